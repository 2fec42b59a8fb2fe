# The failures the paper reports (§5): "3 incomplete runs were recorded due to robot failures or
# associated with communication problems" (config1); "the errors were mainly due to faults in the
# Zigbee communication" (config2). It gives no rate for either, and no loss figures for the
# ZIG-110 were ever published, so every value here is an assumption (../shared/notes/hardware.md
# §2.3), none fitted to the paper's result: the middle of each range that
# scripts/paper-reproduction sweeps (docs/paper-reproduction.md shows the whole surface).
name: paper
# Robot failures: a fall hazard per step, and per bump (100× the step's); range 0-0.002 a step.
falls: { per_step: 0.001, on_bump: 0.1 }
# The stock RC-100 link (no retransmission), simulated in the robot's time. Ranges: packet loss
# 1-5 %; outages (link lost) of 0.5-3 s, one every 5-20 s (the notes' 0.5-2 % per frame, read at
# 10 frames a second); 15 s: the longest the PC waits for a motion's status (it waits twice the
# motion's nominal duration and a second: robot::status_wait_s, as Rc100Robot does).
link: { loss: 0.03, outage_every_s: 12.5, outage_s: 1.75, status_timeout_s: 15 }
