#pragma once
// Planning on the occupancy grid: a costmap (the distance from each cell to the nearest
// obstacle, by a two-pass chamfer transform; cells nearer than the body's radius plus a margin
// are lethal, nearer than the inflation radius cost more, as nav2's inflation layer), Dijkstra
// from the robot over it (a path may end in an unknown cell, at a higher cost, but not run on
// through unknown space: the search stays within the known part of the grid), and
// the exploration goals (Yamauchi 1997): free, reachable cells next to unknown space or whose
// floor the camera has not searched, clustered, chosen by what they would show (unknown or
// unsearched floor round them, a next-best-view gain) against path cost. Every array
// is allocated once, for the grid's size.

#include <cstdint>
#include <vector>

#include "pfnav/mapping/occupancy_grid.hpp"

namespace pfnav::mapping {

struct CostSpec {
  double lethal_m = 0.13;     // the body's radius and a margin: a centre nearer than this collides
  double inflate_m = 0.25;    // cells nearer than this to an obstacle cost more
  double inflation_cost = 3;  // the extra cost factor at the lethal distance
  double unknown_cost = 0.5;  // the extra cost factor of an unknown cell
  double view_weight = 10;    // metres of path a metre of view_gain is worth
  double view_reach_m = 1.3;  // how far view_gain looks (the beams' valid range)
};

struct Goal {
  int cell = -1;    // where to go (the cluster's cheapest reachable cell)
  double cost = 0;  // path cost to it, metres (inflated)
  int size = 0;     // cells in its cluster
};

class Planner {
 public:
  Planner(const OccupancyGrid& grid, CostSpec spec);

  // Recomputes the obstacle distances (after the grid changed).
  void update_costmap();
  // Dijkstra from the cell of (x, y); from a start in the lethal band, the way out of it is
  // passable (cells no nearer to an obstacle than the last). Afterwards cost_to() and parent()
  // answer for any cell.
  void plan_from(double x, double y);
  double cost_to(int cell) const { return cost_[static_cast<std::size_t>(cell)]; }
  bool reachable(int cell) const { return cell >= 0 && cost_to(cell) < kInfinity; }
  // The distance from a cell's centre to the nearest occupied cell's centre, metres.
  double clearance(int cell) const;
  bool lethal(int cell) const { return clearance(cell) < spec_.lethal_m; }
  // Whether the straight walk from (x0, y0) to (x1, y1) keeps every cell it crosses clear of
  // lethal, the band widened by `widen_per_m` for each metre from the start (the heading's
  // uncertainty); unknown cells pass when `unknown_ok`.
  bool straight_clear(double x0, double y0, double x1, double y1, bool unknown_ok,
                      double widen_per_m = 0) const;
  // The path's cells from the goal back towards the start: the next cell after `from` along it.
  int parent(int cell) const { return parent_[static_cast<std::size_t>(cell)]; }
  int start() const { return start_; }
  // The farthest cell along the path to `goal` (within `reach_m` of the start) that a straight
  // walk reaches safely: the next waypoint. -1 without a path.
  int waypoint(int goal, double x, double y, double reach_m, double widen_per_m = 0) const;
  // The best exploration goal: reachable free cells next to unknown ones or not yet looked at,
  // clustered (8-neighbours), each cluster's cheapest cell scored by view_weight × view_gain
  // less its path cost; clusters whose goal is blacklisted are left out. cell -1: none.
  Goal best_goal();
  // The exploration goal that leads toward a point (where the target was seen): the goal cell
  // whose path cost plus straight-line distance on to (x, y) is least (A*'s estimate of a way
  // through the unknown); blacklisted cells left out. cell -1: none.
  Goal goal_toward(double x, double y) const;
  // Whether the cell would be an exploration goal (after plan_from).
  bool is_goal(int cell) const { return goal_cell(cell); }
  // What standing at `cell` would show: the mean length, metres, of unknown or unsearched floor
  // along 16 directions up to view_reach_m (stopping at obstacles).
  double view_gain(int cell) const;
  // A goal that could not be reached: it and its neighbourhood are left out from now on.
  void blacklist(int cell, double radius_m);
  void clear_blacklist();
  const CostSpec& spec() const { return spec_; }

  static constexpr double kInfinity = 1e18;

 private:
  // Dijkstra's indexed binary heap over cells, ordered by cost_to.
  void heap_place(std::size_t k, int cell);
  void heap_up(std::size_t k);
  void heap_down(std::size_t k);
  int heap_pop();
  void relax_neighbours(int c);
  bool goal_cell(int cell) const;
  bool open_unknown(int i, int j) const;
  // The cluster of goal cells around `cell` (8-neighbours), with its cheapest cell.
  Goal grow_cluster(int cell);
  template <class T>
  void fill_box(std::vector<T>& cells, OccupancyGrid::Extent box, T value) const;

  const OccupancyGrid& grid_;
  CostSpec spec_;
  int side_;
  std::vector<float> distance_;  // cells to the nearest obstacle
  std::vector<double> cost_;
  std::vector<int> parent_;
  std::vector<int> heap_, heap_at_;  // an indexed binary heap over cells
  std::vector<int> cluster_, queue_;
  std::vector<std::uint8_t> blacklisted_;
  int start_ = -1;
  // The parts of the arrays the last costmap, search and clustering wrote (the rest holds the
  // initial values): each resets only its own box.
  static constexpr OccupancyGrid::Extent kNoBox{0, 0, -1, -1};
  OccupancyGrid::Extent costmap_box_ = kNoBox, plan_box_ = kNoBox, cluster_box_ = kNoBox;
};

}  // namespace pfnav::mapping
