#pragma once

#include <algorithm>
// The simulated humanoid: discrete motions in (the Bioloid's motion pages), sensor frames out,
// in simulated time, deterministic by seed. The world and the true pose live here only; a
// supervisor sees nothing but the frames.

#include <cstdint>

#include "pfnav/robot/body_params.hpp"
#include "pfnav/robot/sensors.hpp"
#include "pfnav/world/world.hpp"

namespace pfnav::robot {

enum class Motion {
  kWalkShort,
  kWalkMedium,
  kWalkLong,
  kTurnLeft,   // by angle_deg
  kTurnRight,  // by angle_deg
  kTurnAround,
  kPanCamera,  // to angle_deg (absolute, left positive)
  kKnockDown,
  kGetUp,
};
const char* motion_name(Motion m);
// A walk's nominal length (0 for a motion that is not a walk): what a robot that cannot measure
// its steps reports.
inline double nominal_walk_m(const MotionTimes& m, Motion motion) {
  switch (motion) {
    case Motion::kWalkShort:
      return m.walk_short_m;
    case Motion::kWalkMedium:
      return m.walk_medium_m;
    case Motion::kWalkLong:
      return m.walk_long_m;
    default:
      return 0;
  }
}

struct Command {
  Motion motion = Motion::kWalkShort;
  double angle_deg = 0;
};

// How long a motion takes as the body file says, without noise or mishap: what a PC can expect
// before the motion's status arrives. A pan is taken at its longest (a half turn of the camera).
double nominal_duration_s(const MotionTimes& m, const Command& c);
// How long a PC waits for a motion's status before it takes the command or its status as lost
// (the stock RC-100 link resends nothing): twice the nominal duration and a second, never
// longer than `longest_s`. A fixed wait as long as the longest motion made every lost 5 cm
// walk cost 15 s (docs/navigation.md).
double status_wait_s(const MotionTimes& m, const Command& c, double longest_s);

struct Outcome {
  double duration_s = 0;
  double moved_m = 0;
  int steps = 0;
  bool fell = false, bumped = false, slipped = false;
  bool knocked_down = false;  // the target fell
  bool refused = false;       // nothing happened: lying on the floor (get up first)

  // A motion done in pieces (a turn in 10° steps, a walk in short walks): the sum of them.
  void add(const Outcome& piece) {
    duration_s += piece.duration_s;
    moved_m += piece.moved_m;
    steps += piece.steps;
    fell = fell || piece.fell;
    bumped = bumped || piece.bumped;
    slipped = slipped || piece.slipped;
    knocked_down = knocked_down || piece.knocked_down;
    refused = refused || piece.refused;
  }
};

// Whether a command may be sent again when its status does not come: running it twice leaves
// the robot as running it once (a pan goes to an absolute angle; walks and turns are relative,
// a knock may have knocked). A link that resends nothing otherwise resends these, up to
// `kRepeatTries` sends in all while the link is up: a PC that took a lost pan as made computed
// every bearing after it from the wrong angle (docs/protocol.md).
inline bool repeatable(const Command& c) {
  return c.motion == Motion::kPanCamera;
}
constexpr int kRepeatTries = 3;
// Where a PC that got a motion's status holds the camera to point (degrees): where a pan that
// was not refused sent it, otherwise where it was.
inline double pan_after(double was_deg, const Command& c, const Outcome& received) {
  if (c.motion != Motion::kPanCamera || received.refused) return was_deg;
  return std::clamp(c.angle_deg, -90.0, 90.0);
}

// Whether a PC that got a motion's status holds the robot as lying on the floor: it fell, or it
// refused (the body refuses only then, and the status of the fall itself may have been lost);
// a get-up that was not refused stands it up.
inline bool down_after(bool was_down, const Command& c, const Outcome& received) {
  if (c.motion == Motion::kGetUp) return was_down && received.refused;
  return was_down || received.fell || received.refused;
}

struct SensorFrame {
  double time_s = 0;
  std::array<std::uint16_t, 3> ir_adc{};  // front, left, right
  double pan_deg = 0;
  bool fallen = false;  // the robot's gyro says it lies on the floor
  CameraFrame camera;
};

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
