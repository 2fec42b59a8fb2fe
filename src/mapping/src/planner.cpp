#include "pfnav/mapping/planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pfnav/mapping/ray_model.hpp"

namespace pfnav::mapping {

namespace {
constexpr float kFar = 1e6f;
constexpr double kDiagonal = 1.41421356237309515;
}  // namespace

template <class T>
void Planner::fill_box(std::vector<T>& cells, OccupancyGrid::Extent box, T value) const {
  for (int j = box.lo_j; j <= box.hi_j; ++j) {
    const auto row = cells.begin() + static_cast<std::ptrdiff_t>(j) * side_;
    std::fill(row + box.lo_i, row + box.hi_i + 1, value);
  }
}

Planner::Planner(const OccupancyGrid& grid, CostSpec spec)
    : grid_(grid),
      spec_(spec),
      side_(grid.side()),
      distance_(grid.cells(), kFar),
      cost_(grid.cells(), kInfinity),
      parent_(grid.cells(), -1),
      heap_at_(grid.cells(), -1),
      cluster_(grid.cells(), -1),
      blacklisted_(grid.cells(), 0) {
  heap_.reserve(grid.cells());
  queue_.reserve(grid.cells());
}

void Planner::update_costmap() {
  // Two passes of the 3-4 chamfer mask (in units of a third of a cell), over the part of the
  // grid that has evidence and a margin of the inflation's width (elsewhere: no obstacle near).
  const auto at = [&](int i, int j) -> float& {
    return distance_[static_cast<std::size_t>(j * side_ + i)];
  };
  const auto t = grid_.touched();
  const int margin = static_cast<int>(std::ceil(spec_.inflate_m / grid_.cell_m())) + 2;
  const int i0 = std::max(0, t.lo_i - margin), j0 = std::max(0, t.lo_j - margin);
  const int i1 = std::min(side_ - 1, t.hi_i + margin), j1 = std::min(side_ - 1, t.hi_j + margin);
  // Only the last box holds distances (elsewhere all are kFar): reset it, not the whole grid.
  fill_box(distance_, costmap_box_, kFar);
  costmap_box_ = {i0, j0, i1, j1};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) at(i, j) = grid_.occupied(grid_.at(i, j)) ? 0 : kFar;
  // Row by row: the terms from the neighbouring row first (loops without a dependency, which
  // the compiler vectorises), then the one along the row (serial). The minimum does not depend
  // on the order its terms are taken in, so this is the classic raster scan's result.
  const auto n = static_cast<std::size_t>(i1 - i0 + 1);
  const auto from_row = [n](float* d, const float* other) {
    for (std::size_t k = 0; k < n; ++k) d[k] = std::min(d[k], other[k] + 3);
    for (std::size_t k = 1; k < n; ++k) d[k] = std::min(d[k], other[k - 1] + 4);
    for (std::size_t k = 0; k + 1 < n; ++k) d[k] = std::min(d[k], other[k + 1] + 4);
  };
  for (int j = j0; j <= j1; ++j) {
    float* d = &at(i0, j);
    if (j > j0) from_row(d, &at(i0, j - 1));
    for (std::size_t k = 1; k < n; ++k) d[k] = std::min(d[k], d[k - 1] + 3);
  }
  for (int j = j1; j >= j0; --j) {
    float* d = &at(i0, j);
    if (j < j1) from_row(d, &at(i0, j + 1));
    for (std::size_t k = n - 1; k > 0; --k) d[k - 1] = std::min(d[k - 1], d[k] + 3);
  }
}

double Planner::clearance(int cell) const {
  return distance_[static_cast<std::size_t>(cell)] / 3.0 * grid_.cell_m();
}

void Planner::heap_place(std::size_t k, int cell) {
  heap_[k] = cell;
  heap_at_[static_cast<std::size_t>(cell)] = static_cast<int>(k);
}

void Planner::heap_up(std::size_t k) {
  const int c = heap_[k];
  while (k > 0 && cost_to(c) < cost_to(heap_[(k - 1) / 2])) {
    heap_place(k, heap_[(k - 1) / 2]);
    k = (k - 1) / 2;
  }
  heap_place(k, c);
}

void Planner::heap_down(std::size_t k) {
  const int c = heap_[k];
  for (;;) {
    std::size_t child = 2 * k + 1;
    if (child >= heap_.size()) break;
    if (child + 1 < heap_.size() && cost_to(heap_[child + 1]) < cost_to(heap_[child])) ++child;
    if (!(cost_to(heap_[child]) < cost_to(c))) break;
    heap_place(k, heap_[child]);
    k = child;
  }
  heap_place(k, c);
}

int Planner::heap_pop() {
  const int c = heap_[0];
  heap_at_[static_cast<std::size_t>(c)] = -2;  // settled
  const int last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) {
    heap_[0] = last;
    heap_down(0);
  }
  return c;
}

// The eight neighbours of the settled cell `c`, through it if that is cheaper.
void Planner::relax_neighbours(int c) {
  const double cell = grid_.cell_m();
  const double band = std::max(1e-9, spec_.inflate_m - spec_.lethal_m);
  const int i = grid_.column(c), j = grid_.row(c);
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      if (di == 0 && dj == 0) continue;
      const int a = i + di, b = j + dj;
      if (a < 0 || b < 0 || a >= side_ || b >= side_) continue;
      const int n = grid_.at(a, b);
      if (heap_at_[static_cast<std::size_t>(n)] == -2) continue;
      const double room = clearance(n);
      // A lethal cell is passable only on the way out of the lethal band (the robot may
      // stand in it: dead reckoning drifts, a bump pushes it there), never deeper in.
      if (room < spec_.lethal_m && !(room > 0 && room >= clearance(c))) continue;
      double factor = 1;
      if (room < spec_.inflate_m) factor += spec_.inflation_cost * (spec_.inflate_m - room) / band;
      if (!grid_.known(n)) factor += spec_.unknown_cost;
      const double through = cost_to(c) + factor * cell * (di != 0 && dj != 0 ? kDiagonal : 1);
      if (through >= cost_to(n)) continue;
      cost_[static_cast<std::size_t>(n)] = through;
      parent_[static_cast<std::size_t>(n)] = c;
      if (heap_at_[static_cast<std::size_t>(n)] < 0) {
        heap_.push_back(n);
        heap_up(heap_.size() - 1);
      } else {
        heap_up(static_cast<std::size_t>(heap_at_[static_cast<std::size_t>(n)]));
      }
    }
  }
}

void Planner::plan_from(double x, double y) {
  // The search writes only within the known cells and their neighbours (the touched box and
  // one cell more): the last search's box is all there is to reset.
  fill_box(cost_, plan_box_, kInfinity);
  fill_box(parent_, plan_box_, -1);
  fill_box(heap_at_, plan_box_, -1);
  plan_box_ = kNoBox;
  heap_.clear();
  start_ = grid_.index(x, y);
  if (start_ < 0) return;
  const auto t = grid_.touched();
  const int si = grid_.column(start_), sj = grid_.row(start_);
  plan_box_ = {std::max(0, std::min(t.lo_i, si) - 1), std::max(0, std::min(t.lo_j, sj) - 1),
               std::min(side_ - 1, std::max(t.hi_i, si) + 1),
               std::min(side_ - 1, std::max(t.hi_j, sj) + 1)};
  cost_[static_cast<std::size_t>(start_)] = 0;
  heap_.push_back(start_);
  heap_at_[static_cast<std::size_t>(start_)] = 0;
  while (!heap_.empty()) {
    const int c = heap_pop();
    // Unknown cells end a path (a walk may go one cell into the unknown, no further): the
    // search stays within the known part of the grid, not the whole of the mission's extent.
    if (c != start_ && !grid_.known(c)) continue;
    relax_neighbours(c);
  }
}

bool Planner::straight_clear(double x0, double y0, double x1, double y1, bool unknown_ok,
                             double widen_per_m) const {
  const double length = std::hypot(x1 - x0, y1 - y0), step = grid_.cell_m() / 2;
  for (double t = 0; t <= length; t += step) {
    const double f = length > 0 ? t / length : 0;
    const int k = grid_.index(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
    if (k < 0) return false;
    if (k == start_) continue;
    if (clearance(k) < spec_.lethal_m + t * widen_per_m || (!unknown_ok && !grid_.known(k)))
      return false;
  }
  return true;
}

int Planner::waypoint(int goal, double x, double y, double reach_m, double widen_per_m) const {
  if (!reachable(goal)) return -1;
  int best = -1;
  for (int c = goal; c >= 0 && c != start_; c = parent(c)) {
    const double dx = grid_.x_of(grid_.column(c)) - x, dy = grid_.y_of(grid_.row(c)) - y;
    if (std::hypot(dx, dy) > reach_m) continue;
    if (straight_clear(x, y, x + dx, y + dy, true, widen_per_m))
      return c;  // the farthest such, from the goal
    best = c;
  }
  return best;  // the first cell of the path (a short walk), if nothing better
}

// An unknown cell that is open space still to see, not the unresolved sliver between known
// free floor and a wall the IR has found (no occupied cell beside it).
bool Planner::open_unknown(int a, int b) const {
  if (a < 0 || b < 0 || a >= side_ || b >= side_) return false;
  if (grid_.known(grid_.at(a, b))) return false;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int x = a + di, y = b + dj;
      if (x >= 0 && y >= 0 && x < side_ && y < side_ && grid_.occupied(grid_.at(x, y)))
        return false;
    }
  }
  return true;
}

bool Planner::goal_cell(int c) const {
  if (!grid_.free(c) || !reachable(c) || blacklisted_[static_cast<std::size_t>(c)]) return false;
  if (!grid_.looked(c)) return true;
  const int i = grid_.column(c), j = grid_.row(c);
  for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
    if (open_unknown(i + di, j + dj)) return true;
  return false;
}

Goal Planner::best_goal() {
  // Goal cells are free, so within the touched box; so is every cluster.
  fill_box(cluster_, cluster_box_, -1);
  const auto t = grid_.touched();
  cluster_box_ = t;
  Goal best;
  double best_score = -kInfinity;
  for (int j = t.lo_j; j <= t.hi_j; ++j) {
    for (int i = t.lo_i; i <= t.hi_i; ++i) {
      const int c = grid_.at(i, j);
      if (cluster_[static_cast<std::size_t>(c)] != -1 || !goal_cell(c)) continue;
      const Goal g = grow_cluster(c);
      const double score = spec_.view_weight * view_gain(g.cell) - g.cost;
      if (score > best_score) {
        best_score = score;
        best = g;
      }
    }
  }
  return best;
}

Goal Planner::goal_toward(double x, double y) const {
  const auto t = grid_.touched();
  Goal best;
  double best_estimate = kInfinity;
  for (int j = t.lo_j; j <= t.hi_j; ++j) {
    for (int i = t.lo_i; i <= t.hi_i; ++i) {
      const int c = grid_.at(i, j);
      if (!goal_cell(c)) continue;
      const double estimate = cost_to(c) + std::hypot(grid_.x_of(i) - x, grid_.y_of(j) - y);
      if (estimate < best_estimate) {
        best_estimate = estimate;
        best = {c, cost_to(c), 1};
      }
    }
  }
  return best;
}

// What standing at `cell` would show (a next-best-view gain): along 16 directions up to the
// beams' reach (stopping at an obstacle), the mean length of floor that is unknown or that the
// camera has not searched, metres. A frontier cell in the gap between two rays of a sweep has
// known floor all round and gains little; one facing open unknown space gains much.
double Planner::view_gain(int cell) const {
  constexpr int kRays = 16;
  const double x = grid_.x_of(grid_.column(cell)), y = grid_.y_of(grid_.row(cell));
  int count = 0;
  for (int r = 0; r < kRays; ++r) {
    ray::trace(grid_, x, y, 2 * std::numbers::pi * r / kRays, 0, spec_.view_reach_m, [&](int k) {
      if (grid_.occupied(k)) return false;
      if (!grid_.known(k) || !grid_.looked(k)) ++count;
      return true;
    });
  }
  return count * grid_.cell_m() / kRays;
}

Goal Planner::grow_cluster(int c) {
  // One cluster by breadth-first search over 8-neighbours.
  queue_.clear();
  queue_.push_back(c);
  cluster_[static_cast<std::size_t>(c)] = c;
  Goal g{c, cost_to(c), 0};
  for (std::size_t q = 0; q < queue_.size(); ++q) {
    const int k = queue_[q];
    ++g.size;
    if (cost_to(k) < g.cost) g = {k, cost_to(k), g.size};
    const int i = grid_.column(k), j = grid_.row(k);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= side_ || b >= side_) continue;
        const int n = grid_.at(a, b);
        if (cluster_[static_cast<std::size_t>(n)] != -1 || !goal_cell(n)) continue;
        cluster_[static_cast<std::size_t>(n)] = c;
        queue_.push_back(n);
      }
    }
  }
  return g;
}

void Planner::clear_blacklist() {
  std::fill(blacklisted_.begin(), blacklisted_.end(), std::uint8_t{0});
}

void Planner::blacklist(int cell, double radius_m) {
  if (cell < 0) return;
  const int n = static_cast<int>(std::ceil(radius_m / grid_.cell_m()));
  const int i = grid_.column(cell), j = grid_.row(cell);
  for (int b = std::max(0, j - n); b <= std::min(side_ - 1, j + n); ++b)
    for (int a = std::max(0, i - n); a <= std::min(side_ - 1, i + n); ++a)
      blacklisted_[static_cast<std::size_t>(grid_.at(a, b))] = 1;
}

}  // namespace pfnav::mapping
