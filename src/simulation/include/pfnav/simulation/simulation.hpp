#pragma once
// One simulated mission, end to end: a world, a body with a seed, the mission's supervisor
// driving the body through the robot port; what the run did, for JSON, SVG and batches.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pfnav/fuzzy/engine.hpp"
#include "pfnav/mapping/mapper.hpp"
#include "pfnav/robot/body_params.hpp"
#include "pfnav/robot/simulated_robot.hpp"
#include "pfnav/supervisor/mission_models.hpp"
#include "pfnav/supervisor/robot_port.hpp"
#include "pfnav/world/svg.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::supervisor {

using SimulatedRobot = robot::SimulatedRobot;

struct RunInputs;

struct RunOptions {
  std::string mission = "map";  // a mission file or shipped name (the default: docs/navigation.md)
  std::string world = "config1";  // a world file or shipped name
  std::string body = "bioloid";   // a body file or shipped name
  std::string faults = "none";    // a fault profile file or shipped name (none, paper, harsh)
  std::uint64_t seed = 1;
  std::string log_path;  // one JSON line per control cycle, flushed as it goes
  // A robot to drive instead of the simulated body (a link to the real robot or the emulator):
  // then the world and body files give only the geometry the supervisor needs, the faults are
  // the robot's business, and the trajectory is the dead-reckoned one.
  RobotPort* robot = nullptr;
  // The mission's map is the world's true one from the start (it still estimates its pose on
  // it): the oracle that navigation is compared against. Needs a mission with a `map:`.
  bool oracle_map = false;
  // The result carries a picture of the map at the end (RunResult::map_cells, last_plan) for
  // --svg; off in batches (it costs a plan over the whole grid).
  bool map_picture = false;
  // The mission, world, body and fault files as load_inputs() read them for these options:
  // a batch reads its files once, not once a run (they were most of a short run's time).
  // When set, the names above are not read again.
  std::shared_ptr<const RunInputs> inputs;
};

struct TrajectoryPoint {
  world::Vec2 at;
  std::string place;  // the current place's id
};

// How the trajectory SVG draws the path while a place is marked.
struct PlaceStyle {
  std::string color;  // "#rrggbb": the mission file's, else its activity's ("": grey)
  std::string label;  // "P2 Robot searching goal": the id and the net's name for it
};

struct RunResult {
  std::map<std::string, PlaceStyle> place_styles;  // by place id
  std::string mission, world;
  std::uint64_t seed = 0;
  bool success = false;
  std::string outcome;  // target_knocked_down, timeout, safe_stop, knock_failed
  int motions = 0, collisions = 0, falls = 0, cycles = 0, loops_broken = 0;
  double sim_time_s = 0, path_m = 0;
  // How far the supervisor's pose (the map's estimate when it keeps one, else dead reckoning)
  // is from the true one at the end, m; -1 when the truth is unknown (over a link).
  double pose_error_m = -1;
  std::vector<std::string> fired;
  std::vector<TrajectoryPoint> trajectory;
  std::vector<world::SvgMark> marks;  // collisions and falls where they happened
  // The robot's map at the end (in the world's frame, placed from the start pose): occupied,
  // free and searched, free and not, exploration goals; and its last plan.
  std::vector<world::SvgCell> map_cells;
  std::vector<world::Vec2> last_plan;
  // Link statistics (name → value) when the run went over a link: the run's JSON has them.
  std::vector<std::pair<std::string, double>> link;
};

RunResult run_mission(const RunOptions& options);

// The oracle: the world's walls and obstacles (and what lies beyond them) given to the map, in
// its frame (the start's); a cell is occupied when anything solid is within half a cell of its
// centre. Runs and their replays both build it so.
void give_true_map(mapping::Mapper& map, const world::World& world);

class Supervisor;

// One mission a control cycle at a time: run_mission runs it to the end, the monitor steps it.
class MissionRun {
 public:
  explicit MissionRun(const RunOptions& options);  // InputError for any bad file
  ~MissionRun();
  MissionRun(const MissionRun&) = delete;
  MissionRun& operator=(const MissionRun&) = delete;

  // One control cycle (and its log line, with --log); false once the mission has ended.
  bool step();
  bool finished() const;
  // Fires an enabled transition by hand, whatever its guard says; false when it is not
  // enabled; InputError when the net has no such transition.
  bool fire(const std::string& transition_id);
  // Injects a fault into the simulated body: "fall". InputError for another name, or over a
  // link (the body is the robot's).
  void inject_fault(const std::string& fault);
  RunResult result() const;  // so far (outcome "running" until it ends)
  double time_s() const;     // the robot's clock (cheap: result() copies the whole path)
  const Supervisor& supervisor() const;
  const world::World& world() const;
  // The mission's FIS (the wall follower's), as read.
  const fuzzy::Engine& fis() const;
  // Each place's colour and label on the trajectory pictures (RunResult::place_styles).
  const std::map<std::string, PlaceStyle>& place_styles() const;
  // The last cycle as a JSON object with the keys of a log line (docs/cli.md).
  std::string state_json() const;
  // The robot's map now, compact (the monitor's /api/state "map"; docs/monitor.md): the part of
  // the grid with evidence, one character a cell, row after row from the lowest — '?' unknown,
  // '.' free, ',' free and searched by the camera, '#' occupied — with where it lies in the
  // world. "null" when the mission keeps no map.
  std::string map_json() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The stock RC-100 link between the supervisor and the simulated body, in simulated time (a
// fault profile's `link:`; docs/supervisor.md): packets lost in outages of outage_s, beginning
// every outage_every_s on average (exponential), and outside them each with probability
// `loss`; a command or status lost costs the status timeout.
struct SimulatedLink {
  bool enabled = false;
  double loss = 0, outage_every_s = 0, outage_s = 0, status_timeout_s = 15;
};

// The world and the body's parameters (with the fault profile applied) as run_mission loads
// them: what the robot emulator needs to build the same body.
struct SimulationSetup {
  world::World world;
  robot::BodyParams body;
  SimulatedLink link;  // the fault profile's (a simulated run only; over a link, the link's)
};
SimulationSetup load_setup(const RunOptions& options);

// Everything a run reads from files, read once (RunOptions::inputs); each run copies it.
struct RunInputs {
  MissionSources models;
  SimulationSetup setup;
};
std::shared_ptr<const RunInputs> load_inputs(const RunOptions& options);  // InputError

// A fault profile (models/faults-NAME.yaml): what it sets in a body's parameters, and the link
// a simulated run goes through.
struct FaultProfile {
  std::string name;
  double fall_per_step = 0, fall_on_bump = 0;
  SimulatedLink link;
};
FaultProfile read_fault_profile(const std::string& name_or_path);
FaultProfile parse_fault_profile(const std::string& text, const std::string& file);

// The run's JSON object (docs/cli.md, contract).
std::string run_json(const RunResult& r);
// The arena with the path coloured by Petri net place, falls and collisions marked (Fig. 12/14).
std::string run_svg(const RunResult& r, const world::World& w);

}  // namespace pfnav::supervisor
