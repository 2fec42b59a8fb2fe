#include "map_moves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pfnav::supervisor {

using robot::Motion;
constexpr double kDeg = std::numbers::pi / 180;

// With a map: how far (cm) the body's centre can walk along `heading` before the costmap's
// lethal band, widened along the walk by the heading's uncertainty (the particles' spread and
// the walk's own heading noise: a point t ahead may be t·tan(error) aside), but for the
// `target` (its own IR hits are no obstacle to a walk towards it), or before floor across the
// body's width that no beam has crossed yet. A body already in the band may walk out of it:
// only cells nearer to an obstacle than where it stands stop it.
constexpr double kMapWalkLookM = 0.40, kWalkHeadingSlackRad = 0.05, kSpreadCapRad = 0.10;
namespace {

double walk_widening(const Context& c) {
  return std::min(c.map->pose().spread_rad, kSpreadCapRad) + kWalkHeadingSlackRad;
}
// Whether a beam has said anything about every cell across the body's width (widened as the
// lethal band is) at (px, py) on a walk along `heading`, `t` from its start. The costmap keeps
// the body off what the beams found; floor no beam crossed may hold what they missed (the
// side beams sample a passing wall's end only every step, the front beam sees one line).
bool swept_floor_seen(const Context& c, double px, double py, double heading, double t) {
  const auto& g = c.map->grid();
  const double half = c.radius_m + t * walk_widening(c);
  const double nx = -std::sin(heading), ny = std::cos(heading);
  for (double u = -half; u <= half + 1e-9; u += g.cell_m() / 2) {
    const int k = g.index(px + u * nx, py + u * ny);
    if (k >= 0 && !g.observed(k)) return false;
  }
  return true;
}
}  // namespace

double map_room_cm(const Context& c, double heading, navigation::Disk target) {
  const auto& p = c.map->planner();
  const auto& g = c.map->grid();
  const double step = g.cell_m() / 2;
  const double widen = walk_widening(c);
  const int here = g.index(c.x, c.y);
  const double standing = here >= 0 ? p.clearance(here) : 0.0;
  for (double t = step; t < kMapWalkLookM; t += step) {
    const double px = c.x + t * std::cos(heading), py = c.y + t * std::sin(heading);
    const int k = g.index(px, py);
    if (k < 0) return 100 * t;
    const double need = p.spec().lethal_m + t * widen;
    const bool near_target =
        target.radius > 0 && std::hypot(px - target.x, py - target.y) < target.radius;
    if (!near_target && !swept_floor_seen(c, px, py, heading, t)) return 100 * t;
    if (k == here || p.clearance(k) >= std::min(need, standing)) continue;
    if (near_target) continue;
    return 100 * t;
  }
  return 100 * kMapWalkLookM;
}

// With a map, a bump is left the way the map says is clearest (of 16 directions, the one whose
// point a short walk away is farthest from any obstacle): turn to it and walk a short walk. A
// body that touches something can only walk away from it, and no turn of a fixed size says
// which way that is.
void escape_on_map(Context& c) {
  const auto& p = c.map->planner();
  const auto& g = c.map->grid();
  double best = -1, best_bearing = 0;
  for (int k = 0; k < 16; ++k) {
    const double bearing = std::remainder(k * std::numbers::pi / 8, 2 * std::numbers::pi);
    const double a = c.heading + bearing, reach = 0.08;
    const int cell = g.index(c.x + reach * std::cos(a), c.y + reach * std::sin(a));
    const double room = cell < 0 ? 0.0 : p.clearance(cell) - 0.001 * std::fabs(bearing);
    if (room > best) {
      best = room;
      best_bearing = bearing;
    }
  }
  if (std::fabs(best_bearing) > 1e-6)
    c.command({best_bearing > 0 ? Motion::kTurnLeft : Motion::kTurnRight,
               std::fabs(best_bearing) / kDeg});
  c.command({Motion::kWalkShort, 0});
}

// The map's exploring move: towards the best exploration goal (or, after a blocked approach,
// towards where the target was seen) along the planned path — a turn to face the path's next
// waypoint and a walk to it; ChangeDirection carries it out with the front beam's veto. A goal
// reached without resolving it (floor the camera cannot see from there), or pursued for too
// many moves, is blacklisted. With no goal left the arena has been searched: the run ends.
constexpr int kGoalMoves = 40;
constexpr double kGoalReachedM = 0.12, kBlacklistM = 0.16;
// A move walks at most this far before it plans again, on the map the beams have just added to
// (15 cm against 30: fewer contacts, a little slower; docs/navigation.md).
constexpr double kWaypointReachM = 0.15;
constexpr double kTargetApproachM = 0.30;
constexpr int kSearches = 6;

namespace {

// The reachable cell within `kTargetApproachM` of where the target was seen that is cheapest
// to get to, or -1.
int approach_cell(const Context& c, const mapping::Planner& p, const mapping::OccupancyGrid& g) {
  const int n = static_cast<int>(std::ceil(kTargetApproachM / g.cell_m()));
  const int centre = g.index(c.target_x, c.target_y);
  if (centre < 0) return -1;
  int best = -1;
  for (int dj = -n; dj <= n; ++dj) {
    for (int di = -n; di <= n; ++di) {
      const int i = g.column(centre) + di, j = g.row(centre) + dj;
      if (i < 0 || j < 0 || i >= g.side() || j >= g.side()) continue;
      const int k = g.at(i, j);
      if (std::hypot(g.x_of(i) - c.target_x, g.y_of(j) - c.target_y) > kTargetApproachM) continue;
      if (p.reachable(k) && (best < 0 || p.cost_to(k) < p.cost_to(best))) best = k;
    }
  }
  return best;
}

// From the robot to cell `w`'s centre.
PathLeg leg_to(const Context& c, const mapping::OccupancyGrid& g, int w) {
  const double dx = g.x_of(g.column(w)) - c.x, dy = g.y_of(g.row(w)) - c.y;
  return {std::remainder(std::atan2(dy, dx) - c.heading, 2 * std::numbers::pi), std::hypot(dx, dy)};
}

}  // namespace

std::optional<PathLeg> path_leg_to_target(Context& c) {
  auto& p = c.map->planner();
  const auto& g = c.map->grid();
  p.plan_from(c.x, c.y);
  const int goal = approach_cell(c, p, g);
  if (goal < 0) return std::nullopt;
  const int w = p.waypoint(goal, c.x, c.y, kWaypointReachM, walk_widening(c));
  if (w < 0) return std::nullopt;
  return leg_to(c, g, w);
}

void explore_on_map(Context& c) {
  auto& p = c.map->planner();
  const auto& g = c.map->grid();
  p.plan_from(c.x, c.y);
  const bool blocked_approach = c.target_seen && c.ignore_target_moves > 0;
  bool to_target = blocked_approach;
  int goal = to_target ? approach_cell(c, p, g) : -1;
  // Seen but no way to it known yet: explore the way there, not whatever shows most.
  if (goal < 0 && c.target_seen) goal = p.goal_toward(c.target_x, c.target_y).cell;
  if (goal < 0) goal = p.best_goal().cell;
  if (goal < 0 && c.target_seen) {  // nothing left to explore, but the target was seen: go there
    goal = approach_cell(c, p, g);
    to_target = goal >= 0;
  }
  if (goal < 0 && c.map_searches < kSearches) {  // the camera may have missed it: once more
    ++c.map_searches;
    c.map->search_again(c.map_searches >= kSearches / 2);  // the later times, with a new map
    c.map->planner().plan_from(c.x, c.y);                  // on the map as it is now
    goal = p.best_goal().cell;
  }
  if (goal < 0) {
    c.finished = "target_not_found";  // every reachable floor known and looked at
    return;
  }
  if (goal != c.map_goal) {
    c.map_goal = goal;
    c.map_goal_moves = 0;
  }
  const double gx = g.x_of(g.column(goal)), gy = g.y_of(g.row(goal));
  const int w = p.waypoint(goal, c.x, c.y, kWaypointReachM, walk_widening(c));
  const bool reached = std::hypot(gx - c.x, gy - c.y) < kGoalReachedM;
  // Where it was seen, and the searches from there did not find it: it is not there after all.
  if (to_target && !blocked_approach && reached) c.target_seen = false;
  if (w < 0 || ++c.map_goal_moves > kGoalMoves || (!to_target && reached)) {
    p.blacklist(goal, kBlacklistM);
    c.map_goal = -1;
    c.pending = {navigation::Action::kTurnLeft, 0};
    c.pending_turn_deg = 45;  // look round while choosing again
    return;
  }
  const auto [bearing, distance_m] = leg_to(c, g, w);
  constexpr double kStraightRad = 4 * kDeg;
  c.pending.walk_cm = 100 * distance_m;
  c.pending_turn_deg = std::fabs(bearing) / kDeg;
  c.pending.action =
      std::fabs(bearing) < kStraightRad
          ? navigation::Action::kForward
          : (bearing > 0 ? navigation::Action::kTurnLeft : navigation::Action::kTurnRight);
}

}  // namespace pfnav::supervisor
