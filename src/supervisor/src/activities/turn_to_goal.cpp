#include "turn_to_goal.hpp"

#include <cmath>

namespace pfnav::supervisor::activities {

using robot::Motion;

ActivitySchema TurnToGoal::schema() {
  return {"P3: turns the body by the target's bearing, the camera back to the front",
          {ParameterSpec::number("min_deg", 2, 0, 90, "°", "smaller bearings are not turned")}};
}

void TurnToGoal::step(Context& c) {
  const double b = c.target_bearing_deg;
  if (std::fabs(c.pan_deg) > 0.5) c.command({Motion::kPanCamera, 0});
  if (std::fabs(b) >= min_deg_)
    c.command({b > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(b)});
  c.look();
  c.vars[Var::kTurnDone] = 1;
}

}  // namespace pfnav::supervisor::activities
