#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "pfnav/fuzzy/operators.hpp"
#include "pfnav/fuzzy/surface.hpp"
#include "pfnav/monitor/live_mission.hpp"

namespace pfnav::monitor {

namespace {

constexpr int kMembershipSamples = 111;  // 1 cm apart over the IR's 20-130 cm
constexpr int kSurfaceSide = 32;
constexpr int kHeldValues = 5;

nlohmann::json variable(const fuzzy::Variable& v, bool sampled) {
  nlohmann::json j = {{"name", v.name}, {"description", v.description}};
  const bool finite = std::isfinite(v.minimum) && std::isfinite(v.maximum) && v.maximum > v.minimum;
  if (finite) j["range"] = {v.minimum, v.maximum};
  j["terms"] = nlohmann::json::array();
  for (const auto& t : v.terms) {
    nlohmann::json term = {{"name", t.name}};
    if (sampled && finite) {  // membership samples, evenly from the range's minimum to maximum
      term["membership"] = nlohmann::json::array();
      for (int k = 0; k < kMembershipSamples; ++k) {
        const double x = v.minimum + (v.maximum - v.minimum) * k / (kMembershipSamples - 1);
        const double m = fuzzy::membership(t, x);
        term["membership"].push_back(std::isfinite(m) ? m : 0.0);
      }
    }
    j["terms"].push_back(term);
  }
  return j;
}

nlohmann::json surface(const fuzzy::Engine& e, std::size_t output, double held) {
  fuzzy::SurfaceSpec spec{e.inputs[0].name, e.inputs[1].name, e.outputs[output].name, {},
                          kSurfaceSide,     kSurfaceSide};
  if (e.inputs.size() == 3) spec.at = {{e.inputs[2].name, held}};
  const auto s = fuzzy::sample_surface(e, spec, "<mission FIS>");
  nlohmann::json values = nlohmann::json::array();
  for (const double v : s.values) values.push_back(std::isfinite(v) ? nlohmann::json(v) : nullptr);
  nlohmann::json j = {{"x", e.inputs[s.x].name},
                      {"y", e.inputs[s.y].name},
                      {"output", e.outputs[output].name},
                      {"columns", s.columns},
                      {"rows", s.rows},
                      {"x_range", {s.x_min, s.x_max}},
                      {"y_range", {s.y_min, s.y_max}},
                      {"values", values}};
  if (e.inputs.size() == 3) j["held"] = {{e.inputs[2].name, held}};
  return j;
}

}  // namespace

std::string fis_json(const fuzzy::Engine& e) {
  nlohmann::json j = {{"name", e.name}, {"description", e.description}};
  j["inputs"] = nlohmann::json::array();
  for (const auto& v : e.inputs) j["inputs"].push_back(variable(v, true));
  j["outputs"] = nlohmann::json::array();
  for (const auto& v : e.outputs) {
    auto o = variable(v, false);
    o["categorical"] = fuzzy::categorical(v);
    j["outputs"].push_back(o);
  }
  j["rules"] = nlohmann::json::array();  // in the order of a log line's fis.rules
  for (const auto& b : e.rule_blocks)
    for (const auto& r : b.rules) j["rules"].push_back(r.text);
  j["surfaces"] = nlohmann::json::array();
  const bool drawable = e.inputs.size() >= 2 && e.inputs.size() <= 3 && !e.outputs.empty();
  try {
    for (std::size_t o = 0; drawable && o < e.outputs.size(); ++o) {
      const auto& third = e.inputs.size() == 3 ? e.inputs[2] : e.inputs[0];
      for (int k = 0; k < (e.inputs.size() == 3 ? kHeldValues : 1); ++k) {
        const double held =
            third.minimum + (third.maximum - third.minimum) * k / std::max(1, kHeldValues - 1);
        j["surfaces"].push_back(surface(e, o, held));
      }
    }
  } catch (const InputError&) {  // an input without a finite range: no surfaces to draw
    j["surfaces"] = nlohmann::json::array();
  }
  return j.dump();
}

}  // namespace pfnav::monitor
