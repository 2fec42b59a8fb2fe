#include "pfnav/navigation/beam_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfnav::navigation {

namespace {
double turn_between(const BeamReading& from, const BeamReading& to) {
  return std::remainder(to.angle - from.angle, 2 * std::numbers::pi);
}
}  // namespace

bool neighbours(const BeamReading& a, const BeamReading& b, const EdgeRule& rule) {
  return std::fabs(turn_between(a, b)) <= rule.max_turn_rad &&
         std::hypot(b.x - a.x, b.y - a.y) <= rule.max_shift_m;
}

// The rays in between have the two readings' sensor positions and angles interpolated; the
// points are on them at the nearer reading's range (the far ray shows the gap is open there).
EdgePoints edge_points(const BeamReading& a, const BeamReading& b, const EdgeRule& rule) {
  EdgePoints e;
  if (!neighbours(a, b, rule)) return e;
  const BeamReading& nearer = a.range_m < b.range_m ? a : b;
  const BeamReading& further = a.range_m < b.range_m ? b : a;
  if (further.range_m - nearer.range_m <= rule.jump_m || nearer.range_m >= rule.max_range_m)
    return e;
  const double turn = turn_between(nearer, further);
  const double span =
      std::fabs(turn) * nearer.range_m + std::hypot(further.x - nearer.x, further.y - nearer.y);
  const int n =
      std::clamp(static_cast<int>(std::ceil(span / rule.spacing_m)), 2, EdgePoints::kCapacity + 1);
  for (int k = 1; k < n && k <= rule.fill * n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double angle = nearer.angle + t * turn;
    e.points[static_cast<std::size_t>(e.count++)] = {
        nearer.x + t * (further.x - nearer.x) + nearer.range_m * std::cos(angle),
        nearer.y + t * (further.y - nearer.y) + nearer.range_m * std::sin(angle)};
  }
  return e;
}

}  // namespace pfnav::navigation
