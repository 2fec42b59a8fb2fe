#pragma once
// What a mission file brings to a supervisor besides its net: the mission itself, the IR
// calibration and the FIS navigator, loaded one way for a run (simulation or link) and a replay.

#include <string>

#include "pfnav/navigation/wall_follower.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace pfnav::supervisor {

struct MissionModels {
  // A mission file or shipped name (resolve_mission); InputError for a file that does not load.
  explicit MissionModels(const std::string& mission_name_or_path);

  MissionFile mission;
  perception::IrCalibration ir;
  std::string fis_path;  // the mission's `fis`, or the shipped wall follower
  navigation::WallFollower navigator;
};

// A file shipped in models/ (the source tree's).
std::string shipped_model(const std::string& file);

}  // namespace pfnav::supervisor
