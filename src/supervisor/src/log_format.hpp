#pragma once
// The run log's vocabulary (docs/cli.md, `pfnav run --log`): frames, commands and outcomes as
// JSON, both ways, so that `pfnav replay` can feed a logged run back through the supervisor.

#include <nlohmann/json.hpp>

#include "pfnav/robot/body.hpp"

namespace pfnav::supervisor::detail {

nlohmann::json frame_json(const robot::SensorFrame& f);
robot::SensorFrame frame_from_json(const nlohmann::json& j);
nlohmann::json command_json(const robot::Command& c, const robot::Outcome& o);
robot::Command command_from_json(const nlohmann::json& j);
robot::Outcome outcome_from_json(const nlohmann::json& j);
// "walk_long" → Motion; throws std::out_of_range for an unknown name.
robot::Motion motion_named(const std::string& name);

}  // namespace pfnav::supervisor::detail
