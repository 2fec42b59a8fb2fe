// The sensors and the FIS's output over time (uPlot): the three IR distances and the walk the
// FIS asks for in cm on the left axis, the target's pixel count on the right one, the mission's
// simulated time below. While a run log is replayed, a vertical line marks the scrubbed cycle.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import type { CycleState } from "./api";

const KEEP = 600; // cycles shown live
export const SERIES = [
  { key: "front", label: "front IR (cm)", colour: "#1f77b4", scale: "cm" },
  { key: "left", label: "left IR (cm)", colour: "#2ca02c", scale: "cm" },
  { key: "right", label: "right IR (cm)", colour: "#d62728", scale: "cm" },
  { key: "walk", label: "FIS walk (cm)", colour: "#8c564b", scale: "cm" },
  { key: "pixels", label: "target (px)", colour: "#9467bd", scale: "px" },
] as const;

function row(s: CycleState): number[] | null {
  const v = s.variables;
  if (!v) return null;
  return [s.time_s ?? v.time ?? 0, v.front, v.left, v.right, s.fis?.walk_cm ?? 0, v.target_pixels];
}

export class SeriesView {
  private columns: number[][] = [[], ...SERIES.map(() => [])];
  private plot: uPlot;
  private marker: number | null = null;

  constructor(root: HTMLElement) {
    const width = Math.max(320, root.clientWidth || 600);
    this.plot = new uPlot(
      {
        width,
        height: 220,
        scales: { x: { time: false }, cm: { range: [0, 150] }, px: { auto: true } },
        axes: [
          { label: "mission time (s)", stroke: "#555" },
          { scale: "cm", label: "distance (cm)", stroke: "#555" },
          { scale: "px", label: "target pixels", side: 1, stroke: "#9467bd", grid: { show: false } },
        ],
        series: [
          { label: "t (s)", value: (_u, v) => (v == null ? "–" : v.toFixed(1)) },
          ...SERIES.map((s) => ({ label: s.label, stroke: s.colour, scale: s.scale, width: 1.5 })),
        ],
        legend: { live: true },
        hooks: { draw: [(u: uPlot) => this.drawMarker(u)] },
      },
      this.columns as uPlot.AlignedData,
      root,
    );
    new ResizeObserver(() => this.plot.setSize({ width: Math.max(320, root.clientWidth), height: 220 })).observe(root);
  }

  // A live cycle's row, drawn by the next `draw`.
  append(s: CycleState) {
    const r = row(s);
    if (!r) return;
    r.forEach((v, i) => this.columns[i].push(v));
    if (this.columns[0].length > KEEP) this.columns.forEach((c) => c.shift());
  }

  draw() {
    this.plot.setData(this.columns as uPlot.AlignedData);
  }

  // A whole run log at once (replay), the line at `time`.
  setAll(states: CycleState[]) {
    this.columns = [[], ...SERIES.map(() => [])];
    for (const s of states) row(s)?.forEach((v, i) => this.columns[i].push(v));
    this.plot.setData(this.columns as uPlot.AlignedData);
  }

  mark(time: number | null) {
    this.marker = time;
    this.plot.redraw(false);
  }

  clear() {
    this.marker = null;
    this.setAll([]);
  }

  private drawMarker(u: uPlot) {
    if (this.marker === null) return;
    const x = u.valToPos(this.marker, "x", true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = "#e6550d";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x, u.bbox.top);
    ctx.lineTo(x, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  }
}
