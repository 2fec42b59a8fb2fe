#pragma once
// What an activity works with: the robot, the variables the guards read, the latest percept,
// the explorer's navigator and what activities hand on to each other (the last sighting of the
// target, a pending FIS decision, dead-reckoned pose for loop detection).

#include <array>
#include <optional>
#include <string>

#include <memory>

#include "pfnav/mapping/mapper.hpp"
#include "pfnav/navigation/beam_edges.hpp"
#include "pfnav/navigation/obstacle_memory.hpp"
#include "pfnav/navigation/wall_follower.hpp"
#include "pfnav/perception/ir_calibration.hpp"
#include "pfnav/robot_api/body_spec.hpp"
#include "pfnav/supervisor/mission.hpp"
#include "pfnav/supervisor/robot_port.hpp"
#include "pfnav/supervisor/variables.hpp"

namespace pfnav::supervisor {

// Places revisited on a coarse grid of the dead-reckoned pose: an exploration that keeps coming
// back to the same cell is going round in a loop.
class LoopDetector {
 public:
  static constexpr int kSide = 24;       // cells per side (covers 6 m at 0.25 m)
  static constexpr double kCell = 0.25;  // m
  // Counts a visit; true when this cell has now been visited `limit` times (then forgotten).
  bool visit(double x, double y, int limit);
  // How often the cell at (x, y) was visited since it last made a loop.
  int visits(double x, double y) const;

 private:
  std::array<std::uint8_t, kSide * kSide> counts_{};
};

struct Stats {
  int motions = 0, bumps = 0, falls = 0;
};

struct Context {
  Context(RobotPort& r, Variables& v, navigation::WallFollower& n,
          const perception::IrCalibration& i, const robot::CameraParams& c, double f)
      : robot(r), vars(v), ir(i), camera(c), focal_px(f), wall_follower_(&n) {}
  // Without the FIS wall follower, for a program whose missions never explore with it (the
  // `explore` activity then fails its control cycle unless the mission navigates by map).
  Context(RobotPort& r, Variables& v, const perception::IrCalibration& i,
          const robot::CameraParams& c, double f)
      : robot(r), vars(v), ir(i), camera(c), focal_px(f) {}

  // The FIS wall follower; std::logic_error when the context was built without one.
  navigation::WallFollower& navigator() const;
  bool has_navigator() const { return wall_follower_ != nullptr; }

  RobotPort& robot;
  Variables& vars;
  const perception::IrCalibration& ir;
  robot::CameraParams camera;
  double focal_px = 0;
  double edge_cm = 16;  // from an IR sensor to the body's edge along its beam
  double radius_m = 0.10, ir_offset_m = -0.06;  // the footprint; the IR mounts (body_params)
  double knock_reach_cm = 6;  // how far beyond the footprint the knock's swing reaches
  std::array<double, 3> ir_deg{0, 90, -90};  // the front, left and right beams

  // The last sighting of the target (bearing relative to the body, deg; distance, cm).
  double target_bearing_deg = 0, target_distance_cm = 0;
  bool target_seen = false;
  double pan_deg = 0;
  // Exploration state.
  navigation::Decision pending;
  double pending_turn_deg = 0;  // a turn of this size instead of the activity's (0: its own)
  // Changes of direction in a row that found no walk, and which way the last one turned (+1
  // left, -1 right).
  int unwalked_changes = 0, unwalked_turn = 0;
  int moves_since_search = 0;
  int ignore_target_moves = 0;    // after a blocked approach, explore before looking again
  bool search_when_free = false;  // and then look again at once
  int escape_moves_left = 0;      // after leaving a loop: walk on that way while the front is clear
  LoopDetector loops;
  // IR hits of the last motions, in the odometry frame (off unless the mission asks).
  navigation::ObstacleMemory memory{0};
  double memory_margin_m = 0.03;  // walks keep this far sideways from remembered points
  // Edges seen between a beam's last reading and its next go into the memory too (the mission
  // says); the last reading of each beam, while the robot is up.
  bool memory_edges = false;
  std::array<navigation::BeamReading, 3> last_readings{};
  bool last_readings_valid = false;
  bool walk_in_steps = false;  // walks as short walks, sensed after each (the mission says)
  bool loops_to_least_visited = false;  // a loop is left towards the least visited cell
  double turn_piece_deg = 10;           // a turn goes in pieces of at most this, sensed after each
  double target_x = 0, target_y = 0;    // where the target was last seen (dead-reckoned frame)
  int loops_broken = 0;
  // Dead reckoning from the commanded motions (the supervisor does not know the true pose).
  double x = 0, y = 0, heading = 0;
  // Dead reckoning alone, never corrected by the map: the obstacle memory's frame, whose points
  // must keep their place relative to the body when the map's estimate jumps. Without a map
  // navigator it is (x, y, heading).
  navigation::Pose2 odometry;
  // In the odometry frame: the body facing `heading_here` (an angle of the activities' frame,
  // that of x, y, heading), and a disk given in the activities' frame.
  navigation::Pose2 to_odometry(double heading_here) const;
  navigation::Disk to_odometry(navigation::Disk d) const;
  // The robot's map and its pose on it, when the mission keeps one (mission `map:`); its frame
  // is the dead-reckoned one's (the start at the origin, heading 0).
  std::unique_ptr<mapping::Mapper> map;
  mapping::MotionNoiseModel noise;
  // The map decides the exploring moves (mission `navigator: map`); then the pose the
  // activities use is the map's estimate. The goal being walked to and for how many moves.
  bool navigate_by_map = false;
  int map_goal = -1, map_goal_moves = 0;
  int map_searches = 1;  // whole searches of the arena begun
  double half_fov_rad = 0.65;
  double step_m = 0.04;  // the body's step, for walks whose steps the link does not report
  Stats stats;
  const char* finished = nullptr;  // the outcome, once the mission has ended (a literal: no
                                   // allocation in the control cycle)
  bool success = false;

  // The body's footprint and IR mounts.
  void set_body(const robot::BodyParams& body);
  // What the mission says about navigating: the obstacle memory, walks in steps, loops.
  // (After set_body: the map's localizer uses the body's noise.)
  void set_mission(const MissionFile& mission, std::uint64_t seed = 1);
  // Executes a motion, counts it, integrates it, and senses afterwards.
  robot::Outcome command(const robot::Command& c);
  // A fresh frame without moving.
  void look();
  void perceive(const robot::SensorFrame& f);

 private:
  robot::Outcome execute(const robot::Command& c, bool counts_as_motion);

  navigation::WallFollower* wall_follower_ = nullptr;
};

}  // namespace pfnav::supervisor
