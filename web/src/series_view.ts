// The three IR distances and the target's pixel count over the last cycles.
const KEEP = 300;
const COLOURS = { front: "#1f77b4", left: "#2ca02c", right: "#d62728", pixels: "#9467bd" };

export class SeriesView {
  private rows: { front: number; left: number; right: number; pixels: number }[] = [];
  constructor(private canvas: HTMLCanvasElement) {}

  push(v: Record<string, number> | undefined) {
    if (!v) return;
    this.rows.push({ front: v.front, left: v.left, right: v.right, pixels: v.target_pixels / 40 });
    if (this.rows.length > KEEP) this.rows.shift();
    this.draw();
  }

  clear() {
    this.rows = [];
    this.draw();
  }

  private draw() {
    const g = this.canvas.getContext("2d");
    if (!g) return;
    const { width, height } = this.canvas;
    g.clearRect(0, 0, width, height);
    g.strokeStyle = "#ddd";
    for (let cm = 0; cm <= 140; cm += 20) {
      const y = height - (cm / 140) * height;
      g.beginPath();
      g.moveTo(0, y);
      g.lineTo(width, y);
      g.stroke();
    }
    for (const key of ["front", "left", "right", "pixels"] as const) {
      g.strokeStyle = COLOURS[key];
      g.beginPath();
      this.rows.forEach((r, i) => {
        const x = (i / (KEEP - 1)) * width;
        const y = height - (Math.min(r[key], 140) / 140) * height;
        if (i === 0) g.moveTo(x, y);
        else g.lineTo(x, y);
      });
      g.stroke();
    }
  }
}
