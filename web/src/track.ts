// What the tool derives from a decoded track: rider G per axis and the running motion-sickness
// dose, both computed here from the track's pose, twist and acceleration with the planner's
// own definitions (README "Rider and machine safety"; planner/safety.py), so they can be plotted
// against time. The verification report's peak G and final MSDV are the reference: the unit
// tests and the browser tests compare the two.

import type { DecodedTrack } from "./mcap";

export const G0 = 9.80665;

/**
 * Specific force at the rider point in the platform frame [g]: G = Rᵀ(a_point − g)/g₀ with
 * a_point = a + α × r + ω × (ω × r), r = R · rider_point, g = (0, 0, −gravity).
 */
export function riderG(tr: DecodedTrack, riderPoint: ArrayLike<number>, gravity: number): Float32Array[] {
  const n = tr.n;
  const out = [new Float32Array(n), new Float32Array(n), new Float32Array(n)];
  const [qx, qy, qz, qw] = tr.quat;
  const [ax, ay, az] = tr.linAcc;
  const [bx, by, bz] = tr.angAcc;
  const [wx, wy, wz] = tr.angVel;
  const px = riderPoint[0], py = riderPoint[1], pz = riderPoint[2];
  for (let k = 0; k < n; k++) {
    let x = qx[k], y = qy[k], z = qz[k], w = qw[k];
    const q = Math.hypot(x, y, z, w) || 1;
    x /= q; y /= q; z /= q; w /= q;
    const r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - z * w), r02 = 2 * (x * z + y * w);
    const r10 = 2 * (x * y + z * w), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - x * w);
    const r20 = 2 * (x * z - y * w), r21 = 2 * (y * z + x * w), r22 = 1 - 2 * (x * x + y * y);
    const rx = r00 * px + r01 * py + r02 * pz, ry = r10 * px + r11 * py + r12 * pz, rz = r20 * px + r21 * py + r22 * pz;
    const Wx = wx[k], Wy = wy[k], Wz = wz[k], Bx = bx[k], By = by[k], Bz = bz[k];
    // α × r
    const c1x = By * rz - Bz * ry, c1y = Bz * rx - Bx * rz, c1z = Bx * ry - By * rx;
    // ω × (ω × r)
    const ux = Wy * rz - Wz * ry, uy = Wz * rx - Wx * rz, uz = Wx * ry - Wy * rx;
    const c2x = Wy * uz - Wz * uy, c2y = Wz * ux - Wx * uz, c2z = Wx * uy - Wy * ux;
    const fx = ax[k] + c1x + c2x, fy = ay[k] + c1y + c2y, fz = az[k] + c1z + c2z + gravity;
    out[0][k] = (r00 * fx + r10 * fy + r20 * fz) / G0;
    out[1][k] = (r01 * fx + r11 * fy + r21 * fz) / G0;
    out[2][k] = (r02 * fx + r12 * fy + r22 * fz) / G0;
  }
  return out;
}

/** The dose is filtered at this rate (block means), as in planner/safety.py. */
export const MSDV_RATE_HZ = 50;

/** ISO 2631-1 Wf as digital second-order sections [b0, b1, b2, a0, a1, a2] (bilinear transform). */
export function wfSections(rateHz: number): number[][] {
  const w = (f: number) => 2 * Math.PI * f;
  const w1 = w(0.08), w2 = w(0.63), w4 = w(0.25), w5 = w(0.0625), w6 = w(0.1);
  const q1 = 1 / Math.SQRT2, q4 = 0.86, q5 = 0.8, q6 = 0.8;
  const analog: [number[], number[]][] = [
    [[1, 0, 0], [1, w1 / q1, w1 * w1]],
    [[0, 0, w2 * w2], [1, w2 / q1, w2 * w2]],
    [[0, 0, w4 * w4], [1, w4 / q4, w4 * w4]],
    [[1, w5 / q5, w5 * w5], [1, w6 / q6, w6 * w6]],
  ];
  const k = 2 * rateHz;
  return analog.map(([b, a]) => {
    const B = [b[0] * k * k + b[1] * k + b[2], 2 * (b[2] - b[0] * k * k), b[0] * k * k - b[1] * k + b[2]];
    const A = [a[0] * k * k + a[1] * k + a[2], 2 * (a[2] - a[0] * k * k), a[0] * k * k - a[1] * k + a[2]];
    return [...B, ...A].map((v) => v / A[0]);
  });
}

/** A causal filter from rest (scipy's sosfilt, transposed direct form II). */
export function sosfilt(sos: number[][], x: Float64Array): Float64Array {
  let y = Float64Array.from(x);
  for (const [b0, b1, b2, , a1, a2] of sos) {
    let z1 = 0, z2 = 0;
    const out = new Float64Array(y.length);
    for (let i = 0; i < y.length; i++) {
      const xi = y[i];
      const yi = b0 * xi + z1;
      z1 = b1 * xi - a1 * yi + z2;
      z2 = b2 * xi - a2 * yi;
      out[i] = yi;
    }
    y = out;
  }
  return y;
}

/**
 * The running motion-sickness dose per rider axis, MSDV(t) = (∫₀ᵗ a_w² dt)^½ [m/s^1.5], a_w the
 * Wf-weighted specific force (from its resting value) after block means to 50 Hz. The last
 * value is the verification report's MSDV.
 */
export function runningMsdv(G: Float32Array[], rateHz: number): { t: Float64Array; msdv: Float32Array[] } {
  const step = Math.max(1, Math.round(rateHz / MSDV_RATE_HZ));
  const m = Math.floor(G[0].length / step);
  const fs = rateHz / step;
  const sos = wfSections(fs);
  const t = new Float64Array(m + 1);
  for (let j = 0; j <= m; j++) t[j] = (j * step) / rateHz;
  const msdv = G.map((g) => {
    const x = new Float64Array(m);
    for (let j = 0; j < m; j++) {
      let s = 0;
      for (let i = j * step; i < (j + 1) * step; i++) s += g[i];
      x[j] = (s / step) * G0;
    }
    const x0 = x[0] ?? 0;
    for (let j = 0; j < m; j++) x[j] -= x0;
    const aw = sosfilt(sos, x);
    const out = new Float32Array(m + 1);
    let acc = 0;
    for (let j = 0; j < m; j++) { acc += aw[j] * aw[j]; out[j + 1] = Math.sqrt(acc / fs); }
    return out;
  });
  return { t, msdv };
}

/** The sample index nearest to time t. */
export function indexAt(tr: { n: number; rateHz: number; t: Float64Array }, time: number): number {
  if (tr.n === 0) return 0;
  const k = Math.round((time - tr.t[0]) * tr.rateHz);
  return Math.max(0, Math.min(tr.n - 1, k));
}

/** The time in [t0, t1] at which the track passes closest to a pose (m, deg), or null. */
export function closestTime(tr: DecodedTrack, pose: number[], t0: number, t1: number): number | null {
  const k0 = indexAt(tr, t0), k1 = indexAt(tr, t1);
  if (k1 <= k0) return null;
  const [px, py, pz] = tr.pos;
  let best = Infinity, bk = -1;
  for (let k = k0; k <= k1; k++) {
    const d = (px[k] - pose[0]) ** 2 + (py[k] - pose[1]) ** 2 + (pz[k] - pose[2]) ** 2;
    if (d < best) { best = d; bk = k; }
  }
  return bk < 0 ? null : tr.t[bk];
}

/** Peak (min, max) of each column. */
export function ranges(cols: ArrayLike<number>[]): [number, number][] {
  return cols.map((c) => {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < c.length; i++) { const v = c[i]; if (v < lo) lo = v; if (v > hi) hi = v; }
    return [lo, hi];
  });
}
