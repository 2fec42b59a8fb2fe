// libFuzzer: any byte stream through the link's decoders (frames, RC-100 packets, the body bus's
// Dynamixel packets), every decoded frame through every unpacker and the robot's session, every
// Dynamixel packet's parameters through the body device's sensor block. Nothing may crash, hang
// or read out of bounds; a command the session accepts must unpack to valid fields.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "pfnav_dxl.h"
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
  dxl_decoder bus;
  dxl_decoder_init(&bus);
  for (std::size_t i = 0; i < size; ++i) {
    dxl_packet p;
    if (dxl_decoder_push(&bus, data[i], &p)) {
      if (p.count > DXL_MAX_PARAMS) std::abort();
      std::uint8_t block[BODY_SENSORS_SIZE] = {};
      for (std::size_t k = 0; k < p.count && k < sizeof block; ++k) block[k] = p.params[k];
      pfl_sensor s;
      if (body_unpack_sensors(block, &s) && s.region_count > PFL_MAX_REGIONS) std::abort();
      std::uint8_t out[DXL_MAX_PACKET];
      if (dxl_encode(&p, out, sizeof out) != p.count + 6u) std::abort();
    }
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
