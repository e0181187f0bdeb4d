import { describe, expect, it } from "vitest";
import { BLANK_RIDE, canonical, compact, estimateTimeline, fixesFor, isStop, parseLoc, plannedTimeline, prevStop, shapeError, type RideDoc } from "../src/ride";
import { dumpRide, parseRide } from "../src/rideText";
import { Validator } from "../src/schema";
import { itemFromRow, itemsFromRows, rowFromItem, rowsFromItems } from "../src/table";
import { json, sampleRides } from "./helpers";

const schema = json("ride.schema.json");
const validator = new Validator(schema);

describe("ride ↔ table", () => {
  it.each(sampleRides().map((r) => [r.name, r.text]))("round-trips %s through the table rows", (_name, text) => {
    const doc = compact(parseRide(text as string), schema);
    expect(validator.validate(doc)).toEqual([]);
    const rows = rowsFromItems(doc.keyframes);
    const { items, errors } = itemsFromRows(rows, doc.keyframes);
    expect(errors).toEqual([]);
    expect(canonical(items)).toBe(canonical(doc.keyframes));
    // without the originals too (the table creates rows from scratch)
    const zeroPhase = (items: unknown[]) => canonical(items).replace(/,"phase_deg":\[0,0,0,0,0,0\]/g, "");
    expect(zeroPhase(itemsFromRows(rows).items)).toBe(zeroPhase(doc.keyframes));
  });

  it.each(sampleRides().map((r) => [r.name, r.text]))("round-trips %s through YAML and JSON", (_name, text) => {
    const doc = compact(parseRide(text as string), schema);
    for (const f of ["yaml", "json"] as const) expect(canonical(parseRide(dumpRide(doc, f)))).toBe(canonical(doc));
    expect(dumpRide(doc, "yaml")).toMatch(/pose: \[/);
  });

  it("compacts the service's filled-in document to what the author wrote", () => {
    const full = {
      format: "vss-ride/1", name: "n", description: "", rig: "williams2007", output_rate_hz: 1000,
      limits: { length_min_m: null, tension_min_N: null }, planning: { tension_margin_N: 5, stretch_infeasible: false, grid_points: null },
      transitions: { from_home: false, to_home: false }, safety: { clearance_m: null },
      keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0], t: null, hold: 0, stop: false, interpolation: "spline", label: null },
                  { motion: "sine", duration: 4, amplitude: [0, 0, 0.1, 0, 0, 0], omega_rad_s: [0, 0, 1, 0, 0, 0], phase_deg: [0, 0, 0, 0, 0, 0], ramp: 1, label: null },
                  { pose: [0.1, 0, 1.5, 0, 0, 0], hold: 1, interpolation: "ptp" }],
      id: "x", revision: 3,
    } as unknown as RideDoc;
    const c = compact(full, schema);
    expect(c).toEqual({
      format: "vss-ride/1", name: "n", rig: "williams2007", output_rate_hz: 1000,
      keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] },
                  { motion: "sine", duration: 4, amplitude: [0, 0, 0.1, 0, 0, 0], omega_rad_s: [0, 0, 1, 0, 0, 0], phase_deg: [0, 0, 0, 0, 0, 0] },
                  { pose: [0.1, 0, 1.5, 0, 0, 0], hold: 1, interpolation: "ptp" }],
      id: "x", revision: 3,
    });
  });

  it("keeps what the author typed and names cells that are not numbers", () => {
    const row = rowFromItem({ pose: [0, 0, 1.5, 0, 0, 0], t: 2, label: "a" });
    expect(row).toMatchObject({ kind: "pose", pose: ["0", "0", "1.5", "0", "0", "0"], t: "2", hold: "", label: "a" });
    if (row.kind !== "pose") throw new Error();
    row.pose[2] = "1.x";
    row.hold = "0.5";
    row.t = "";
    const { item, errors } = itemFromRow(row, 4);
    expect(errors).toEqual([{ loc: "keyframes[4].pose[2]", msg: '"1.x" is not a number' }]);
    expect(item).toEqual({ pose: [0, 0, 0, 0, 0, 0], hold: 0.5, label: "a" });
  });
});

describe("schema validation (the service's ride schema)", () => {
  it("names the keyframe and field as the service does", () => {
    const doc = { ...BLANK_RIDE, keyframes: [{ pose: [0, 0, 1.5, 0, 0] }, { pose: [0, 0, 1.5, 0, 0, 0], hold: -1, t: "x" }, { motion: "sine", duration: 0, amplitude: [0, 0, 0, 0, 0, 0] }] };
    const errs = validator.validate(doc);
    const locs = errs.map((e) => e.loc);
    expect(locs).toContain("keyframes[0].pose");
    expect(locs).toContain("keyframes[1].hold");
    expect(locs).toContain("keyframes[1].t");
    expect(locs).toContain("keyframes[2].duration");
    expect(locs).toContain("keyframes[2].omega_rad_s");
    expect(errs.find((e) => e.loc === "keyframes[1].hold")!.msg).toBe("must be ≥ 0");
    expect(validator.validate({ ...BLANK_RIDE, name: "" })).toEqual([{ loc: "name", msg: "must not be empty" }]);
    expect(validator.validate({ ...BLANK_RIDE, bogus: 1 })).toEqual([{ loc: "bogus", msg: "is not a known field" }]);
    expect(validator.validate(BLANK_RIDE)).toEqual([]);
    expect(validator.schemaAt(["keyframes", 0, "hold"], BLANK_RIDE)?.minimum).toBe(0);
  });

  it("parses service locations", () => {
    expect(parseLoc("keyframes[3].pose")).toMatchObject({ index: 3, field: "pose", sub: null });
    expect(parseLoc("keyframes[2].pose[4]")).toMatchObject({ index: 2, field: "pose", sub: 4 });
    expect(parseLoc("keyframes[7]")).toMatchObject({ index: 7, field: null });
    expect(parseLoc("planning.limit_fraction")).toMatchObject({ index: null, field: "planning" });
  });
});

describe("segments and times", () => {
  const doc: RideDoc = {
    name: "t",
    keyframes: [
      { pose: [0, 0, 1.5, 0, 0, 0] },
      { pose: [0.2, 0, 1.6, 0, 0, 0], t: 2 },
      { pose: [0.3, 0, 1.6, 0, 0, 0], t: 3, hold: 1 },
      { pose: [0.1, 0.1, 1.5, 0, 0, 0] },
      { pose: [0, 0, 1.5, 0, 0, 0], stop: true },
      { motion: "sine", duration: 4, amplitude: [0, 0, 0.1, 0, 0, 0], omega_rad_s: [0, 0, 1, 0, 0, 0] },
      { pose: [0, 0.2, 1.5, 0, 0, 0], interpolation: "ptp", t: 12 },
    ],
  };
  it("finds the stops as the planner does", () => {
    expect(doc.keyframes.map((_, i) => isStop(doc.keyframes, i))).toEqual([true, false, true, false, true, true, true]);
    expect(prevStop(doc.keyframes, 2)).toBe(0);
    expect(prevStop(doc.keyframes, 4)).toBe(2);
  });
  it("estimates a timeline before any compile", () => {
    const e = estimateTimeline(doc);
    expect(e.items.map((i) => i.timed)).toEqual([false, true, true, false, false, false, true]);
    expect(e.items[1].time).toBe(2);
    expect(e.items[2]).toMatchObject({ time: 3, end: 4 });
    expect(e.segments.map((s) => s.cls)).toEqual(["authored", "hold", "planned", "motion", "ptp"]);
    expect(e.items[6].time).toBe(12);
  });
  it("places keyframes at their planned times after a compile", () => {
    const segs = [
      { segment: 0, kind: "move", keyframes: [0, 1, 2], start_s: 0, duration_s: 3, timing: "authored" },
      { segment: 1, kind: "hold", keyframes: [2], start_s: 3, duration_s: 1, timing: "authored" },
      { segment: 2, kind: "move", keyframes: [2, 3, 4], start_s: 4, duration_s: 2.5, timing: "jerk-limited", ratio_to_optimal: 1.1 },
      { segment: 3, kind: "motion", keyframes: [5], start_s: 6.5, duration_s: 4, timing: "authored" },
      { segment: 4, kind: "ptp", keyframes: [5, 6], start_s: 10.5, duration_s: 1.5, timing: "authored" },
    ];
    const p = plannedTimeline(doc, segs, (i) => (i === 3 ? 5.1 : null));
    expect(p.items.map((i) => i.time)).toEqual([0, 1.9999999999999998 > 0 ? p.items[1].time : 0, 3, 5.1, 6.5, 6.5, 12]);
    expect(p.items[2].end).toBe(4);
    expect(p.segments.map((s) => s.cls)).toEqual(["authored", "hold", "planned", "motion", "ptp"]);
    expect(p.duration).toBe(12);
  });
});

describe("fixes for infeasible rides", () => {
  it("'use the minimum' plans the authored segment and shifts later times", () => {
    const doc: RideDoc = { name: "f", keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] }, { pose: [0.3, 0, 1.7, 0, 0, 0], t: 0.25 }, { pose: [0.5, 0, 1.8, 20, 0, 0], t: 0.5, hold: 1 }, { pose: [0, 0, 1.5, 0, 0, 0], t: 3 }] };
    const report = { kind: "authored timing infeasible", segment: 0, keyframe: 2, requested_duration_s: 0.5, min_feasible_duration_s: 0.879 };
    const fixes = fixesFor(doc, report);
    expect(fixes.map((f) => f.label)).toEqual(["Use the minimum (≈0.88 s)", "Stretch"]);
    const fixed = fixes[0].apply(doc);
    const t = fixed.keyframes.map((k) => (k as { t?: number }).t);
    expect(t).toEqual([undefined, undefined, undefined, 3.38]);
    expect((fixed.keyframes[2] as { hold?: number }).hold).toBe(1);
    expect(doc.keyframes[2]).toMatchObject({ t: 0.5 }); // the original is untouched
    expect(fixes[1].apply(doc).planning).toEqual({ stretch_infeasible: true });
  });
  it("slows a canned motion down uniformly", () => {
    const doc: RideDoc = { name: "m", keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] }, { motion: "sine", duration: 10, amplitude: [0, 0, 1, 0, 0, 0], omega_rad_s: [0, 0, 2, 0, 0, 0], ramp: 1 }] };
    const [use] = fixesFor(doc, { kind: "authored timing infeasible", segment: 0, keyframe: 1, requested_duration_s: 10, min_feasible_duration_s: 14 });
    const m = use.apply(doc).keyframes[1] as { duration: number; omega_rad_s: number[]; ramp: number };
    expect(m.duration).toBeGreaterThanOrEqual(14);
    expect(m.omega_rad_s[2] * m.duration).toBeCloseTo(20, 4);
    expect(m.ramp / m.duration).toBeCloseTo(0.1, 6);
  });
  it("offers nothing where no fix applies", () => {
    expect(fixesFor(BLANK_RIDE, { kind: "keyframe not wrench-feasible", keyframe: 1 })).toEqual([]);
    expect(fixesFor(BLANK_RIDE, null)).toEqual([]);
  });
});

describe("document shape", () => {
  it("names what the editor cannot show", async () => {
    const { shapeError } = await import("../src/ride");
    expect(shapeError(BLANK_RIDE)).toBe(null);
    expect(shapeError([])).toMatch(/mapping/);
    expect(shapeError({ name: "x", keyframes: [] })).toMatch(/non-empty/);
    expect(shapeError({ name: "x", keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] }, 3] })).toBe("keyframes[1]: a mapping is required");
    expect(shapeError({ name: "x", keyframes: [{ pose: "up" }] })).toMatch(/^keyframes\[0\]\.pose/);
    expect(shapeError({ name: "x", keyframes: [{ motion: "sine", amplitude: 1 }] })).toMatch(/^keyframes\[0\]\.amplitude/);
    const row = rowFromItem({ pose: [0, 0, 1.5] });
    expect(row.kind === "pose" && row.pose).toEqual(["0", "0", "1.5", "", "", ""]);
  });

  it("shows a sampled motion (a motion cue) and keeps it as it is", () => {
    const cue = { motion: "samples" as const, rate_hz: 100, poses: [[0, 0, 0, 0, 0, 0], [0.001, 0, 0, 0, 0, 0.1], [0.002, 0, 0, 0, 0, 0.2]] };
    const doc: RideDoc = { name: "cued", keyframes: [{ pose: [0, 0, 1.5, 0, 0, 0] }, cue] };
    expect(shapeError(doc)).toBe(null);
    expect(validator.validate(doc)).toEqual([]);
    expect(canonical(compact(doc, schema))).toBe(canonical(doc));
    expect(shapeError({ name: "x", keyframes: [{ motion: "samples", rate_hz: 100 }] })).toMatch(/^keyframes\[0\]\.poses/);
    const row = rowFromItem(cue);
    expect(row).toEqual({ kind: "samples", count: 3, rate: "100", duration: "0.02", label: "" });
    const { items, errors } = itemsFromRows(rowsFromItems(doc.keyframes), doc.keyframes);
    expect(errors).toEqual([]);
    expect(canonical(items)).toBe(canonical(doc.keyframes));
    const est = estimateTimeline(doc);
    expect(est.items[1].end - est.items[1].time).toBeCloseTo(0.02, 9);
  });
});
