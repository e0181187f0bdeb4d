// Live statics of a pose from the service (/v1/analysis/ik, /tensions, /feasibility): the
// gizmo's readout (cable lengths, the bounded tension distribution, the exact tension margin)
// and the per-keyframe feasibility dots of the table. Requests are throttled: one set in
// flight per probe, the newest pose waits, results are cached per (rig, pose, margin).

import type { Api } from "./api";
import { Emitter } from "./store";

export interface Statics {
  pose: number[];
  lengths: number[];
  tensions: number[];
  margin: number; // exact tension margin [N]
  required: number; // the ride's margin [N]
  feasible: boolean; // margin ≥ required and lengths in range
  lengthsInRange: boolean;
  ms: number;
}

const keyOf = (rig: string, pose: number[], margin: number) => `${rig}|${pose.map((v) => v.toFixed(5)).join(",")}|${margin}`;

export class Probe extends Emitter {
  result: Statics | null = null;
  error = "";
  pending = false;
  private want: { rig: string; pose: number[]; margin: number } | null = null;
  private busy = false;
  private cache = new Map<string, Statics>();

  constructor(private api: Api) { super(); }

  request(rig: string, pose: number[] | null, margin: number): void {
    if (!pose) { this.want = null; this.result = null; this.emit(); return; }
    const hit = this.cache.get(keyOf(rig, pose, margin));
    if (hit) { this.want = null; this.result = hit; this.pending = false; this.emit(); return; }
    this.want = { rig, pose: [...pose], margin };
    this.pending = true;
    this.emit();
    void this.pump();
  }

  private async pump(): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    try {
      while (this.want) {
        const w = this.want;
        this.want = null;
        const t0 = performance.now();
        try {
          const body = { rig: w.rig, pose: w.pose };
          const [ik, ten, fe] = await Promise.all([
            this.api.analysis<{ lengths_m: number[] }>("ik", body),
            this.api.analysis<{ tensions_N: number[] }>("tensions", { ...body, method: "qp" }),
            this.api.analysis<{ feasible: boolean; tension_margin_N: number; lengths_in_range: boolean }>("feasibility", { ...body, margin_N: w.margin }),
          ]);
          const s: Statics = {
            pose: w.pose, lengths: ik.data.lengths_m, tensions: ten.data.tensions_N, margin: fe.data.tension_margin_N,
            required: w.margin, feasible: fe.data.feasible && fe.data.tension_margin_N >= w.margin && fe.data.lengths_in_range !== false,
            lengthsInRange: fe.data.lengths_in_range !== false, ms: performance.now() - t0,
          };
          this.cache.set(keyOf(w.rig, w.pose, w.margin), s);
          if (this.cache.size > 2000) this.cache.clear();
          if (!this.want) { this.result = s; this.error = ""; }
        } catch (e) {
          this.error = (e as Error).message;
        }
      }
    } finally {
      this.busy = false;
      this.pending = false;
      this.emit();
    }
  }
}

/** Feasibility of every keyframe pose (table dots), a few requests at a time. */
export class FeasibilityMap extends Emitter {
  private map = new Map<string, { feasible: boolean; margin: number } | "pending">();
  private queue: { key: string; rig: string; pose: number[]; margin: number }[] = [];
  private active = 0;

  constructor(private api: Api, private concurrency = 3) { super(); }

  private timer: ReturnType<typeof setTimeout> | null = null;
  /** One re-render of the table for a burst of answers. */
  private soon(): void {
    if (this.timer) return;
    this.timer = setTimeout(() => { this.timer = null; this.emit(); }, this.queue.length || this.active ? 150 : 0);
  }

  get(rig: string, pose: number[], margin: number): { feasible: boolean; margin: number } | "pending" | undefined {
    const key = keyOf(rig, pose, margin);
    const v = this.map.get(key);
    if (v === undefined && pose.every(Number.isFinite)) {
      this.map.set(key, "pending");
      this.queue.push({ key, rig, pose: [...pose], margin });
      queueMicrotask(() => this.pump());
    }
    return v ?? "pending";
  }

  private pump(): void {
    while (this.active < this.concurrency && this.queue.length) {
      const j = this.queue.shift()!;
      this.active++;
      this.api.analysis<{ feasible: boolean; tension_margin_N: number; lengths_in_range: boolean }>("feasibility", { rig: j.rig, pose: j.pose, margin_N: j.margin })
        .then((r) => this.map.set(j.key, { feasible: r.data.feasible && r.data.tension_margin_N >= j.margin && r.data.lengths_in_range !== false, margin: r.data.tension_margin_N }))
        .catch(() => this.map.set(j.key, { feasible: false, margin: NaN }))
        .finally(() => { this.active--; this.soon(); this.pump(); });
    }
  }
}
