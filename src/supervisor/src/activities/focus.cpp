#include "focus.hpp"

#include <cmath>

namespace pfnav::supervisor::activities {

ActivitySchema Focus::schema() {
  return {"P4: looks again; centred when the target is within the tolerance",
          {ParameterSpec::number("tolerance_deg", 6, 0.1, 37, "°",
                                 "how far off the axis counts as centred")}};
}

void Focus::step(Context& c) {
  c.look();
  c.vars[Var::kCentered] =
      c.vars[Var::kTargetVisible] != 0 && std::fabs(c.target_bearing_deg) <= tolerance_deg_;
}

}  // namespace pfnav::supervisor::activities
