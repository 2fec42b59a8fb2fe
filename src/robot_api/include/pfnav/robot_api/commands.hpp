#pragma once
// What a PC asks of the robot and what it hears back: the motions (the BIOLOID's motion pages),
// a command, a motion's outcome, and the rules a PC keeps about them over a lossy link.

#include <algorithm>

#include "pfnav/robot_api/body_spec.hpp"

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

}  // namespace pfnav::robot
