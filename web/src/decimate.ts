// Decimation for display only: a 180 s track at 1 kHz has 180 001 samples per series, a plot is
// ~1000 px wide. Each pixel column (bucket of consecutive samples) becomes two points per
// series, its minimum and its maximum in the order they occur, at the bucket's first and last
// sample times, so the drawn line covers exactly the range the full-rate data spans in that
// column: every peak and every limit crossing stays visible. It is recomputed from the
// full-rate arrays for the visible range whenever the view is zoomed, and views of fewer
// samples than two per pixel get the samples themselves.

export interface Decimated {
  x: Float64Array;
  ys: Float64Array[];
}

/** The index range [i0, i1) of sorted `x` inside [x0, x1] (one sample of margin either side). */
export function visibleRange(x: ArrayLike<number>, x0: number, x1: number): [number, number] {
  const lower = (v: number) => {
    let lo = 0, hi = x.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (x[mid] < v) lo = mid + 1; else hi = mid; }
    return lo;
  };
  return [Math.max(0, lower(x0) - 1), Math.min(x.length, lower(x1) + 1)];
}

/** Min/max decimation of the samples [i0, i1) of `ys` (all sharing `x`) into `buckets` columns. */
export function decimateMinMax(x: ArrayLike<number>, ys: ArrayLike<number>[], buckets: number, i0 = 0, i1 = x.length): Decimated {
  i0 = Math.max(0, i0);
  i1 = Math.min(x.length, i1);
  const n = Math.max(0, i1 - i0);
  buckets = Math.max(1, Math.floor(buckets));
  if (n <= 2 * buckets) {
    const xs = new Float64Array(n);
    for (let i = 0; i < n; i++) xs[i] = x[i0 + i];
    return { x: xs, ys: ys.map((y) => { const o = new Float64Array(n); for (let i = 0; i < n; i++) o[i] = y[i0 + i]; return o; }) };
  }
  const m = 2 * buckets;
  const xs = new Float64Array(m);
  const out = ys.map(() => new Float64Array(m));
  for (let b = 0; b < buckets; b++) {
    const s = i0 + Math.floor((b * n) / buckets);
    const e = i0 + Math.floor(((b + 1) * n) / buckets); // exclusive, e > s since n > buckets
    xs[2 * b] = x[s];
    xs[2 * b + 1] = x[e - 1];
    for (let j = 0; j < ys.length; j++) {
      const y = ys[j];
      let lo = Infinity, hi = -Infinity, ilo = s, ihi = s;
      for (let i = s; i < e; i++) {
        const v = y[i];
        if (v < lo) { lo = v; ilo = i; }
        if (v > hi) { hi = v; ihi = i; }
      }
      if (lo === Infinity) { lo = NaN; hi = NaN; } // all NaN in this column
      const o = out[j];
      if (ilo <= ihi) { o[2 * b] = lo; o[2 * b + 1] = hi; } else { o[2 * b] = hi; o[2 * b + 1] = lo; }
    }
  }
  return { x: xs, ys: out };
}
