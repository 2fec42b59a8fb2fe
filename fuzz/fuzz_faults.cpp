// libFuzzer harness for fault specs: any byte string, read as a fault spec and added to the
// paper's net, must either be refused with an InputError or give a net whose PNML reads back the
// same and whose proof is decided or stopped within small limits.
//   scripts/fuzz faults

#include <cstdint>
#include <cstdlib>
#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fault_handling/add_faults.hpp"
#include "pfnav/fault_handling/fault_proof.hpp"
#include "pfnav/petri/pnml.hpp"

namespace {

// Read once: the fuzzer runs from the repository's root (scripts/fuzz).
const pfnav::petri::Net& paper_net() {
  static const auto net = pfnav::petri::read_pnml_file("models/supervisor-paper.pnml");
  return net;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  namespace fh = pfnav::fault_handling;
  try {
    const auto spec = fh::parse_fault_spec(text, "fuzz.yaml");
    const auto faulty = fh::add_faults(paper_net(), spec);
    const auto written = pfnav::petri::write_pnml(faulty.net, {spec.comment, "page0"});
    const auto again = pfnav::petri::read_pnml(written, "again.pnml");
    if (pfnav::petri::write_pnml(again, {spec.comment, "page0"}) != written) std::abort();
    pfnav::petri::QueryLimits limits;
    limits.max_states = 5000;
    limits.max_seconds = 2;
    (void)fh::prove(faulty, limits);
  } catch (const pfnav::InputError&) {
  }
  return 0;
}
