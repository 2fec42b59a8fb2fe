#pragma once
// The cells a reading changes, whatever stores them: the shared map (OccupancyGrid, floats) and
// the particles' own maps (ParticleMaps, bytes) apply the same inverse sensor model
// (Probabilistic Robotics §9.2) through these templates.

#include <algorithm>
#include <cmath>

namespace pfnav::mapping::ray {

// Calls visit(cell) once for every cell of `grid` the segment from (x, y) along `angle` crosses
// from `skip` to `length` (half-cell steps: none is missed); stops when the segment leaves the
// grid or visit returns false.
template <class Grid, class Visit>
void trace(const Grid& grid, double x, double y, double angle, double skip, double length,
           Visit&& visit) {
  const double step = grid.cell_m() / 2, c = std::cos(angle), s = std::sin(angle);
  int last = -2;
  for (double t = skip; t < length; t += step) {
    const int k = grid.index(x + t * c, y + t * s);
    if (k < 0) return;
    if (k == last) continue;
    last = k;
    if (!visit(k)) return;
  }
}

// One IR reading of `range_m` from a sensor at (x, y) along `angle`: add(cell, delta) for each
// cell it says something about (RangerModel, occupancy_grid.hpp).
template <class Grid, class Model, class Add>
void reading(const Grid& grid, double x, double y, double angle, double range_m, const Model& m,
             Add&& add) {
  if (!(range_m >= 0) || !std::isfinite(range_m)) return;
  const auto free = [&](int k) {
    add(k, static_cast<float>(m.free_log_odds));
    return true;
  };
  if (range_m >= m.max_m) {
    // Nothing within range, or (when the body does not cover it) something in the fold-back.
    trace(grid, x, y, angle, m.blind_m >= m.min_m ? 0.0 : m.min_m, m.clear_m, free);
    return;
  }
  const double r = std::max(range_m, m.min_m), cell = grid.cell_m();
  trace(grid, x, y, angle, 0, r - cell / 2, free);
  const double c = std::cos(angle), s = std::sin(angle);
  int last = -2;
  for (double t = r; t <= r + m.hit_depth_m; t += cell / 2) {
    const int k = grid.index(x + t * c, y + t * s);
    if (k == last) continue;
    last = k;
    if (k >= 0) add(k, static_cast<float>(m.hit_log_odds));
  }
}

// visit(cell) for every cell whose centre-offset from (x, y) is within `radius_m`.
template <class Grid, class Visit>
void disk(const Grid& grid, double x, double y, double radius_m, Visit&& visit) {
  const double cell = grid.cell_m();
  const int n = static_cast<int>(std::ceil(radius_m / cell));
  for (int dj = -n; dj <= n; ++dj) {
    for (int di = -n; di <= n; ++di) {
      const double px = x + di * cell, py = y + dj * cell;
      if (std::hypot(px - x, py - y) > radius_m) continue;
      const int k = grid.index(px, py);
      if (k >= 0) visit(k);
    }
  }
}

// What a beam from (x, y) along `angle` should read on a map whose cells are told apart by
// klass(cell) (> 0 occupied, 0 unknown, < 0 free): the distance to the first occupied cell (or
// `max_m` when none is within it), or, negative, minus the distance at which the ray enters
// unknown space first.
template <class Grid, class Klass>
double expected_range(const Grid& grid, double x, double y, double angle, double max_m,
                      Klass&& klass) {
  const double step = grid.cell_m() / 2, c = std::cos(angle), s = std::sin(angle);
  for (double t = 0; t < max_m; t += step) {
    const int k = grid.index(x + t * c, y + t * s);
    if (k < 0) return t;
    const int kind = klass(k);
    if (kind > 0) return t;
    if (kind == 0) return -std::max(t, step);
  }
  return max_m;
}

}  // namespace pfnav::mapping::ray
