"""Checks of the whole timed ride, right after timing and before sampling (the planner's own
computations; the verifier has its own, on the samples): the rider envelope's durations across
segment joins (a tilted pose held between two moves is one run beyond a level), and the
motion-sickness dose: ISO 2631-1's Wf weighting of the rider's accelerations, MSDV per axis,
with the segments that contribute most.

Wf as in the standard: band limits 0.08 / 0.63 Hz (second-order Butterworth), a-v transition
f4 = 0.25 Hz (Q 0.86), upward step f5 = 0.0625 Hz / f6 = 0.1 Hz (Q 0.80), discretised here with
the bilinear transform and run as second-order sections from rest, in blocks of matrix products
(no scipy.signal: its import costs more than a short compile).
MSDV = (∫ a_w² dt)^½ [m/s^1.5] per rider axis, a_w the weighted specific force less its value at
rest at the start.
"""

from __future__ import annotations

import functools

import numpy as np

from ..base.cache import memo
from ..base.errors import InfeasibleError
from ..base.units import G0
from ..trajectory.rider import rider_at_times
from .context import Context, report

#: The rate at which the dose is computed [Hz]: Wf has no gain above a few hertz.
DOSE_RATE_HZ = 50.0
#: Segments named in a dose report, the largest contributions first.
DOSE_SEGMENTS_NAMED = 5


@functools.cache
def wf_sos(rate_hz: float) -> np.ndarray:
    """ISO 2631-1 Wf as digital second-order sections at `rate_hz` ((4, 6): b0 b1 b2 a0 a1 a2 with
    a0 = 1), each analog section b(s)/a(s) by the bilinear transform s = 2 f_s (1 − z⁻¹)/(1 + z⁻¹)."""
    w = {k: 2 * np.pi * f for k, f in {"1": 0.08, "2": 0.63, "4": 0.25, "5": 0.0625, "6": 0.1}.items()}
    q = 1 / np.sqrt(2)
    sections = [([1.0, 0.0, 0.0], [1.0, w["1"] / q, w["1"] ** 2]), ([0.0, 0.0, w["2"] ** 2], [1.0, w["2"] / q, w["2"] ** 2]),
                ([0.0, 0.0, w["4"] ** 2], [1.0, w["4"] / 0.86, w["4"] ** 2]), ([1.0, w["5"] / 0.80, w["5"] ** 2], [1.0, w["6"] / 0.80, w["6"] ** 2])]
    k = 2.0 * rate_hz
    out = []
    for b, a in sections:  # c2 s² + c1 s + c0 with s = k (1 − z⁻¹)/(1 + z⁻¹), times (1 + z⁻¹)²
        def digital(c):
            return np.array([c[0] * k * k + c[1] * k + c[2], 2 * (c[2] - c[0] * k * k), c[0] * k * k - c[1] * k + c[2]])

        B, A = digital(b), digital(a)
        out.append(np.r_[B, A] / A[0])
    return np.array(out)


#: Samples per block of the filter (`_filtered`): one matrix product per block and section.
FILTER_BLOCK = 128


@functools.lru_cache(maxsize=64)
def _section_blocks(section: tuple[float, ...], n: int) -> tuple[np.ndarray, ...]:
    """One second-order section (b0 b1 b2 a0 a1 a2, a0 = 1; transposed direct form II: y = b0 x
    + z1, z1' = b1 x − a1 y + z2, z2' = b2 x − a2 y) over blocks of n samples, as matrices:
    the state z' = A z + B x, y = C z + D x, so a block's outputs are T x + O z0 (T the (n, n)
    lower-triangular Toeplitz matrix of the impulse response, O = [C Aᵏ]) and its end state
    Aⁿ z0 + W x (W = [Aⁿ⁻¹⁻ᵐ B])."""
    b0, b1, b2, _, a1, a2 = section
    A = np.array([[-a1, 1.0], [-a2, 0.0]])
    B = np.array([b1 - a1 * b0, b2 - a2 * b0])
    powers = [np.eye(2)]
    for _ in range(n):
        powers.append(A @ powers[-1])
    O = np.array([P[0] for P in powers[:n]])  # C Aᵏ, C = (1, 0): the first row
    h = np.concatenate([[b0], [P[0] @ B for P in powers[: n - 1]]])  # h[0] = D, h[j] = C Aʲ⁻¹ B
    T = np.zeros((n, n))
    for j in range(n):
        T[j:, j] = h[: n - j]
    W = np.array([powers[n - 1 - m] @ B for m in range(n)]).T  # (2, n)
    out = T, O, powers[n], W
    for a in out:  # shared by every call (cached)
        a.setflags(write=False)
    return out


def _filtered(sos: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The causal filter `sos` over x (K, m) from rest, section after section, FILTER_BLOCK
    samples at a time (`_section_blocks`: the recursion y = b0 x + z1, ... written as matrix
    products; the same outputs to rounding, tested against the plain recursion)."""
    y = np.array(x, dtype=float)
    K, m = y.shape
    n = FILTER_BLOCK
    nb = -(-K // n)
    for section in sos:
        T, O, An, W = _section_blocks(tuple(section.tolist()), n)
        xb = np.zeros((nb * n, m))
        xb[:K] = y
        xb = xb.reshape(nb, n, m)
        forced = T @ xb  # (nb, n, m): each block from rest
        z = np.zeros((nb, 2, m))  # the state at each block's start
        push = W @ xb  # (nb, 2, m)
        for j in range(1, nb):
            z[j] = An @ z[j - 1] + push[j - 1]
        y = (forced + O @ z).reshape(nb * n, m)[:K]
    return y


def rider_of_segments(ctx: Context, segments, rate_hz: float, cache=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(instants (K,) [s], the segment of each (K,), G (K, 3) [g]) at `rate_hz` over the ride
    (each segment's share through `cache`, keyed by its path, timing and instants)."""
    end = segments[-1].end if segments else 0.0
    t = np.arange(int(np.floor(end * rate_hz)) + 1) / rate_hz
    starts = np.array([s.start for s in segments])
    which = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segments) - 1)
    G = np.zeros((t.size, 3))
    for seg in segments:
        sel = np.flatnonzero(which == seg.index)
        if sel.size:
            ts = t[sel] - seg.start
            G[sel] = memo(cache, "ride_checks.rider", (ctx.rider, seg.path, seg.timing, ts),
                          lambda seg=seg, ts=ts: rider_at_times(seg.path, seg.timing, ts, ctx.rider)[0], disk=False)
    return t, which, G


#: The rate at which the envelope's durations are checked over the whole ride [Hz].
ENVELOPE_RATE_HZ = 100.0


def check_envelope_runs(ctx: Context, segments, cache=None) -> None:
    """Raise an InfeasibleError when the rider is beyond an envelope level for longer than it
    allows across segment joins, naming the keyframes of the run: no timing helps there (it is
    the poses' own static G). A run within one timed segment is that segment's own, checked
    with it at its finer instants (`checks._rider_violations`): at this check's coarser rate it
    could only seem longer (measured: a random rig's PTP move 0.21 s beyond a 0.2 s level here,
    where its own check, which the track verified with, found it within)."""
    t, which, G = rider_of_segments(ctx, segments, ENVELOPE_RATE_HZ, cache)
    dt = 1.0 / ENVELOPE_RATE_HZ
    hold = np.array([s.kind == "hold" for s in segments], dtype=bool)
    env = ctx.rig.file.safety.envelope
    for n, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for allowed, g in getattr(env[ax], side):
                mask = G[:, n] > g if side == "max" else G[:, n] < g
                if not mask.any():
                    continue
                edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
                starts, ends = edges[::2], edges[1::2]
                own = (which[starts] == which[ends - 1]) & ~hold[which[starts]]  # (within one timed segment)
                lasts = np.where(own, 0, ends - starts + 1) * dt
                k = int(np.argmax(lasts))
                run = float(lasts[k])
                if run > allowed:
                    segs = sorted({int(x) for x in which[starts[k] : ends[k]]})
                    kfs = sorted({i for j in segs for i in segments[j].items})
                    raise InfeasibleError(
                        f"the rider feels G{ax} {'above' if side == 'max' else 'below'} {g:g} g for {run:.2f} s around keyframes "
                        f"{kfs} (segments {segs}, from t = {t[starts[k]]:.2f} s), where the envelope allows {allowed:g} s: the poses "
                        f"there tilt the rider so far that even at rest it lasts too long; tilt them less or hold them shorter",
                        report=report("rider envelope across segments", segment=segs[0], keyframe=kfs[0], keyframes=kfs,
                                      constraint=f"rider G{ax}", value=run, limit=float(allowed), level_g=float(g),
                                      time_s=float(t[starts[k]]), timing_can_help=False),
                    )


def dose_of_segments(ctx: Context, segments, cache=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(MSDV (3,) [m/s^1.5], contribution of each segment to ∫a_w² per axis (S, 3), instants)."""
    t, which, G = rider_of_segments(ctx, segments, DOSE_RATE_HZ, cache)
    a = (G - G[:1]) * G0
    aw = _filtered(wf_sos(DOSE_RATE_HZ), a)
    energy = aw**2 / DOSE_RATE_HZ
    per_segment = np.zeros((len(segments), 3))
    np.add.at(per_segment, which, energy)
    return np.sqrt(energy.sum(axis=0)), per_segment, t


def check_dose(ctx: Context, segments, cache=None) -> dict:
    """Raise an InfeasibleError naming the axis, the dose, the limit and the segments that
    contribute most when the ride's MSDV is over the rig's limit; else the figures."""
    limit = ctx.rig.file.safety.msdv_max_m_s15
    msdv, per_segment, _ = dose_of_segments(ctx, segments, cache)
    i = int(np.argmax(msdv))
    out = {"msdv_m_s15": dict(zip("xyz", map(float, msdv))), "limit_m_s15": limit}
    if msdv[i] > limit:
        share = per_segment[:, i] / max(float(per_segment[:, i].sum()), 1e-300)
        top = np.argsort(-share)[:DOSE_SEGMENTS_NAMED]
        named = [{"segment": int(k), "keyframes": list(segments[k].items), "share": float(share[k])} for k in top if share[k] > 0]
        listing = ", ".join(f"segment {d['segment']} (keyframes {d['keyframes'][0]}–{d['keyframes'][-1]}) {100 * d['share']:.0f} %" for d in named)
        raise InfeasibleError(
            f"the ride's motion-sickness dose on the {'xyz'[i]} axis is {msdv[i]:.2f} m/s^1.5, over the limit of {limit:g} "
            f"(ISO 2631-1, Wf): the most of it comes from {listing}; make them gentler or shorter",
            report=report("motion-sickness dose", constraint=f"msdv_{'xyz'[i]}", value=float(msdv[i]), limit=limit,
                          segment=named[0]["segment"] if named else None, contributions=named),
        )
    return out
