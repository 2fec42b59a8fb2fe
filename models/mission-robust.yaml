# The robust mission (the default of pfnav run until 2026-12-20, now `map`: docs/navigation.md):
# the paper's mission on the robust net
# (supervisor-robust.pnml), which adds a fall (get up, then search again), a lost link (hold
# still, resume the same activity when it returns) and a low battery (safe stop). Fault guards
# have the highest priority: they fire before the activity's own outcome.
name: robust
net: supervisor-robust.pnml
# The base FIS's 36 rules (the project's design) with side sets that let it walk beside a wall
# 30 cm off instead of circling away from it (docs/fis-design.md, "The near variant"): through
# corridors and gaps.
fis: wall-follower-near.fll
# Walks stay clear of the IR hits of the last 6 motions (corners the beams saw while turning,
# now between them: docs/supervisor.md, "Collisions"), and an exploration loop is left towards
# the least visited of eight directions a walk can take, not by turning round.
obstacle_memory_motions: 6
loop_break: least_visited
places:
  P1: wait                                   # Robot waiting instruction
  P2: { activity: search, sweep_deg: [0, 40, -40, 80, -80] }   # searching goal (pan sweep)
  P3: turn_to_goal                           # turning
  P4: { activity: focus, tolerance_deg: 6 }  # camera focusing goal
  P5: compute_distance                       # calculating distance (eq. 1)
  # Something before the target: one exploring move, then search again (docs/supervisor.md).
  P6: { activity: walk_to_goal, reach_cm: 19, explore_moves: 1 }   # walking towards goal
  P7: knock_down                             # knocking down goal
  P8: done                                   # task done
  # After leaving a loop, two moves on that way while the front is clear (docs/supervisor.md).
  P9: { activity: explore, search_every: 4, escape_moves: 2 } # exploring (FIS)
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
# What the robust net's design claims, checked before every run (pfnav verify robust prints
# each with its evidence; the syntax: docs/queries.md). A run refuses the mission if one fails.
verify:
  one_activity_at_a_time: AG P1 + P2 + P3 + P4 + P5 + P6 + P7 + P8 + P9 + P10 + P11 + P12 + P13 + P14 + P15 + P16 + P17 + P18 + P19 + P20 + P21 + P22 == 1
  never_walks_while_fallen: AG !(P6 && P11)
  a_fall_is_followed_by_search_hold_or_stop: AG (P11 -> AX (P2 || P12 || P22))
  a_lost_link_resumes_what_it_interrupted: AG ((P14 -> AX P2) && (P18 -> AX P6) && (P20 -> AX P9) && (P22 -> AX P11))
  the_task_can_always_be_finished: AG (P12 || EF P8)
  the_only_deadlocks_are_done_and_safe_stop: AG (deadlock -> P8 || P12)
  battery_low_always_stops_safely: G (P12 -> G P12)
