#pragma once
// P1: an instruction arrives at once (the simulator's operator is always ready).

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Wait final : public Activity {
 public:
  static ActivitySchema schema() {
    return {"P1: the operator's instruction (the simulator's arrives at once)", {}};
  }
  void step(Context& c) override { c.vars[Var::kInstructed] = 1; }
};

}  // namespace pfnav::supervisor::activities
