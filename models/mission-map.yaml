# The map mission (the default of pfnav run; docs/navigation.md): the robust net and activities,
# but the exploring moves come from the robot's map instead of the FIS — frontier and
# unsearched-floor goals, planned walks on an inflated costmap over floor the beams have seen, the
# front beam's veto — and the pose from the map's particle filter. On 1000 generated arenas it
# beats the wall follower (97.1 against 89.4 % success, 90.2 against 44.3 % collision-free) and in
# the shipped worlds on collisions and in total; it is 1.3-1.5x slower at the paper's scale and
# about ten times costlier to simulate. With the true map given (--oracle-map) it is the oracle
# that navigation is compared against.
#
# It is the robust mission (its net, FIS, places, transitions and verify: claims) with what
# differs said here: the keys below replace the base's, a place or transition given here
# replaces the base's binding of the same id whole (docs/supervisor.md, "base:").
base: robust                 # the shipped robust mission, found from any folder
name: map
navigator: map
# The IR hits of the last 12 motions, in the odometry frame (never corrected by the map, so
# they keep their place relative to the body when the map's estimate jumps): a walk keeps 2 cm
# sideways from them. The map holds the same walls, but placed from poses 10-50° off after a
# while; on 1000 generated worlds the memory took collision-free runs from 867 to 902
# (docs/navigation.md, "The obstacle memory on the map").
obstacle_memory_motions: 12
obstacle_memory_margin_cm: 2
# Loop breaking is the robust mission's, not the map's.
loop_break: turn_around
# Walks go as 5 cm walks with the IR read after each: each is one step (the body's 4 cm steps
# round to one), so a metre takes less time than in long walks, drifts less, and the map and
# the pose are updated every 5 cm (docs/navigation.md).
walk_in_steps: true
# A map for each of 50 particles (Rao-Blackwellised; 150 with one shared map measured no better
# and 2.3x slower: docs/navigation.md).
map: { cell_cm: 4, extent_m: 10, particles: 50, maps: per_particle }
places:
  # The pans whose floor the camera has searched twice are skipped (min_new_cm).
  P2: { activity: search, sweep_deg: [0, 40, -40, 80, -80], min_new_cm: 4 }   # searching goal (pan sweep)
  # Something before the target: one exploring move, then search again (docs/supervisor.md).
  # The corridor to the target is scanned ±20° before a longer walk: the front beam, on the
  # target, misses a corner beside the way that the body's width would hit.
  P6: { activity: walk_to_goal, reach_cm: 19, explore_moves: 1, scan_deg: 20 }   # walking towards goal
  P9: { activity: explore, search_every: 1 }                   # exploring (map)
