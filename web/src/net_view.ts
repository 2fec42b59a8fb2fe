// The Petri net drawn like the paper's Fig. 9: places as circles with their tokens, transitions
// as bars, arcs as arrows; the marked places filled, the last fired transition highlighted.
import type { Net } from "./api";
import { el } from "./svg";

export class NetView {
  private places = new Map<string, SVGGElement>();
  private transitions = new Map<string, SVGRectElement>();

  constructor(svg: SVGSVGElement, net: Net) {
    const nodes = [...net.places, ...net.transitions];
    // PNML positions when the file has them, a circle otherwise.
    const at = new Map<string, [number, number]>();
    nodes.forEach((n, i) => {
      const a = (2 * Math.PI * i) / nodes.length;
      at.set(n.id, n.position ?? [200 + 180 * Math.cos(a), 200 + 180 * Math.sin(a)]);
    });
    const xs = [...at.values()].map((p) => p[0]);
    const ys = [...at.values()].map((p) => p[1]);
    const pad = 30;
    const [x0, y0] = [Math.min(...xs) - pad, Math.min(...ys) - pad];
    svg.setAttribute(
      "viewBox",
      `${x0} ${y0} ${Math.max(...xs) - x0 + pad} ${Math.max(...ys) - y0 + pad}`,
    );
    el("defs", {}, svg).innerHTML =
      '<marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="5" markerHeight="5" orient="auto"><path d="M0,0L10,5L0,10z" fill="#777"/></marker>';
    for (const a of net.arcs) {
      const [p, q] = [at.get(a.from)!, at.get(a.to)!];
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]) || 1;
      const shrink = 12 / d;
      el("line", {
        x1: p[0] + (q[0] - p[0]) * shrink,
        y1: p[1] + (q[1] - p[1]) * shrink,
        x2: q[0] - (q[0] - p[0]) * shrink,
        y2: q[1] - (q[1] - p[1]) * shrink,
        class: "arc",
        "marker-end": "url(#arrow)",
      }, svg);
    }
    for (const t of net.transitions) {
      const [x, y] = at.get(t.id)!;
      const r = el("rect", { x: x - 3, y: y - 9, width: 6, height: 18, class: "transition" }, svg);
      r.dataset.id = t.id;
      el("title", {}, r).textContent = `${t.id}: ${t.name}`;
      this.transitions.set(t.id, r);
      el("text", { x: x + 5, y: y - 10, class: "label" }, svg).textContent = t.id;
    }
    for (const p of net.places) {
      const [x, y] = at.get(p.id)!;
      const g = el("g", { class: "place" }, svg);
      g.dataset.id = p.id;
      el("circle", { cx: x, cy: y, r: 11 }, g);
      el("circle", { cx: x, cy: y, r: 4, class: "token" }, g);
      el("title", {}, g).textContent = `${p.id}: ${p.name}`;
      el("text", { x, y: y + 22, class: "label", "text-anchor": "middle" }, svg).textContent = p.id;
      this.places.set(p.id, g);
    }
  }

  update(marking: Record<string, number>, fired: string | null | undefined) {
    for (const [id, g] of this.places) g.classList.toggle("marked", (marking[id] ?? 0) > 0);
    if (fired) {
      for (const r of this.transitions.values()) r.classList.remove("fired");
      this.transitions.get(fired)?.classList.add("fired");
    }
  }

  marked(): string[] {
    return [...this.places].filter(([, g]) => g.classList.contains("marked")).map(([id]) => id);
  }
}
