// The FIS panel: its inputs, the strength of each of its rules, the four action activations
// and the chosen action and walk.
import type { CycleState } from "./api";

const ACTIONS = ["TurnAround", "TurnLeft", "TurnRight", "Forward"];

export class FisView {
  private bars: HTMLDivElement[] = [];
  private summary: HTMLParagraphElement;
  private actions: HTMLDivElement[] = [];

  constructor(private root: HTMLElement) {
    this.summary = document.createElement("p");
    root.append(this.summary);
    const acts = document.createElement("div");
    acts.className = "actions";
    for (const a of ACTIONS) {
      const d = document.createElement("div");
      d.className = "action";
      d.dataset.action = a;
      d.textContent = a;
      acts.append(d);
      this.actions.push(d);
    }
    root.append(acts);
  }

  update(s: CycleState) {
    const f = s.fis;
    if (!f) return;
    const [front, left, right] = f.inputs.map((v) => v.toFixed(0));
    this.summary.textContent = `front ${front} · left ${left} · right ${right} cm → ${f.action}, walk ${f.walk_cm.toFixed(1)} cm`;
    f.activation.forEach((a, i) => {
      this.actions[i].style.setProperty("--strength", String(a));
      this.actions[i].classList.toggle("chosen", ACTIONS[i] === f.action);
    });
    const rules = f.rules ?? [];
    if (this.bars.length !== rules.length) {
      this.bars.forEach((b) => b.remove());
      const grid = document.createElement("div");
      grid.className = "rules";
      this.bars = rules.map((_, i) => {
        const b = document.createElement("div");
        b.className = "rule";
        b.title = `rule ${i + 1}`;
        grid.append(b);
        return b;
      });
      this.root.append(grid);
    }
    rules.forEach((r, i) => this.bars[i].style.setProperty("--strength", String(r)));
  }
}
