// The arena: walls, obstacles, the target, a scale bar, the robot's own map under them (when
// the mission keeps one), the path coloured by the place that was marked, the three IR rays
// (solid to a hit with a dot, dashed when the beam read nothing within its 130 cm), the
// camera's field of view (74°, panned), and markers where the robot bumped into something or
// fell. The legend below the drawing says which is which.
import type { CycleState, RobotMap, World } from "./api";
import { el } from "./svg";

const IR_DEG = [0, 90, -90]; // front, left, right (models/bioloid.yaml)
const IR_OFFSET_M = -0.06; // the sensors sit 6 cm behind the centre, along their beams
const IR_MAX_CM = 130; // the paper's valid range ends here
const FOV_DEG = 74;
const PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
  "#7f7f7f", "#bcbd22", "#17becf"];
const MAP_COLOURS: Record<string, [number, number, number, number]> = {
  "?": [0, 0, 0, 0],
  ".": [120, 200, 120, 90],
  ",": [110, 160, 230, 110],
  "#": [40, 40, 40, 200],
};
const GOAL_COLOUR = [255, 160, 40, 170]; // an exploration goal (frontier or unsearched floor)

export class ArenaView {
  private paths: SVGGElement;
  private marks: SVGGElement;
  private robot: SVGGElement;
  private rays: { line: SVGLineElement; hit: SVGCircleElement }[];
  private fov: SVGPathElement;
  private mapImage: SVGImageElement;
  private plan: SVGPolylineElement;
  private segment: { place: string; line: SVGPolylineElement; last: [number, number] } | null = null;
  private colours = new Map<string, string>();
  private onColours: (colours: Map<string, string>) => void;
  private collisions = 0;
  private falls = 0;
  private fallen = false;

  // `placeColours`: the trajectory SVG's colour of each place (/api/net), others from a palette.
  constructor(
    private svg: SVGSVGElement,
    private world: World,
    onColours: (c: Map<string, string>) => void = () => {},
    private placeColours: Map<string, string> = new Map(),
  ) {
    this.onColours = onColours;
    svg.setAttribute("viewBox", `-0.05 -0.05 ${world.width + 0.1} ${world.height + 0.17}`);
    // World y grows upwards, SVG y downwards: one group flips it.
    const g = el("g", { transform: `translate(0 ${world.height}) scale(1 -1)` }, svg);
    el("rect", { x: 0, y: 0, width: world.width, height: world.height, class: "walls" }, g);
    this.mapImage = el("image", { class: "map", "image-rendering": "pixelated" }, g);
    this.plan = el("polyline", { class: "plan" }, g);
    for (const o of world.obstacles)
      el("polygon", { points: o.map((p) => p.join(",")).join(" "), class: "obstacle" }, g);
    const t = world.target;
    el("circle", { cx: t.x, cy: t.y, r: Math.max(t.radius, 0.025), class: "target" }, g);
    this.paths = el("g", { class: "paths" }, g);
    this.fov = el("path", { class: "fov" }, g);
    this.rays = IR_DEG.map(() => ({ line: el("line", { class: "ray" }, g), hit: el("circle", { r: 0.012, class: "ray-hit" }, g) }));
    this.marks = el("g", { class: "marks" }, g);
    this.robot = el("g", { class: "robot" }, g);
    el("circle", { r: 0.1 }, this.robot);
    el("line", { x1: 0, y1: 0, x2: 0.12, y2: 0 }, this.robot);
    this.scaleBar(svg);
  }

  // Half a metre (or 1 m in a large arena) under the arena's lower-left corner.
  private scaleBar(svg: SVGSVGElement) {
    const metres = this.world.width > 3 ? 1 : 0.5;
    const y = this.world.height + 0.07;
    const g = el("g", { class: "scale" }, svg);
    el("line", { x1: 0, y1: y, x2: metres, y2: y }, g);
    el("line", { x1: 0, y1: y - 0.015, x2: 0, y2: y + 0.015 }, g);
    el("line", { x1: metres, y1: y - 0.015, x2: metres, y2: y + 0.015 }, g);
    el("text", { x: metres + 0.03, y: y + 0.015, class: "scale-label" }, g).textContent =
      metres >= 1 ? `${metres} m` : `${metres * 100} cm`;
  }

  placeColour(place: string): string {
    let c = this.colours.get(place);
    if (!c) {
      // A palette colour neither a place's own nor one given out already.
      const taken = new Set([...this.colours.values(), ...this.placeColours.values()]);
      c = this.placeColours.get(place) ?? PALETTE.find((p) => !taken.has(p)) ?? PALETTE[this.colours.size % PALETTE.length];
      this.colours.set(place, c);
      this.onColours(this.colours);
    }
    return c;
  }

  update(s: CycleState) {
    const pose = s.true_pose ?? this.toWorld(s.believed_pose);
    if (!pose) return;
    const [x, y, h] = pose;
    this.robot.setAttribute("transform", `translate(${x} ${y}) rotate(${(h * 180) / Math.PI})`);
    this.robot.dataset.x = x.toFixed(3);
    this.robot.dataset.y = y.toFixed(3);
    this.extendPath(s.place ?? "?", x, y);
    const v = s.variables ?? {};
    [v.front, v.left, v.right].forEach((cm, i) => this.drawRay(i, x, y, h, cm));
    const pan = ((s.senses?.at(-1)?.pan_deg ?? 0) * Math.PI) / 180;
    const half = (FOV_DEG * Math.PI) / 360;
    const reach = 0.6;
    const p1 = [x + reach * Math.cos(h + pan - half), y + reach * Math.sin(h + pan - half)];
    const p2 = [x + reach * Math.cos(h + pan + half), y + reach * Math.sin(h + pan + half)];
    this.fov.setAttribute("d", `M${x},${y}L${p1.join(",")}L${p2.join(",")}Z`);
    for (const c of s.commands ?? []) if (c.bumped) this.mark("collision", x, y, ++this.collisions);
    // A fall: a motion's, or one injected (the robot lies down without a command saying so).
    const fallen = (v.fallen ?? 0) > 0;
    if ((s.commands ?? []).some((c) => c.fell) || (fallen && !this.fallen)) this.mark("fall", x, y, ++this.falls);
    this.fallen = fallen;
  }

  counts() {
    return { collisions: this.collisions, falls: this.falls };
  }

  // A new polyline each time the marked place changes, in that place's colour. Points are
  // appended to the line's point list: rewriting its attribute made a long run quadratic.
  private extendPath(place: string, x: number, y: number) {
    if (!this.segment || this.segment.place !== place) {
      const line = el("polyline", { class: "path", stroke: this.placeColour(place) }, this.paths) as SVGPolylineElement;
      line.dataset.place = place;
      const from = this.segment?.last;
      this.segment = { place, line, last: [x, y] };
      if (from) this.appendPoint(line, from[0], from[1]);
    }
    this.appendPoint(this.segment.line, x, y);
    this.segment.last = [x, y];
  }

  private appendPoint(line: SVGPolylineElement, x: number, y: number) {
    const p = this.svg.createSVGPoint();
    p.x = x;
    p.y = y;
    line.points.appendItem(p);
  }

  private drawRay(i: number, x: number, y: number, h: number, cm: number | undefined) {
    const a = h + (IR_DEG[i] * Math.PI) / 180;
    const far = cm === undefined || cm >= IR_MAX_CM;
    const from = IR_OFFSET_M, to = IR_OFFSET_M + Math.min(cm ?? IR_MAX_CM, IR_MAX_CM) / 100;
    const { line, hit } = this.rays[i];
    line.setAttribute("x1", String(x + from * Math.cos(a)));
    line.setAttribute("y1", String(y + from * Math.sin(a)));
    line.setAttribute("x2", String(x + to * Math.cos(a)));
    line.setAttribute("y2", String(y + to * Math.sin(a)));
    line.classList.toggle("far", far);
    hit.setAttribute("cx", String(x + to * Math.cos(a)));
    hit.setAttribute("cy", String(y + to * Math.sin(a)));
    hit.style.display = far ? "none" : "";
  }

  private mark(kind: "collision" | "fall", x: number, y: number, n: number) {
    const g = el("g", { class: kind, transform: `translate(${x} ${y})` }, this.marks);
    g.dataset.n = String(n);
    if (kind === "collision") {
      el("path", { d: "M-0.03,-0.03L0.03,0.03M-0.03,0.03L0.03,-0.03" }, g);
    } else {
      el("path", { d: "M-0.03,0.03L0.03,0.03L0,-0.03Z" }, g);
    }
    el("title", {}, g).textContent = `${kind} ${n}`;
  }

  // The robot's map as an image: one pixel a cell, placed by its frame (the start pose).
  setMap(m: RobotMap | null | undefined) {
    if (!m || !m.columns || !m.rows) {
      this.mapImage.removeAttribute("href");
      this.plan.setAttribute("points", "");
      return;
    }
    const canvas = document.createElement("canvas");
    canvas.width = m.columns;
    canvas.height = m.rows;
    const g = canvas.getContext("2d");
    if (!g) return;
    const image = g.createImageData(m.columns, m.rows);
    for (let k = 0; k < m.columns * m.rows; ++k) image.data.set(MAP_COLOURS[m.cells[k]] ?? MAP_COLOURS["?"], 4 * k);
    for (const [c, r] of m.goals ?? []) image.data.set(GOAL_COLOUR, 4 * (r * m.columns + c));
    g.putImageData(image, 0, 0);
    const [fx, fy, fh] = m.frame;
    this.mapImage.setAttribute("href", canvas.toDataURL());
    this.mapImage.setAttribute("width", String(m.columns));
    this.mapImage.setAttribute("height", String(m.rows));
    const frame = `translate(${fx} ${fy}) rotate(${(fh * 180) / Math.PI})`;
    this.mapImage.setAttribute("transform", `${frame} translate(${m.corner[0]} ${m.corner[1]}) scale(${m.cell_m})`);
    this.plan.setAttribute("transform", frame);
    this.plan.setAttribute("points", (m.plan ?? []).map((p) => p.join(",")).join(" "));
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
