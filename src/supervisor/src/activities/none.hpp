#pragma once
// A place that is a condition, not an activity (e.g. "link up" in the robust net).

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class None final : public Activity {
 public:
  static ActivitySchema schema() { return {"a place that is a condition, not an activity", {}}; }
  void step(Context&) override {}
};

}  // namespace pfnav::supervisor::activities
