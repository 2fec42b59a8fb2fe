#pragma once
// What several activities do alike: how far a walk may go (the front beam, the obstacle memory,
// the map's costmap), a walk in steps, a corridor scan, a turn away from a remembered corner.

#include <numbers>
#include <optional>

#include "pfnav/navigation/obstacle_memory.hpp"
#include "pfnav/supervisor/context.hpp"

namespace pfnav::supervisor::activities {

using robot::Motion;

// Remembered obstacle points are placed by dead reckoning: keep them this far from the body's
// front (and sideways by the mission's obstacle_memory_margin_cm).
constexpr double kMemoryAheadMarginCm = 3;
// What a walk keeps between the body and the target the front beam sees (a short walk's length
// varies by 15 %, σ ≈ 0.75 cm): over 3σ on the way; about 1.3σ for the knock's last step, which
// must not stop short of the arm's 6 cm reach either.
constexpr double kTargetMarginCm = 2.5, kKnockStepMarginCm = 1.0;
// The target as seen by eq. 1 and dead reckoning is this uncertain (the front beam sees it too).
constexpr double kTargetUncertaintyM = 0.12;

constexpr double kShortWalkCm = 5;
constexpr double kDeg = std::numbers::pi / 180;

// From the body's front edge to what the front beam sees, cm.
double front_gap_cm(const Context& c);
// Where the camera saw the target (eq. 1 and dead reckoning): not an obstacle.
navigation::Disk seen_target(const Context& c);

// How far the body can walk before the remembered IR hits (the corridor a walk sweeps), the
// sideways margin widened by `widen_m`.
navigation::Clearance remembered_clearance(const Context& c, double heading,
                                           navigation::Disk target, double widen_m = 0);
navigation::Clearance remembered_clearance(const Context& c, double heading);
navigation::Clearance remembered_clearance(const Context& c);

// The longest walk (of at most `wanted` cm) that keeps `margin_cm` between the body and what
// the front IR sees, and clear of what the beams saw during the last motions (the obstacle
// memory, when the mission keeps one, but for the `target`); nothing when even the short one
// would not.
std::optional<Motion> safe_walk(const Context& c, double wanted_cm, double margin_cm,
                                navigation::Disk target, double widen_m = 0);

// A walk of `m`; with the mission's walk_in_steps, as short walks with the IR read after each
// (the side beams record what the body passes; dead reckoning drifts less between checks): it
// stops as soon as the next short walk would not be safe or a step bumped.
robot::Outcome walk(Context& c, Motion m, double margin_cm, navigation::Disk target);
robot::Outcome walk(Context& c, Motion m, double margin_cm);

// Looks left and right of the heading by `deg` and back, the IR streaming into the obstacle
// memory: the front beam alone misses a corner a little off the heading that the body's width
// would still hit. After a turn to one side (`turned`: +1 left, -1 right) the front beam has
// just swept the other: only the side it turned to is looked at.
void scan_corridor(Context& c, double deg, int turned = 0);

// The longest safe walk as safe_walk says, but a medium or long one only after scanning its
// corridor ±`scan_deg` (0: no scan; after a turn, the side turned to) and asking again with
// what the scan saw.
std::optional<Motion> scanned_walk(Context& c, double wanted_cm, double margin_cm, double scan_deg,
                                   int turned, navigation::Disk target);
std::optional<Motion> scanned_walk(Context& c, double wanted_cm, double margin_cm, double scan_deg,
                                   int turned);

// Turns `deg` away from the side the obstacle memory says limits the walk (+1: left); returns
// the way it turned (+1: left, -1: right).
int turn_away_from(Context& c, int side, double deg);

}  // namespace pfnav::supervisor::activities
