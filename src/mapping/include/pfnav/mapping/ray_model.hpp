#pragma once
// The cells a reading changes, whatever stores them: the shared map (OccupancyGrid, floats) and
// the particles' own maps (ParticleMaps, bytes) apply the same inverse sensor model
// (Probabilistic Robotics §9.2) through these templates.

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfnav::mapping::ray {

// A direction as its cosine and sine: a particle's beams are its heading's, turned by fixed
// angles (angle addition, not a sin and a cos a beam).
struct Direction {
  double c = 1, s = 0;
  static Direction of(double angle) { return {std::cos(angle), std::sin(angle)}; }
  Direction turned(Direction by) const { return {c * by.c - s * by.s, s * by.c + c * by.s}; }
};

// Calls visit(cell, t) for every cell of `grid` the segment from (x, y) in direction `d` crosses
// from `skip` to `length`, in order, with t the distance at which the segment enters it (skip
// for the first): the cell-by-cell traversal of Amanatides & Woo (1987), no cell missed or
// visited twice. Stops when the segment leaves the grid or visit returns false.
template <class Grid, class Visit>
void cells_along(const Grid& grid, double x, double y, Direction d, double skip, double length,
                 Visit&& visit) {
  if (!(skip < length)) return;
  const double c = d.c, s = d.s, per_cell = 1 / grid.cell_m();
  const double gx = (x + skip * c + grid.half_extent()) * per_cell;
  const double gy = (y + skip * s + grid.half_extent()) * per_cell;
  const double fi = std::floor(gx), fj = std::floor(gy);
  const int side = grid.side();
  if (!(fi >= 0 && fj >= 0 && fi < side && fj < side)) return;
  int i = static_cast<int>(fi), j = static_cast<int>(fj);
  const int di = c > 0 ? 1 : -1, dj = s > 0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Distances along the segment between column (row) boundaries, and to the next one.
  const double across_i = c != 0 ? grid.cell_m() / std::fabs(c) : kNever;
  const double across_j = s != 0 ? grid.cell_m() / std::fabs(s) : kNever;
  double next_i = c != 0 ? skip + (c > 0 ? fi + 1 - gx : gx - fi) * across_i : kNever;
  double next_j = s != 0 ? skip + (s > 0 ? fj + 1 - gy : gy - fj) * across_j : kNever;
  double t = skip;
  for (;;) {
    if (!visit(j * side + i, t)) return;
    if (next_i < next_j) {
      t = next_i;
      next_i += across_i;
      i += di;
    } else {
      t = next_j;
      next_j += across_j;
      j += dj;
    }
    if (t >= length || i < 0 || j < 0 || i >= side || j >= side) return;
  }
}

// visit(cell) for each cell cells_along() crosses.
template <class Grid, class Visit>
void trace(const Grid& grid, double x, double y, Direction d, double skip, double length,
           Visit&& visit) {
  cells_along(grid, x, y, d, skip, length, [&](int k, double) { return visit(k); });
}
template <class Grid, class Visit>
void trace(const Grid& grid, double x, double y, double angle, double skip, double length,
           Visit&& visit) {
  trace(grid, x, y, Direction::of(angle), skip, length, visit);
}

// One IR reading of `range_m` from a sensor at (x, y) along `angle`: add(cell, delta) for each
// cell it says something about (RangerModel, occupancy_grid.hpp).
template <class Grid, class Model, class Add>
void reading(const Grid& grid, double x, double y, Direction d, double range_m, const Model& m,
             Add&& add) {
  if (!(range_m >= 0) || !std::isfinite(range_m)) return;
  const auto free = [&](int k) {
    add(k, static_cast<float>(m.free_log_odds));
    return true;
  };
  if (range_m >= m.max_m) {
    // Nothing within range, or (when the body does not cover it) something in the fold-back.
    trace(grid, x, y, d, m.blind_m >= m.min_m ? 0.0 : m.min_m, m.clear_m, free);
    return;
  }
  const double r = std::max(range_m, m.min_m), cell = grid.cell_m();
  trace(grid, x, y, d, 0, r - cell / 2, free);
  const double c = d.c, s = d.s;
  int last = -2;
  for (double t = r; t <= r + m.hit_depth_m; t += cell / 2) {
    const int k = grid.index(x + t * c, y + t * s);
    if (k == last) continue;
    last = k;
    if (k >= 0) add(k, static_cast<float>(m.hit_log_odds));
  }
}
template <class Grid, class Model, class Add>
void reading(const Grid& grid, double x, double y, double angle, double range_m, const Model& m,
             Add&& add) {
  reading(grid, x, y, Direction::of(angle), range_m, m, add);
}

// visit(cell) for every cell whose offset (in whole cells) from the cell of (x, y) is within
// `radius_m`; nothing when (x, y) is off the grid. Returns the offset's bound, in cells.
template <class Grid, class Visit>
int disk(const Grid& grid, double x, double y, double radius_m, Visit&& visit) {
  const double cell = grid.cell_m();
  const int n = static_cast<int>(std::ceil(radius_m / cell));
  const int centre = grid.index(x, y), side = grid.side();
  if (centre < 0) return n;
  const int ci = centre % side, cj = centre / side;
  const double r2 = radius_m * radius_m;
  for (int dj = -n; dj <= n; ++dj) {
    for (int di = -n; di <= n; ++di) {
      const double dx = di * cell, dy = dj * cell;
      const int i = ci + di, j = cj + dj;
      if (dx * dx + dy * dy > r2 || i < 0 || j < 0 || i >= side || j >= side) continue;
      visit(j * side + i);
    }
  }
  return n;
}

// What a beam from (x, y) in direction `d` should read on a map whose cells are told apart by
// klass(cell) (> 0 occupied, 0 unknown, < 0 free): the distance to the first occupied cell (or
// `max_m` when none is within it), or, negative, minus the distance at which the ray enters
// unknown space first.
template <class Grid, class Klass>
double expected_range(const Grid& grid, double x, double y, Direction d, double max_m,
                      Klass&& klass) {
  const double least = grid.cell_m() / 2;
  double range = max_m;  // also when the beam leaves the grid first (never within a beam's reach)
  cells_along(grid, x, y, d, 0, max_m, [&](int k, double t) {
    const int kind = klass(k);
    if (kind > 0) range = t + least;  // the surface is, on average, half a cell in
    if (kind == 0) range = -std::max(t, least);
    return kind < 0;
  });
  return range;
}

}  // namespace pfnav::mapping::ray
