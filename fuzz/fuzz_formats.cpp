// libFuzzer harness for the FIS and FCL readers (the first byte picks one): any byte string
// must load or be refused with an InputError; a model that loads is written back in its format
// (refusals allowed: FIS cannot say everything), and what is written must read back to the
// same text; a model that validates is evaluated on a few inputs.

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/fuzzy/evaluator.hpp"
#include "pfnav/fuzzy/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using pfnav::fuzzy::ModelFormat;
  const auto format = (data[0] & 1) ? ModelFormat::kFcl : ModelFormat::kFis;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const auto engine = pfnav::fuzzy::read_model(text, format, "fuzz");
    try {
      const auto written = pfnav::fuzzy::write_model(engine, format);
      const auto again = pfnav::fuzzy::read_model(written, format, "again");
      if (pfnav::fuzzy::write_model(again, format) != written) std::abort();
    } catch (const pfnav::InputError&) {
    }
    pfnav::fuzzy::Evaluator ev(engine, "fuzz");
    for (double x : {0.0, 0.5, 1.0, -3.0, 1e9}) {
      for (std::size_t i = 0; i < engine.inputs.size(); ++i) ev.set_input(i, x);
      ev.process();
    }
  } catch (const pfnav::InputError&) {
  }
  return 0;
}
