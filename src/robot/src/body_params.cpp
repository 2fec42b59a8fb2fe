#include "pfnav/robot/body_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

#include "pfnav/common/data_path.hpp"
#include "pfnav/common/diagnostic.hpp"
#include "pfnav/yaml/document.hpp"

namespace pfnav::robot {

namespace {

// Every settable field: "section.key" → where it goes. Integers are read as numbers and
// checked to be whole.
struct Field {
  double* real = nullptr;
  int* whole = nullptr;
  bool positive = false;
  bool signed_value = false;  // angles may be negative
};

std::map<std::string, Field> fields_of(BodyParams& b) {
  auto& m = b.motion;
  auto& n = b.noise;
  auto& i = b.ir;
  auto& c = b.camera;
  const auto pos = [](double* p) { return Field{p, nullptr, true}; };
  const auto any = [](double* p) { return Field{p, nullptr, false}; };
  const auto whole = [](int* p) { return Field{nullptr, p, true}; };
  const auto angle = [](double* p) { return Field{p, nullptr, false, true}; };  // or an offset
  return {
      {"footprint_radius_m", pos(&b.footprint_radius_m)},
      {"motion.walk_short_m", pos(&m.walk_short_m)},
      {"motion.walk_medium_m", pos(&m.walk_medium_m)},
      {"motion.walk_long_m", pos(&m.walk_long_m)},
      {"motion.step_m", pos(&m.step_m)},
      {"motion.step_s", pos(&m.step_s)},
      {"motion.turn_deg_per_s", pos(&m.turn_deg_per_s)},
      {"motion.turn_around_s", pos(&m.turn_around_s)},
      {"motion.pan_deg_per_s", pos(&m.pan_deg_per_s)},
      {"motion.knock_down_s", pos(&m.knock_down_s)},
      {"motion.knock_reach_m", pos(&m.knock_reach_m)},
      {"motion.get_up_s", pos(&m.get_up_s)},
      {"noise.step_sigma", any(&n.step_sigma)},
      {"noise.drift_sigma_m", any(&n.drift_sigma_m)},
      {"noise.heading_sigma_deg", any(&n.heading_sigma_deg)},
      {"noise.heading_bias_sigma_deg", any(&n.heading_bias_sigma_deg)},
      {"noise.turn_sigma", any(&n.turn_sigma)},
      {"noise.slip_probability", any(&n.slip_probability)},
      {"noise.slip_loss_min", any(&n.slip_loss_min)},
      {"noise.slip_loss_max", any(&n.slip_loss_max)},
      {"noise.fall_per_step", any(&n.fall_per_step)},
      {"noise.fall_long_walk_factor", any(&n.fall_long_walk_factor)},
      {"noise.fall_after_turn_factor", any(&n.fall_after_turn_factor)},
      {"noise.fall_on_bump", any(&n.fall_on_bump)},
      {"noise.get_up_heading_sigma_deg", any(&n.get_up_heading_sigma_deg)},
      {"ir.mount_offset_m", angle(&i.mount_offset_m)},
      {"ir.front_deg", angle(&i.front_deg)},
      {"ir.left_deg", angle(&i.left_deg)},
      {"ir.right_deg", angle(&i.right_deg)},
      {"ir.rays", whole(&i.rays)},
      {"ir.spread_deg", any(&i.spread_deg)},
      {"ir.noise", any(&i.noise)},
      {"ir.period_s", pos(&i.period_s)},
      {"ir.adc_bits", whole(&i.adc_bits)},
      {"ir.adc_vref", pos(&i.adc_vref)},
      {"ir.max_range_m", pos(&i.max_range_m)},
      {"camera.width", whole(&c.width)},
      {"camera.height", whole(&c.height)},
      {"camera.fov_deg", pos(&c.fov_deg)},
      {"camera.height_m", pos(&c.height_m)},
      {"camera.edge_loss_px", any(&c.edge_loss_px)},
      {"camera.pan_limit_deg", pos(&c.pan_limit_deg)},
      {"camera.segmentation_sigma", any(&c.segmentation_sigma)},
      {"camera.miss_probability", any(&c.miss_probability)},
      {"camera.min_pixels", whole(&c.min_pixels)},
      {"camera.columns", whole(&c.columns)},
  };
}

}  // namespace

BodyParams read_body(const std::string& yaml_text, const std::string& file) {
  const auto fail = [&](const YAML::Mark& m, const std::string& message) {
    throw InputError(Diagnostic{file, {m.line + 1, m.column + 1}, "body", message, {}});
  };
  const YAML::Node root = yaml::load(yaml_text, file, "body");
  if (!root.IsMap())
    fail(root.Mark(), "a body file is a mapping (name, motion, noise, ir, camera)");
  BodyParams b;
  auto fields = fields_of(b);
  const std::function<void(const YAML::Node&, const std::string&)> walk =
      [&](const YAML::Node& map, const std::string& prefix) {
        for (const auto& kv : map) {
          const auto key = prefix + kv.first.as<std::string>();
          if (key == "name" || key == "description") {
            if (key == "name") b.name = kv.second.as<std::string>();
            continue;
          }
          if (kv.second.IsMap() && prefix.empty()) {
            walk(kv.second, key + ".");
            continue;
          }
          const auto f = fields.find(key);
          if (f == fields.end()) fail(kv.first.Mark(), "unknown body parameter '" + key + "'");
          if (!kv.second.IsScalar()) fail(kv.second.Mark(), "'" + key + "' is a number");
          const auto text = kv.second.as<std::string>();
          char* end = nullptr;
          const double v = std::strtod(text.c_str(), &end);
          if (text.empty() || *end != '\0' || !std::isfinite(v))
            fail(kv.second.Mark(), "'" + key + "' must be a number, not '" + text + "'");
          if ((v < 0 && !f->second.signed_value) || (f->second.positive && v == 0))
            fail(kv.second.Mark(),
                 "'" + key + "' must be " + (f->second.positive ? "positive" : "at least 0"));
          if (f->second.whole) {
            if (v != std::floor(v) || v > 1e6)
              fail(kv.second.Mark(), "'" + key + "' is a whole number");
            *f->second.whole = static_cast<int>(v);
          } else {
            *f->second.real = v;
          }
        }
      };
  try {
    walk(root, "");
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a plain value
    fail(e.mark, e.msg);
  }
  if (b.ir.rays < 1) fail(root.Mark(), "'ir.rays' must be at least 1");
  if (b.ir.adc_bits > 16) fail(root.Mark(), "'ir.adc_bits' is at most 16");
  if (b.camera.columns < 1 || b.camera.width < 2 || b.camera.height < 2)
    fail(root.Mark(), "the camera needs a size and at least one occlusion column");
  if (b.noise.slip_loss_min > b.noise.slip_loss_max)
    fail(root.Mark(), "'noise.slip_loss_min' is above 'noise.slip_loss_max'");
  return b;
}

BodyParams read_body_file(const std::string& path) {
  return read_body(read_text_file(path), path);
}

std::string resolve_body(const std::string& name_or_path) {
  return resolve_named_file(name_or_path, {"models", "", "body", "body", "bioloid, bioloid-ideal"});
}

}  // namespace pfnav::robot
