# Eight small obstacles scattered over the arena: many short walls, frequent occlusion.
name: cluttered
arena: { width: 2.0, height: 1.9 }
obstacles:
  - box: { x: 0.55, y: 0.30, w: 0.15, h: 0.15 }
  - box: { x: 1.10, y: 0.20, w: 0.20, h: 0.12 }
  - box: { x: 1.60, y: 0.55, w: 0.15, h: 0.20 }
  - box: { x: 0.30, y: 0.85, w: 0.20, h: 0.15 }
  - box: { x: 0.90, y: 0.75, w: 0.15, h: 0.25 }
  - polygon: [[1.25, 1.00], [1.45, 1.00], [1.35, 1.20]]
  - box: { x: 0.55, y: 1.35, w: 0.25, h: 0.12 }
  - box: { x: 1.05, y: 1.45, w: 0.12, h: 0.20 }
target: { x: 1.75, y: 1.65, radius: 0.026, height: 0.29, color: red }
start: { x: 0.20, y: 0.20, heading_deg: 45 }
