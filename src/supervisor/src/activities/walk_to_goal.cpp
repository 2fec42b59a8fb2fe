#include "walk_to_goal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../map_moves.hpp"
#include "walks.hpp"

namespace pfnav::supervisor::activities {

namespace {

// A walk to the goal that a remembered point stops turns this far away from it and walks on.
constexpr double kDeflectDeg = 20;
// Within this the front beam may see the target itself (beyond it, anything it sees is in the
// way).
constexpr double kTargetNearCm = 45;
// A walk to the goal that a scan turned further off the target than this turns back first.
constexpr double kReaimDeg = 6;
// From this gap on the knock's steps closer (at most two short walks) reach the target.
constexpr double kKnockStepsFromCm = 2 * kShortWalkCm + kTargetMarginCm;

// The longest of the three walks that is not longer than `cm` (the short one when none is).
Motion walk_within(double cm) {
  if (cm >= 30) return Motion::kWalkLong;
  if (cm >= 15) return Motion::kWalkMedium;
  return Motion::kWalkShort;
}

// The walk to the goal blocked, or stopped by a bump (stepped out of first, with a map): the
// approach is exploring's for `explore_moves` moves, then the robot looks again.
void hand_to_exploring(Context& c, bool bumped, int explore_moves) {
  if (bumped && c.map && c.navigate_by_map) escape_on_map(c);
  c.vars[Var::kBlocked] = 1;
  c.ignore_target_moves = explore_moves;
  c.search_when_free = true;
  c.vars[Var::kStepDone] = 1;
}

// With a map, a target that the planned path reaches by a bend (round a door's edge, past a
// corner the beams found) is walked to along the path: a turn to its next waypoint and a walk
// towards it (the front beam keeping `margin_cm`: off the line, the target is not what it
// sees), then one move more along the plan (exploring's approach) before the next look. False
// when the straight walk is the plan or the map leaves no short walk along the bend. A bend the
// front beam finds blocked hands the approach to exploring for `explore_moves` moves, which
// plans round it (turning back and forth between the target and the bend would never end).
// Nearer the target than kAlongPlanFromCm the walk is straight: the map's lethal band round
// the target is no obstacle to a walk towards it, so a bend there could lead into it.
constexpr double kAlongPlanRad = 12 * std::numbers::pi / 180, kAlongPlanFromCm = 75;
bool walk_along_plan(Context& c, double left_cm, double margin_cm, int explore_moves) {
  const auto leg = path_leg_to_target(c);
  if (!leg || std::fabs(leg->bearing) < kAlongPlanRad) return false;
  const navigation::Disk none{};
  if (map_room_cm(c, c.heading + leg->bearing, none) - kTargetMarginCm < kShortWalkCm) return false;
  const double deg = std::fabs(leg->bearing) * 180 / std::numbers::pi;
  c.command({leg->bearing > 0 ? Motion::kTurnLeft : Motion::kTurnRight, deg});
  const auto m = safe_walk(c, std::min(left_cm, 100 * leg->distance_m), margin_cm, none);
  bool bumped = false;
  if (!m || (bumped = walk(c, *m, margin_cm, none).bumped)) {
    hand_to_exploring(c, bumped, explore_moves);
    return true;
  }
  // Round the bend the target may be out of sight: one more move along the plan before
  // looking again, so that losing it does not send the robot back to where it was seen.
  c.ignore_target_moves = std::max(c.ignore_target_moves, 1);
  c.search_when_free = true;
  c.vars[Var::kStepDone] = 1;
  return true;
}

}  // namespace

ActivitySchema WalkToGoal::schema() {
  using P = ParameterSpec;
  return {
      "P6: one walk towards the target, by the distance left",
      {P::number("reach_cm", 19, 5, 100, "cm", "reached within this distance (eq. 1)"),
       P::number("margin_cm", 10, 0, 100, "cm", "kept to what the front beam sees"),
       P::whole("explore_moves", 4, 0, 1000, "moves explored without looking after a blocked walk"),
       P::number("scan_deg", 0, 0, 90, "°", "the corridor scan before a long walk (0: none)"),
       P::flag("guarded", true, "0: the paper's walk, whatever the beams see")}};
}

WalkToGoal::WalkToGoal(const ActivityParameters& p)
    : reach_cm_(p.number("reach_cm")),
      margin_cm_(p.number("margin_cm")),
      scan_deg_(p.number("scan_deg")),
      explore_moves_(p.whole("explore_moves")),
      guarded_(p.flag("guarded")) {}

void WalkToGoal::step(Context& c) {
  const double d = c.target_distance_cm;
  if (d <= reach_cm_) {
    c.vars[Var::kReached] = 1;
    return;
  }
  const double left = d - reach_cm_;
  if (!guarded_) {
    c.command({walk_within(left), 0});
    c.vars[Var::kStepDone] = 1;
    return;
  }
  const double front = c.vars[Var::kFront];
  if (front < kTargetNearCm && front + margin_cm_ < d) {  // an obstacle before the target
    hand_to_exploring(c, false, explore_moves_);
    return;
  }
  // Near the target the front IR sees the target itself: keep only a small margin then, and
  // when even a short walk would come too close, it is near enough to knock (which steps
  // closer if it must).
  const bool sees_target = front + 12 >= d;
  if (sees_target && front_gap_cm(c) < kShortWalkCm + kTargetMarginCm) {
    c.vars[Var::kReached] = 1;
    return;
  }
  const double margin = sees_target ? kTargetMarginCm : margin_cm_;
  if (c.map && c.navigate_by_map && d > kAlongPlanFromCm &&
      walk_along_plan(c, left, margin_cm_, explore_moves_))
    return;
  auto m = safe_walk(c, left, margin, seen_target(c));
  if (m && *m != Motion::kWalkShort && scan_deg_ > 0) {
    scan_corridor(c, scan_deg_);
    // The scan's turns do not quite add up (each is noisy): face the target again.
    const double b = c.target_bearing_deg;
    if (c.vars[Var::kTargetVisible] != 0 && std::fabs(b) > kReaimDeg)
      c.command({b > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(b)});
    m = safe_walk(c, left, margin, seen_target(c));
  }
  const bool sees_it_now = sees_target && c.vars[Var::kFront] + 12 >= d;
  // What shows up ahead on the way is an obstacle unless the target is near.
  const double on_the_way = d > kTargetNearCm ? margin_cm_ : margin;
  if (!m && sees_it_now && (left < kShortWalkCm || front_gap_cm(c) < kKnockStepsFromCm)) {
    // Less than a short walk left, or two from the arm's reach, and the beam sees the target:
    // what stops the walk is the target itself (its hits beside the way), and a walk turned
    // 20° away would pass it out of the beam's sight. Near enough; the knock steps closer.
    c.vars[Var::kReached] = 1;
    return;
  }
  if (!m) {
    // Something remembered beside the way (a corner the beams saw while scanning): step
    // round it, and aim at the target again next time.
    const int side = remembered_clearance(c).side;
    if (side != 0) {
      // Off the line to it, the target is an obstacle like any other.
      const navigation::Disk none{};
      const int turned = turn_away_from(c, side, kDeflectDeg);
      m = scanned_walk(c, 15, margin_cm_, scan_deg_, turned, none);
      if (m && !walk(c, *m, margin_cm_, none).bumped) {
        c.vars[Var::kStepDone] = 1;
        return;
      }
      m.reset();
    }
  }
  bool bumped = false;
  if (!m || (bumped = walk(c, *m, on_the_way).bumped)) {  // blocked, or hit what it missed
    hand_to_exploring(c, bumped, explore_moves_);
    return;
  }
  c.vars[Var::kStepDone] = 1;
}

}  // namespace pfnav::supervisor::activities
