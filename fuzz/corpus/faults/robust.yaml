# The faults the paper's supervisor does not model (its section 3.6), added to it by
# `pfnav net add-faults models/supervisor-paper.pnml --spec models/fault-handling-robust.yaml
# -o models/supervisor-robust.pnml` (docs/fault-handling.md). CI checks that the shipped robust
# net is exactly that command's output.
net:
  id: furlan2017-supervisor-robust
  name: Humanoid robot supervisor with fault handling (after Furlan et al. 2017)
  comment: |
    The robust supervisor: the paper's net (Furlan et al. 2017, Fig. 9; places P1-P10 and
    transitions T1-T14 exactly as in supervisor-paper.pnml) with the faults the paper does not
    model (its section 3.6). A fall from any moving activity leads to P11 (get up), then to a
    new search (T23). A lost link from any activity leads to a place of its own (P13-P22: hold
    still) and back to that same activity when the link returns, so the robot resumes where it
    was. A low battery from any activity leads to P12, a safe stop: the only dead markings
    besides the task done. Every place is one state of one state machine, so the net stays safe
    and conservative. docs/supervisor.md explains it; `pfnav analyze` checks it.

# The places a fault may interrupt, and the words the names of what interrupts them use.
activities:
  P1: waiting
  P2: searching
  P3: turning
  P4: focusing
  P5: calculating distance
  P6: walking to goal
  P7: knocking down
  P9: exploring
  P10: changing direction

faults:
  - name: fall
    kind: recover
    from: all
    except: [P1]  # waiting, the robot stands still
    place: {id: P11, name: "Robot fallen, getting up", activity: getting up, at: [40, 720]}
    enter: Robot fell while {activity}
    leave: Robot got up
    resume: P2

  - name: link lost
    kind: hold
    from: all  # every activity, and getting up
    place: Link lost while {activity} (holding still)
    enter: Link lost while {activity}
    leave: Link back while {activity}
    offset: [0, -120]

  - name: battery low
    kind: stop
    from: all
    place: {id: P12, name: Robot stopped safely (battery low), at: [1020, 720]}
    enter: Battery low while {activity}
