# A U open towards the start with the target behind its bottom: walking straight at the target
# leads into the U, where only a 180° turn gets the robot out.
name: u-trap
arena: { width: 2.0, height: 1.9 }
obstacles:
  - box: { x: 0.70, y: 1.10, w: 0.60, h: 0.08 }   # the bottom of the U, between robot and target
  - box: { x: 0.70, y: 0.55, w: 0.08, h: 0.63 }   # left arm
  - box: { x: 1.22, y: 0.55, w: 0.08, h: 0.63 }   # right arm
target: { x: 1.00, y: 1.55, radius: 0.026, height: 0.29, color: red }
start: { x: 1.00, y: 0.25, heading_deg: 90 }
