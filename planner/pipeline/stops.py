"""Stop-ability of a timed segment, the planner's own check (the verifier has its own, on the
samples): from every checked instant where the platform moves it can come to rest along its
path within the cable limits and with tensions in [t_min, t_max], by the stop the verifier
certifies.

The stop slows the segment's clock: σ̇ from 1 to 0 in a jerk-limited profile of length T
(σ⃛ = −β for T/4, σ̈ = −α for T/2, σ⃛ = +β for T/4; α = 4/(3T), β = 16/(3T²)), covering T/2
of nominal time, and it ends at the segment's end (at rest) at the latest. The stop is cut
into PHASES equal phases; in each, σ̇ lies between its values at the phase's ends, |σ̈| and
|σ⃛| below their largest there, and the nominal time passed is a known span. With the largest
|ℓ′|, |ℓ″|, |ℓ‴| of each cable over that span (W1, W2, W3) the cable speed, acceleration
ℓ″σ̇² + ℓ′σ̈ and jerk ℓ‴σ̇³ + 3ℓ″σ̇σ̈ + ℓ′σ⃛ are bounded:

    W1 σ̇ ≤ V,   W2 σ̇² + W1 |σ̈| ≤ A,   W3 σ̇³ + 3 W2 σ̇ |σ̈| + W1 |σ⃛| ≤ J,

and the stop's wrench (1 − σ̇²) w_s + σ̇² w_n + σ̈ W_v is feasible where
(1 − σ̇²) m_s + σ̇² m_n ≥ |σ̈| κ, with the least margins m_s, m_n of the static and nominal
wrenches over the span and the largest κ = max over facets |c·S⁺W_v| (the margin is concave
in the wrench, and per facet the triangle inequality). The phases' bounds contain those of
the verifier's finer windows, so a segment that passes here passes there (tested); the limits
are held to STOP_LIMIT_FRACTION of themselves, for what the verifier's finite differences of
the samples may add.
"""

from __future__ import annotations

import numpy as np

#: Stop durations tried [s], the likeliest first (the verifier tries more; one that passes here
#: passes there).
STOP_TIMES_S = (1.0, 2.0, 0.5, 4.0, 0.25)
#: The checked instants are taken in blocks this long [s] (see `stop_failures`).
STOP_BLOCK_S = 0.01
#: Equal phases a stop is cut into (a multiple of 4: the profile's switches at T/4 and 3T/4).
PHASES = 16
#: Share of the cable limits the stop's conditions are held to (the verifier holds the stop to the
#: limits themselves; the phases here already bound more than its finer windows do).
STOP_LIMIT_FRACTION = 1.0
#: A cable slower than this is at rest [m/s] (the segment's ends; no stop needed there).
AT_REST_M_S = 1e-6


def _warp(T: float, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(nominal time passed [s], σ̇) at times f·T of a stop of length T."""
    tau = f * T
    a, b = 4.0 / (3.0 * T), 16.0 / (3.0 * T * T)
    t1, t3 = T / 4, 3 * T / 4
    s1, v1 = t1 - b * t1**3 / 6, 1 - b * t1**2 / 2
    s3, v3 = s1 + v1 * (t3 - t1) - a * (t3 - t1) ** 2 / 2, v1 - a * (t3 - t1)
    u, w = tau - t1, tau - t3
    d = np.where(tau < t1, tau - b * tau**3 / 6, np.where(tau < t3, s1 + v1 * u - a * u**2 / 2, s3 + v3 * w - a * w**2 / 2 + b * w**3 / 6))
    v = np.where(tau < t1, 1 - b * tau**2 / 2, np.where(tau < t3, v1 - a * u, v3 - a * w + b * w**2 / 2))
    return d, np.clip(v, 0.0, 1.0)


def _phases(T: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per phase: nominal time passed at its start and end [s], σ̇ at its start and end, and
    the largest |σ̈| and |σ⃛| in it."""
    f = np.linspace(0.0, 1.0, PHASES + 1)
    d, v = _warp(T, f)
    a, b = 4.0 / (3.0 * T), 16.0 / (3.0 * T * T)
    mid = 0.5 * (f[:-1] + f[1:])
    inner = (mid > 0.25) & (mid < 0.75)
    # |σ̈| rises to α over the first quarter and falls from it over the last: largest at the end
    # of a rising phase, at the start of a falling one
    acc = np.where(inner, a, np.where(mid < 0.25, a * np.minimum(1.0, 4 * f[1:]), a * np.minimum(1.0, 4 * (1 - f[:-1]))))
    jerk = np.where(inner, 0.0, b)
    return np.stack([d[:-1], d[1:]], axis=1), np.stack([v[:-1], v[1:]], axis=1), acc, jerk


class _Spans:
    """Extremes of x (K, ...) along axis 0 over windows x[k + start : k + stop + 1] for every k
    (past the end: `fill`, the rest the segment ends in), for any 0 ≤ start ≤ stop ≤ `longest`:
    a range-extreme table of x (levels of power-of-two windows, built once) read at two
    overlapping windows per k. Exact (no arithmetic), so the same as a sliding-window filter."""

    def __init__(self, x: np.ndarray, ufunc: np.ufunc, fill: float, longest: int):
        pad = np.concatenate([x, np.full((longest + 1,) + x.shape[1:], fill)], axis=0)
        levels = [pad]
        while (1 << len(levels)) <= longest + 1:
            prev, step = levels[-1], 1 << (len(levels) - 1)
            nxt = prev.copy()
            nxt[:-step] = ufunc(prev[:-step], prev[step:])
            levels.append(nxt)
        self.levels, self.ufunc, self.K, self.longest = levels, ufunc, x.shape[0], longest

    def __call__(self, start: int, stop: int) -> np.ndarray:
        assert 0 <= start <= stop <= self.longest
        lev = (stop - start + 1).bit_length() - 1
        table, K = self.levels[lev], self.K
        second = stop - (1 << lev) + 1
        return self.ufunc(table[start : start + K], table[second : second + K])


def _blocks(x: np.ndarray, b: int, reduce) -> np.ndarray:
    """x (K, ...) reduced over consecutive blocks of b rows (the last one shorter)."""
    K = x.shape[0]
    n = -(-K // b)
    pad = np.concatenate([x, np.repeat(x[-1:], n * b - K, axis=0)], axis=0)
    return reduce(pad.reshape((n, b) + x.shape[1:]), axis=1)


def stop_failures(rate_hz: float, vel: np.ndarray, acc: np.ndarray, jerk: np.ndarray, limits, margins_static: np.ndarray,
                  margins_nominal: np.ndarray, kappa: np.ndarray) -> np.ndarray:
    """Instants (K,) bool where the platform moves and no stop of STOP_TIMES_S meets the
    conditions. vel, acc, jerk (K, n): the cables' ℓ′, ℓ″, ℓ‴ [m/s, m/s², m/s³] at instants
    1/rate_hz apart, the last at rest; margins (K,) [N] of the static and nominal wrenches;
    kappa (K,) [N·s].

    The instants are taken in blocks of STOP_BLOCK_S: each block keeps its largest |ℓ′|, |ℓ″|,
    |ℓ‴|, κ and least margins, and a stop from anywhere in a block is checked against the
    blocks its phases can reach from any of the block's instants (one block more at each end),
    so the verdict of a block holds for each of its instants."""
    V = STOP_LIMIT_FRACTION * limits.cable_speed_max_m_s
    A = STOP_LIMIT_FRACTION * limits.cable_accel_max_m_s2
    J = STOP_LIMIT_FRACTION * limits.cable_jerk_max_m_s3
    K = vel.shape[0]
    b = max(1, int(round(STOP_BLOCK_S * rate_hz)))
    rb = rate_hz / b  # blocks per second
    x1, x2, x3 = (_blocks(np.abs(x), b, np.max) for x in (vel, acc, jerk))
    ms_b, mn_b = _blocks(margins_static, b, np.min), _blocks(margins_nominal, b, np.min)
    k_b = _blocks(kappa, b, np.max)
    failed = np.any(x1 > AT_REST_M_S, axis=1)
    phases = {T: _phases(T) for T in STOP_TIMES_S}
    # blocks reached from a block's first to its last instant, per stop and phase
    reach = {T: [(int(np.floor(spans[p, 0] * rb)), int(np.ceil(spans[p, 1] * rb)) + 1) for p in range(PHASES)]
             for T, (spans, *_) in phases.items()}
    longest = max(i1 for r in reach.values() for _, i1 in r)
    tables: list[_Spans] | None = None
    for T in STOP_TIMES_S:
        if not failed.any():
            break
        if tables is None:
            tables = [_Spans(x, np.maximum, 0.0, longest) for x in (x1, x2, x3, k_b)]
            tables += [_Spans(x, np.minimum, np.inf, longest) for x in (ms_b, mn_b)]
        t1, t2, t3, t_k, t_ms, t_mn = tables
        _, sd, sa, sj = phases[T]
        ok = np.ones_like(failed)
        for p, (i0, i1) in enumerate(reach[T]):
            W1, W2, W3 = t1(i0, i1), t2(i0, i1), t3(i0, i1)
            v = sd[p, 0]  # σ̇ decreases: its largest in the phase is at the start
            ok &= (np.all(W1 * v <= V, axis=1) & np.all(W2 * v**2 + W1 * sa[p] <= A, axis=1)
                   & np.all(W3 * v**3 + 3 * W2 * v * sa[p] + W1 * sj[p] <= J, axis=1))
            ms, mn, k = t_ms(i0, i1), t_mn(i0, i1), t_k(i0, i1)
            for vv in sd[p]:  # (1 − σ̇²) m_s + σ̇² m_n is linear in σ̇²: its least at an end of the phase
                ok &= (1 - vv**2) * ms + vv**2 * mn >= sa[p] * k
        failed &= ~ok
    moving = np.any(np.abs(vel) > AT_REST_M_S, axis=1)
    return np.repeat(failed, b)[:K] & moving


def stop_tension_terms(rig, limits, S: np.ndarray, w_nominal: np.ndarray, w_static: np.ndarray, w_velocity: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The tension terms of `stop_failures` at K instants: the margins [N] of the static and
    nominal wrenches and κ = max over facets |c·S⁺W_v| — exact where cheap bounds
    (margin ≥ h − ‖t₀ − t_mid‖∞ with the mid-range tensions t₀; κ ≤ ‖S⁺W_v‖∞, since Σ|c| = 1)
    do not already pass the gentlest stop, those bounds elsewhere (never optimistic).
    S (K, 6, n); wrenches (K, 6)."""
    from ..physics.feasibility import tension_margins_from_particular, tension_margins_from_wrenches
    from ..physics.statics import nullspace_bases_from_structure_matrices, tensions_particular

    lo, hi = limits.tension_min_N, limits.tension_max_N
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    ones = S.sum(axis=-1)
    ms = half - np.abs(tensions_particular(S, w_static - mid * ones)).max(axis=-1)
    mn = half - np.abs(tensions_particular(S, w_nominal - mid * ones)).max(axis=-1)
    p_v = tensions_particular(S, w_velocity)
    kappa = np.abs(p_v).max(axis=-1)
    weak = np.flatnonzero(np.minimum(ms, mn) < (4.0 / (3.0 * max(STOP_TIMES_S))) * kappa)
    if weak.size:
        Sw = S[weak]
        ms[weak] = tension_margins_from_wrenches(Sw, w_static[weak], lo, hi)
        mn[weak] = tension_margins_from_wrenches(Sw, w_nominal[weak], lo, hi)
        kappa[weak] = half - tension_margins_from_particular(nullspace_bases_from_structure_matrices(Sw), p_v[weak] + mid, lo, hi)
    return ms, mn, kappa
