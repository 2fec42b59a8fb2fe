#include "pfnav/supervisor/activities.hpp"

#include "pfnav/supervisor/activity_registry.hpp"

#include "map_moves.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

namespace pfnav::supervisor {

namespace {

using robot::Motion;

// Remembered obstacle points are placed by dead reckoning: keep them this far from the body's
// front (and sideways by the mission's obstacle_memory_margin_cm).
constexpr double kMemoryAheadMarginCm = 3;
// Each 5 cm step of a walk in steps drifts sideways from what the memory was placed by (σ 1 cm
// of drift and 3° of heading a step): the sideways margin widens this much a step.
constexpr double kDriftPerStepM = 0.01;
// After this many changes of direction without a walk, the sideways margin is gone.
constexpr double kMarginRelaxChanges = 4;
// What a walk keeps between the body and the target the front beam sees (a short walk's length
// varies by 15 %, σ ≈ 0.75 cm): over 3σ on the way; about 1.3σ for the knock's last step, which
// must not stop short of the arm's 6 cm reach either.
constexpr double kTargetMarginCm = 2.5, kKnockStepMarginCm = 1.0;
// The target as seen by eq. 1 and dead reckoning is this uncertain (the front beam sees it too).
constexpr double kTargetUncertaintyM = 0.12;

constexpr double kShortWalkCm = 5;
constexpr double kDeg = std::numbers::pi / 180;
// A knock that missed turns to the target first when it is further off the axis than this (the
// swing reaches 35° either side).
constexpr double kKnockAimDeg = 15;
// Knocking starts with the target within 7.5 cm of the body: once the front beam sees nothing
// within this, the target is no longer standing there.
constexpr double kTargetGoneGapCm = 20;
// A walk to the goal that a remembered point stops turns this far away from it and walks on.
constexpr double kDeflectDeg = 20;
// Within this the front beam may see the target itself (beyond it, anything it sees is in the
// way).
constexpr double kTargetNearCm = 45;
// A walk to the goal that a scan turned further off the target than this turns back first.
constexpr double kReaimDeg = 6;
// Leaving a loop, the robot walks on the way it chose while the front beam sees this far clear.
constexpr double kEscapeClearCm = 60, kEscapeWalkCm = 30;
// From this gap on the knock's steps closer (at most two short walks) reach the target.
constexpr double kKnockStepsFromCm = 2 * kShortWalkCm + kTargetMarginCm;

// The longest of the three walks that is not longer than `cm` (the short one when none is).
Motion walk_within(double cm) {
  if (cm >= 30) return Motion::kWalkLong;
  if (cm >= 15) return Motion::kWalkMedium;
  return Motion::kWalkShort;
}

// The walk nearest a length the FIS defuzzified (the body has three; the paper, §3.3: "it all
// depends on the mechanical limitations (minimum step)").
Motion nearest_walk(double cm) {
  if (cm >= 22.5) return Motion::kWalkLong;
  if (cm >= 10) return Motion::kWalkMedium;
  return Motion::kWalkShort;
}

// From the body's front edge to what the front beam sees, cm.
double front_gap_cm(const Context& c) {
  return c.vars[Var::kFront] - c.edge_cm;
}

// Where the camera saw the target (eq. 1 and dead reckoning): not an obstacle.
navigation::Disk seen_target(const Context& c) {
  return {c.target_x, c.target_y, c.target_seen ? kTargetUncertaintyM : -1.0};
}

// How far the body can walk before the remembered IR hits (the corridor a walk sweeps), the
// sideways margin widened by `widen_m`.
// The sideways margin shrinks as changes of direction keep finding no walk: in a tight spot the
// margin that keeps dead-reckoning errors off the corners is what holds the body there.
navigation::Clearance remembered_clearance(const Context& c, double heading,
                                           navigation::Disk target, double widen_m = 0) {
  const double relax = std::clamp(1 - c.unwalked_changes / kMarginRelaxChanges, 0.0, 1.0);
  return c.memory.clearance({c.x, c.y, heading}, c.radius_m, relax * c.memory_margin_m + widen_m,
                            10.0, c.stats.motions, target);
}
navigation::Clearance remembered_clearance(const Context& c, double heading) {
  return remembered_clearance(c, heading, seen_target(c));
}
navigation::Clearance remembered_clearance(const Context& c) {
  return remembered_clearance(c, c.heading);
}

// The longest walk (of at most `wanted` cm) that keeps `margin_cm` between the body and what
// the front IR sees, and clear of what the beams saw during the last motions (the obstacle
// memory, when the mission keeps one, but for the `target`); nothing when even the short one
// would not.
std::optional<Motion> safe_walk(const Context& c, double wanted_cm, double margin_cm,
                                navigation::Disk target, double widen_m = 0) {
  const double seen = c.vars[Var::kFront] - c.edge_cm - margin_cm;
  double room = std::min(seen, 100 * remembered_clearance(c, c.heading, target, widen_m).travel_m -
                                   kMemoryAheadMarginCm);
  if (c.map) room = std::min(room, map_room_cm(c, c.heading, target) - kTargetMarginCm);
  const double side = std::min(c.vars[Var::kLeft], c.vars[Var::kRight]) - c.edge_cm;
  if (side < 10) wanted_cm = std::min(wanted_cm, 15.0);  // squeezing past something: go slowly
  if (wanted_cm >= 22.5 && room >= 30) return Motion::kWalkLong;
  if (wanted_cm >= 10 && room >= 15) return Motion::kWalkMedium;
  if (room >= 5) return Motion::kWalkShort;
  return std::nullopt;
}

// A walk of `m`; with the mission's walk_in_steps, as short walks with the IR read after each
// (the side beams record what the body passes; dead reckoning drifts less between checks): it
// stops as soon as the next short walk would not be safe or a step bumped.
robot::Outcome walk(Context& c, Motion m, double margin_cm, navigation::Disk target) {
  if (!c.walk_in_steps || m == Motion::kWalkShort) return c.command({m, 0});
  const int pieces = m == Motion::kWalkLong ? 6 : 3;  // 30 and 15 cm in 5 cm walks
  robot::Outcome total;
  for (int k = 0; k < pieces; ++k) {
    if (k > 0 && !safe_walk(c, 5, margin_cm, target, k * kDriftPerStepM)) break;
    const auto o = c.command({Motion::kWalkShort, 0});
    total.add(o);
    if (o.bumped || o.fell || o.refused) break;
  }
  return total;
}
robot::Outcome walk(Context& c, Motion m, double margin_cm) {
  return walk(c, m, margin_cm, seen_target(c));
}

// Looks left and right of the heading by `deg` and back, the IR streaming into the obstacle
// memory: the front beam alone misses a corner a little off the heading that the body's width
// would still hit. After a turn to one side (`turned`: +1 left, -1 right) the front beam has
// just swept the other: only the side it turned to is looked at.
void scan_corridor(Context& c, double deg, int turned = 0) {
  if (deg <= 0) return;
  if (turned != 0) {
    c.command({turned > 0 ? Motion::kTurnLeft : Motion::kTurnRight, deg});
    c.command({turned > 0 ? Motion::kTurnRight : Motion::kTurnLeft, deg});
    return;
  }
  c.command({Motion::kTurnLeft, deg});
  c.command({Motion::kTurnRight, 2 * deg});
  c.command({Motion::kTurnLeft, deg});
}

// The longest safe walk as safe_walk says, but a medium or long one only after scanning its
// corridor ±`scan_deg` (0: no scan; after a turn, the side turned to) and asking again with
// what the scan saw.
std::optional<Motion> scanned_walk(Context& c, double wanted_cm, double margin_cm, double scan_deg,
                                   int turned, navigation::Disk target) {
  auto m = safe_walk(c, wanted_cm, margin_cm, target);
  if (m && *m != Motion::kWalkShort && scan_deg > 0) {
    scan_corridor(c, scan_deg, turned);
    m = safe_walk(c, wanted_cm, margin_cm, target);
  }
  return m;
}
std::optional<Motion> scanned_walk(Context& c, double wanted_cm, double margin_cm, double scan_deg,
                                   int turned) {
  return scanned_walk(c, wanted_cm, margin_cm, scan_deg, turned, seen_target(c));
}

// Turns `deg` away from the side the obstacle memory says limits the walk (+1: left); returns
// the way it turned (+1: left, -1: right).
int turn_away_from(Context& c, int side, double deg) {
  c.command({side > 0 ? Motion::kTurnRight : Motion::kTurnLeft, deg});
  return side > 0 ? -1 : 1;
}

// After a bump the beams may not see what was hit (a corner between them): turn towards the
// freer side.
void bump_reflex(Context& c, double turn_deg) {
  if (c.map && c.navigate_by_map) {
    escape_on_map(c);
    return;
  }
  const bool left_freer = c.vars[Var::kLeft] >= c.vars[Var::kRight];
  c.command({left_freer ? Motion::kTurnLeft : Motion::kTurnRight, turn_deg});
}

// Closes the gap to the target `gap_cm` ahead of the body's edge (the arm did not reach it): a
// short walk straight at it when the walk cannot touch it; nearer, a short walk at the angle
// that leaves half the arm's reach (it closes the gap by less than its length), then facing
// the target again; straight only when no walk at an angle is safe and the old margin allows.
void step_closer(Context& c, double gap_cm) {
  if (gap_cm >= kShortWalkCm + kTargetMarginCm) {
    c.command({Motion::kWalkShort, 0});
    return;
  }
  const double d = 100 * c.radius_m + gap_cm;  // the body's centre to the target's near side
  const double wanted = 100 * c.radius_m + c.knock_reach_cm / 2;
  const double s = kShortWalkCm;
  const double phi =
      std::acos(std::clamp((d * d + s * s - wanted * wanted) / (2 * s * d), -1.0, 1.0));
  // The target's bearing (within the knock's aim when it gets here) and where it is, in the
  // frame of the current heading.
  const double b = c.vars[Var::kTargetVisible] != 0 ? c.target_bearing_deg * kDeg : 0.0;
  const double tx = d * std::cos(b), ty = d * std::sin(b);
  // The front beam places the target; eq. 1 does not, once the body turns away from it (at the
  // image's edge, part of it out of view, it counts fewer pixels: further by eq. 1, up to 25 cm
  // measured). Its own remembered hits are no obstacle to the walk.
  const navigation::Disk target{c.x + d / 100 * std::cos(c.heading + b),
                                c.y + d / 100 * std::sin(c.heading + b), kTargetUncertaintyM};
  const auto turn = [&](double rad) {
    c.command({rad > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(rad) / kDeg});
  };
  const int freer = c.vars[Var::kLeft] >= c.vars[Var::kRight] ? 1 : -1;
  for (const int side : {freer, -freer}) {
    const double way = b + side * phi;
    turn(way);
    if (safe_walk(c, kShortWalkCm, kTargetMarginCm, target)) {
      const double moved = 100 * c.command({Motion::kWalkShort, 0}).moved_m;
      turn(std::atan2(ty - moved * std::sin(way), tx - moved * std::cos(way)) - way);
      return;
    }
    turn(-way);
  }
  if (gap_cm >= kShortWalkCm + kKnockStepMarginCm) c.command({Motion::kWalkShort, 0});
}

// P1: an instruction arrives at once (the simulator's operator is always ready).
struct Wait final : Activity {
  void step(Context& c) override { c.vars[Var::kInstructed] = 1; }
};

// P2: a pan sweep; stops at the first angle that shows the target. After a blocked approach
// the sweep is skipped for a few exploration moves.
struct Search final : Activity {
  std::vector<double> angles;
  double min_new_cm;
  std::size_t next = 0;
  Search(std::vector<double> a, double m) : angles(std::move(a)), min_new_cm(m) {}
  void enter(Context&) override { next = 0; }
  // With a map, a pan is worth its time when its view holds floor the camera has not searched
  // (at least min_new_cm a ray): the rest of the sweep would only look again.
  bool worth_looking(const Context& c, double pan_deg) const {
    if (!c.map || min_new_cm <= 0) return true;
    const auto& g = c.map->grid();
    const double cells = g.unlooked_in_view(c.x, c.y, c.heading + pan_deg * kDeg, c.half_fov_rad,
                                            c.map->spec().view_range_m);
    return 100 * cells * g.cell_m() >= min_new_cm;
  }
  void step(Context& c) override {
    if (c.ignore_target_moves > 0) {
      c.command({Motion::kPanCamera, 0});
      c.vars[Var::kTargetVisible] = 0;
      c.vars[Var::kSweepDone] = 1;
      return;
    }
    while (next < angles.size() && !worth_looking(c, angles[next])) ++next;
    if (next < angles.size()) {
      c.command({Motion::kPanCamera, angles[next++]});
      if (c.vars[Var::kTargetVisible] == 0 && next >= angles.size()) {
        c.command({Motion::kPanCamera, 0});
        c.vars[Var::kSweepDone] = 1;
      }
      return;
    }
    // The rest of the sweep skipped: the camera to the front, a frame that says whether the
    // target is in sight after all.
    c.command({Motion::kPanCamera, 0});
    if (c.vars[Var::kTargetVisible] == 0) c.vars[Var::kSweepDone] = 1;
  }
};

// P3: turn the body towards where the target was seen, and the camera back to the front.
struct TurnToGoal final : Activity {
  double min_deg;
  explicit TurnToGoal(double m) : min_deg(m) {}
  void step(Context& c) override {
    const double b = c.target_bearing_deg;
    if (std::fabs(c.pan_deg) > 0.5) c.command({Motion::kPanCamera, 0});
    if (std::fabs(b) >= min_deg)
      c.command({b > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(b)});
    c.look();
    c.vars[Var::kTurnDone] = 1;
  }
};

// P4: is the target centred in the image?
struct Focus final : Activity {
  double tolerance_deg;
  explicit Focus(double t) : tolerance_deg(t) {}
  void step(Context& c) override {
    c.look();
    c.vars[Var::kCentered] =
        c.vars[Var::kTargetVisible] != 0 && std::fabs(c.target_bearing_deg) <= tolerance_deg;
  }
};

// P5: the distance by eq. 1 (perception already computed it from the pixel count).
struct ComputeDistance final : Activity {
  void step(Context& c) override {
    c.vars[Var::kTargetDistance] = c.target_distance_cm;
    c.vars[Var::kTaskSelected] = c.target_seen ? 1 : 0;
  }
};

// P6: one walk towards the target, long, medium or short by the distance left; "reached" when
// within knocking distance; "blocked" when the front IR sees something nearer than the target.
// With `guarded: 0` (the paper: it gives the approach no obstacle check) the walk is the
// longest that does not pass reach_cm by eq. 1, whatever the beams see.
struct WalkToGoal final : Activity {
  double reach_cm, margin_cm, scan_deg;
  int explore_moves;
  bool guarded;
  WalkToGoal(double r, double m, int e, double s, bool g)
      : reach_cm(r), margin_cm(m), scan_deg(s), explore_moves(e), guarded(g) {}
  void step(Context& c) override {
    const double d = c.target_distance_cm;
    if (d <= reach_cm) {
      c.vars[Var::kReached] = 1;
      return;
    }
    const double left = d - reach_cm;
    if (!guarded) {
      c.command({walk_within(left), 0});
      c.vars[Var::kStepDone] = 1;
      return;
    }
    const double front = c.vars[Var::kFront];
    if (front < kTargetNearCm && front + margin_cm < d) {  // an obstacle before the target
      c.vars[Var::kBlocked] = 1;
      c.ignore_target_moves = explore_moves;
      c.search_when_free = true;
      c.vars[Var::kStepDone] = 1;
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
    const double margin = sees_target ? kTargetMarginCm : margin_cm;
    auto m = safe_walk(c, left, margin, seen_target(c));
    if (m && *m != Motion::kWalkShort && scan_deg > 0) {
      scan_corridor(c, scan_deg);
      // The scan's turns do not quite add up (each is noisy): face the target again.
      const double b = c.target_bearing_deg;
      if (c.vars[Var::kTargetVisible] != 0 && std::fabs(b) > kReaimDeg)
        c.command({b > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(b)});
      m = safe_walk(c, left, margin, seen_target(c));
    }
    const bool sees_it_now = sees_target && c.vars[Var::kFront] + 12 >= d;
    // What shows up ahead on the way is an obstacle unless the target is near.
    const double on_the_way = d > kTargetNearCm ? margin_cm : margin;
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
        m = scanned_walk(c, 15, margin_cm, scan_deg, turned, none);
        if (m && !walk(c, *m, margin_cm, none).bumped) {
          c.vars[Var::kStepDone] = 1;
          return;
        }
        m.reset();
      }
    }
    bool bumped = false;
    if (!m || (bumped = walk(c, *m, on_the_way).bumped)) {  // blocked, or hit what it missed
      if (bumped && c.map && c.navigate_by_map) escape_on_map(c);
      c.vars[Var::kBlocked] = 1;
      c.ignore_target_moves = explore_moves;
      c.search_when_free = true;
    }
    c.vars[Var::kStepDone] = 1;
  }
};

// P7: knock the target down; if it still stands, step closer and try again.
// A knock whose answer the link lost may have been done: when the link is back, the target is
// down if neither the camera nor the front beam finds it where it stood.
struct KnockDown final : Activity {
  int attempts, approach_steps, left = 0, free_steps = 0;
  bool unanswered = false;  // kept across the hold places' round trip
  KnockDown(int a, int s) : attempts(a), approach_steps(s) {}
  void enter(Context&) override {
    left = attempts;
    free_steps = approach_steps;
  }
  void step(Context& c) override {
    if (unanswered) {
      unanswered = false;
      c.look();
      if (c.vars[Var::kTargetVisible] == 0 && front_gap_cm(c) > kTargetGoneGapCm) {
        c.vars[Var::kKnockedDown] = 1;
        return;
      }
    }
    // The front beam sees the target (where eq. 1 says) a straight short walk off the arm's
    // reach: walk first; a knock would only miss and spend an attempt (a step may slip).
    const double gap = front_gap_cm(c);
    const bool beam_on_target = std::fabs(c.vars[Var::kFront] - c.target_distance_cm) <= 10;
    if (beam_on_target && gap >= kShortWalkCm + kTargetMarginCm && gap < kTargetGoneGapCm &&
        free_steps > 0) {
      --free_steps;
      step_closer(c, gap);  // straight, so far off
      return;
    }
    const auto o = c.command({Motion::kKnockDown, 0});
    if (o.knocked_down) {
      c.vars[Var::kKnockedDown] = 1;
      return;
    }
    if (o.refused) {  // the link is down: not an attempt, and perhaps done
      unanswered = true;
      return;
    }
    if (--left <= 0) {
      c.finished = "knock_failed";
      return;
    }
    c.look();
    const double b = c.target_bearing_deg;
    if (c.vars[Var::kTargetVisible] != 0 && std::fabs(b) > kKnockAimDeg) {
      c.command({b > 0 ? Motion::kTurnLeft : Motion::kTurnRight, std::fabs(b)});
      // Facing it now, the front beam says whether it was out of reach too.
      const double facing_gap = front_gap_cm(c);
      if (facing_gap > c.knock_reach_cm + kKnockStepMarginCm && facing_gap < kTargetGoneGapCm)
        step_closer(c, facing_gap);
      return;
    }
    // Facing the target, a knock that missed proves the gap is beyond the swing's reach, however
    // short the front beam reads it (its noise near 20 cm is a few millimetres).
    step_closer(c, std::max(front_gap_cm(c), c.knock_reach_cm));
  }
};

// P8: the task is done.
struct Done final : Activity {
  void step(Context& c) override {
    c.finished = "target_knocked_down";
    c.success = true;
  }
};

// A loop is left towards where the exploration has been least: of the eight directions, the one
// whose cell half a metre away has the fewest visits (among equals the smallest turn, forward
// first; turning round last) — of those a walk can take: where nothing remembered (or, ahead,
// seen) is within a short walk and its margin. A loop break that only turns is no break.
void leave_towards_the_least_visited(Context& c) {
  constexpr double kLook = 0.5;
  constexpr int kBlocked = 1 << 20;  // a direction no walk can take comes after every other
  int best_k = 4, best = 1 << 30;
  for (const int k : {0, 1, -1, 2, -2, 3, -3, 4}) {
    const double a = c.heading + k * std::numbers::pi / 4;
    double room_cm = 100 * remembered_clearance(c, a).travel_m - kMemoryAheadMarginCm;
    if (k == 0) room_cm = std::min(room_cm, front_gap_cm(c) - kTargetMarginCm);
    const int n = c.loops.visits(c.x + kLook * std::cos(a), c.y + kLook * std::sin(a)) +
                  (room_cm < kShortWalkCm ? kBlocked : 0);
    if (n < best) {
      best = n;
      best_k = k;
    }
  }
  if (best_k == 0) {
    c.pending.action = navigation::Action::kForward;
  } else if (best_k == 4) {
    c.pending.action = navigation::Action::kTurnAround;
  } else {
    c.pending.action = best_k > 0 ? navigation::Action::kTurnLeft : navigation::Action::kTurnRight;
    c.pending_turn_deg = 45.0 * std::abs(best_k);
  }
}

// P9: ask the FIS what to do (or, every few moves, ask for a new search); a loop (the same
// dead-reckoned cell visited loop_visits times; 0: never, as in the paper) is broken by turning
// around on the other wall, or (loop_break: least_visited) towards the least visited direction.
// With `escape_moves: N`, the N moves after a loop break walk on that way while the front is
// clear, whatever the FIS says (a wall follower turns back to the walls of the loop it just left).
struct Explore final : Activity {
  int search_every, loop_visits, escape_moves;
  Explore(int s, int l, int e) : search_every(s), loop_visits(l), escape_moves(e) {}
  void step(Context& c) override {
    const bool due = c.moves_since_search >= search_every || c.search_when_free;
    if (due && c.ignore_target_moves <= 0) {
      c.moves_since_search = 0;
      c.search_when_free = false;
      c.vars[Var::kSearchRequested] = 1;
      return;
    }
    if (c.map && c.navigate_by_map) {
      explore_on_map(c);
      c.vars[Var::kFisAction] = c.finished ? 0 : 1;
      return;
    }
    c.pending = c.navigator.decide({c.vars[Var::kFront], c.vars[Var::kLeft], c.vars[Var::kRight]});
    c.pending_turn_deg = 0;
    if (c.escape_moves_left > 0) {
      --c.escape_moves_left;
      if (c.vars[Var::kFront] >= kEscapeClearCm)
        c.pending = {navigation::Action::kForward, kEscapeWalkCm};
    }
    if (loop_visits > 0 && c.loops.visit(c.x, c.y, loop_visits)) {
      c.escape_moves_left = escape_moves;
      if (c.loops_to_least_visited)
        leave_towards_the_least_visited(c);
      else
        c.pending.action = navigation::Action::kTurnAround;
      c.navigator.forget_last_turn();
      ++c.loops_broken;
    }
    c.vars[Var::kFisAction] = 1;
  }
};

// Turns as the FIS's action says (left or right by `deg`, or round); the way it turned (+1
// left, -1 right, 0 neither).
int turn_as(Context& c, navigation::Action action, double deg) {
  switch (action) {
    case navigation::Action::kTurnLeft:
      c.command({Motion::kTurnLeft, deg});
      return 1;
    case navigation::Action::kTurnRight:
      c.command({Motion::kTurnRight, deg});
      return -1;
    case navigation::Action::kTurnAround:
      c.command({Motion::kTurnAround, 180});
      return 0;
    case navigation::Action::kForward:
      break;
  }
  return 0;
}

// P10: carry out the FIS's action: turn (or turn around), then walk its length unless
// something is right ahead. With `same_way_after: N`, after N changes in a row that found no
// walk, a turn goes the way the last one went, whatever the FIS says, until a walk is made: in
// a corner the FIS may otherwise turn left, then right, then left, on the spot for ever.
// With `guarded: 0` (the paper's: the FIS alone keeps the robot off the walls) it turns as the
// FIS says and walks the FIS's length as the nearest of the three walks, whatever is ahead.
struct ChangeDirection final : Activity {
  double turn_deg, stop_cm, scan_deg;
  int same_way_after;
  bool guarded;
  ChangeDirection(double t, double s, double scan, int same_way, bool g)
      : turn_deg(t), stop_cm(s), scan_deg(scan), same_way_after(same_way), guarded(g) {}
  void step(Context& c) override {
    if (!guarded) {
      as_the_fis_says(c);
      return;
    }
    const bool keep_way =
        same_way_after > 0 && c.unwalked_changes >= same_way_after && c.unwalked_turn != 0;
    auto action = c.pending.action;
    const bool fis_turn =
        action == navigation::Action::kTurnLeft || action == navigation::Action::kTurnRight;
    if (keep_way && fis_turn && c.pending_turn_deg == 0)
      action = c.unwalked_turn > 0 ? navigation::Action::kTurnLeft : navigation::Action::kTurnRight;
    int turned = turn_as(c, action, c.pending_turn_deg > 0 ? c.pending_turn_deg : turn_deg);
    auto m = scanned_walk(c, c.pending.walk_cm, stop_cm, scan_deg, turned);
    if (!m && action == navigation::Action::kForward) {
      // The FIS sees the way clear but something remembered is in the corridor: turn away from
      // it, and walk if the way is clear then.
      const int side = keep_way ? -c.unwalked_turn : remembered_clearance(c).side;
      turned = turn_away_from(c, side, turn_deg);
      m = scanned_walk(c, c.pending.walk_cm, stop_cm, scan_deg, turned);
    }
    if (!m && c.map && c.navigate_by_map) {
      // The plan's next walk is refused (the body stands too near something, or the map
      // and the front beam disagree): step out the clearest way, then plan again.
      escape_on_map(c);
    } else if (m && walk(c, *m, stop_cm).bumped) {
      bump_reflex(c, 60);
    }
    if (!m) {  // (a walk that moves starts the count again: Context::command)
      ++c.unwalked_changes;
      if (turned != 0) c.unwalked_turn = turned;
    }
    ++c.moves_since_search;
    if (c.ignore_target_moves > 0) --c.ignore_target_moves;
    c.vars[Var::kDirectionDone] = 1;
  }

  void as_the_fis_says(Context& c) const {
    turn_as(c, c.pending.action, turn_deg);
    c.command({nearest_walk(c.pending.walk_cm), 0});
    ++c.moves_since_search;
    if (c.ignore_target_moves > 0) --c.ignore_target_moves;
    c.vars[Var::kDirectionDone] = 1;
  }
};

// Robust net: after a fall, get up.
struct GetUp final : Activity {
  void step(Context& c) override {
    c.command({Motion::kGetUp, 0});
    c.memory.clear();  // the heading is new and unknown: what was remembered is misplaced
    c.vars[Var::kGotUp] = c.vars[Var::kFallen] == 0 ? 1 : 0;
  }
};

// Robust net: the link is down — hold still and look again.
struct Hold final : Activity {
  void step(Context& c) override { c.look(); }
};

// Robust net: battery low — stop for good.
struct SafeStop final : Activity {
  void step(Context& c) override { c.finished = "safe_stop"; }
};

// A place that is a condition, not an activity (e.g. "link up" in the robust net).
struct None final : Activity {
  void step(Context&) override {}
};

}  // namespace

namespace {

using Kind = ParameterSpec::Kind;

ParameterSpec number(std::string name, double fallback, double lo, double hi, std::string unit,
                     std::string doc) {
  return {std::move(name), Kind::kNumber, {fallback}, lo, hi, std::move(unit), std::move(doc)};
}
ParameterSpec whole(std::string name, double fallback, double lo, double hi, std::string doc) {
  return {std::move(name), Kind::kWhole, {fallback}, lo, hi, "", std::move(doc)};
}
ParameterSpec flag(std::string name, bool fallback, std::string doc) {
  return {std::move(name), Kind::kFlag, {fallback ? 1.0 : 0.0}, 0, 1, "", std::move(doc)};
}

template <class A>
ActivityRegistry::Factory plain() {
  return [](const ActivityParameters&) { return std::make_unique<A>(); };
}

ActivityRegistry make_shipped() {
  ActivityRegistry r;
  r.add("wait", {"P1: the operator's instruction (the simulator's arrives at once)", {}},
        plain<Wait>());
  r.add(
      "search",
      {"P2: pans the camera through a sweep until the target is seen",
       {{"sweep_deg",
         Kind::kList,
         {0, 40, -40, 80, -80},
         -90,
         90,
         "°",
         "the pan angles, in order (the pan servo's range)"},
        number("min_new_cm", 0, 0, 1000, "cm",
               "with a map: skip a pan whose view holds less unsearched floor a ray (0: never)")}},
      [](const ActivityParameters& p) {
        return std::make_unique<Search>(p.list("sweep_deg"), p.number("min_new_cm"));
      });
  r.add("turn_to_goal",
        {"P3: turns the body by the target's bearing, the camera back to the front",
         {number("min_deg", 2, 0, 90, "°", "smaller bearings are not turned")}},
        [](const ActivityParameters& p) {
          return std::make_unique<TurnToGoal>(p.number("min_deg"));
        });
  r.add("focus",
        {"P4: looks again; centred when the target is within the tolerance",
         {number("tolerance_deg", 6, 0.1, 37, "°", "how far off the axis counts as centred")}},
        [](const ActivityParameters& p) {
          return std::make_unique<Focus>(p.number("tolerance_deg"));
        });
  r.add("compute_distance", {"P5: the target's distance by eq. 1", {}}, plain<ComputeDistance>());
  r.add("walk_to_goal",
        {"P6: one walk towards the target, by the distance left",
         {number("reach_cm", 19, 5, 100, "cm", "reached within this distance (eq. 1)"),
          number("margin_cm", 10, 0, 100, "cm", "kept to what the front beam sees"),
          whole("explore_moves", 4, 0, 1000, "moves explored without looking after a blocked walk"),
          number("scan_deg", 0, 0, 90, "°", "the corridor scan before a long walk (0: none)"),
          flag("guarded", true, "0: the paper's walk, whatever the beams see")}},
        [](const ActivityParameters& p) {
          return std::make_unique<WalkToGoal>(p.number("reach_cm"), p.number("margin_cm"),
                                              p.whole("explore_moves"), p.number("scan_deg"),
                                              p.flag("guarded"));
        });
  r.add("knock_down",
        {"P7: knocks the target over, stepping closer between attempts",
         {whole("attempts", 3, 1, 100, "knocks before the run ends knock_failed"),
          whole("approach_steps", 4, 0, 1000,
                "short walks towards a target seen out of the arm's reach first")}},
        [](const ActivityParameters& p) {
          return std::make_unique<KnockDown>(p.whole("attempts"), p.whole("approach_steps"));
        });
  r.add("done", {"P8: the mission succeeded", {}}, plain<Done>());
  r.add("explore",
        {"P9: the next exploring move (the FIS wall follower, or the map's goal)",
         {whole("search_every", 4, 1, 1000, "moves between searches for the target"),
          whole("loop_visits", 4, 0, 1000, "visits of a place that make a loop (0: never)"),
          whole("escape_moves", 0, 0, 1000, "long walks on after leaving a loop")}},
        [](const ActivityParameters& p) {
          return std::make_unique<Explore>(p.whole("search_every"), p.whole("loop_visits"),
                                           p.whole("escape_moves"));
        });
  r.add("change_direction",
        {"P10: carries out the exploring move: a turn, then a walk",
         {number("turn_deg", 30, 1, 180, "°", "the FIS's turn"),
          number("stop_cm", 15, 0, 130, "cm", "no walk when the front beam sees this near"),
          number("scan_deg", 0, 0, 90, "°", "the corridor scan before a long walk (0: none)"),
          whole("same_way_after", 0, 0, 1000,
                "changes without a walk after which turns keep their way (0: never)"),
          flag("guarded", true, "0: the paper's move, whatever is ahead")}},
        [](const ActivityParameters& p) {
          return std::make_unique<ChangeDirection>(p.number("turn_deg"), p.number("stop_cm"),
                                                   p.number("scan_deg"), p.whole("same_way_after"),
                                                   p.flag("guarded"));
        });
  r.add("get_up", {"robust net: the get-up motion after a fall", {}}, plain<GetUp>());
  r.add("hold", {"robust net: the link is down; hold still and look again", {}}, plain<Hold>());
  r.add("safe_stop", {"robust net: battery low; stop for good", {}}, plain<SafeStop>());
  r.add("none", {"a place that is a condition, not an activity", {}}, plain<None>());
  return r;
}

}  // namespace

const ActivityRegistry& shipped_activities() {
  static const ActivityRegistry registry = make_shipped();
  return registry;
}

}  // namespace pfnav::supervisor
