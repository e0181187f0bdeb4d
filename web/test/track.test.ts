import { describe, expect, it } from "vitest";
import { readTrack } from "../src/mcap";
import { indexAt, ranges, riderG, runningMsdv, sosfilt, wfSections } from "../src/track";
import { json, readFixture, zstd } from "./helpers";

describe.each(["sine_100hz", "ptp_100hz"])("rider G and MSDV of %s", (name) => {
  it("match the verification report", async () => {
    const tr = await readTrack(readFixture(`${name}.mcap`), { zstd: await zstd() });
    const rep = json(`${name}.report.json`).verification.safety;
    const rig = JSON.parse(tr.meta.rig);
    const G = riderG(tr, rig.safety.rider_point_m, rig.gravity_m_s2);
    const r = ranges(G);
    ["x", "y", "z"].forEach((ax, i) => {
      expect(r[i][0]).toBeCloseTo(rep.peak_g[ax][0], 4);
      expect(r[i][1]).toBeCloseTo(rep.peak_g[ax][1], 4);
    });
    const { t, msdv } = runningMsdv(G, tr.rateHz);
    expect(t.length).toBe(msdv[0].length);
    ["x", "y", "z"].forEach((ax, i) => {
      const last = msdv[i][msdv[i].length - 1];
      expect(Math.abs(last - rep.msdv_m_s15[ax])).toBeLessThan(2e-3 * Math.max(1, rep.msdv_m_s15[ax]));
      for (let j = 1; j < msdv[i].length; j++) expect(msdv[i][j]).toBeGreaterThanOrEqual(msdv[i][j - 1]);
    });
  });
});

describe("Wf weighting", () => {
  it("passes the band and blocks DC", () => {
    const fs = 50;
    const sos = wfSections(fs);
    const gain = (f: number) => {
      const n = fs * 400;
      const x = new Float64Array(n);
      for (let i = 0; i < n; i++) x[i] = Math.sin(2 * Math.PI * f * (i / fs));
      const y = sosfilt(sos, x);
      let s = 0;
      for (let i = n / 2; i < n; i++) s = Math.max(s, Math.abs(y[i]));
      return s;
    };
    // ISO 2631-1 Table 3 (Wf): 1.0 near 0.16–0.2 Hz, ~0.39 at 0.63 Hz... within a few per cent
    expect(gain(0.2)).toBeGreaterThan(0.9);
    expect(gain(0.2)).toBeLessThan(1.1);
    expect(gain(2.0)).toBeLessThan(0.06);
    expect(gain(0.02)).toBeLessThan(0.1);
  });
  it("indexAt clamps", () => {
    const tr = { n: 11, rateHz: 10, t: Float64Array.from({ length: 11 }, (_, i) => i / 10) };
    expect(indexAt(tr, -1)).toBe(0);
    expect(indexAt(tr, 0.44)).toBe(4);
    expect(indexAt(tr, 5)).toBe(10);
  });
});
