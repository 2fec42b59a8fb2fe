#pragma once
// The shipped files the fault-handling tests start from: the paper's net, the robust fault spec
// and the net the two make.

#include <string>

#include "pfnav/fault_handling/add_faults.hpp"
#include "pfnav/fault_handling/fault_spec.hpp"
#include "pfnav/petri/pnml.hpp"

namespace pfnav::fault_handling::shipped {

inline const std::string kModels = std::string(PFNAV_SOURCE_DIR) + "/models/";
inline const std::string kPaperNet = kModels + "supervisor-paper.pnml";
inline const std::string kRobustSpec = kModels + "fault-handling-robust.yaml";

inline petri::Net paper_net() {
  return petri::read_pnml_file(kPaperNet);
}
inline FaultNet robust() {
  return add_faults(paper_net(), read_fault_spec_file(kRobustSpec));
}

}  // namespace pfnav::fault_handling::shipped
