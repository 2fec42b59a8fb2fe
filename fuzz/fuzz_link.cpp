// libFuzzer: any byte stream through the link's decoders (frames and RC-100 packets), every
// decoded frame through every unpacker and the robot's session. Nothing may crash, hang or
// read out of bounds; a command the session accepts must unpack to valid fields.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "pfnav_link.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pfl_decoder d;
  pfl_decoder_init(&d);
  pfl_robot robot, keyed;
  static const std::uint8_t key[PFL_KEY_SIZE] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  pfl_robot_init(&robot, 500, 0, nullptr);
  pfl_robot_init(&keyed, 500, 0, key);
  pfl_rc100_decoder rc;
  pfl_rc100_init(&rc);
  for (std::size_t i = 0; i < size; ++i) {
    std::uint16_t word = 0;
    if (pfl_rc100_push(&rc, data[i], &word)) {
      pfl_command c;
      if (pfl_rc100_parse_command(word, &c) && c.motion >= PFL_MOTION_COUNT) std::abort();
    }
    if (!pfl_decoder_push(&d, data[i])) std::abort();  // next() always makes room
    pfl_frame f;
    while (pfl_decoder_next(&d, &f)) {
      if (f.length > PFL_MAX_PAYLOAD) std::abort();
      pfl_sensor s;
      if (pfl_unpack_sensor(&f, &s) && s.region_count > PFL_MAX_REGIONS) std::abort();
      pfl_status st;
      (void)pfl_unpack_status(&f, &st);
      pfl_command c;
      const auto now = static_cast<std::uint32_t>(i);
      if (pfl_robot_receive(&robot, &f, now, now * 2654435761u, &c) == PFL_ROBOT_EXECUTE &&
          (c.motion >= PFL_MOTION_COUNT || c.angle_cdeg > 18000 || c.angle_cdeg < -18000))
        std::abort();
      // Without the key nothing gets through the authenticated session (a 2^-64 chance).
      if (pfl_robot_receive(&keyed, &f, now, now, &c) != PFL_ROBOT_NONE) std::abort();
      std::uint8_t out[PFL_MAX_FRAME];
      if (pfl_encode(&f, nullptr, out, sizeof out) != PFL_OVERHEAD + f.length) std::abort();
      if (pfl_encode(&f, key, out, sizeof out) != PFL_OVERHEAD + PFL_TAG_SIZE + f.length)
        std::abort();
    }
  }
  return 0;
}
