#pragma once

// The simulated humanoid: discrete motions in (the Bioloid's motion pages), sensor frames out,
// in simulated time, deterministic by seed. The world and the true pose live here only; a
// supervisor sees nothing but the frames.

#include <cstdint>

#include "pfnav/robot/body_params.hpp"
#include "pfnav/robot/sensors.hpp"
#include "pfnav/robot_api/commands.hpp"
#include "pfnav/robot_api/frames.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::robot {

class Body {
 public:
  Body(BodyParams params, const world::World& world, std::uint64_t seed);

  Outcome execute(const Command& c);
  SensorFrame sense();
  // Back to the state it was made in (the world's start, the target standing, the same seed):
  // the emulator's robot for a new session.
  void reset();

  const world::Pose& pose() const { return pose_; }
  double pan_rad() const { return pan_; }
  bool fallen() const { return fallen_; }
  // An injected fault (the monitor's "fault: fall"): the robot lies on the floor now.
  void fall_over() { fallen_ = true; }
  bool target_standing() const { return target_standing_; }
  double time_s() const { return time_; }
  // What really happened so far (the PC may not have heard of all of it over a link).
  int collisions() const { return collisions_; }
  int falls() const { return falls_; }
  // Stands still for `seconds` (a PC waiting for an answer that does not come).
  void wait(double seconds) { time_ += std::max(0.0, seconds); }
  const BodyParams& params() const { return p_; }
  const Camera& camera() const { return camera_; }
  const world::World& world() const { return world_; }

 private:
  Outcome walk(double distance, bool long_walk);
  Outcome turn(double angle_rad, double duration_s);
  double gauss(double sigma);
  bool chance(double p);

  BodyParams p_;
  const world::World& world_;
  std::uint64_t seed_;
  Rng rng_;
  IrArray ir_;
  Camera camera_;
  world::Pose pose_;
  double pan_ = 0, time_ = 0, heading_bias_ = 0;
  bool fallen_ = false, target_standing_ = true, just_turned_ = false;
  int collisions_ = 0, falls_ = 0;
};

}  // namespace pfnav::robot
