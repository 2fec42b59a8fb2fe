#pragma once
// P3: turn the body towards where the target was seen, and the camera back to the front.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class TurnToGoal final : public Activity {
 public:
  static ActivitySchema schema();
  explicit TurnToGoal(const ActivityParameters& p) : min_deg_(p.number("min_deg")) {}
  void step(Context& c) override;

 private:
  double min_deg_;
};

}  // namespace pfnav::supervisor::activities
