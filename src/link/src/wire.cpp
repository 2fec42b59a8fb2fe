#include "pfnav/link/wire.hpp"

#include <algorithm>
#include <cmath>

namespace pfnav::link {

namespace {

std::int16_t centidegrees(double deg) {
  return static_cast<std::int16_t>(std::lround(std::clamp(deg, -180.0, 180.0) * 100));
}

std::uint16_t sixteenths(double px) {
  return static_cast<std::uint16_t>(std::lround(std::clamp(px, 0.0, 4095.0) * 16));
}

}  // namespace

pfl_command to_wire(const robot::Command& c) {
  return {static_cast<std::uint8_t>(c.motion), centidegrees(c.angle_deg)};
}

std::optional<robot::Command> from_wire(const pfl_command& c) {
  if (c.motion >= PFL_MOTION_COUNT) return std::nullopt;
  return robot::Command{static_cast<robot::Motion>(c.motion), c.angle_cdeg / 100.0};
}

pfl_sensor to_wire(const robot::SensorFrame& f, bool battery_low) {
  pfl_sensor s{};
  s.time_ms = static_cast<std::uint32_t>(std::lround(std::max(0.0, f.time_s) * 1000));
  for (std::size_t i = 0; i < 3; ++i) s.ir_adc[i] = std::min<std::uint16_t>(f.ir_adc[i], 1023);
  s.pan_cdeg = centidegrees(std::clamp(f.pan_deg, -90.0, 90.0));
  s.flags = static_cast<std::uint8_t>((f.fallen ? PFL_FLAG_FALLEN : 0) |
                                      (battery_low ? PFL_FLAG_BATTERY_LOW : 0));
  // The largest regions first (the camera reports them in its own order).
  std::array<const robot::Region*, 15> order{};
  const auto count = static_cast<std::size_t>(std::clamp(f.camera.count, 0, 15));
  for (std::size_t i = 0; i < count; ++i) order[i] = &f.camera.regions[i];
  std::stable_sort(
      order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count),
      [](const robot::Region* a, const robot::Region* b) { return a->pixels > b->pixels; });
  s.region_count = static_cast<std::uint8_t>(std::min<std::size_t>(count, PFL_MAX_REGIONS));
  for (std::size_t i = 0; i < s.region_count; ++i) {
    const auto& r = *order[i];
    s.regions[i] = {r.color, r.pixels, sixteenths(r.cx), sixteenths(r.cy),
                    r.min_x, r.max_x,  r.min_y,          r.max_y};
  }
  return s;
}

robot::SensorFrame from_wire(const pfl_sensor& s) {
  robot::SensorFrame f;
  f.time_s = s.time_ms / 1000.0;
  for (std::size_t i = 0; i < 3; ++i) f.ir_adc[i] = s.ir_adc[i];
  f.pan_deg = s.pan_cdeg / 100.0;
  f.fallen = (s.flags & PFL_FLAG_FALLEN) != 0;
  f.camera.count = std::min<int>(s.region_count, PFL_MAX_REGIONS);
  for (std::size_t i = 0; i < static_cast<std::size_t>(f.camera.count); ++i) {
    const auto& w = s.regions[i];
    auto& r = f.camera.regions[i];
    r.color = w.color;
    r.pixels = w.pixels;
    r.cx = w.cx16 / 16.0;
    r.cy = w.cy16 / 16.0;
    r.min_x = w.min_x;
    r.max_x = w.max_x;
    r.min_y = w.min_y;
    r.max_y = w.max_y;
  }
  return f;
}

std::uint8_t outcome_flags(const robot::Outcome& o) {
  return static_cast<std::uint8_t>((o.fell ? PFL_OUT_FELL : 0) | (o.bumped ? PFL_OUT_BUMPED : 0) |
                                   (o.slipped ? PFL_OUT_SLIPPED : 0) |
                                   (o.knocked_down ? PFL_OUT_KNOCKED_DOWN : 0) |
                                   (o.refused ? PFL_OUT_REFUSED : 0));
}

robot::Outcome from_wire(const pfl_status& s) {
  robot::Outcome o;
  o.duration_s = s.duration_ms / 1000.0;
  o.moved_m = s.moved_mm / 1000.0;
  o.steps = s.steps;
  o.fell = (s.outcome & PFL_OUT_FELL) != 0;
  o.bumped = (s.outcome & PFL_OUT_BUMPED) != 0;
  o.slipped = (s.outcome & PFL_OUT_SLIPPED) != 0;
  o.knocked_down = (s.outcome & PFL_OUT_KNOCKED_DOWN) != 0;
  o.refused = (s.outcome & PFL_OUT_REFUSED) != 0;
  return o;
}

std::span<const std::uint8_t> encode(const pfl_frame& f, FrameBytes& out, const LinkKey* key) {
  return {out.data(), pfl_encode(&f, key ? key->data() : nullptr, out.data(), out.size())};
}

}  // namespace pfnav::link
