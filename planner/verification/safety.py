"""Rider and machine safety beyond the cable limits: what the rider feels, the motion-sickness
dose, cable interference, floor and ceiling (issue 6). Pure functions over sample arrays, used
by `planner.verification.verify`; the rig file's `safety` section configures them (`SafetyFile`), a ride may
only tighten it (`SafetyOverride`).

Rider frame: the rider sits at `rider_point_m` in {P} facing +x, +y to the left, +z up (the
platform axes). G = Rᵀ (a_point − g) / g₀ (g₀ the standard 9.80665 m/s²), so a rider at rest reads
(0, 0, g/g₀) ≈ (0, 0, +1) g.
"""

from __future__ import annotations

import functools

import numpy as np

from ..base.arrays import accelerations_of_points
from ..base.units import G0, GRAVITY_M_S2
from ..model.safety import AxisEnvelope, SafetyFile
from .interference import interference_distances
from .memo import TRACK_ARRAYS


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


def msdv_from_accelerations(acc: np.ndarray, rate_hz: float) -> np.ndarray:
    """ISO 2631-1 motion-sickness dose value per column, MSDV = (∫ a_w² dt)^½ [m/s^1.5], a_w the
    Wf-weighted acceleration (K, m) [m/s²]."""
    step = max(1, int(round(rate_hz / MSDV_RATE_HZ)))
    n = (acc.shape[0] // step) * step
    x = acc[:n].reshape(-1, step, acc.shape[1]).mean(axis=1) if step > 1 else acc
    fs = rate_hz / step
    aw = sos_filter(wf_weighting(fs), x - x[:1], fs)  # from the resting value (no step)
    return np.sqrt(np.sum(aw**2, axis=0) / fs)


def safety_checks(chk, sf: SafetyFile, *, h, R, p, P, d, L, omega, a, alpha, anchors, attach, gravity, ranges=None, same=None,
                  memo=None) -> dict:
    """Add the rider, dose and interference checks to a verification `chk` (`planner.verification.verify`'s
    check list); returns the per-axis figures for the report. P (K, n, 3) are the platform
    attachment points in {B}, d = anchors − P (None: computed by range) and L = |d|.
    `ranges` (slices covering the samples) bound the interference's temporaries: its least
    distances and their places are exact in each range, so over all of them too. `same` (K,)
    bool marks samples that repeat the one before bit for bit (holds): their clearances are
    those of the one before, computed once (the least distances and their first places are
    the same). `memo` (`planner.verification.memo`) may answer a range from the samples it was
    computed from."""
    G = rider_g_from_samples(R, omega, a, alpha, sf.rider_point_m, gravity)
    viol = envelope_violations(G, sf.envelope, h)
    out: dict = {"rider_point_m": list(sf.rider_point_m), "peak_g": {}, "msdv_m_s15": {}}
    for i, ax in enumerate("xyz"):
        rows = [r for r in viol if r["axis"] == ax]
        worst = max(rows, key=lambda r: r["longest_s"] - r["allowed_s"])
        excess = worst["longest_s"] - worst["allowed_s"] if worst["longest_s"] > 0 else -worst["allowed_s"] - h
        beyond = "above" if worst["side"] == "max" else "below"
        k = worst["start_index"] if worst["start_index"] >= 0 else int(np.argmax(np.abs(G[:, i] - (1.0 if ax == "z" else 0.0))))
        out["peak_g"][ax] = [float(G[:, i].min()), float(G[:, i].max())]
        chk.add(f"rider_g{ax}", excess, 0.0, "s", k=k,
                what=f"rider G{ax} at the rider point: G {beyond} {worst['g']:g} g for {worst['longest_s']:.3f} s "
                     f"(allowed {worst['allowed_s']:g} s; range {G[:, i].min():.3f}…{G[:, i].max():.3f} g); excess time")
    onset = np.abs(np.gradient(G, h, axis=0))
    k, c = np.unravel_index(int(np.argmax(onset)), onset.shape)
    chk.add("rider_onset", onset[k, c], sf.onset_max_g_s, "g/s", k=int(k), what=f"rider G onset |dG/dt| (axis {'xyz'[c]})")
    ms = msdv_from_accelerations(G * G0, 1.0 / h)
    for i, ax in enumerate("xyz"):
        out["msdv_m_s15"][ax] = float(ms[i])
        chk.add(f"msdv_{ax}", ms[i], sf.msdv_max_m_s15, "m/s^1.5", what=f"ISO 2631-1 motion-sickness dose value, {ax} axis (Wf)")
    # interference: cable–cable, cable–body, body–floor/ceiling
    def gaps(r: slice) -> dict:
        return _interference_of_range(sf, anchors, attach, R, p, P, d, L, r, same)

    ranges = ranges or [slice(0, R.shape[0])]
    parts = [gaps(r) if memo is None or d is not None else memo("interference", functools.partial(gaps, r), r.start, r.stop, TRACK_ARRAYS)
             for r in ranges]
    gap = {key: np.concatenate([g[key] for g in parts]) if isinstance(v, np.ndarray) else v for key, v in parts[0].items()}
    if gap["pairs"]:
        I, J = np.array(gap["pairs"]).T
        dcc = gap["cable_cable"]
        k, m = np.unravel_index(int(np.argmin(dcc)), dcc.shape)
        out["cable_cable_min_m"] = float(dcc[k, m])
        chk.add("cable_cable_clearance", dcc[k, m], sf.clearance_m, "m", kind="min", k=int(k),
                what=f"least distance between cables {I[m] + 1} and {J[m] + 1}")
    dcb = gap["cable_body"]
    k, c = np.unravel_index(int(np.argmin(dcb)), dcb.shape)
    out["cable_body_min_m"] = float(dcb[k, c])
    chk.add("cable_body_clearance", dcb[k, c], sf.clearance_m, "m", kind="min", k=int(k), cable=int(c) + 1,
            what="least distance between a cable and the cockpit body")
    lo_k, hi_k = int(np.argmin(gap["floor"])), int(np.argmin(gap["ceiling"]))
    chk.add("floor_clearance", gap["floor"][lo_k], sf.clearance_m, "m", kind="min", k=lo_k, what=f"cockpit (box and attachments) above the floor (z = {gap['floor_z']:g} m)")
    chk.add("ceiling_clearance", gap["ceiling"][hi_k], sf.clearance_m, "m", kind="min", k=hi_k, what=f"cockpit (box and attachments) below the ceiling (z = {gap['ceiling_z']:g} m)")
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
