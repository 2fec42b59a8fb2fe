#pragma once
// The run log's vocabulary (docs/cli.md, `pfnav run --log`): frames, commands and outcomes as
// JSON, both ways, so that `pfnav replay` can feed a logged run back through the supervisor.

#include <nlohmann/json.hpp>

#include "pfnav/robot/body.hpp"

namespace pfnav::supervisor::detail {

// A frame as the supervisor sensed it, with whether the link was up then (a simulated body's
// always is): the "link_ok" guard variable comes from it.
struct Sensed {
  robot::SensorFrame frame;
  bool link_ok = true;
};
nlohmann::json frame_json(const Sensed& s);
Sensed frame_from_json(const nlohmann::json& j);  // a log without "link_ok": up
nlohmann::json command_json(const robot::Command& c, const robot::Outcome& o);
robot::Command command_from_json(const nlohmann::json& j);
robot::Outcome outcome_from_json(const nlohmann::json& j);
// "walk_long" → Motion; throws std::out_of_range for an unknown name.
robot::Motion motion_named(const std::string& name);

}  // namespace pfnav::supervisor::detail
