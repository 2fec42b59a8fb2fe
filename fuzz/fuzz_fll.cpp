// libFuzzer harness for the FLL reader and the evaluator: any byte string must load or be
// refused with an InputError; a model that loads and validates is evaluated on a few inputs,
// and its FLL export must read back to the same text.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/fll.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto engine = pfnav::fuzzy::read_fll(text, "fuzz.fll");
    const auto written = pfnav::fuzzy::write_fll(engine);
    if (pfnav::fuzzy::write_fll(pfnav::fuzzy::read_fll(written, "again.fll")) != written)
      std::abort();
    pfnav::fuzzy::Evaluator ev(engine, "fuzz.fll");
    for (double x : {0.0, 0.5, 1.0, -3.0, 1e9}) {
      for (std::size_t i = 0; i < engine.inputs.size(); ++i) ev.set_input(i, x);
      ev.process();
    }
  } catch (const pfnav::InputError&) {
  }
  return 0;
}
