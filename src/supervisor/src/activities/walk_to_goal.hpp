#pragma once
// P6: one walk towards the target, long, medium or short by the distance left; "reached" when
// within knocking distance; "blocked" when the front IR sees something nearer than the target.
// With `guarded: 0` (the paper: it gives the approach no obstacle check) the walk is the
// longest that does not pass reach_cm by eq. 1, whatever the beams see.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class WalkToGoal final : public Activity {
 public:
  static ActivitySchema schema();
  explicit WalkToGoal(const ActivityParameters& p);
  void step(Context& c) override;

 private:
  double reach_cm_, margin_cm_, scan_deg_;
  int explore_moves_;
  bool guarded_;
};

}  // namespace pfnav::supervisor::activities
