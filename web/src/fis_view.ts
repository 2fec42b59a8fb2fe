// The FIS panel, as fuzzylite's and MATLAB's rule viewers show a Mamdani system: its inputs
// with the degree of each term, the four action activations (the chosen one outlined), every
// rule's text with its firing strength, and the control surface (an output over the first two
// inputs, at the sampled value of the third nearest the current reading) with the current
// point marked. The FIS itself comes from /api/fis once.
import type { CycleState, Fis } from "./api";

const ACTIONS = ["TurnAround", "TurnLeft", "TurnRight", "Forward"];
const TERM_COLOURS = ["#e15759", "#4e79a7", "#f28e2b", "#59a14f", "#b07aa1", "#76b7b2"];

// The degree of each term at x, from the membership samples (linear between them).
function degrees(fis: Fis, input: number, x: number): { name: string; degree: number }[] {
  const v = fis.inputs[input];
  if (!v.range) return [];
  const [lo, hi] = v.range;
  return v.terms.map((t) => {
    const m = t.membership ?? [];
    if (m.length < 2) return { name: t.name, degree: 0 };
    const f = ((Math.min(Math.max(x, lo), hi) - lo) / (hi - lo)) * (m.length - 1);
    const k = Math.min(Math.floor(f), m.length - 2);
    return { name: t.name, degree: m[k] + (m[k + 1] - m[k]) * (f - k) };
  });
}

// A colour for a surface value: the categorical output's term (its interval: value k is term k,
// as the action's floor(value) is), else a light-to-dark ramp over the range.
function colour(v: number | null, categorical: boolean, range: [number, number]): string {
  if (v === null) return "#ddd";
  if (categorical) return TERM_COLOURS[Math.max(0, Math.floor(v)) % TERM_COLOURS.length];
  const t = Math.min(Math.max((v - range[0]) / (range[1] - range[0] || 1), 0), 1);
  const mix = (a: number, b: number) => Math.round(a + (b - a) * t);
  return `rgb(${mix(255, 8)},${mix(247, 48)},${mix(188, 107)})`;
}

export class FisView {
  private summary: HTMLParagraphElement;
  private terms: HTMLParagraphElement;
  private actions: HTMLDivElement[] = [];
  private rules: { row: HTMLLIElement; bar: HTMLSpanElement }[] = [];
  private surface: HTMLCanvasElement;
  private surfaceNote: HTMLParagraphElement;
  private output: HTMLSelectElement;
  private last?: CycleState;

  constructor(private root: HTMLElement, private fis?: Fis) {
    this.summary = this.add("p", "fis-summary");
    this.terms = this.add("p", "fis-terms");
    const acts = this.add("div", "actions");
    for (const a of ACTIONS) {
      const d = document.createElement("div");
      d.className = "action";
      d.dataset.action = a;
      d.textContent = a;
      acts.append(d);
      this.actions.push(d);
    }
    const columns = this.add("div", "fis-columns");
    const list = document.createElement("ol");
    list.className = "rule-list";
    columns.append(list);
    for (const text of fis?.rules ?? []) {
      const row = document.createElement("li");
      const bar = document.createElement("span");
      bar.className = "strength";
      const words = document.createElement("span");
      words.textContent = text;
      row.append(bar, words);
      row.title = text;
      list.append(row);
      this.rules.push({ row, bar });
    }
    const side = document.createElement("div");
    side.className = "surface";
    columns.append(side);
    this.output = document.createElement("select");
    this.output.setAttribute("aria-label", "surface output");
    for (const o of fis?.outputs ?? []) this.output.add(new Option(`surface: ${o.name}`, o.name));
    this.output.onchange = () => this.last && this.drawSurface(this.last);
    this.surface = document.createElement("canvas");
    this.surface.width = 224;
    this.surface.height = 224;
    this.surface.id = "fis-surface";
    this.surfaceNote = document.createElement("p");
    this.surfaceNote.className = "surface-note";
    side.append(this.output, this.surface, this.surfaceNote);
  }

  private add<K extends keyof HTMLElementTagNameMap>(tag: K, className: string) {
    const e = document.createElement(tag);
    e.className = className;
    this.root.append(e);
    return e;
  }

  update(s: CycleState) {
    const f = s.fis;
    if (!f) return;
    this.last = s;
    const [front, left, right] = f.inputs.map((v) => v.toFixed(0));
    this.summary.textContent = `front ${front} · left ${left} · right ${right} cm → ${f.action}, walk ${f.walk_cm.toFixed(1)} cm`;
    if (this.fis) {
      this.terms.textContent = this.fis.inputs
        .map((v, i) => {
          const active = degrees(this.fis!, i, f.inputs[i] ?? 0).filter((d) => d.degree > 0.005);
          return `${v.name}: ${active.map((d) => `${d.name} ${d.degree.toFixed(2)}`).join(", ") || "–"}`;
        })
        .join(" · ");
    }
    f.activation.forEach((a, i) => {
      this.actions[i].style.setProperty("--strength", String(a));
      this.actions[i].classList.toggle("chosen", ACTIONS[i] === f.action);
    });
    (f.rules ?? []).forEach((r, i) => {
      const rule = this.rules[i];
      if (!rule) return;
      rule.bar.style.setProperty("--strength", String(r));
      rule.row.classList.toggle("active", r > 0);
      rule.row.dataset.strength = r.toFixed(2);
    });
    this.drawSurface(s);
  }

  private drawSurface(s: CycleState) {
    const fis = this.fis;
    const f = s.fis;
    if (!fis || !f || !fis.surfaces.length) return;
    const candidates = fis.surfaces.filter((x) => x.output === this.output.value);
    const third = fis.inputs[2]?.name;
    const reading = f.inputs[2] ?? 0;
    const surface = candidates.reduce((best, x) =>
      third && Math.abs((x.held?.[third] ?? 0) - reading) < Math.abs((best.held?.[third] ?? 0) - reading) ? x : best,
    );
    const out = fis.outputs.find((o) => o.name === surface.output)!;
    const g = this.surface.getContext("2d");
    if (!g) return;
    const { width, height } = this.surface;
    const cw = width / surface.columns, ch = height / surface.rows;
    const values = surface.values.filter((v): v is number => v !== null);
    const range: [number, number] = [Math.min(...values), Math.max(...values)];
    for (let r = 0; r < surface.rows; ++r)
      for (let c = 0; c < surface.columns; ++c) {
        g.fillStyle = colour(surface.values[r * surface.columns + c], out.categorical === true, range);
        g.fillRect(c * cw, height - (r + 1) * ch, cw + 0.5, ch + 0.5);
      }
    // The current point: the first two inputs, clamped to the surface.
    const [x0, x1] = surface.x_range, [y0, y1] = surface.y_range;
    const px = ((Math.min(Math.max(f.inputs[0], x0), x1) - x0) / (x1 - x0)) * width;
    const py = height - ((Math.min(Math.max(f.inputs[1], y0), y1) - y0) / (y1 - y0)) * height;
    g.strokeStyle = "#000";
    g.lineWidth = 2;
    g.beginPath();
    g.arc(px, py, 5, 0, 2 * Math.PI);
    g.stroke();
    const held = third && surface.held ? `, ${third} = ${surface.held[third].toFixed(0)}` : "";
    // Built from nodes, not markup: the names come from the mission's FIS file.
    const line = document.createElement("span");
    line.textContent = `${surface.output} over ${surface.x} (→) × ${surface.y} (↑)${held}`;
    const key = document.createElement("span");
    key.className = "surface-key";
    if (out.categorical) {
      out.terms.forEach((t, i) => {
        const b = document.createElement("b");
        b.style.color = TERM_COLOURS[i % TERM_COLOURS.length];
        b.textContent = "■";
        key.append(b, ` ${t.name} `);
      });
    } else {
      key.textContent = `light ${range[0].toFixed(0)} → dark ${range[1].toFixed(0)}`;
    }
    this.surfaceNote.replaceChildren(line, document.createElement("br"), key);
  }
}
