#include "pfnav/mapping/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace pfnav::mapping {

OccupancyGrid::OccupancyGrid(GridSpec spec)
    : cell_(std::clamp(spec.cell_m, 0.01, 0.5)),
      half_(std::max(spec.extent_m, 1.0) / 2),
      side_(static_cast<int>(std::ceil(2 * half_ / cell_))),
      log_odds_(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_), 0.0f),
      looked_(log_odds_.size(), 0) {
  half_ = side_ * cell_ / 2;
  per_cell_ = 1 / cell_;
  touched_ = {side_, side_, -1, -1};
}

int OccupancyGrid::index(double x, double y) const {
  const double fi = std::floor((x + half_) * per_cell_), fj = std::floor((y + half_) * per_cell_);
  if (!(fi >= 0 && fj >= 0 && fi < side_ && fj < side_)) return -1;
  return at(static_cast<int>(fi), static_cast<int>(fj));
}

bool OccupancyGrid::take_changes() {
  const bool c = changed_;
  changed_ = false;
  return c;
}

void OccupancyGrid::add(int cell, float delta) {
  if (cell < 0) return;
  auto& l = log_odds_[static_cast<std::size_t>(cell)];
  const float before = l;
  const int i = column(cell), j = row(cell);
  touched_ = {std::min(touched_.lo_i, i), std::min(touched_.lo_j, j), std::max(touched_.hi_i, i),
              std::max(touched_.hi_j, j)};
  l = std::clamp(l + delta, -kClamp, kClamp);
  // Only a change of class (free, unknown, occupied) changes a plan.
  const auto klass = [](float v) { return v > kOccupied ? 1 : (v < kFree ? -1 : 0); };
  if (klass(before) != klass(l)) changed_ = true;
}

void OccupancyGrid::trace(double x, double y, double angle, double skip, double length, float delta,
                          bool stop_at_obstacle, bool look) {
  // Half-cell steps: every cell the ray crosses is visited at least once; each once.
  const double step = cell_ / 2, c = std::cos(angle), s = std::sin(angle);
  int last = -2;
  for (double t = skip; t < length; t += step) {
    const int k = index(x + t * c, y + t * s);
    if (k < 0) return;
    if (k == last) continue;
    last = k;
    if (stop_at_obstacle && occupied(k)) return;
    if (look) {
      auto& n = looked_[static_cast<std::size_t>(k)];
      if (n < 255) ++n;
    } else {
      add(k, delta);
    }
  }
}

void OccupancyGrid::add_reading(double x, double y, double angle, double range_m,
                                const RangerModel& m) {
  if (!(range_m >= 0) || !std::isfinite(range_m)) return;
  if (range_m >= m.max_m) {
    // Nothing within range, or (when the body does not cover it) something in the fold-back.
    const double skip = m.blind_m >= m.min_m ? 0.0 : m.min_m;
    trace(x, y, angle, skip, m.clear_m, static_cast<float>(m.free_log_odds), false, false);
    return;
  }
  const double r = std::max(range_m, m.min_m);
  trace(x, y, angle, 0, r - cell_ / 2, static_cast<float>(m.free_log_odds), false, false);
  const double c = std::cos(angle), s = std::sin(angle);
  int last = -2;
  for (double t = r; t <= r + m.hit_depth_m; t += cell_ / 2) {
    const int k = index(x + t * c, y + t * s);
    if (k == last) continue;
    last = k;
    add(k, static_cast<float>(m.hit_log_odds));
  }
}

void OccupancyGrid::forget_looks() {
  std::fill(looked_.begin(), looked_.end(), std::uint8_t{0});
}

void OccupancyGrid::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0f);
  touched_ = {side_, side_, -1, -1};
  forget_looks();
  changed_ = true;
}

void OccupancyGrid::add_footprint(double x, double y, double radius_m) {
  const int n = static_cast<int>(std::ceil(radius_m / cell_));
  for (int dj = -n; dj <= n; ++dj) {
    for (int di = -n; di <= n; ++di) {
      const double px = x + di * cell_, py = y + dj * cell_;
      if (std::hypot(px - x, py - y) > radius_m) continue;
      const int k = index(px, py);
      if (k >= 0 && log_odds(k) > -kClamp) add(k, -kClamp);
    }
  }
}

void OccupancyGrid::add_contact(double x, double y) {
  add(index(x, y), kClamp);
}

void OccupancyGrid::add_view(double x, double y, double angle, double half_fov, double range_m) {
  // One ray per cell width at the far end.
  const int rays = std::max(3, static_cast<int>(std::ceil(2 * half_fov * range_m / cell_)));
  for (int k = 0; k < rays; ++k) {
    const double a = angle - half_fov + 2 * half_fov * k / (rays - 1);
    trace(x, y, a, 0, range_m, 0, true, true);
  }
}

void OccupancyGrid::add_target_ray(double x, double y, double angle, double distance_m) {
  trace(x, y, angle, 0, distance_m - 2 * cell_, -kClamp / 4, false, false);
}

}  // namespace pfnav::mapping
