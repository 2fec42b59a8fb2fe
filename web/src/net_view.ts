// The Petri net drawn like the paper's Fig. 9: places as circles with their tokens, transitions
// as bars, arcs as arrows, every node labelled with its id and its Table 1 meaning; the marked
// places filled, the enabled transitions outlined, the last fired one highlighted. The PNML
// positions are used when no two labelled nodes would overlap there, otherwise a layered layout
// (dagre, left to right or top to bottom). A net too large to read whole is shown around the
// marked place, following the token; the wheel zooms, a drag pans (both stop the following), a
// double click shows the whole net.
import dagre, { type graphlib } from "@dagrejs/dagre";
import type { Net } from "./api";
import { el } from "./svg";
import { Box, overlaps } from "./boxes";

const PLACE_R = 13;
const BAR = { width: 7, height: 26 };
const LABEL_LINE = 12; // px between the lines of a label
const WRAP = 20; // characters a label line holds
const MIN_SCALE = 1; // below this the 10 px labels are too small to read at a glance

interface Drawn {
  id: string;
  kind: "place" | "transition";
  group: SVGGElement;
  label: SVGTextElement;
  width: number; // the node with its label, for the layout
  height: number;
}

// Words to lines of at most `width` characters (a longer word stays whole).
function wrap(text: string, width: number): string[] {
  const lines: string[] = [];
  for (const word of text.split(/\s+/).filter(Boolean)) {
    const last = lines.at(-1);
    if (last !== undefined && last.length + 1 + word.length <= width) lines[lines.length - 1] = `${last} ${word}`;
    else lines.push(word);
  }
  return lines;
}

export class NetView {
  private places = new Map<string, SVGGElement>();
  private transitions = new Map<string, SVGGElement>();
  private inputs = new Map<string, { place: string; weight: number }[]>();
  private fit = "0 0 100 100";
  private at = new Map<string, [number, number]>();
  private following = false;
  readonly layout: "positions" | "layered";

  constructor(private svg: SVGSVGElement, net: Net) {
    el("defs", {}, svg).innerHTML =
      '<marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="6" markerHeight="6" orient="auto"><path d="M0,0L10,5L0,10z" fill="#777"/></marker>';
    const arcs = el("g", { class: "arcs" }, svg);
    const drawn = [
      ...net.places.map((p) => this.node(p.id, p.name, "place", `activity: ${p.activity ?? "–"}`)),
      ...net.transitions.map((t) => this.node(t.id, t.name, "transition", `guard: ${t.guard || "true"}`)),
    ];
    for (const a of net.arcs) {
      if (!this.transitions.has(a.to)) continue;
      this.inputs.set(a.to, [...(this.inputs.get(a.to) ?? []), { place: a.from, weight: a.weight }]);
    }
    const given = new Map<string, [number, number]>();
    for (const n of [...net.places, ...net.transitions]) if (n.position) given.set(n.id, n.position);
    const fitsGiven = given.size === drawn.length && !overlaps(drawn.map((d) => this.box(d, given.get(d.id)!)));
    this.layout = fitsGiven ? "positions" : "layered";
    const at = fitsGiven ? given : this.layered(drawn, net);
    const routes = fitsGiven ? undefined : this.routes;
    for (const d of drawn) {
      const [x, y] = at.get(d.id)!;
      d.group.setAttribute("transform", `translate(${x} ${y})`);
    }
    for (const a of net.arcs) {
      const points = routes?.get(`${a.from}->${a.to}`) ?? [at.get(a.from)!, at.get(a.to)!];
      const path = el("path", { d: this.arcPath(points, a.from, a.to, at), class: "arc", "marker-end": "url(#arrow)" }, arcs);
      path.dataset.from = a.from;
      path.dataset.to = a.to;
      if (a.weight > 1) {
        const [mx, my] = points[Math.floor(points.length / 2)];
        el("text", { x: mx + 3, y: my - 3, class: "weight" }, arcs).textContent = String(a.weight);
      }
    }
    const boxes = drawn.map((d) => this.box(d, at.get(d.id)!));
    const pad = 20;
    const x0 = Math.min(...boxes.map((b) => b.x)) - pad, y0 = Math.min(...boxes.map((b) => b.y)) - pad;
    const x1 = Math.max(...boxes.map((b) => b.x + b.width)) + pad;
    const y1 = Math.max(...boxes.map((b) => b.y + b.height)) + pad;
    this.fit = `${x0} ${y0} ${x1 - x0} ${y1 - y0}`;
    svg.setAttribute("viewBox", this.fit);
    this.at = at;
    // A net too large to read whole in the panel (the robust net's 75 nodes) is shown at a
    // readable scale around the marked place, following the token until the user zooms or pans.
    const panel = svg.getBoundingClientRect();
    this.following = Math.min(panel.width / (x1 - x0), panel.height / (y1 - y0)) < MIN_SCALE;
    svg.dataset.following = String(this.following);
    svg.dataset.fit = this.fit;
    svg.dataset.layout = this.layout;
    this.zoomAndPan();
  }

  // A place or a transition with its label below: id in bold, then its meaning, wrapped.
  private node(id: string, name: string, kind: Drawn["kind"], detail: string): Drawn {
    const group = el("g", { class: kind }, this.svg);
    group.dataset.id = id;
    if (kind === "place") {
      el("circle", { r: PLACE_R }, group);
      el("circle", { r: 4, class: "token" }, group);
      this.places.set(id, group);
    } else {
      el("rect", { x: -BAR.width / 2, y: -BAR.height / 2, ...BAR }, group);
      this.transitions.set(id, group);
    }
    el("title", {}, group).textContent = `${id}: ${name}\n${detail}`;
    const top = (kind === "place" ? PLACE_R : BAR.height / 2) + LABEL_LINE;
    const label = el("text", { class: "label", "text-anchor": "middle", y: top }, group);
    const lines = [id, ...wrap(name, WRAP)];
    lines.forEach((line, i) => {
      const span = el("tspan", { x: 0, dy: i === 0 ? 0 : LABEL_LINE }, label);
      if (i === 0) span.setAttribute("class", "id");
      span.textContent = line;
    });
    const text = label.getBBox();
    const shape = kind === "place" ? 2 * PLACE_R : BAR.height;
    const width = Math.max(text.width || 7 * Math.max(...lines.map((l) => l.length)), shape) + 6;
    const height = shape / 2 + top + (lines.length - 1) * LABEL_LINE + 4 + shape / 2;
    return { id, kind, group, label, width, height };
  }

  // The node's box (shape and label) at its position: the shape's centre is `at`.
  private box(d: Drawn, at: [number, number]): Box {
    const shapeHalf = d.kind === "place" ? PLACE_R : BAR.height / 2;
    return { x: at[0] - d.width / 2, y: at[1] - shapeHalf, width: d.width, height: d.height - shapeHalf };
  }

  private routes = new Map<string, [number, number][]>();

  // Left to right and top to bottom, the one that fills the panel better (the larger scale
  // at which the whole net fits).
  private layered(drawn: Drawn[], net: Net): Map<string, [number, number]> {
    const panel = this.svg.getBoundingClientRect();
    const [w, h] = [panel.width || 1200, panel.height || 600];
    let best: { scale: number; g: graphlib.Graph } | undefined;
    for (const rankdir of ["LR", "TB"]) {
      const g = new dagre.graphlib.Graph();
      g.setGraph({ rankdir, nodesep: 18, ranksep: 46, marginx: 10, marginy: 10 });
      g.setDefaultEdgeLabel(() => ({}));
      for (const d of drawn) g.setNode(d.id, { width: d.width, height: d.height });
      for (const a of net.arcs) g.setEdge(a.from, a.to);
      dagre.layout(g);
      const size = g.graph();
      const scale = Math.min(w / (size.width ?? 1), h / (size.height ?? 1));
      if (!best || scale > best.scale) best = { scale, g };
    }
    const g = best!.g;
    this.svg.dataset.rankdir = String(g.graph().rankdir);
    const at = new Map<string, [number, number]>();
    for (const d of drawn) {
      const n = g.node(d.id);
      // dagre centres the whole box; the shape sits at its top.
      const shapeHalf = d.kind === "place" ? PLACE_R : BAR.height / 2;
      at.set(d.id, [n.x, n.y - d.height / 2 + shapeHalf]);
    }
    for (const e of g.edges()) {
      const points = (g.edge(e).points ?? []).map((p: { x: number; y: number }) => [p.x, p.y] as [number, number]);
      if (points.length) this.routes.set(`${e.v}->${e.w}`, points);
    }
    return at;
  }

  // The arc from its source's shape to its target's: the route's ends moved onto the shapes.
  private arcPath(points: [number, number][], from: string, to: string, at: Map<string, [number, number]>): string {
    const ps = points.slice();
    ps[0] = this.onShape(at.get(from)!, ps[1] ?? at.get(to)!, from);
    ps[ps.length - 1] = this.onShape(at.get(to)!, ps[ps.length - 2] ?? at.get(from)!, to);
    return "M" + ps.map((p) => `${p[0].toFixed(1)},${p[1].toFixed(1)}`).join("L");
  }

  private onShape(centre: [number, number], towards: [number, number], id: string): [number, number] {
    const dx = towards[0] - centre[0], dy = towards[1] - centre[1];
    const d = Math.hypot(dx, dy) || 1;
    if (this.places.has(id)) return [centre[0] + (dx / d) * PLACE_R, centre[1] + (dy / d) * PLACE_R];
    const sx = Math.abs(dx) > 1e-9 ? BAR.width / 2 / Math.abs(dx) : Infinity;
    const sy = Math.abs(dy) > 1e-9 ? BAR.height / 2 / Math.abs(dy) : Infinity;
    const s = Math.min(sx, sy, 1);
    return [centre[0] + dx * s, centre[1] + dy * s];
  }

  private zoomAndPan() {
    const svg = this.svg;
    const view = () => svg.getAttribute("viewBox")!.split(" ").map(Number);
    svg.addEventListener("wheel", (e) => {
      e.preventDefault();
      this.stopFollowing();
      const [x, y, w, h] = view();
      const r = svg.getBoundingClientRect();
      const fx = (e.clientX - r.left) / r.width, fy = (e.clientY - r.top) / r.height;
      const k = e.deltaY > 0 ? 1.15 : 1 / 1.15;
      svg.setAttribute("viewBox", `${x + fx * w * (1 - k)} ${y + fy * h * (1 - k)} ${w * k} ${h * k}`);
    }, { passive: false });
    // No pointer capture: it would send the click that selects a transition to the svg.
    let drag: { x: number; y: number; view: number[] } | null = null;
    svg.addEventListener("pointerdown", (e) => (drag = { x: e.clientX, y: e.clientY, view: view() }));
    svg.addEventListener("pointerleave", () => (drag = null));
    svg.addEventListener("pointermove", (e) => {
      if (!drag || e.buttons === 0) return;
      if (Math.hypot(e.clientX - drag.x, e.clientY - drag.y) > 3) this.stopFollowing();
      const r = svg.getBoundingClientRect();
      const [x, y, w, h] = drag.view;
      const scale = Math.max(w / r.width, h / r.height);
      svg.setAttribute("viewBox", `${x - (e.clientX - drag.x) * scale} ${y - (e.clientY - drag.y) * scale} ${w} ${h}`);
    });
    svg.addEventListener("pointerup", () => (drag = null));
    svg.addEventListener("dblclick", () => {
      this.stopFollowing();
      svg.setAttribute("viewBox", this.fit);
    });
  }

  private stopFollowing() {
    this.following = false;
    this.svg.dataset.following = "false";
  }

  // The view at MIN_SCALE centred on the first marked place.
  private follow(marking: Record<string, number>) {
    const place = [...this.places.keys()].find((id) => (marking[id] ?? 0) > 0);
    const centre = place ? this.at.get(place) : undefined;
    if (!centre) return;
    const panel = this.svg.getBoundingClientRect();
    const w = (panel.width || 800) / MIN_SCALE, h = (panel.height || 600) / MIN_SCALE;
    this.svg.setAttribute("viewBox", `${centre[0] - w / 2} ${centre[1] - h / 2} ${w} ${h}`);
  }

  update(marking: Record<string, number>, fired: string | null | undefined) {
    if (this.following) this.follow(marking);
    for (const [id, g] of this.places) {
      const n = marking[id] ?? 0;
      g.classList.toggle("marked", n > 0);
      g.dataset.tokens = String(n);
    }
    for (const [id, g] of this.transitions) {
      const pre = this.inputs.get(id) ?? [];
      g.classList.toggle("enabled", pre.every((a) => (marking[a.place] ?? 0) >= a.weight));
    }
    if (fired) {
      for (const g of this.transitions.values()) g.classList.remove("fired");
      this.transitions.get(fired)?.classList.add("fired");
    }
  }

  marked(): string[] {
    return [...this.places].filter(([, g]) => g.classList.contains("marked")).map(([id]) => id);
  }

  enabled(): string[] {
    return [...this.transitions].filter(([, g]) => g.classList.contains("enabled")).map(([id]) => id);
  }
}
