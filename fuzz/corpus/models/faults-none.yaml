# No faults: the robot never falls (walking noise and slips, which are not faults, remain).
name: none
falls: { per_step: 0, on_bump: 0 }
