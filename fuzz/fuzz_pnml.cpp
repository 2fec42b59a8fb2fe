// libFuzzer harness for the PNML reader: any byte string must either load or be refused with
// an InputError; a net that loads is written back and must load again to the same text, and
// its analysis must finish within small limits.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/petri/analysis.hpp"
#include "pfnav/petri/pnml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto net = pfnav::petri::read_pnml(text, "fuzz.pnml");
    const auto written = pfnav::petri::write_pnml(net);
    const auto again = pfnav::petri::read_pnml(written, "roundtrip.pnml");
    if (pfnav::petri::write_pnml(again) != written) std::abort();
    pfnav::petri::AnalysisOptions options;
    options.exploration.max_states = 2000;
    options.invariants.max_work = 200000;
    options.max_coverability_nodes = 2000;
    (void)pfnav::petri::analyse(net, options);
  } catch (const pfnav::InputError&) {
    // refused with a diagnostic: fine
  }
  return 0;
}
