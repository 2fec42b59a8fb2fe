#pragma once
// The moves of the map navigator (mission `navigator: map`): how far a walk may go on the
// costmap, the way out of a contact, and the exploring move towards the best goal. The
// activities call them when the context keeps a map (docs/navigation.md).

#include <optional>

#include "pfnav/navigation/obstacle_memory.hpp"
#include "pfnav/supervisor/context.hpp"

namespace pfnav::supervisor {

// How far (cm) the body's centre can walk along `heading` before the costmap's lethal band
// (widened along the walk by the heading's uncertainty), but for the `target`.
double map_room_cm(const Context& c, double heading, navigation::Disk target);
// With a map, where the planned path to the target's neighbourhood leads first: the bearing
// (rad, from the heading) and the distance (m) to its next straight-walk waypoint; nothing when
// no path is known.
struct PathLeg {
  double bearing = 0;
  double distance_m = 0;
};
std::optional<PathLeg> path_leg_to_target(Context& c);
// Turn towards the clearest of 16 directions and walk a short walk.
void escape_on_map(Context& c);
// Sets the pending decision (a turn to face the next waypoint and a walk to it) or ends the run
// (`target_not_found`) when no goal is left after the searches.
void explore_on_map(Context& c);

}  // namespace pfnav::supervisor
