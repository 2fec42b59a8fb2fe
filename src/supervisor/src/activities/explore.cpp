#include "explore.hpp"

#include <cmath>

#include "../map_moves.hpp"
#include "walks.hpp"

namespace pfnav::supervisor::activities {

namespace {

// Leaving a loop, the robot walks on the way it chose while the front beam sees this far clear.
constexpr double kEscapeClearCm = 60, kEscapeWalkCm = 30;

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

}  // namespace

ActivitySchema Explore::schema() {
  using P = ParameterSpec;
  return {"P9: the next exploring move (the FIS wall follower, or the map's goal)",
          {P::whole("search_every", 4, 1, 1000, "moves between searches for the target"),
           P::whole("loop_visits", 4, 0, 1000, "visits of a place that make a loop (0: never)"),
           P::whole("escape_moves", 0, 0, 1000, "long walks on after leaving a loop")}};
}

void Explore::step(Context& c) {
  const bool due = c.moves_since_search >= search_every_ || c.search_when_free;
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
  c.pending = c.navigator().decide({c.vars[Var::kFront], c.vars[Var::kLeft], c.vars[Var::kRight]});
  c.pending_turn_deg = 0;
  if (c.escape_moves_left > 0) {
    --c.escape_moves_left;
    if (c.vars[Var::kFront] >= kEscapeClearCm)
      c.pending = {navigation::Action::kForward, kEscapeWalkCm};
  }
  if (loop_visits_ > 0 && c.loops.visit(c.x, c.y, loop_visits_)) {
    c.escape_moves_left = escape_moves_;
    if (c.loops_to_least_visited)
      leave_towards_the_least_visited(c);
    else
      c.pending.action = navigation::Action::kTurnAround;
    c.navigator().forget_last_turn();
    ++c.loops_broken;
  }
  c.vars[Var::kFisAction] = 1;
}

}  // namespace pfnav::supervisor::activities
