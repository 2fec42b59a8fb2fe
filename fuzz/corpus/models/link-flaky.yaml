# The issue's test condition for linked missions: 20 % bursty loss and 2 s outages, over a
# Zigbee-like link. Applied to what one side sends (`--link-faults flaky`; with `--link inproc`
# to both directions). docs/protocol.md explains each setting.
name: flaky
loss:                 # Gilbert–Elliott, one step per frame
  good: 0.08          # losses in the good state (mean loss: 0.83 × 0.08 + 0.17 × 0.8 = 20 %)
  bad: 0.80           # and in the bad state (a burst)
  enter_bad: 0.05     # good → bad per frame
  leave_bad: 0.25     # bad → good per frame: bursts of 4 frames on average
outage:
  every_s: 30         # mean time between outages (wall clock, exponential)
  duration_s: 2       # each outage: nothing gets through
