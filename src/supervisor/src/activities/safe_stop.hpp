#pragma once
// Robust net: battery low — stop for good.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class SafeStop final : public Activity {
 public:
  static ActivitySchema schema() { return {"robust net: battery low; stop for good", {}}; }
  void step(Context& c) override { c.finished = "safe_stop"; }
};

}  // namespace pfnav::supervisor::activities
