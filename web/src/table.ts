// The keyframe table's rows ↔ the ride's items. A row keeps every cell as the text the author
// typed (so "1." or "-" survive while typing); `itemFromRow` turns it back into a ride item,
// keeping the fields the table does not show (e.g. a label) from the original item, and
// reporting cells that are not numbers at the location the schema uses (`keyframes[i].pose`).

import type { FieldError } from "./schema";
import { isMotion, isSamples, motionDuration, type Item, type Keyframe, type SamplesMotion, type SineMotion } from "./ride";

export const POSE_COLS = ["x", "y", "z", "α", "β", "γ"] as const;

export interface PoseRow {
  kind: "pose";
  pose: string[]; // 6
  t: string; // "" = none
  hold: string; // "" = 0
  stop: boolean;
  interpolation: "spline" | "ptp";
  label: string;
}

export interface MotionRow {
  kind: "motion";
  duration: string;
  amplitude: string[];
  omega: string[];
  phase: string[];
  ramp: string;
  label: string;
}

/** A sampled motion: shown, not edited (its poses come from cueing or a file). */
export interface SamplesRow {
  kind: "samples";
  count: number;
  rate: string;
  duration: string;
  label: string;
}

export type Row = PoseRow | MotionRow | SamplesRow;

/** Numbers as the table shows them: as short as they round-trip exactly. */
export function fmt(v: number | null | undefined): string {
  if (v === null || v === undefined || Number.isNaN(v)) return "";
  return String(v);
}

/** Six cells (a list of another length shows its first six; the schema flags the length). */
const six = (v: unknown): string[] => Array.from({ length: 6 }, (_, k) => (Array.isArray(v) && typeof v[k] === "number" ? fmt(v[k]) : Array.isArray(v) && v[k] !== undefined ? String(v[k]) : ""));

export function rowFromItem(it: Item): Row {
  if (isSamples(it)) {
    return { kind: "samples", count: Array.isArray(it.poses) ? it.poses.length : 0, rate: fmt(it.rate_hz), duration: fmt(motionDuration(it)), label: it.label ?? "" };
  }
  if (isMotion(it)) {
    return {
      kind: "motion",
      duration: fmt(it.duration),
      amplitude: six(it.amplitude),
      omega: six(it.omega_rad_s),
      phase: six(it.phase_deg ?? [0, 0, 0, 0, 0, 0]),
      ramp: it.ramp === undefined ? "" : fmt(it.ramp),
      label: it.label ?? "",
    };
  }
  return {
    kind: "pose",
    pose: six(it.pose),
    t: it.t === undefined || it.t === null ? "" : fmt(it.t),
    hold: it.hold ? fmt(it.hold) : "",
    stop: !!it.stop,
    interpolation: it.interpolation ?? "spline",
    label: it.label ?? "",
  };
}

const num = (s: string): number | null => {
  const t = s.trim();
  if (t === "") return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : NaN;
};

/** The item a row stands for, or the cells that are not numbers. */
export function itemFromRow(row: Row, index: number, original?: Item): { item: Item; errors: FieldError[] } {
  const errors: FieldError[] = [];
  const loc = (f: string, sub?: number) => `keyframes[${index}].${f}${sub === undefined ? "" : `[${sub}]`}`;
  const need = (s: string, f: string, sub?: number): number => {
    const v = num(s);
    if (v === null) { errors.push({ loc: loc(f, sub), msg: "is required" }); return 0; }
    if (Number.isNaN(v)) { errors.push({ loc: loc(f, sub), msg: `"${s}" is not a number` }); return 0; }
    return v;
  };
  const opt = (s: string, f: string): number | undefined => {
    const v = num(s);
    if (v === null) return undefined;
    if (Number.isNaN(v)) { errors.push({ loc: loc(f), msg: `"${s}" is not a number` }); return undefined; }
    return v;
  };
  if (row.kind === "samples") {  // kept as it is
    return { item: (original && isSamples(original) ? original : { motion: "samples", rate_hz: Number(row.rate), poses: [] }) as SamplesMotion, errors };
  }
  if (row.kind === "motion") {
    const base = original && isMotion(original) && !isSamples(original) ? { ...original } : ({} as Partial<SineMotion>);
    const m: SineMotion = {
      ...base,
      motion: "sine",
      duration: need(row.duration, "duration"),
      amplitude: row.amplitude.map((s, i) => need(s, "amplitude", i)),
      omega_rad_s: row.omega.map((s, i) => need(s, "omega_rad_s", i)),
    };
    const phase = row.phase.map((s, i) => need(s, "phase_deg", i));
    if (phase.some((p) => p !== 0) || (base.phase_deg !== undefined)) m.phase_deg = phase; else delete m.phase_deg;
    const ramp = opt(row.ramp, "ramp");
    if (ramp === undefined) delete m.ramp; else m.ramp = ramp;
    if (row.label) m.label = row.label; else delete m.label;
    return { item: m, errors };
  }
  const base = original && !isMotion(original) ? { ...original } : ({} as Partial<Keyframe>);
  const k: Keyframe = { ...base, pose: row.pose.map((s, i) => need(s, "pose", i)) };
  const t = opt(row.t, "t");
  if (t === undefined) delete k.t; else k.t = t;
  const hold = opt(row.hold, "hold");
  if (hold === undefined || hold === 0) delete k.hold; else k.hold = hold;
  if (row.stop) k.stop = true; else delete k.stop;
  if (row.interpolation === "ptp") k.interpolation = "ptp"; else delete k.interpolation;
  if (row.label) k.label = row.label; else delete k.label;
  return { item: k, errors };
}

export function rowsFromItems(items: Item[]): Row[] {
  return items.map(rowFromItem);
}

export function itemsFromRows(rows: Row[], originals: Item[] = []): { items: Item[]; errors: FieldError[] } {
  const errors: FieldError[] = [];
  const items = rows.map((r, i) => {
    const o = itemFromRow(r, i, originals[i]);
    errors.push(...o.errors);
    return o.item;
  });
  return { items, errors };
}
