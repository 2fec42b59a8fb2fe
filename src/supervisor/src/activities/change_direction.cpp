#include "change_direction.hpp"

#include "../map_moves.hpp"
#include "walks.hpp"

namespace pfnav::supervisor::activities {

namespace {

// The walk nearest a length the FIS defuzzified (the body has three; the paper, §3.3: "it all
// depends on the mechanical limitations (minimum step)").
Motion nearest_walk(double cm) {
  if (cm >= 22.5) return Motion::kWalkLong;
  if (cm >= 10) return Motion::kWalkMedium;
  return Motion::kWalkShort;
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

}  // namespace

ActivitySchema ChangeDirection::schema() {
  using P = ParameterSpec;
  return {"P10: carries out the exploring move: a turn, then a walk",
          {P::number("turn_deg", 30, 1, 180, "°", "the FIS's turn"),
           P::number("stop_cm", 15, 0, 130, "cm", "no walk when the front beam sees this near"),
           P::number("scan_deg", 0, 0, 90, "°", "the corridor scan before a long walk (0: none)"),
           P::whole("same_way_after", 0, 0, 1000,
                    "changes without a walk after which turns keep their way (0: never)"),
           P::flag("guarded", true, "0: the paper's move, whatever is ahead")}};
}

ChangeDirection::ChangeDirection(const ActivityParameters& p)
    : turn_deg_(p.number("turn_deg")),
      stop_cm_(p.number("stop_cm")),
      scan_deg_(p.number("scan_deg")),
      same_way_after_(p.whole("same_way_after")),
      guarded_(p.flag("guarded")) {}

void ChangeDirection::step(Context& c) {
  if (!guarded_) {
    as_the_fis_says(c);
    return;
  }
  const bool keep_way =
      same_way_after_ > 0 && c.unwalked_changes >= same_way_after_ && c.unwalked_turn != 0;
  auto action = c.pending.action;
  const bool fis_turn =
      action == navigation::Action::kTurnLeft || action == navigation::Action::kTurnRight;
  if (keep_way && fis_turn && c.pending_turn_deg == 0)
    action = c.unwalked_turn > 0 ? navigation::Action::kTurnLeft : navigation::Action::kTurnRight;
  int turned = turn_as(c, action, c.pending_turn_deg > 0 ? c.pending_turn_deg : turn_deg_);
  auto m = scanned_walk(c, c.pending.walk_cm, stop_cm_, scan_deg_, turned);
  if (!m && action == navigation::Action::kForward) {
    // The FIS sees the way clear but something remembered is in the corridor: turn away from
    // it, and walk if the way is clear then.
    const int side = keep_way ? -c.unwalked_turn : remembered_clearance(c).side;
    turned = turn_away_from(c, side, turn_deg_);
    m = scanned_walk(c, c.pending.walk_cm, stop_cm_, scan_deg_, turned);
  }
  if (!m && c.map && c.navigate_by_map) {
    // The plan's next walk is refused (the body stands too near something, or the map
    // and the front beam disagree): step out the clearest way, then plan again.
    escape_on_map(c);
  } else if (m && walk(c, *m, stop_cm_).bumped) {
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

void ChangeDirection::as_the_fis_says(Context& c) const {
  turn_as(c, c.pending.action, turn_deg_);
  c.command({nearest_walk(c.pending.walk_cm), 0});
  ++c.moves_since_search;
  if (c.ignore_target_moves > 0) --c.ignore_target_moves;
  c.vars[Var::kDirectionDone] = 1;
}

}  // namespace pfnav::supervisor::activities
