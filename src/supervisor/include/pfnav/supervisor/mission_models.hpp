#pragma once
// What a mission file brings to a supervisor besides its net: the mission itself, the IR
// calibration and the FIS navigator, loaded one way for a run (simulation or link) and a replay.

#include <string>

#include "pfnav/fuzzy/engine.hpp"
#include "pfnav/navigation/wall_follower.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/supervisor/mission.hpp"

namespace pfnav::supervisor {

// The mission's files as parsed, nothing compiled yet: copyable, so a batch reads them once.
struct MissionSources {
  // A mission file or shipped name (resolve_mission); InputError for a file that does not load.
  explicit MissionSources(const std::string& mission_name_or_path);

  MissionFile mission;
  perception::IrCalibration ir;
  std::string fis_path;  // the mission's `fis`, or the shipped wall follower
  fuzzy::Engine fis;
};

struct MissionModels {
  explicit MissionModels(const std::string& mission_name_or_path)
      : MissionModels(MissionSources(mission_name_or_path)) {}
  explicit MissionModels(const MissionSources& sources);

  MissionFile mission;
  perception::IrCalibration ir;
  std::string fis_path;
  navigation::WallFollower navigator;
};

// A file shipped in models/ (the source tree's).
std::string shipped_model(const std::string& file);

}  // namespace pfnav::supervisor
