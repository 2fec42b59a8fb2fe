#pragma once
// Robust net: the link is down — hold still and look again.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class Hold final : public Activity {
 public:
  static ActivitySchema schema() {
    return {"robust net: the link is down; hold still and look again", {}};
  }
  void step(Context& c) override { c.look(); }
};

}  // namespace pfnav::supervisor::activities
