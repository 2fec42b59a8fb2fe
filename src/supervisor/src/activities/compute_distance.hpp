#pragma once
// P5: the distance by eq. 1 (perception already computed it from the pixel count).

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class ComputeDistance final : public Activity {
 public:
  static ActivitySchema schema() { return {"P5: the target's distance by eq. 1", {}}; }
  void step(Context& c) override {
    c.vars[Var::kTargetDistance] = c.target_distance_cm;
    c.vars[Var::kTaskSelected] = c.target_seen ? 1 : 0;
  }
};

}  // namespace pfnav::supervisor::activities
