#include "walks.hpp"

#include <algorithm>
#include <cmath>

#include "../map_moves.hpp"

namespace pfnav::supervisor::activities {

namespace {

// Each 5 cm step of a walk in steps drifts sideways from what the memory was placed by (σ 1 cm
// of drift and 3° of heading a step): the sideways margin widens this much a step.
constexpr double kDriftPerStepM = 0.01;
// After this many changes of direction without a walk, the sideways margin is gone.
constexpr double kMarginRelaxChanges = 4;

}  // namespace

double front_gap_cm(const Context& c) {
  return c.vars[Var::kFront] - c.edge_cm;
}

navigation::Disk seen_target(const Context& c) {
  return {c.target_x, c.target_y, c.target_seen ? kTargetUncertaintyM : -1.0};
}

// The sideways margin shrinks as changes of direction keep finding no walk: in a tight spot the
// margin that keeps dead-reckoning errors off the corners is what holds the body there.
navigation::Clearance remembered_clearance(const Context& c, double heading,
                                           navigation::Disk target, double widen_m) {
  const double relax = std::clamp(1 - c.unwalked_changes / kMarginRelaxChanges, 0.0, 1.0);
  return c.memory.clearance(c.to_odometry(heading), c.radius_m, relax * c.memory_margin_m + widen_m,
                            10.0, c.stats.motions, c.to_odometry(target));
}
navigation::Clearance remembered_clearance(const Context& c, double heading) {
  return remembered_clearance(c, heading, seen_target(c));
}
navigation::Clearance remembered_clearance(const Context& c) {
  return remembered_clearance(c, c.heading);
}

std::optional<Motion> safe_walk(const Context& c, double wanted_cm, double margin_cm,
                                navigation::Disk target, double widen_m) {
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

void scan_corridor(Context& c, double deg, int turned) {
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

int turn_away_from(Context& c, int side, double deg) {
  c.command({side > 0 ? Motion::kTurnRight : Motion::kTurnLeft, deg});
  return side > 0 ? -1 : 1;
}

}  // namespace pfnav::supervisor::activities
