#include "pfnav/navigation/obstacle_memory.hpp"

#include <algorithm>
#include <cmath>

namespace pfnav::navigation {

void ObstacleMemory::record(double x, double y, int motion_count) {
  if (max_age_ <= 0) return;
  points_[next_] = {x, y, motion_count};
  next_ = (next_ + 1) % kCapacity;
  size_ = std::min(size_ + 1, kCapacity);
}

Clearance ObstacleMemory::clearance(const Pose2& from, double radius_m, double lateral_margin_m,
                                    double horizon_m, int motion_count, Disk ignore) const {
  Clearance c{horizon_m, 0};
  const double reach = radius_m + lateral_margin_m;
  const double cos_h = std::cos(from.heading), sin_h = std::sin(from.heading);
  for (std::size_t i = 0; i < size_; ++i) {
    const Point& p = points_[i];
    if (motion_count - p.stamp >= max_age_) continue;
    if (std::hypot(p.x - ignore.x, p.y - ignore.y) < ignore.radius) continue;
    const double dx = p.x - from.x, dy = p.y - from.y;
    const double ahead = dx * cos_h + dy * sin_h;
    const double lateral = -dx * sin_h + dy * cos_h;
    // Behind the centre a point cannot be walked into; beside it further than the reach, never.
    if (ahead <= 0 || std::fabs(lateral) >= reach) continue;
    const double travel = std::max(0.0, ahead - std::sqrt(reach * reach - lateral * lateral));
    if (travel < c.travel_m) c = {travel, lateral > 0 ? 1 : -1};
  }
  return c;
}

}  // namespace pfnav::navigation
