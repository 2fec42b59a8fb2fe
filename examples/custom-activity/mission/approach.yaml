# A mission of this project's own: two activities registered by main.cpp (approach_wall, beep),
# one of pfnav's (done), guards over pfnav's variables (front) and this project's (beeped).
name: approach-and-beep
net: approach.pnml
time_limit_s: 120
places:
  A1: { activity: approach_wall, stop_cm: 35 }
  A2: { activity: beep, times: 3 }
  A3: done
transitions:
  U1: front < 40
  U2: beeped
