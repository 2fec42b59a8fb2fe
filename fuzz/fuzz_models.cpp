// libFuzzer harness for the model files a mission is made of: the same bytes as a mission, a
// body, a fault profile and a link-fault profile. Each loads or is refused with an InputError
// (never another exception, a crash or a hang: aliases, sizes and duplicate keys are the YAML
// loader's, ranges each reader's).

#include <cstdint>
#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/link/link_faults.hpp"
#include "pfnav/robot/body_params.hpp"
#include "pfnav/simulation/simulation.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace {

template <class Read>
void refused_or_read(Read&& read) {
  try {
    read();
  } catch (const pfnav::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  refused_or_read([&] { (void)pfnav::supervisor::read_mission(text, "fuzz-mission.yaml"); });
  refused_or_read([&] { (void)pfnav::robot::read_body(text, "fuzz-body.yaml"); });
  refused_or_read([&] { (void)pfnav::supervisor::parse_fault_profile(text, "fuzz-faults.yaml"); });
  refused_or_read([&] { (void)pfnav::link::parse_link_faults(text, "fuzz-link.yaml"); });
  return 0;
}
