#include "pfnav/robot_api/commands.hpp"

#include <cmath>

namespace pfnav::robot {

double nominal_duration_s(const MotionTimes& m, const Command& c) {
  switch (c.motion) {
    case Motion::kWalkShort:
    case Motion::kWalkMedium:
    case Motion::kWalkLong: {
      const double length = nominal_walk_m(m, c.motion);
      return std::max(1.0, std::round(length / m.step_m)) * m.step_s;
    }
    case Motion::kTurnLeft:
    case Motion::kTurnRight:
      return std::fabs(c.angle_deg) / m.turn_deg_per_s;
    case Motion::kTurnAround:
      return m.turn_around_s;
    case Motion::kPanCamera:
      return 180 / m.pan_deg_per_s;
    case Motion::kKnockDown:
      return m.knock_down_s;
    case Motion::kGetUp:
      return m.get_up_s;
  }
  return 0;
}

double status_wait_s(const MotionTimes& m, const Command& c, double longest_s) {
  return std::min(longest_s, 2 * nominal_duration_s(m, c) + 1.0);
}

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::kWalkShort:
      return "walk_short";
    case Motion::kWalkMedium:
      return "walk_medium";
    case Motion::kWalkLong:
      return "walk_long";
    case Motion::kTurnLeft:
      return "turn_left";
    case Motion::kTurnRight:
      return "turn_right";
    case Motion::kTurnAround:
      return "turn_around";
    case Motion::kPanCamera:
      return "pan_camera";
    case Motion::kKnockDown:
      return "knock_down";
    case Motion::kGetUp:
      return "get_up";
  }
  return "?";
}

}  // namespace pfnav::robot
