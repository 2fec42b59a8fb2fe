// The arena: walls, obstacles, the target, the robot with its path, its three IR rays (as long
// as they read) and the camera's field of view (74°, panned).
import type { CycleState, World } from "./api";
import { el } from "./svg";

const IR_DEG = [0, 90, -90]; // front, left, right (models/bioloid.yaml)
const FOV_DEG = 74;

export class ArenaView {
  private path: SVGPolylineElement;
  private robot: SVGGElement;
  private rays: SVGLineElement[];
  private fov: SVGPathElement;
  private points: string[] = [];

  constructor(svg: SVGSVGElement, private world: World) {
    svg.setAttribute("viewBox", `-0.05 -0.05 ${world.width + 0.1} ${world.height + 0.1}`);
    // World y grows upwards, SVG y downwards: one group flips it.
    const g = el("g", { transform: `translate(0 ${world.height}) scale(1 -1)` }, svg);
    el("rect", { x: 0, y: 0, width: world.width, height: world.height, class: "walls" }, g);
    for (const o of world.obstacles)
      el("polygon", { points: o.map((p) => p.join(",")).join(" "), class: "obstacle" }, g);
    const t = world.target;
    el("circle", { cx: t.x, cy: t.y, r: Math.max(t.radius, 0.025), class: "target" }, g);
    this.path = el("polyline", { points: "", class: "path" }, g);
    this.fov = el("path", { class: "fov" }, g);
    this.rays = IR_DEG.map(() => el("line", { class: "ray" }, g));
    this.robot = el("g", { class: "robot" }, g);
    el("circle", { r: 0.1 }, this.robot);
    el("line", { x1: 0, y1: 0, x2: 0.12, y2: 0 }, this.robot);
  }

  update(s: CycleState) {
    const pose = s.true_pose ?? this.toWorld(s.believed_pose);
    if (!pose) return;
    const [x, y, h] = pose;
    this.robot.setAttribute("transform", `translate(${x} ${y}) rotate(${(h * 180) / Math.PI})`);
    this.robot.dataset.x = x.toFixed(3);
    this.robot.dataset.y = y.toFixed(3);
    this.points.push(`${x},${y}`);
    this.path.setAttribute("points", this.points.join(" "));
    const v = s.variables ?? {};
    [v.front, v.left, v.right].forEach((cm, i) => {
      const a = h + (IR_DEG[i] * Math.PI) / 180;
      const r = Math.min(cm ?? 0, 130) / 100;
      const line = this.rays[i];
      line.setAttribute("x1", String(x));
      line.setAttribute("y1", String(y));
      line.setAttribute("x2", String(x + r * Math.cos(a)));
      line.setAttribute("y2", String(y + r * Math.sin(a)));
    });
    const pan = ((s.senses?.at(-1)?.pan_deg ?? 0) * Math.PI) / 180;
    const half = (FOV_DEG * Math.PI) / 360;
    const reach = 0.6;
    const p1 = [x + reach * Math.cos(h + pan - half), y + reach * Math.sin(h + pan - half)];
    const p2 = [x + reach * Math.cos(h + pan + half), y + reach * Math.sin(h + pan + half)];
    this.fov.setAttribute("d", `M${x},${y}L${p1.join(",")}L${p2.join(",")}Z`);
  }

  reset(world: World) {
    this.world = world;
    this.points = [];
  }

  // Dead reckoning starts at 0: put it at the world's start (linked robots have no true pose).
  private toWorld(b?: [number, number, number]): [number, number, number] | undefined {
    if (!b) return undefined;
    const s = this.world.start;
    const c = Math.cos(s.heading);
    const n = Math.sin(s.heading);
    return [s.x + b[0] * c - b[1] * n, s.y + b[0] * n + b[1] * c, s.heading + b[2]];
  }
}
