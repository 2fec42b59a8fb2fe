# A 0.50 m corridor between two long walls: the wall follower must keep to it; the target
# waits at the far end.
name: corridor
arena: { width: 2.0, height: 1.9 }
obstacles:
  - box: { x: 0.00, y: 0.70, w: 1.60, h: 0.10 }
  - box: { x: 0.40, y: 1.30, w: 1.60, h: 0.10 }
target: { x: 0.20, y: 1.65, radius: 0.026, height: 0.29, color: red }
start: { x: 0.25, y: 0.30, heading_deg: 0 }
