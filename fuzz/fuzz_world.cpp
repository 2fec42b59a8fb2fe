// libFuzzer harness for world files: any byte string loads or is refused with an InputError
// (YAML syntax, missing fields, bad geometry, an unreachable target), never anything else.

#include <cstdint>
#include <string>

#include "pfnav/common/diagnostic.hpp"
#include "pfnav/world/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto w = pfnav::world::read_world(text, "fuzz.yaml");
    (void)w.cast({w.start().x, w.start().y}, w.start().heading, 5.0);
  } catch (const pfnav::InputError&) {
  }
  return 0;
}
