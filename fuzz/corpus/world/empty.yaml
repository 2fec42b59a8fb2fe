# No obstacles: the target is in view from the start after a pan sweep.
name: empty
arena: { width: 2.0, height: 1.9 }
target: { x: 1.60, y: 1.50, radius: 0.026, height: 0.29, color: red }
start: { x: 0.30, y: 0.30, heading_deg: 0 }
