# The map mission (the default of pfnav run; docs/navigation.md): the robust net and activities,
# but the exploring moves come from the robot's map instead of the FIS — frontier and
# unsearched-floor goals, planned walks on an inflated costmap over floor the beams have seen, the
# front beam's veto — and the pose from the map's particle filter. On 1000 generated arenas it
# beats the wall follower (97.6 against 89.4 % success, 86.7 against 44.3 % collision-free) and in
# the shipped worlds on collisions and in total; it is 1.3-1.5x slower at the paper's scale and
# about ten times costlier to simulate. With the true map given (--oracle-map) it is the oracle
# that navigation is compared against.
name: map
net: supervisor-robust.pnml
fis: wall-follower-near.fll
navigator: map
# Walks go as 5 cm walks with the IR read after each: each is one step (the body's 4 cm steps
# round to one), so a metre takes less time than in long walks, drifts less, and the map and
# the pose are updated every 5 cm (docs/navigation.md).
walk_in_steps: true
# A map for each of 50 particles (Rao-Blackwellised; 150 with one shared map measured no better
# and 2.3x slower: docs/navigation.md).
map: { cell_cm: 4, extent_m: 10, particles: 50, maps: per_particle }
places:
  P1: wait                                   # Robot waiting instruction
  # The pans whose floor the camera has searched twice are skipped (min_new_cm).
  P2: { activity: search, sweep_deg: [0, 40, -40, 80, -80], min_new_cm: 4 }   # searching goal (pan sweep)
  P3: turn_to_goal                           # turning
  P4: { activity: focus, tolerance_deg: 6 }  # camera focusing goal
  P5: compute_distance                       # calculating distance (eq. 1)
  # Something before the target: one exploring move, then search again (docs/supervisor.md).
  # The corridor to the target is scanned ±20° before a longer walk: the front beam, on the
  # target, misses a corner beside the way that the body's width would hit.
  P6: { activity: walk_to_goal, reach_cm: 19, explore_moves: 1, scan_deg: 20 }   # walking towards goal
  P7: knock_down                             # knocking down goal
  P8: done                                   # task done
  P9: { activity: explore, search_every: 1 }                   # exploring (map)
  P10: { activity: change_direction, turn_deg: 30 }            # changing direction
  P11: get_up                               # Robot fallen, getting up
  P12: safe_stop                            # Robot stopped safely (battery low)
  P13: hold                                 # Link lost while waiting (holding still)
  P14: hold                                 # Link lost while searching (holding still)
  P15: hold                                 # Link lost while turning (holding still)
  P16: hold                                 # Link lost while focusing (holding still)
  P17: hold                                 # Link lost while calculating distance (holding still)
  P18: hold                                 # Link lost while walking to goal (holding still)
  P19: hold                                 # Link lost while knocking down (holding still)
  P20: hold                                 # Link lost while exploring (holding still)
  P21: hold                                 # Link lost while changing direction (holding still)
  P22: hold                                 # Link lost while getting up (holding still)
transitions:
  T1: instructed                             # Instruction received
  T2: target_visible                         # Goal found
  T3: turn_done                              # Turn done
  T4: target_visible && centered == 0        # Goal not centered
  T5: target_visible == 0                    # Goal lost
  T6: centered                               # Goal centered
  T7: task_selected                          # Robot task selected
  T8: step_done                              # Step completed
  T9: reached                                # Goal reached
  T10: knocked_down                          # Goal knocked down
  T11: sweep_done                            # Goal out of sight
  T12: fis_action                            # FIS indicated action
  T13: direction_done                        # New direction acquired
  T14: search_requested                      # New search requested
  T15: { guard: fallen, priority: -10 }       # Robot fell while searching
  T16: { guard: fallen, priority: -10 }       # Robot fell while turning
  T17: { guard: fallen, priority: -10 }       # Robot fell while focusing
  T18: { guard: fallen, priority: -10 }       # Robot fell while calculating distance
  T19: { guard: fallen, priority: -10 }       # Robot fell while walking to goal
  T20: { guard: fallen, priority: -10 }       # Robot fell while knocking down
  T21: { guard: fallen, priority: -10 }       # Robot fell while exploring
  T22: { guard: fallen, priority: -10 }       # Robot fell while changing direction
  T23: got_up                                 # Robot got up
  T24: { guard: link_ok == 0, priority: -20 } # Link lost while waiting
  T25: link_ok                                # Link back while waiting
  T26: { guard: link_ok == 0, priority: -20 } # Link lost while searching
  T27: link_ok                                # Link back while searching
  T28: { guard: link_ok == 0, priority: -20 } # Link lost while turning
  T29: link_ok                                # Link back while turning
  T30: { guard: link_ok == 0, priority: -20 } # Link lost while focusing
  T31: link_ok                                # Link back while focusing
  T32: { guard: link_ok == 0, priority: -20 } # Link lost while calculating distance
  T33: link_ok                                # Link back while calculating distance
  T34: { guard: link_ok == 0, priority: -20 } # Link lost while walking to goal
  T35: link_ok                                # Link back while walking to goal
  T36: { guard: link_ok == 0, priority: -20 } # Link lost while knocking down
  T37: link_ok                                # Link back while knocking down
  T38: { guard: link_ok == 0, priority: -20 } # Link lost while exploring
  T39: link_ok                                # Link back while exploring
  T40: { guard: link_ok == 0, priority: -20 } # Link lost while changing direction
  T41: link_ok                                # Link back while changing direction
  T42: { guard: link_ok == 0, priority: -20 } # Link lost while getting up
  T43: link_ok                                # Link back while getting up
  T44: { guard: battery_low, priority: -30 }  # Battery low while waiting
  T45: { guard: battery_low, priority: -30 }  # Battery low while searching
  T46: { guard: battery_low, priority: -30 }  # Battery low while turning
  T47: { guard: battery_low, priority: -30 }  # Battery low while focusing
  T48: { guard: battery_low, priority: -30 }  # Battery low while calculating distance
  T49: { guard: battery_low, priority: -30 }  # Battery low while walking to goal
  T50: { guard: battery_low, priority: -30 }  # Battery low while knocking down
  T51: { guard: battery_low, priority: -30 }  # Battery low while exploring
  T52: { guard: battery_low, priority: -30 }  # Battery low while changing direction
  T53: { guard: battery_low, priority: -30 }  # Battery low while getting up
# The robust net's design claims, as in mission-robust.yaml (the same net), checked before every
# run (pfnav verify map prints each with its evidence; docs/queries.md).
verify:
  one_activity_at_a_time: AG P1 + P2 + P3 + P4 + P5 + P6 + P7 + P8 + P9 + P10 + P11 + P12 + P13 + P14 + P15 + P16 + P17 + P18 + P19 + P20 + P21 + P22 == 1
  never_walks_while_fallen: AG !(P6 && P11)
  a_fall_is_followed_by_search_hold_or_stop: AG (P11 -> AX (P2 || P12 || P22))
  a_lost_link_resumes_what_it_interrupted: AG ((P14 -> AX P2) && (P18 -> AX P6) && (P20 -> AX P9) && (P22 -> AX P11))
  the_task_can_always_be_finished: AG (P12 || EF P8)
  the_only_deadlocks_are_done_and_safe_stop: AG (deadlock -> P8 || P12)
  battery_low_always_stops_safely: G (P12 -> G P12)
