#pragma once
// P8: the task is done.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Done final : public Activity {
 public:
  static ActivitySchema schema() { return {"P8: the mission succeeded", {}}; }
  void step(Context& c) override {
    c.finished = "target_knocked_down";
    c.success = true;
  }
};

}  // namespace pfnav::supervisor::activities
