#pragma once
// One simulated mission, end to end: a world, a body with a seed, the mission's supervisor
// driving the body through the robot port; what the run did, for JSON, SVG and batches.

#include <cstdint>
#include <string>
#include <vector>

#include "pfnav/world/svg.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::supervisor {

struct RunOptions {
  std::string mission = "robust";  // a mission file or shipped name
  std::string world = "config1";   // a world file or shipped name
  std::string body = "bioloid";    // a body file or shipped name
  std::string faults = "none";     // a fault profile file or shipped name (none, paper, harsh)
  std::uint64_t seed = 1;
  std::string log_path;  // one JSON line per control cycle, flushed as it goes
};

struct TrajectoryPoint {
  world::Vec2 at;
  std::string place;  // the current place's id
};

struct RunResult {
  std::string mission, world;
  std::uint64_t seed = 0;
  bool success = false;
  std::string outcome;  // target_knocked_down, timeout, safe_stop, knock_failed
  int motions = 0, collisions = 0, falls = 0, cycles = 0, loops_broken = 0;
  double sim_time_s = 0, path_m = 0;
  std::vector<std::string> fired;
  std::vector<TrajectoryPoint> trajectory;
  std::vector<world::SvgMark> marks;  // collisions and falls where they happened
};

RunResult run_mission(const RunOptions& options);

// A fault profile (models/faults-NAME.yaml): what it sets in a body's parameters.
struct FaultProfile {
  std::string name;
  double fall_per_step = 0, fall_on_bump = 0;
};
FaultProfile read_fault_profile(const std::string& name_or_path);

// The run's JSON object (docs/cli.md, contract).
std::string run_json(const RunResult& r);
// The arena with the path coloured by Petri net place, falls and collisions marked (Fig. 12/14).
std::string run_svg(const RunResult& r, const world::World& w);

}  // namespace pfnav::supervisor
