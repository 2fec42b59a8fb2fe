#include "log_format.hpp"

#include <stdexcept>

namespace pfnav::supervisor::detail {

nlohmann::json frame_json(const Sensed& s) {
  const auto& f = s.frame;
  nlohmann::json j = {{"time_s", f.time_s},
                      {"ir_adc", f.ir_adc},
                      {"pan_deg", f.pan_deg},
                      {"fallen", f.fallen},
                      {"link_ok", s.link_ok}};
  j["regions"] = nlohmann::json::array();
  for (int i = 0; i < f.camera.count; ++i) {
    const auto& r = f.camera.regions[static_cast<std::size_t>(i)];
    j["regions"].push_back({{"color", r.color},
                            {"pixels", r.pixels},
                            {"cx", r.cx},
                            {"cy", r.cy},
                            {"box", {r.min_x, r.max_x, r.min_y, r.max_y}}});
  }
  return j;
}

Sensed frame_from_json(const nlohmann::json& j) {
  Sensed s;
  s.link_ok = j.value("link_ok", true);
  auto& f = s.frame;
  f.time_s = j.at("time_s").get<double>();
  f.ir_adc = j.at("ir_adc").get<std::array<std::uint16_t, 3>>();
  f.pan_deg = j.at("pan_deg").get<double>();
  f.fallen = j.at("fallen").get<bool>();
  for (const auto& r : j.at("regions")) {
    if (f.camera.count >= static_cast<int>(f.camera.regions.size()))
      throw std::out_of_range("more than 15 regions in a frame");
    auto& out = f.camera.regions[static_cast<std::size_t>(f.camera.count++)];
    out.color = r.at("color").get<std::uint8_t>();
    out.pixels = r.at("pixels").get<std::uint16_t>();
    out.cx = r.at("cx").get<double>();
    out.cy = r.at("cy").get<double>();
    const auto box = r.at("box").get<std::array<std::uint8_t, 4>>();
    out.min_x = box[0];
    out.max_x = box[1];
    out.min_y = box[2];
    out.max_y = box[3];
  }
  return s;
}

nlohmann::json command_json(const robot::Command& c, const robot::Outcome& o) {
  return {{"motion", robot::motion_name(c.motion)},
          {"angle_deg", c.angle_deg},
          {"duration_s", o.duration_s},
          {"moved_m", o.moved_m},
          {"steps", o.steps},
          {"fell", o.fell},
          {"bumped", o.bumped},
          {"slipped", o.slipped},
          {"knocked_down", o.knocked_down},
          {"refused", o.refused}};
}

robot::Motion motion_named(const std::string& name) {
  for (int m = 0; m <= static_cast<int>(robot::Motion::kGetUp); ++m) {
    if (name == robot::motion_name(static_cast<robot::Motion>(m)))
      return static_cast<robot::Motion>(m);
  }
  throw std::out_of_range("unknown motion '" + name + "'");
}

robot::Command command_from_json(const nlohmann::json& j) {
  return {motion_named(j.at("motion").get<std::string>()), j.at("angle_deg").get<double>()};
}

robot::Outcome outcome_from_json(const nlohmann::json& j) {
  robot::Outcome o;
  o.duration_s = j.at("duration_s").get<double>();
  o.moved_m = j.at("moved_m").get<double>();
  o.steps = j.at("steps").get<int>();
  o.fell = j.at("fell").get<bool>();
  o.bumped = j.at("bumped").get<bool>();
  o.slipped = j.at("slipped").get<bool>();
  o.knocked_down = j.at("knocked_down").get<bool>();
  o.refused = j.at("refused").get<bool>();
  return o;
}

}  // namespace pfnav::supervisor::detail
