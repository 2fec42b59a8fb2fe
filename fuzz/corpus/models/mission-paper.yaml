# The paper's mission (Furlan et al. 2017, §3, Fig. 9, Table 1) on its net exactly: each place's
# activity and each transition's guard (an expression over the percept and the activity's
# outcome; docs/supervisor.md lists the names). Lower priority numbers fire first when several
# guards hold (none overlap here).
name: paper
net: supervisor-paper.pnml
fis: wall-follower.fll
places:
  P1: wait                                   # Robot waiting instruction
  P2: { activity: search, sweep_deg: [0, 40, -40, 80, -80] }   # searching goal (pan sweep)
  P3: turn_to_goal                           # turning
  P4: { activity: focus, tolerance_deg: 6 }  # camera focusing goal
  P5: compute_distance                       # calculating distance (eq. 1)
  P6: { activity: walk_to_goal, reach_cm: 19 }                 # walking towards goal
  P7: knock_down                             # knocking down goal
  P8: done                                   # task done
  P9: { activity: explore, search_every: 4 } # exploring (FIS)
  P10: { activity: change_direction, turn_deg: 30 }            # changing direction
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
