"""Rider and machine safety beyond the cable limits: what the rider feels, the motion-sickness
dose, cable interference, floor and ceiling (issue 6). Pure functions over sample arrays, used
by `planner.verification.verify`; the rig file's `safety` section configures them (`SafetyFile`), a ride may
only tighten it (`SafetyOverride`).

Rider frame: the rider sits at `rider_point_m` in {P} facing +x, +y to the left, +z up (the
platform axes). G = Rᵀ (a_point − g) / g₀ (g₀ the standard 9.80665 m/s²), so a rider at rest reads
(0, 0, g/g₀) ≈ (0, 0, +1) g.
"""

from __future__ import annotations

import numpy as np

from ..base.arrays import accelerations_of_points
from ..base.units import G0, GRAVITY_M_S2
from ..model.safety import AxisEnvelope, SafetyFile
from .interference import interference_distances


def rider_g_from_samples(R, omega, a, alpha, point, gravity=GRAVITY_M_S2):
    """Specific force at the rider point in the rider (platform) frame [g], (K, 3).
    R: (K, 3, 3) platform rotations; a, alpha, omega (K, 3) of P in {B}."""
    f = accelerations_of_points(a, alpha, omega, R @ np.asarray(point, dtype=float)) - np.array([0.0, 0.0, -gravity])
    return np.einsum("kji,kj->ki", R, f) / G0


def longest_runs(mask: np.ndarray, h: float) -> tuple[float, int]:
    """Longest run of True in a 1-D mask [s] (runs of n samples last n·h) and where it starts."""
    if not mask.any():
        return 0.0, -1
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    k = int(np.argmax(ends - starts))
    return float((ends[k] - starts[k]) * h), int(starts[k])


def envelope_violations(G: np.ndarray, envelope: dict[str, AxisEnvelope], h: float) -> list[dict]:
    """Every (axis, side, entry) of the envelope with the longest time beyond it: a list of
    {axis, side, g, allowed_s, longest_s, start_index, worst_g}."""
    out = []
    for i, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for d, g in getattr(envelope[ax], side):
                beyond = G[:, i] > g if side == "max" else G[:, i] < g
                longest, k = longest_runs(beyond, h)
                worst = float(G[:, i].max() if side == "max" else G[:, i].min())
                out.append({"axis": ax, "side": side, "g": float(g), "allowed_s": float(d), "longest_s": longest, "start_index": k,
                            "worst_g": worst})
    return out


#: The dose is filtered at this rate (block means of the samples): Wf has no gain above ~2 Hz,
#: and second-order sections at 1 kHz with 0.06 Hz corners would be needlessly stiff.
MSDV_RATE_HZ = 50.0


def wf_weighting(rate_hz: float) -> np.ndarray:
    """ISO 2631-1 frequency weighting Wf (motion sickness) as digital second-order sections
    (scipy's sos layout, (4, 6)): band limits 0.08 / 0.63 Hz (2nd-order Butterworth), a-v
    transition f4 = 0.25 Hz (Q 0.86), upward step f5 = 0.0625 Hz (Q 0.80) / f6 = 0.1 Hz
    (Q 0.80); each analog section by the bilinear transform s = 2 f_s (z − 1)/(z + 1)."""
    k = 2.0 * rate_hz
    rows = []
    for b, a in _wf_sections():
        b, a = np.pad(b, (3 - len(b), 0)), np.pad(a, (3 - len(a), 0))
        B = np.array([b[0] * k * k + b[1] * k + b[2], 2 * (b[2] - b[0] * k * k), b[0] * k * k - b[1] * k + b[2]])
        A = np.array([a[0] * k * k + a[1] * k + a[2], 2 * (a[2] - a[0] * k * k), a[0] * k * k - a[1] * k + a[2]])
        rows.append(np.r_[B, A] / A[0])
    return np.array(rows)


def _wf_sections() -> list[tuple[np.ndarray, np.ndarray]]:
    """Wf's analog second-order sections (b, a) in s [rad/s], highest power first."""
    w = {k: 2 * np.pi * f for k, f in {"1": 0.08, "2": 0.63, "4": 0.25, "5": 0.0625, "6": 0.1}.items()}
    q1, q4, q5, q6 = 1 / np.sqrt(2), 0.86, 0.80, 0.80
    hp = ([1.0, 0.0, 0.0], [1.0, w["1"] / q1, w["1"] ** 2])
    lp = ([w["2"] ** 2], [1.0, w["2"] / q1, w["2"] ** 2])
    tr = ([w["4"] ** 2], [1.0, w["4"] / q4, w["4"] ** 2])
    st = ([1.0, w["5"] / q5, w["5"] ** 2], [1.0, w["6"] / q6, w["6"] ** 2])
    return [(np.array(nb), np.array(na)) for nb, na in (hp, lp, tr, st)]


def wf_analog():
    """Wf as an analog transfer function (b, a) in s [rad/s]."""
    b, a = np.array([1.0]), np.array([1.0])
    for nb, na in _wf_sections():
        b, a = np.polymul(b, nb), np.polymul(a, na)
    return b, a


#: Zero padding of the FFT filtering [s]: the weighting's impulse response has decayed far
#: below e⁻³⁰ after this long (slowest poles: the 0.08 Hz high-pass, time constant ≈ 2.8 s).
FILTER_TAIL_S = 120.0


def sos_filter(sos: np.ndarray, x: np.ndarray, rate_hz: float) -> np.ndarray:
    """The causal filter `sos` applied along axis 0 from rest (zero initial state), as scipy's
    `sosfilt`, computed as a linear convolution by FFT: the signal is zero-padded by
    FILTER_TAIL_S, so the wrap-around is below e⁻³⁰ of the response."""
    n = x.shape[0]
    N = 1 << int(np.ceil(np.log2(n + int(FILTER_TAIL_S * rate_hz) + 1)))
    z = np.exp(-2j * np.pi * np.arange(N // 2 + 1) / N)  # z⁻¹ on the FFT grid
    H = np.prod([(r[0] + r[1] * z + r[2] * z * z) / (r[3] + r[4] * z + r[5] * z * z) for r in sos], axis=0)
    return np.fft.irfft(np.fft.rfft(x, N, axis=0) * H.reshape(-1, *([1] * (x.ndim - 1))), N, axis=0)[:n]


def msdv_step(rate_hz: float) -> int:
    """Samples per block mean of the dose (MSDV_RATE_HZ from `rate_hz`)."""
    return max(1, int(round(rate_hz / MSDV_RATE_HZ)))


def group_means(x: np.ndarray, step: int) -> np.ndarray:
    """Means of consecutive groups of `step` rows of x (len(x) a multiple of step)."""
    return x.reshape(-1, step, x.shape[1]).mean(axis=1) if step > 1 else x


def msdv_from_means(x: np.ndarray, fs: float) -> np.ndarray:
    """MSDV per column from the block means x (M, m) at the dose rate fs [Hz]."""
    aw = sos_filter(wf_weighting(fs), x - x[:1], fs)  # from the resting value (no step)
    return np.sqrt(np.sum(aw**2, axis=0) / fs)


def msdv_from_accelerations(acc: np.ndarray, rate_hz: float) -> np.ndarray:
    """ISO 2631-1 motion-sickness dose value per column, MSDV = (∫ a_w² dt)^½ [m/s^1.5], a_w the
    Wf-weighted acceleration (K, m) [m/s²]."""
    step = msdv_step(rate_hz)
    n = (acc.shape[0] // step) * step
    return msdv_from_means(group_means(acc[:n], step), rate_hz / step)


# -- by blocks of samples ------------------------------------------------------------------------
# The verification (`planner.verification.verify`) computes everything per fixed block of samples
# and keeps only reductions: the worst value of each check with the first index where it occurs
# (numpy's argmax order: over the blocks in order, the first block holding the largest value),
# the runs of the envelope that reach the block's edges, the block means of the dose. Combining
# them gives exactly what the same computation over the whole track gives.


def first_best(items, kind: str = "max"):
    """Of `items` (value, *where) in sample order, the first with the largest (kind "max") or
    smallest value, a NaN first of all: what np.argmax / np.argmin pick over the concatenation."""
    best = None
    for it in items:
        if best is None:
            best = it
            continue
        b, v = best[0], it[0]
        if np.isnan(b):
            break
        if np.isnan(v) or (v > b if kind == "max" else v < b):
            best = it
    return best


def arg_best(x: np.ndarray, offset: int, kind: str = "max") -> tuple:
    """(value, sample index + offset, column or None) of the first largest (smallest) entry of
    x (k,) or (k, m) in row-major order (np.argmax / np.argmin)."""
    i = int(np.argmax(x) if kind == "max" else np.argmin(x))
    if x.ndim == 1:
        return x[i], offset + i, None
    k, c = divmod(i, x.shape[1])
    return x[k, c], offset + k, c


def run_summary(mask: np.ndarray, offset: int) -> tuple:
    """The runs of True in a block's 1-D mask as `join_runs` needs them: (all True, length of the
    run at the block's start, length of the run at its end, longest run touching neither edge
    and its start + offset (the first of equal ones; 0 and -1 without one))."""
    n = mask.size
    if n and mask.all():
        return True, n, n, 0, -1
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    if starts.size == 0:
        return False, 0, 0, 0, -1
    head = int(ends[0]) if starts[0] == 0 else 0
    tail = n - int(starts[-1]) if ends[-1] == n else 0
    inner = (starts > 0) & (ends < n)
    if not inner.any():
        return False, head, tail, 0, -1
    s, e = starts[inner], ends[inner]
    k = int(np.argmax(e - s))
    return False, head, tail, int(e[k] - s[k]), offset + int(s[k])


def join_runs(blocks: list[tuple[int, int]], summaries: list[tuple]) -> tuple[int, int]:
    """The longest run of True over blocks [b0, b1) in order (their `run_summary`) and where it
    starts, the first of equal ones ((0, -1) without one): as `longest_runs` over the whole mask."""
    best, best_start = 0, -1
    run, run_start = 0, -1

    def consider(n: int, start: int) -> None:
        nonlocal best, best_start
        if n > best:
            best, best_start = n, start

    for (b0, b1), (full, head, tail, inner, inner_start) in zip(blocks, summaries):
        if full:
            if run == 0:
                run_start = b0
            run += b1 - b0
            continue
        if run + head:
            consider(run + head, run_start if run else b0)
        consider(inner, inner_start)
        run, run_start = tail, b1 - tail
    if run:
        consider(run, run_start)
    return best, best_start


def dose_pieces(acc: np.ndarray, b0: int, used: int, step: int) -> list:
    """The block's part of the dose input: acc (k, m) the samples [b0, b0 + k), `used` the
    samples the dose reads (whole groups of `step` from sample 0). ("raw", rows) for the rows
    of groups the block shares with its neighbours, ("means", means) for its whole groups."""
    e = min(b0 + acc.shape[0], used)
    if e <= b0:
        return []
    rows = acc[: e - b0]
    g1 = -(-b0 // step) * step  # the first group boundary at or after b0
    if g1 >= e:
        return [("raw", rows)]
    g2 = (e // step) * step
    out = [("raw", rows[: g1 - b0])] if g1 > b0 else []
    if g2 > g1:
        out.append(("means", group_means(rows[g1 - b0 : g2 - b0], step)))
    if e > g2:
        out.append(("raw", rows[g2 - b0 :]))
    return out


def join_dose(pieces: list, step: int, m: int) -> np.ndarray:
    """The block means (M, m) of the dose from the blocks' `dose_pieces` in order."""
    out, raw = [], []
    for kind, x in pieces:
        if kind == "means":
            out.append(x)
            continue
        raw.append(x)
        if sum(r.shape[0] for r in raw) == step:
            out.append(group_means(np.concatenate(raw), step))
            raw = []
    return np.concatenate(out) if out else np.zeros((0, m))


def safety_block(sf: SafetyFile, *, h, R, p, P, L, omega, a, alpha, anchors, attach, gravity, same, inner: slice, offset: int,
                 used: int) -> dict:
    """The rider, dose and interference reductions of one block of samples: the arrays are
    those of the block's window (the block `inner` of it, at sample `offset`, with at least one
    neighbour each side where it is not at the track's first or last sample), `same` its
    repeats (holds; the window's first counts as new), `used` the samples the dose reads."""
    G = rider_g_from_samples(R, omega, a, alpha, sf.rider_point_m, gravity)
    onset = np.abs(np.gradient(G, h, axis=0))[inner]  # one neighbour each side, the track's ends as np.gradient's
    G = G[inner]
    out: dict = {"peak": [(G[:, i].min(), G[:, i].max()) for i in range(3)],
                 "off": [arg_best(np.abs(G[:, i] - (1.0 if ax == "z" else 0.0)), offset) for i, ax in enumerate("xyz")],
                 "onset": arg_best(onset, offset), "runs": []}
    for i, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for d, g in getattr(sf.envelope[ax], side):
                out["runs"].append(run_summary(G[:, i] > g if side == "max" else G[:, i] < g, offset))
    out["dose"] = dose_pieces(G * G0, offset, used, msdv_step(1.0 / h))
    gap = _interference_of_range(sf, anchors, attach, R, p, P, None, L, inner, same)
    out["pairs"], out["floor_z"], out["ceiling_z"] = gap["pairs"], gap["floor_z"], gap["ceiling_z"]
    if gap["pairs"]:
        out["cable_cable"] = arg_best(gap["cable_cable"], offset, "min")
    out["cable_body"] = arg_best(gap["cable_body"], offset, "min")
    out["floor"], out["ceiling"] = arg_best(gap["floor"], offset, "min"), arg_best(gap["ceiling"], offset, "min")
    return out


def safety_join(chk, sf: SafetyFile, h: float, blocks: list[tuple[int, int]], parts: list[dict]) -> dict:
    """Add the rider, dose and interference checks to a verification `chk` from the blocks'
    `safety_block` reductions (blocks [b0, b1) in order, covering the track); returns the
    per-axis figures for the report."""
    out: dict = {"rider_point_m": list(sf.rider_point_m), "peak_g": {}, "msdv_m_s15": {}}
    entries = [(ax, side, d, g) for ax in "xyz" for side in ("max", "min") for d, g in getattr(sf.envelope[ax], side)]
    viol = []
    for e, (ax, side, d, g) in enumerate(entries):
        n, k = join_runs(blocks, [pt["runs"][e] for pt in parts])
        i = "xyz".index(ax)
        worst = max(pt["peak"][i][1] for pt in parts) if side == "max" else min(pt["peak"][i][0] for pt in parts)
        viol.append({"axis": ax, "side": side, "g": float(g), "allowed_s": float(d), "longest_s": float(n * h) if n else 0.0,
                     "start_index": k if n else -1, "worst_g": float(worst)})
    for i, ax in enumerate("xyz"):
        rows = [r for r in viol if r["axis"] == ax]
        worst = max(rows, key=lambda r: r["longest_s"] - r["allowed_s"])
        excess = worst["longest_s"] - worst["allowed_s"] if worst["longest_s"] > 0 else -worst["allowed_s"] - h
        beyond = "above" if worst["side"] == "max" else "below"
        k = worst["start_index"] if worst["start_index"] >= 0 else first_best([pt["off"][i] for pt in parts])[1]
        lo, hi = min(pt["peak"][i][0] for pt in parts), max(pt["peak"][i][1] for pt in parts)
        out["peak_g"][ax] = [float(lo), float(hi)]
        chk.add(f"rider_g{ax}", excess, 0.0, "s", k=k,
                what=f"rider G{ax} at the rider point: G {beyond} {worst['g']:g} g for {worst['longest_s']:.3f} s "
                     f"(allowed {worst['allowed_s']:g} s; range {lo:.3f}…{hi:.3f} g); excess time")
    v, k, c = first_best([pt["onset"] for pt in parts])
    chk.add("rider_onset", v, sf.onset_max_g_s, "g/s", k=int(k), what=f"rider G onset |dG/dt| (axis {'xyz'[c]})")
    step = msdv_step(1.0 / h)
    ms = msdv_from_means(join_dose([x for pt in parts for x in pt["dose"]], step, 3), 1.0 / h / step)
    for i, ax in enumerate("xyz"):
        out["msdv_m_s15"][ax] = float(ms[i])
        chk.add(f"msdv_{ax}", ms[i], sf.msdv_max_m_s15, "m/s^1.5", what=f"ISO 2631-1 motion-sickness dose value, {ax} axis (Wf)")
    # interference: cable–cable, cable–body, body–floor/ceiling
    first = parts[0]
    if first["pairs"]:
        I, J = np.array(first["pairs"]).T
        v, k, m = first_best([pt["cable_cable"] for pt in parts], "min")
        out["cable_cable_min_m"] = float(v)
        chk.add("cable_cable_clearance", v, sf.clearance_m, "m", kind="min", k=int(k),
                what=f"least distance between cables {I[m] + 1} and {J[m] + 1}")
    v, k, c = first_best([pt["cable_body"] for pt in parts], "min")
    out["cable_body_min_m"] = float(v)
    chk.add("cable_body_clearance", v, sf.clearance_m, "m", kind="min", k=int(k), cable=int(c) + 1,
            what="least distance between a cable and the cockpit body")
    v, k, _ = first_best([pt["floor"] for pt in parts], "min")
    chk.add("floor_clearance", v, sf.clearance_m, "m", kind="min", k=k, what=f"cockpit (box and attachments) above the floor (z = {first['floor_z']:g} m)")
    v, k, _ = first_best([pt["ceiling"] for pt in parts], "min")
    chk.add("ceiling_clearance", v, sf.clearance_m, "m", kind="min", k=k, what=f"cockpit (box and attachments) below the ceiling (z = {first['ceiling_z']:g} m)")
    return out


def _interference_of_range(sf: SafetyFile, anchors, attach, R, p, P, d, L, r: slice, same) -> dict:
    """`interference_distances` of the samples in range r, of its distinct samples only when
    `same` marks repeats (the range's first always counts), expanded to every sample."""
    if same is None:
        return interference_distances(sf, anchors, attach, R[r], p[r], P=P[r], d=None if d is None else d[r], L=L[r])
    new = ~same[r]
    new[0] = True
    i = (r.start or 0) + np.flatnonzero(new)
    inv = np.cumsum(new) - 1
    out = interference_distances(sf, anchors, attach, R[i], p[i], P=P[i], d=None if d is None else d[i], L=L[i])
    return {k: v[inv] if isinstance(v, np.ndarray) else v for k, v in out.items()}
