import { describe, expect, it } from "vitest";
import { decimateMinMax, visibleRange } from "../src/decimate";

function series(n: number, seed = 1) {
  let s = seed;
  const rnd = () => ((s = (s * 16807) % 2147483647) / 2147483647);
  const x = Float64Array.from({ length: n }, (_, i) => i / 1000);
  const ys = [0, 1, 2].map(() => Float64Array.from({ length: n }, (_, i) => Math.sin(i / 300) + (rnd() - 0.5) * 0.1));
  return { x, ys };
}

describe("min/max decimation", () => {
  it("keeps every extreme of the full-rate data, two points per column", () => {
    const { x, ys } = series(180001);
    ys[1][123457] = 42; // a one-sample spike must survive
    ys[2][99] = -17;
    const d = decimateMinMax(x, ys, 900);
    expect(d.x.length).toBe(1800);
    const mx = (a: ArrayLike<number>) => { let m = -Infinity; for (let i = 0; i < a.length; i++) m = Math.max(m, a[i]); return m; };
    const mn = (a: ArrayLike<number>) => { let m = Infinity; for (let i = 0; i < a.length; i++) m = Math.min(m, a[i]); return m; };
    d.ys.forEach((y, j) => {
      expect(mx(y)).toBe(mx(ys[j]));
      expect(mn(y)).toBe(mn(ys[j]));
    });
    for (let i = 1; i < d.x.length; i++) expect(d.x[i]).toBeGreaterThanOrEqual(d.x[i - 1]);
    expect(d.x[0]).toBe(x[0]);
    expect(d.x[d.x.length - 1]).toBe(x[x.length - 1]);
  });

  it("covers each column's range exactly and in the order the extremes occur", () => {
    const x = Float64Array.from({ length: 40 }, (_, i) => i);
    const y = Float64Array.from({ length: 40 }, (_, i) => (i % 10 === 3 ? 5 : i % 10 === 7 ? -5 : 0));
    y[13] = -9; y[17] = 9; // in the second column the minimum comes first
    const d = decimateMinMax(x, [y], 4);
    expect(Array.from(d.ys[0])).toEqual([5, -5, -9, 9, 5, -5, 5, -5]);
    expect(Array.from(d.x)).toEqual([0, 9, 10, 19, 20, 29, 30, 39]);
  });

  it("returns the samples themselves when there are few, and handles ranges and NaN", () => {
    const { x, ys } = series(1000);
    const d = decimateMinMax(x, ys, 600);
    expect(Array.from(d.ys[0])).toEqual(Array.from(ys[0]));
    const [i0, i1] = visibleRange(x, 0.2, 0.3);
    expect(x[i0]).toBeLessThanOrEqual(0.2);
    expect(x[i1 - 1]).toBeGreaterThanOrEqual(0.3);
    const part = decimateMinMax(x, ys, 10, i0, i1);
    expect(part.x[0]).toBe(x[i0]);
    const nan = decimateMinMax(x, [new Float64Array(1000).fill(NaN)], 10);
    expect(Number.isNaN(nan.ys[0][0])).toBe(true);
  });

  it("decimates nine series of 180 001 samples (the 180 s track) to a plot's width", () => {
    const x = Float64Array.from({ length: 180001 }, (_, i) => i / 1000);
    const ys = Array.from({ length: 9 }, (_, j) => Float32Array.from({ length: 180001 }, (_, i) => Math.sin(i / (100 + j))));
    const d = decimateMinMax(x, ys, 1200);
    expect(d.ys.length).toBe(9);
    expect(d.x.length).toBe(2400);
    d.ys.forEach((y) => { expect(Math.max(...y)).toBeCloseTo(1, 6); expect(Math.min(...y)).toBeCloseTo(-1, 6); });
});
});
