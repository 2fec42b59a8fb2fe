#pragma once
// pfnav's types on the wire: robot::Command, robot::SensorFrame and robot::Outcome to and from
// the firmware library's fixed-point messages (firmware/include/pfnav_link.h). Encoding rounds
// to the wire's resolution (1/100°, 1/16 pixel, 1 ms, 1 mm); decoding checks every field.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "pfnav/robot/body.hpp"
#include "pfnav_link.h"

namespace pfnav::link {

using FrameBytes = std::array<std::uint8_t, PFL_MAX_FRAME>;
// The pre-shared key of the authenticated mode (docs/protocol.md, "Authenticated mode").
using LinkKey = std::array<std::uint8_t, PFL_KEY_SIZE>;

pfl_command to_wire(const robot::Command& c);
std::optional<robot::Command> from_wire(const pfl_command& c);

// The largest PFL_MAX_REGIONS regions go on the wire (the target is the largest of its colour).
pfl_sensor to_wire(const robot::SensorFrame& f, bool battery_low = false);
robot::SensorFrame from_wire(const pfl_sensor& s);

std::uint8_t outcome_flags(const robot::Outcome& o);
robot::Outcome from_wire(const pfl_status& s);

// A whole frame's bytes (the size is the span's); tagged when a key is given.
std::span<const std::uint8_t> encode(const pfl_frame& f, FrameBytes& out,
                                     const LinkKey* key = nullptr);

}  // namespace pfnav::link
