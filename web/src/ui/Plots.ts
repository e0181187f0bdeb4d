// Plots of the compiled track (uPlot): cable lengths, speeds and tensions with their limits,
// rider G per axis against the envelope, and the running MSDV. The full-rate arrays stay in
// memory; each plot shows their min/max decimation to its pixel width (src/decimate.ts),
// recomputed for the visible range on every zoom. Cursors are synchronised; a click seeks the
// playhead, hovering previews the pose in the 3-D view, and the playhead moves on every plot.

import uPlot from "uplot";
import { decimateMinMax, visibleRange } from "../decimate";

export interface Limit { value: number; color: string; dash?: number[]; label: string }

export interface PlotSpec {
  id: string;
  title: string;
  unit: string;
  x: Float64Array;
  ys: ArrayLike<number>[];
  names: string[];
  colors: string[];
  limits: Limit[];
  includeLimits: boolean;
  note?: string; // limits not drawn because they are far outside the data
}


interface Panel { spec: PlotSpec; u: uPlot; head: HTMLDivElement; hovering: boolean }

export class PlotSet {
  private panels: Panel[] = [];
  private syncing = false;
  private duration = 1;
  onSeek: ((t: number) => void) | null = null;
  onHover: ((t: number | null) => void) | null = null;
  draws = 0; // redraws (for the benchmark)

  constructor(private root: HTMLElement) {}

  destroy(): void {
    for (const p of this.panels) p.u.destroy();
    this.panels = [];
    this.root.replaceChildren();
  }

  /** Build the plots (replacing earlier ones). */
  set(specs: PlotSpec[], duration: number): void {
    this.destroy();
    this.duration = duration;
    const width = Math.max(300, Math.floor((this.root.clientWidth - 10) / 2));
    for (const spec of specs) {
      const box = document.createElement("div");
      box.className = "plot";
      box.dataset.plot = spec.id;
      const h = document.createElement("h4");
      h.textContent = `${spec.title} [${spec.unit}]`;
      if (spec.note) { const s = document.createElement("span"); s.className = "muted"; s.style.fontWeight = "400"; s.textContent = ` · ${spec.note}`; h.appendChild(s); }
      box.appendChild(h);
      this.root.appendChild(box);
      const panel = { spec, head: document.createElement("div"), hovering: false } as Panel;
      const opts: uPlot.Options = {
        width, height: 170,
        cursor: {
          sync: { key: "vss", setSeries: false },
          drag: { x: true, y: false, setScale: true },
          bind: { dblclick: () => () => null },
          points: { size: 5 },
          y: false,
        },
        scales: { x: { time: false, auto: false, range: (_u, lo, hi) => [lo, hi] }, y: { auto: true, range: (_u, lo, hi) => this.yRange(spec, lo, hi) } },
        axes: [{ size: 30, values: (_u, vals) => vals.map((v) => `${+v.toFixed(2)}s`) }, { size: 52 }],
        legend: { live: true },
        series: [{ label: "t [s]", value: (_u, v) => (v === null || v === undefined ? "—" : v.toFixed(3)) },
          ...spec.names.map((n, j) => ({ label: n, stroke: spec.colors[j % spec.colors.length], width: 1, points: { show: false }, value: (_u: uPlot, v: number | null) => (v === null || v === undefined ? "—" : fmtVal(v)) }))],
        hooks: {
          setScale: [(u, key) => { if (key === "x") this.onScale(panel, u); }],
          draw: [(u) => this.drawLimits(u, spec)],
          setCursor: [(u) => { if (panel.hovering && u.cursor.left !== undefined && u.cursor.left >= 0) this.onHover?.(u.posToVal(u.cursor.left, "x")); }],
        },
      };
      const data = this.decimated(spec, 0, duration, width);
      panel.u = new uPlot(opts, data, box);
      panel.head.className = "playhead";
      panel.u.over.appendChild(panel.head);
      let downX = 0;
      panel.u.over.addEventListener("mousedown", (e) => { downX = e.clientX; });
      panel.u.over.addEventListener("mouseup", (e) => {
        if (Math.abs(e.clientX - downX) < 4) {
          const r = panel.u.over.getBoundingClientRect();
          this.onSeek?.(panel.u.posToVal(e.clientX - r.left, "x"));
        }
      });
      panel.u.over.addEventListener("dblclick", () => this.setRange(0, this.duration));
      panel.u.over.addEventListener("mouseenter", () => { panel.hovering = true; });
      panel.u.over.addEventListener("mouseleave", () => { panel.hovering = false; this.onHover?.(null); });
      this.panels.push(panel);
      panel.u.setScale("x", { min: 0, max: duration });
    }
  }

  resize(): void {
    const width = Math.max(300, Math.floor((this.root.clientWidth - 10) / 2));
    for (const p of this.panels) if (Math.abs(p.u.width - width) > 2) p.u.setSize({ width, height: 170 });
  }

  private yRange(spec: PlotSpec, lo: number, hi: number): uPlot.Range.MinMax {
    if (spec.includeLimits) for (const l of spec.limits) { lo = Math.min(lo, l.value); hi = Math.max(hi, l.value); }
    if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
    const pad = (hi - lo) * 0.06 || Math.abs(hi) * 0.1 || 1;
    return [lo - pad, hi + pad];
  }

  private decimated(spec: PlotSpec, x0: number, x1: number, width: number): uPlot.AlignedData {
    const [i0, i1] = visibleRange(spec.x, x0, x1);
    const d = decimateMinMax(spec.x, spec.ys, Math.max(50, width - 60), i0, i1);
    return [d.x, ...d.ys] as unknown as uPlot.AlignedData;
  }

  private onScale(panel: Panel, u: uPlot): void {
    if (this.syncing) return;
    const { min, max } = u.scales.x;
    if (min === undefined || max === undefined || min === null || max === null) return;
    this.syncing = true;
    try {
      for (const p of this.panels) {
        if (p !== panel && (p.u.scales.x.min !== min || p.u.scales.x.max !== max)) p.u.setScale("x", { min, max });
        p.u.setData(this.decimated(p.spec, min, max, p.u.width), false);
        this.draws++;
      }
    } finally {
      this.syncing = false;
    }
  }

  setRange(min: number, max: number): void {
    const p = this.panels[0];
    if (p) p.u.setScale("x", { min, max });
  }

  private drawLimits(u: uPlot, spec: PlotSpec): void {
    const ctx = u.ctx;
    const { min, max } = u.scales.y;
    if (min === undefined || max === undefined) return;
    ctx.save();
    ctx.lineWidth = 1 * devicePixelRatio;
    ctx.font = `${10 * devicePixelRatio}px system-ui, sans-serif`;
    for (const l of spec.limits) {
      if (l.value < min! || l.value > max!) continue;
      const y = u.valToPos(l.value, "y", true);
      ctx.strokeStyle = l.color;
      ctx.setLineDash((l.dash ?? [6, 4]).map((d) => d * devicePixelRatio));
      ctx.beginPath();
      ctx.moveTo(u.bbox.left, y);
      ctx.lineTo(u.bbox.left + u.bbox.width, y);
      ctx.stroke();
      ctx.fillStyle = l.color;
      ctx.textAlign = "right";
      ctx.fillText(l.label, u.bbox.left + u.bbox.width - 4 * devicePixelRatio, y - 3 * devicePixelRatio);
    }
    ctx.restore();
  }

  /** Move the playhead on every plot and (unless the pointer is on a plot) the cursor, so the legends read the values there. */
  setTime(t: number): void {
    this.movePlayheads(t);
    this.moveCursor(t);
  }

  movePlayheads(t: number): void {
    for (const p of this.panels) {
      const px = p.u.valToPos(t, "x");
      p.head.style.transform = `translateX(${px}px)`;
      p.head.style.display = px < 0 || px > p.u.over.clientWidth ? "none" : "";
    }
  }

  moveCursor(t: number): void {
    if (this.panels.some((q) => q.hovering)) return;
    for (const p of this.panels) p.u.setCursor({ left: p.u.valToPos(t, "x"), top: 10 }, false);
  }

  get count(): number { return this.panels.length; }

  /** Number of drawn series per plot, excluding x (for the tests). */
  seriesCounts(): Record<string, number> {
    return Object.fromEntries(this.panels.map((p) => [p.spec.id, p.u.series.length - 1]));
  }
}

function fmtVal(v: number): string {
  const a = Math.abs(v);
  return a >= 100 ? v.toFixed(1) : a >= 1 ? v.toFixed(3) : v.toFixed(4);
}
