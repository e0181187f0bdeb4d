// The ride document (`format: vss-ride/1`, README "Ride files") and what the editor derives from
// it: the compact form it shows and saves, the stops that cut it into segments, keyframe times
// (estimated before a compile, planned after one) and the fixes it offers for infeasible rides.

import type { JsonSchema } from "./schema";

export interface Keyframe {
  pose: number[];
  t?: number | null;
  hold?: number;
  stop?: boolean;
  interpolation?: "spline" | "ptp";
  label?: string | null;
}

export interface SineMotion {
  motion: "sine";
  duration: number;
  amplitude: number[];
  omega_rad_s: number[];
  phase_deg?: number[];
  ramp?: number;
  label?: string | null;
}

/** A sampled pose track about the pose where it starts (`motion: samples`, e.g. a motion cue):
 * shown and kept as it is; the editor does not edit its samples. */
export interface SamplesMotion {
  motion: "samples";
  rate_hz: number;
  poses: number[][];
  label?: string | null;
}

export type Item = Keyframe | SineMotion | SamplesMotion;

export interface RideDoc {
  format?: string;
  name: string;
  description?: string;
  rig?: string;
  output_rate_hz?: number;
  limits?: Record<string, number | null>;
  safety?: Record<string, unknown>;
  planning?: Record<string, unknown>;
  transitions?: { from_home?: boolean; to_home?: boolean };
  keyframes: Item[];
  [k: string]: unknown;
}

export const isMotion = (it: Item): it is SineMotion | SamplesMotion => (it as SineMotion).motion !== undefined;
export const isSamples = (it: Item): it is SamplesMotion => (it as SamplesMotion).motion === "samples";
/** How long a canned motion lasts [s]: a sine its `duration`, samples (n − 1) / rate_hz. */
export const motionDuration = (it: SineMotion | SamplesMotion): number =>
  it.motion === "samples" ? (Array.isArray(it.poses) && it.rate_hz > 0 ? (it.poses.length - 1) / it.rate_hz : 0) : it.duration;

/** Fields the service adds to a stored ride (not part of the document). */
export const IDENTITY_FIELDS = ["id", "revision", "created", "updated"];

export function stripIdentity(doc: Record<string, unknown>): RideDoc {
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(doc)) if (!IDENTITY_FIELDS.includes(k)) out[k] = v;
  return out as RideDoc;
}

/** Top-level fields kept even at their defaults: what every sample ride states. */
const KEEP = ["format", "rig", "output_rate_hz"];

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };

function deref(schema: JsonSchema | undefined, root: JsonSchema | undefined): JsonSchema | undefined {
  if (!schema || !root || typeof schema.$ref !== "string") return schema;
  const name = schema.$ref.replace(/^#\/\$defs\//, "");
  return root.$defs?.[name];
}

function sameJson(a: unknown, b: unknown): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/**
 * The document without what the service would fill in anyway: nulls, values equal to the
 * schema's defaults, and objects left empty by that. Semantically the same ride (the service
 * applies the same defaults); it is what the table, the source view and the drafts show.
 */
export function compact(doc: RideDoc, schema?: JsonSchema): RideDoc {
  const walk = (v: unknown, s: JsonSchema | undefined, top = false): unknown => {
    s = deref(s, schema);
    if (Array.isArray(v)) {
      const itemSchema = s?.items as JsonSchema | undefined;
      return v.map((x) => walk(x, pickBranch(x, itemSchema)));
    }
    if (v && typeof v === "object") {
      const out: Record<string, unknown> = {};
      for (const [k, x] of Object.entries(v as Record<string, unknown>)) {
        if (x === null || x === undefined) continue;
        const ps = deref(s?.properties?.[k], schema);
        if (ps && "default" in ps && sameJson(ps.default, x) && !(top && KEEP.includes(k))) continue;
        const w = walk(x, ps);
        if (w && typeof w === "object" && !Array.isArray(w) && Object.keys(w).length === 0 && ps && !(s?.required ?? []).includes(k)) continue;
        out[k] = w;
      }
      return out;
    }
    return v;
  };
  const pickBranch = (x: unknown, s: JsonSchema | undefined): JsonSchema | undefined => {
    const branches = s?.oneOf ?? s?.anyOf;
    if (!branches) return s;
    const isObj = x && typeof x === "object" && !Array.isArray(x);
    // a branch may itself be a union (the canned motions, by their `motion` tag): its members count
    const flat = (bs: JsonSchema[]): JsonSchema[] => bs.flatMap((b) => {
      const d = deref(b, schema);
      return !d ? [] : d.oneOf || d.anyOf ? flat((d.oneOf ?? d.anyOf) as JsonSchema[]) : [d];
    });
    for (const d of flat(branches as JsonSchema[])) {
      if (isObj && d.properties && Object.keys(x as object).every((k) => k in d.properties!) &&
          (d.required ?? []).every((k) => k in (x as object))) return d;
    }
    return deref(branches[0], schema);
  };
  return walk(stripNulls(doc), schema, true) as RideDoc;
}

function stripNulls(v: unknown): unknown {
  if (Array.isArray(v)) return v.map(stripNulls);
  if (v && typeof v === "object") {
    const out: Record<string, unknown> = {};
    for (const [k, x] of Object.entries(v as Record<string, unknown>)) if (x !== null && x !== undefined) out[k] = stripNulls(x);
    return out;
  }
  return v;
}

/**
 * What the editor needs of a document's shape before it can show it (the schema checks the
 * rest, inline): a list of keyframes, each a pose keyframe with a `pose` list or a motion with
 * its lists. A message naming the first problem, or null.
 */
export function shapeError(doc: unknown): string | null {
  if (!doc || typeof doc !== "object" || Array.isArray(doc)) return "a ride is a mapping (format, name, keyframes, …)";
  const k = (doc as RideDoc).keyframes;
  if (!Array.isArray(k) || k.length === 0) return "keyframes: a non-empty list is required";
  for (let i = 0; i < k.length; i++) {
    const it = k[i] as unknown as Record<string, unknown>;
    if (!it || typeof it !== "object" || Array.isArray(it)) return `keyframes[${i}]: a mapping is required`;
    if (it.motion === "samples") {
      if (!Array.isArray(it.poses) || it.poses.some((p) => !Array.isArray(p))) return `keyframes[${i}].poses: a list of [x, y, z, alpha, beta, gamma] offsets is required`;
      if (typeof it.rate_hz !== "number") return `keyframes[${i}].rate_hz: a number [Hz] is required`;
    } else if ("motion" in it) {
      for (const f of ["amplitude", "omega_rad_s"]) if (!Array.isArray(it[f])) return `keyframes[${i}].${f}: a list of 6 numbers is required`;
      if (it.phase_deg !== undefined && !Array.isArray(it.phase_deg)) return `keyframes[${i}].phase_deg: a list of 6 numbers is required`;
    } else if (!Array.isArray(it.pose)) return `keyframes[${i}].pose: a list [x, y, z, alpha, beta, gamma] is required`;
  }
  return null;
}

/** Canonical JSON (sorted keys): equality of documents, drafts, dirty state. */
export function canonical(v: unknown): string {
  const sort = (x: unknown): Json => {
    if (Array.isArray(x)) return x.map(sort);
    if (x && typeof x === "object") {
      const o: { [k: string]: Json } = {};
      for (const k of Object.keys(x as object).sort()) {
        const val = (x as Record<string, unknown>)[k];
        if (val !== undefined) o[k] = sort(val);
      }
      return o;
    }
    return x as Json;
  };
  return JSON.stringify(sort(v));
}

export function clone<T>(v: T): T {
  return structuredClone(v);
}

// ------------------------------------------------------------------ error locations

/** `keyframes[3].pose` → {index: 3, field: "pose"}; `keyframes[2].pose[4]` → field "pose", sub 4. */
export function parseLoc(loc: string | undefined | null): { index: number | null; field: string | null; sub: number | null; path: string } {
  const s = String(loc ?? "");
  const m = /^keyframes\[(\d+)\](?:\.([A-Za-z_]+)(?:\[(\d+)\])?)?/.exec(s);
  if (m) return { index: Number(m[1]), field: m[2] ?? null, sub: m[3] !== undefined ? Number(m[3]) : null, path: s };
  return { index: null, field: s.split(/[.[]/)[0] || null, sub: null, path: s };
}

// ------------------------------------------------------------------ segments

/** A keyframe where the platform comes to rest (the planner's `_is_stop`). */
export function isStop(items: Item[], i: number): boolean {
  const it = items[i];
  if (isMotion(it)) return true;
  const last = i === items.length - 1;
  const nxt = last ? null : items[i + 1];
  const nxtRest = !!nxt && (isMotion(nxt) || nxt.interpolation === "ptp");
  return i === 0 || last || (it.hold ?? 0) > 0 || !!it.stop || nxtRest || it.interpolation === "ptp";
}

/** The stop before item i: where the run (segment) that ends at i starts. */
export function prevStop(items: Item[], i: number): number {
  let j = i - 1;
  while (j > 0 && !isStop(items, j)) j--;
  return Math.max(0, j);
}

export interface SegmentReport {
  segment: number;
  kind: string; // move | ptp | hold | motion
  keyframes: number[];
  start_s: number;
  duration_s: number;
  timing: string; // authored | jerk-limited | authored, stretched
  optimal_duration_s?: number | null;
  ratio_to_optimal?: number | null;
  stretch_factor?: number | null;
}

export type SegmentClass = "authored" | "planned" | "ptp" | "hold" | "motion";

export function classifySegment(s: SegmentReport): SegmentClass {
  if (s.kind === "hold") return "hold";
  if (s.kind === "motion") return "motion";
  if (s.kind === "ptp") return "ptp";
  return s.timing.startsWith("authored") ? "authored" : "planned";
}

export interface TimelineItem {
  index: number;
  time: number; // arrival at the keyframe (start of a motion)
  end: number; // end of its hold (or of the motion)
  estimated: boolean; // no compile yet: a guess
  timed: boolean; // the author gave `t`
}

export interface TimelineSegment { start: number; end: number; cls: SegmentClass; keyframes: number[]; segment: number | null }

/** A rough move duration for the timeline before any compile [s]. */
function guessMove(a: number[], b: number[]): number {
  const d = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  const ang = Math.max(Math.abs(b[3] - a[3]), Math.abs(b[4] - a[4]), Math.abs(b[5] - a[5]));
  return Math.max(0.8, d / 0.4 + ang / 25 + 0.5);
}

/** Keyframe times before a compile: authored `t` where given, otherwise a guess. */
export function estimateTimeline(doc: RideDoc, homePose?: number[]): { items: TimelineItem[]; segments: TimelineSegment[]; duration: number } {
  const items = doc.keyframes;
  const out: TimelineItem[] = [];
  const segs: TimelineSegment[] = [];
  let t = 0;
  let pose = poseAt(items, 0);
  if (doc.transitions?.from_home && homePose) {
    const d = guessMove(homePose, pose);
    segs.push({ start: 0, end: d, cls: "ptp", keyframes: [0], segment: null });
    t = d;
  }
  let rs = 0; // the stop that opens the current run
  let rsTime = t;
  for (let i = 0; i < items.length; i++) {
    const it = items[i];
    if (isMotion(it)) {
      const d = motionDuration(it);
      out.push({ index: i, time: t, end: t + d, estimated: false, timed: false });
      segs.push({ start: t, end: t + d, cls: "motion", keyframes: [i], segment: null });
      t += d;
      rs = i; rsTime = t;
      continue;
    }
    const timed = it.t !== undefined && it.t !== null;
    if (i > 0) {
      const prev = t;
      t = timed ? (it.t as number) : t + guessMove(pose, it.pose);
      pose = it.pose;
      if (it.interpolation === "ptp") {
        segs.push({ start: prev, end: t, cls: "ptp", keyframes: [i - 1, i], segment: null });
      } else if (isStop(items, i)) {
        const run = range(rs, i);
        const authored = run.slice(1).every((j) => { const x = items[j]; return !isMotion(x) && x.t !== undefined && x.t !== null; });
        segs.push({ start: rsTime, end: t, cls: authored ? "authored" : "planned", keyframes: run, segment: null });
      }
    }
    out.push({ index: i, time: t, end: t + (it.hold ?? 0), estimated: !timed && i > 0, timed });
    if ((it.hold ?? 0) > 0) {
      segs.push({ start: t, end: t + it.hold!, cls: "hold", keyframes: [i], segment: null });
      t += it.hold!;
    }
    if (isStop(items, i)) { rs = i; rsTime = t; }
  }
  if (doc.transitions?.to_home && homePose) {
    const d = guessMove(pose, homePose);
    segs.push({ start: t, end: t + d, cls: "ptp", keyframes: [items.length - 1], segment: null });
    t += d;
  }
  // a guess never passes a later authored time: squeeze guessed keyframes in before it
  let bound = Infinity;
  for (let j = out.length - 1; j >= 0; j--) {
    const it = out[j];
    if (it.timed) { bound = Math.min(bound, it.time); continue; }
    if (it.estimated && it.end > bound) {
      const span = it.end - it.time;
      it.end = Math.max(0, bound - 0.05);
      it.time = Math.max(0, it.end - span);
    }
    bound = Math.min(bound, it.time);
  }
  return { items: out, segments: segs.map((s) => ({ ...s, end: Math.max(s.start, s.end) })), duration: Math.max(t, 1) };
}

function range(a: number, b: number): number[] {
  const r: number[] = [];
  for (let i = a; i <= b; i++) r.push(i);
  return r;
}

/**
 * Keyframe times of a compiled ride from the job's per-segment summary. Keyframes inside a
 * planned run (neither end of a segment) get `inner(index, start, end)`, e.g. the time the
 * track passes closest to them, or else a chord-proportional guess.
 */
export function plannedTimeline(doc: RideDoc, segments: SegmentReport[], inner?: (index: number, start: number, end: number) => number | null): { items: TimelineItem[]; segments: TimelineSegment[]; duration: number } {
  const n = doc.keyframes.length;
  const arrive = new Array<number | null>(n).fill(null);
  const leave = new Array<number | null>(n).fill(null);
  const set = (i: number, t: number) => { if (i >= 0 && i < n && (arrive[i] === null || t < arrive[i]!)) arrive[i] = t; };
  const segs: TimelineSegment[] = [];
  let duration = 0;
  segments.forEach((s, j) => {
    const end = s.start_s + s.duration_s;
    duration = Math.max(duration, end);
    const cls = classifySegment(s);
    segs.push({ start: s.start_s, end, cls, keyframes: s.keyframes, segment: s.segment });
    const k = s.keyframes;
    if (s.kind === "hold") { set(k[0], s.start_s); leave[k[0]] = end; return; }
    if (s.kind === "motion") { set(k[0], s.start_s); leave[k[0]] = end; return; }
    if (k.length === 1) { // a transition from home (first) or to home (last)
      if (j === 0) set(k[0], end); else set(k[0], s.start_s);
      return;
    }
    set(k[0], s.start_s);
    set(k[k.length - 1], end);
    const innerIdx = k.slice(1, -1);
    if (innerIdx.length) {
      const fallback = chordTimes(doc, k, s.start_s, end);
      innerIdx.forEach((i, m) => {
        const t = inner?.(i, s.start_s, end);
        set(i, t ?? fallback[m + 1]);
      });
    }
  });
  const items: TimelineItem[] = [];
  for (let i = 0; i < n; i++) {
    const it = doc.keyframes[i];
    const t = arrive[i] ?? 0;
    const timed = !isMotion(it) && it.t !== undefined && it.t !== null;
    items.push({ index: i, time: t, end: leave[i] ?? t, estimated: false, timed });
  }
  return { items, segments: segs, duration: Math.max(duration, 1e-3) };
}

function chordTimes(doc: RideDoc, k: number[], t0: number, t1: number): number[] {
  const poses = k.map((i) => (doc.keyframes[i] as Keyframe).pose ?? [0, 0, 0, 0, 0, 0]);
  const d = [0];
  for (let m = 1; m < poses.length; m++) {
    const a = poses[m - 1], b = poses[m];
    d.push(d[m - 1] + Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) + 0.5 * (Math.PI / 180) * Math.hypot(b[3] - a[3], b[4] - a[4], b[5] - a[5]));
  }
  const total = d[d.length - 1] || 1;
  return d.map((x) => t0 + ((t1 - t0) * x) / total);
}

// ------------------------------------------------------------------ fixes for infeasible rides

export interface InfeasibleReport {
  kind?: string;
  segment?: number;
  keyframe?: number;
  constraint?: string;
  cable?: number | null;
  value?: number | null;
  limit?: number | null;
  time_s?: number | null;
  requested_duration_s?: number | null;
  min_feasible_duration_s?: number | null;
  violations?: { constraint: string; cable?: number | null; value: number; limit: number; time_s: number }[];
}

export interface Fix { label: string; title: string; apply: (doc: RideDoc) => RideDoc }

const ceilTo = (x: number, step: number) => Math.ceil(x / step - 1e-9) * step;
const round6 = (x: number) => Math.round(x * 1e6) / 1e6;

/** Shift every authored `t` after item `after` by `delta` seconds (later segments keep their durations). */
function shiftLater(doc: RideDoc, after: number, delta: number): void {
  for (let i = after + 1; i < doc.keyframes.length; i++) {
    const it = doc.keyframes[i];
    if (!isMotion(it) && it.t !== undefined && it.t !== null) it.t = round6(it.t + delta);
  }
}

/** The one-click fixes that apply to an infeasibility report ("use the minimum", "stretch"). */
export function fixesFor(doc: RideDoc, report: InfeasibleReport | null | undefined): Fix[] {
  if (!report || report.keyframe === undefined || report.keyframe === null) return [];
  const fixes: Fix[] = [];
  const k = report.keyframe;
  const item = doc.keyframes[k];
  if (!item) return fixes;
  const min = report.min_feasible_duration_s ?? null;
  const req = report.requested_duration_s ?? null;
  if (report.kind === "authored timing infeasible" && min && req && min > req) {
    const f = ceilTo((min * 1.005) / req, 0.001);
    if (isSamples(item)) {
      /* authored samples: cueing makes them feasible; nothing to offer here */
    } else if (isMotion(item)) {
      fixes.push({
        label: `Use the minimum (${(req * f).toFixed(2)} s)`,
        title: `play the motion ${f.toFixed(3)}× slower: duration and ramp ×${f.toFixed(3)}, frequencies ÷${f.toFixed(3)}`,
        apply: (d0) => {
          const d = clone(d0);
          const m = d.keyframes[k] as SineMotion;
          m.duration = round6(m.duration * f);
          m.ramp = round6((m.ramp ?? 1) * f);
          m.omega_rad_s = m.omega_rad_s.map((w) => round6(w / f));
          shiftLater(d, k, m.duration - (d0.keyframes[k] as SineMotion).duration);
          return d;
        },
      });
    } else if (item.t !== undefined && item.t !== null) {
      // The report's minimum is the jerk-limited time-optimal timing of the same path: a timing
      // the authored spline cannot reach by its t values (measured: t at the minimum still broke
      // the jerk limit). Dropping the segment's times makes it planned, which is that timing.
      const delta = ceilTo(Math.max(0, min - req), 0.01);
      fixes.push({
        label: `Use the minimum (≈${min.toFixed(2)} s)`,
        title: `plan segment ${report.segment} (jerk-limited, time-optimal: about ${min.toFixed(3)} s instead of the authored ${req.toFixed(3)} s): its keyframes lose their t; later times shift by ${delta.toFixed(2)} s`,
        apply: (d0) => {
          const d = clone(d0);
          const first = prevStop(d.keyframes, k);
          for (let i = first + 1; i <= k; i++) {
            const it = d.keyframes[i];
            if (!isMotion(it)) delete it.t;
          }
          shiftLater(d, k, delta);
          return d;
        },
      });
    }
    if (!(doc.planning?.stretch_infeasible)) {
      fixes.push({
        label: "Stretch",
        title: "planning.stretch_infeasible: true — play segments that break a limit uniformly slower (by the smallest factor that meets every limit)",
        apply: (d0) => {
          const d = clone(d0);
          d.planning = { ...(d.planning ?? {}), stretch_infeasible: true };
          return d;
        },
      });
    }
  } else if (report.kind === "ptp infeasible" && min && !isMotion(item) && item.t !== undefined && item.t !== null && req) {
    const delta = ceilTo(min * 1.005, 0.01) - req;
    fixes.push({
      label: `Use the minimum (${(req + delta).toFixed(2)} s)`,
      title: `the PTP move into keyframes[${k}] lasts at least ${min.toFixed(3)} s: t ${item.t} → ${round6(item.t + delta)} s; later times shift by the difference`,
      apply: (d0) => {
        const d = clone(d0);
        (d.keyframes[k] as Keyframe).t = round6(item.t! + delta);
        shiftLater(d, k, delta);
        return d;
      },
    });
  } else if (report.kind === "requested time too short" && !isMotion(item) && item.t !== undefined && item.t !== null && report.limit) {
    const t = ceilTo(report.limit, 0.01);
    fixes.push({
      label: `Use the earliest time (${t.toFixed(2)} s)`,
      title: `the platform arrives at ${report.limit.toFixed(3)} s at the earliest: t ${item.t} → ${t} s; later times shift by the difference`,
      apply: (d0) => {
        const d = clone(d0);
        (d.keyframes[k] as Keyframe).t = t;
        shiftLater(d, k, t - item.t!);
        return d;
      },
    });
  }
  return fixes;
}

// ------------------------------------------------------------------ templates

export const BLANK_RIDE: RideDoc = {
  format: "vss-ride/1",
  name: "untitled",
  rig: "williams2007",
  output_rate_hz: 1000,
  keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] }, { pose: [0.2, 0, 1.6, 0, 5, 0], hold: 1 }],
};

export interface CannedMotion { name: string; motion: SineMotion }

/** Canned motions the table can insert (sines about the pose where they start). */
export const CANNED: CannedMotion[] = [
  { name: "Heave (z sine)", motion: { motion: "sine", duration: 8, amplitude: [0, 0, 0.2, 0, 0, 0], omega_rad_s: [0, 0, 2, 0, 0, 0], ramp: 1 } },
  { name: "Roll (γ sine)", motion: { motion: "sine", duration: 8, amplitude: [0, 0, 0, 0, 0, 8], omega_rad_s: [0, 0, 0, 0, 0, 2], ramp: 1 } },
  { name: "Pitch (β sine)", motion: { motion: "sine", duration: 8, amplitude: [0, 0, 0, 0, 8, 0], omega_rad_s: [0, 0, 0, 0, 2, 0], ramp: 1 } },
  { name: "Yaw (α sine)", motion: { motion: "sine", duration: 8, amplitude: [0, 0, 0, 10, 0, 0], omega_rad_s: [0, 0, 0, 1.5, 0, 0], ramp: 1 } },
  { name: "Surge (x sine)", motion: { motion: "sine", duration: 8, amplitude: [0.15, 0, 0, 0, 0, 0], omega_rad_s: [1.5, 0, 0, 0, 0, 0], ramp: 1 } },
  { name: "Paper §5.3 (z + α)", motion: { motion: "sine", duration: 10, amplitude: [0, 0, 1, 30, 0, 0], omega_rad_s: [0, 0, 1, 2, 0, 0], ramp: 1 } },
];

/** The pose where item i is (a motion: the pose where it starts, i.e. the previous keyframe's). */
export function poseAt(items: Item[], i: number): number[] {
  for (let j = Math.min(i, items.length - 1); j >= 0; j--) {
    const it = items[j];
    if (!isMotion(it)) return it.pose;
  }
  return [0, 0, 1.5, 0, 0, 0];
}
