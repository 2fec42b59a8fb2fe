#pragma once
// Robust net: after a fall, get up.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class GetUp final : public Activity {
 public:
  static ActivitySchema schema() { return {"robust net: the get-up motion after a fall", {}}; }
  void step(Context& c) override {
    c.command({robot::Motion::kGetUp, 0});
    c.memory.clear();  // the heading is new and unknown: what was remembered is misplaced
    c.vars[Var::kGotUp] = c.vars[Var::kFallen] == 0 ? 1 : 0;
  }
};

}  // namespace pfnav::supervisor::activities
