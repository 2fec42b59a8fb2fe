#pragma once
// P10: carry out the FIS's action: turn (or turn around), then walk its length unless
// something is right ahead. With `same_way_after: N`, after N changes in a row that found no
// walk, a turn goes the way the last one went, whatever the FIS says, until a walk is made: in
// a corner the FIS may otherwise turn left, then right, then left, on the spot for ever.
// With `guarded: 0` (the paper's: the FIS alone keeps the robot off the walls) it turns as the
// FIS says and walks the FIS's length as the nearest of the three walks, whatever is ahead.

#include "pfnav/supervisor/activity.hpp"

namespace pfnav::supervisor::activities {

class ChangeDirection final : public Activity {
 public:
  static ActivitySchema schema();
  explicit ChangeDirection(const ActivityParameters& p);
  void step(Context& c) override;

 private:
  void as_the_fis_says(Context& c) const;

  double turn_deg_, stop_cm_, scan_deg_;
  int same_way_after_;
  bool guarded_;
};

}  // namespace pfnav::supervisor::activities
