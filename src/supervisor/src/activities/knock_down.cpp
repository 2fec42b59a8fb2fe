#include "knock_down.hpp"

#include <algorithm>
#include <cmath>

#include "walks.hpp"

namespace pfnav::supervisor::activities {

namespace {

// A knock that missed turns to the target first when it is further off the axis than this (the
// swing reaches 35° either side).
constexpr double kKnockAimDeg = 15;
// Knocking starts with the target within 7.5 cm of the body: once the front beam sees nothing
// within this, the target is no longer standing there.
constexpr double kTargetGoneGapCm = 20;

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

}  // namespace

ActivitySchema KnockDown::schema() {
  return {"P7: knocks the target over, stepping closer between attempts",
          {ParameterSpec::whole("attempts", 3, 1, 100, "knocks before the run ends knock_failed"),
           ParameterSpec::whole("approach_steps", 4, 0, 1000,
                                "short walks towards a target seen out of the arm's reach first")}};
}

void KnockDown::step(Context& c) {
  if (unanswered_) {
    unanswered_ = false;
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
      free_steps_ > 0) {
    --free_steps_;
    step_closer(c, gap);  // straight, so far off
    return;
  }
  const auto o = c.command({Motion::kKnockDown, 0});
  if (o.knocked_down) {
    c.vars[Var::kKnockedDown] = 1;
    return;
  }
  if (o.refused) {  // the link is down: not an attempt, and perhaps done
    unanswered_ = true;
    return;
  }
  if (--left_ <= 0) {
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

}  // namespace pfnav::supervisor::activities
