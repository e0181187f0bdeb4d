"""Safe stops: from every sample of a track, a jerk-limited stop along the path within the cable
speed, acceleration and jerk limits and with tensions in [t_min, t_max] (a tension-rate limit,
when set, is not checked for the stop), with its stopping time and distance.

The stop follows the track's own path by slowing its clock: the platform is at the nominal
state of time σ(τ), with σ̇ going from 1 to 0 in a jerk-limited three-phase profile of length T
(σ⃛ = −β for T/4, σ̈ = −α for T/2, σ⃛ = +β for T/4; α = 4/(3T), β = 16/(3T²), so the stop covers
T/2 of nominal time). Then, with ℓ the nominal cable lengths as functions of nominal time,

    cable speed  ℓ' σ̇,   acceleration  ℓ'' σ̇² + ℓ' σ̈,   jerk  ℓ''' σ̇³ + 3 ℓ'' σ̇ σ̈ + ℓ' σ⃛

and the required wrench is w = w_s + σ̇² (w_n − w_s) + σ̈ W_v (static, nominal, and the inertial
wrench of accelerating along the velocity), so the tensions

    t = t_s + σ̇² (t_n − t_s) + σ̈ S⁺ W_v

hold it exactly (S t = w) — a certificate: if they lie in [t_min, t_max] the stop is
tension-feasible. t_n are the track's tensions, t_s the bounded-QP static tensions.
Cable speed, acceleration and jerk are bounded over the whole stop: between consecutive
checked instants (`stop_instants`) the nominal |ℓ'|, |ℓ''|, |ℓ'''| are taken at their worst
over the samples the stop passes, and σ̇, |σ̈|, |σ⃛| at their worst over the window, so
nothing peaks unchecked.
The tension certificate is evaluated at the instants (the nominal sample at or before each σ).
Each sample gets the shortest T of STOP_TIMES_S that passes. Samples at rest need no stop.
Everything is computed from the samples and the rig alone (the verifier's own
`planner.verification.rigid_body`), so `planner.verification.verify` runs it on
any track, including one read back from an MCAP file.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.arrays import norms
from .rigid_body import RigArrays

#: Stop durations tried, shortest first [s].
STOP_TIMES_S = (0.05, 0.08, 0.12, 0.18, 0.25, 0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 3.0, 4.0)
_E = 1e-6
#: Fractions of T where every stop is checked (both sides of the jerk switches at T/4, 3T/4).
STOP_INSTANTS = np.array([_E, 1 / 8, 1 / 4 - _E, 1 / 4 + _E, 3 / 8, 1 / 2, 5 / 8, 3 / 4 - _E, 3 / 4 + _E, 7 / 8, 1 - _E])
#: Checked instants per second of stop (at least STOP_INSTANTS): narrow windows keep the
#: worst-over-window bounds tight on long stops.
INSTANTS_PER_S = 60
#: Windows per block of the stop check: a sample failing in a block skips the rest.
BLOCK_INSTANTS = 12
#: A sample whose fastest cable moves slower than this is at rest [m/s].
MOVING_M_S = 1e-6
#: Rounding allowed when nominal times become sample indices [samples].
INDEX_SLACK = 1e-9


def stop_instants(T: float) -> np.ndarray:
    """Fractions of a stop of length T where it is checked (always both sides of the switches)."""
    m = int(np.clip(np.ceil(T * INSTANTS_PER_S), STOP_INSTANTS.size, 600))
    return np.unique(np.concatenate([STOP_INSTANTS, np.linspace(_E, 1 - _E, m)]))


@dataclass(frozen=True)
class SafeStops:
    time_s: np.ndarray  # (K,) stopping time per sample (0 at rest, inf where none passed)
    distance_m: np.ndarray  # (K,) platform travel until rest [m]
    ok: np.ndarray  # (K,) bool

    def worst(self, t: np.ndarray) -> dict:
        """The longest and farthest stops and the failures, with their times and sample indices."""
        k = int(np.argmax(np.where(np.isfinite(self.time_s), self.time_s, -1.0)))
        kd = int(np.argmax(np.where(np.isfinite(self.distance_m), self.distance_m, -1.0)))
        bad = np.flatnonzero(~self.ok)
        return {
            "max_stop_time_s": float(self.time_s[k]), "at_time_s": float(t[k]), "at_index": k,
            "max_stop_distance_m": float(self.distance_m[kd]), "distance_at_time_s": float(t[kd]),
            "failed_samples": int(bad.size), "first_failure_time_s": None if bad.size == 0 else float(t[bad[0]]),
            "first_failure_index": None if bad.size == 0 else int(bad[0]),
        }


def warp_states(T: float | np.ndarray, f: np.ndarray) -> tuple[np.ndarray, ...]:
    """(Δσ, σ̇, σ̈, σ⃛) at times f·T of a stop of length T (T and f broadcast together)."""
    tau = T * f
    a, b = 4 / (3 * T), 16 / (3 * T**2)
    t1, t3 = T / 4, 3 * T / 4
    # phase A: 0..T/4
    dA, vA, aA, jA = tau - b * tau**3 / 6, 1 - b * tau**2 / 2, -b * tau, -b
    s1, v1 = t1 - b * t1**3 / 6, 1 - b * t1**2 / 2
    u = tau - t1
    dB, vB, aB = s1 + v1 * u - a * u**2 / 2, v1 - a * u, -a
    s3, v3 = s1 + v1 * (t3 - t1) - a * (t3 - t1) ** 2 / 2, v1 - a * (t3 - t1)
    w = tau - t3
    dC, vC, aC = s3 + v3 * w - a * w**2 / 2 + b * w**3 / 6, v3 - a * w + b * w**2 / 2, -a + b * w
    inA, inB = tau < t1, tau < t3
    d = np.where(inA, dA, np.where(inB, dB, dC))
    v = np.where(inA, vA, np.where(inB, vB, vC))
    acc = np.where(inA, aA, np.where(inB, aB, aC))
    j = np.where(inA, jA, np.where(inB, 0.0, b))
    return d, np.maximum(v, 0.0), acc * np.ones_like(tau), j * np.ones_like(tau)


def sparse_table(x: np.ndarray, longest: int) -> np.ndarray:
    """Range-maximum table along axis 0 for windows of up to `longest` rows: level L holds
    max(x[i : i + 2^L]) (clipped at the end); (levels, *x.shape)."""
    out = [x]
    while (1 << len(out)) <= min(longest, x.shape[0]):
        prev, step = out[-1], 1 << (len(out) - 1)
        nxt = prev.copy()
        nxt[:-step] = np.maximum(prev[:-step], prev[step:])
        out.append(nxt)
    return np.stack(out)


def window_rows(lo: np.ndarray, hi: np.ndarray, rows: int) -> tuple[np.ndarray, np.ndarray]:
    """The two rows of a flattened `sparse_table(x, longest)` ((levels · rows), ...) whose
    maximum is max(x[lo : hi + 1]) for index arrays lo ≤ hi, windows of at most `longest` rows
    (two overlapping power-of-two blocks; computed once, used for every table of that length)."""
    lev = np.floor(np.log2(hi - lo + 1)).astype(np.intp)
    return lev * rows + lo, lev * rows + hi - (1 << lev) + 1


def range_max_at(flat: np.ndarray, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
    return np.maximum(np.take(flat, ia, axis=0), np.take(flat, ib, axis=0))


@dataclass(frozen=True, eq=False)
class SafeStopPlan:
    """What every part of a track's safe-stop check shares (computed once, cheap): the nominal
    ℓ', ℓ'', ℓ''' per sample, the moving samples, the arc length and the limits. `parts` splits
    the samples into contiguous ranges, `solve` checks one range on its own (with the statics
    and tables of just that range and the 2 s a stop from it can reach), `join` puts the ranges
    together: the same result for any split, so the ranges can run in threads beside other work."""

    rig: RigArrays
    track: object
    rate: float
    speeds: np.ndarray  # (K + 1, n) |ℓ'|, ℓ'', ℓ''' with one padding row: a window may end one
    accels: np.ndarray  # sample past the last (the track ends at rest)
    jerks: np.ndarray
    moving: np.ndarray  # (M,) indices of the moving samples
    need: np.ndarray  # (K,) bool: samples a stop can pass (moving ones and up to `reach` after)
    arc: np.ndarray  # (K,) platform path length [m]
    reach: int
    longest: int
    V: float
    A: float
    J: float
    lo: float
    hi: float

    @classmethod
    def from_track(cls, rig: RigArrays, limits: dict, track, *, margin: float = 0.0) -> SafeStopPlan:
        """`limits` as a dict; the track's time base must be uniform (verification checks it first)."""
        K = np.asarray(track.t).size
        rate = float(track.rate_hz)
        # the nominal first derivative ℓ' and, by differences of the samples, the second and third
        # (the same for a track read back from a file)
        speeds = np.asarray(track.speeds, dtype=float)
        accels = np.gradient(speeds, 1.0 / rate, axis=0) if K > 2 else np.zeros_like(speeds)
        jerks = np.gradient(accels, 1.0 / rate, axis=0) if K > 2 else np.zeros_like(speeds)
        moving = np.flatnonzero(np.abs(speeds).max(axis=1) > MOVING_M_S)
        reach = int(np.ceil(max(STOP_TIMES_S) / 2 * rate)) + 1
        count = np.zeros(K + 1, dtype=np.int64)  # moving samples before each index
        count[moving + 1] = 1
        count = np.cumsum(count)
        need = count[1:] > count[np.maximum(np.arange(1, K + 1) - reach, 0)]  # one moving in the last `reach`
        arc = np.concatenate([[0.0], np.cumsum(norms(np.diff(np.asarray(track.p), axis=0)))])
        # the longest window between two checked instants sets the tables' depth
        longest = 2 + int(np.ceil(rate * max(np.diff(warp_states(T, stop_instants(T))[0]).max() for T in STOP_TIMES_S)))
        pad = lambda x: np.abs(np.concatenate([x, x[-1:]]))  # noqa: E731
        return cls(rig=rig, track=track, rate=rate, speeds=pad(speeds), accels=pad(accels), jerks=pad(jerks), moving=moving,
                   need=need, arc=arc, reach=reach, longest=longest,
                   V=limits["cable_speed_max_m_s"], A=limits["cable_accel_max_m_s2"], J=limits["cable_jerk_max_m_s3"],
                   lo=limits["tension_min_N"] + margin, hi=limits["tension_max_N"] - margin)

    @property
    def n_samples(self) -> int:
        return self.arc.size

    def parts(self, n: int) -> list[tuple[int, int]]:
        """Up to n contiguous sample ranges [a, b) covering the track, with equal numbers of
        moving samples."""
        K, M = self.n_samples, self.moving.size
        n = max(1, min(n, M))
        cuts = [0] + [int(self.moving[(i * M) // n]) for i in range(1, n)] + [K]
        return [(a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]

    def solve(self, part: tuple[int, int]) -> SafeStops:
        """The safe stops of the samples [a, b) (see the module docstring)."""
        a, b = part
        return _stops_in_range(self, a, b)

    def join(self, parts: list[tuple[int, int]], results: list[SafeStops]) -> SafeStops:
        K = self.n_samples
        time_s, dist, ok = np.zeros(K), np.zeros(K), np.ones(K, dtype=bool)
        for (a, b), r in zip(parts, results):
            time_s[a:b], dist[a:b], ok[a:b] = r.time_s, r.distance_m, r.ok
        return SafeStops(time_s, dist, ok)


def _accel_jerk_ok(W1, W2, W3, v, a, j, A: float, J: float) -> np.ndarray:
    """Cable acceleration ℓ″ σ̇² + ℓ′ σ̈ and jerk ℓ‴ σ̇³ + 3 ℓ″ σ̇ σ̈ + ℓ′ σ⃛ within A and J, from
    bounds W1 ≥ |ℓ′|, W2 ≥ |ℓ″|, W3 ≥ |ℓ‴| and v = σ̇, a ≥ |σ̈|, j ≥ |σ⃛| (elementwise). One
    expression for the sample screen, the cables' maxima and every cable: every term is ≥ 0
    and rounding keeps the order, so larger bounds never pass where smaller ones fail."""
    return (W2 * v**2 + W1 * a <= A) & (W3 * v**3 + 3 * W2 * v * a + W1 * j <= J)


def safe_stops_from_track(rig: RigArrays, limits: dict, track, *, margin: float = 0.0, threads: int = 1) -> SafeStops:
    """The safe stop of every sample (see the module docstring). `limits` as a dict; the track's
    time base must be uniform (verification checks it first). From
    `planner.base.parallel.PARALLEL_MIN_SAMPLES` moving samples, in `threads` threads."""
    from ..base.parallel import thread_map, threads_for

    plan = SafeStopPlan.from_track(rig, limits, track, margin=margin)
    parts = plan.parts(threads_for(plan.moving.size, threads))
    return plan.join(parts, thread_map(plan.solve, parts, threads))


def _stops_in_range(plan: SafeStopPlan, a: int, b: int) -> SafeStops:
    from .rigid_body import bounded_tensions, particular_tensions, required_wrenches, rotations_from_quaternions, structure_matrices

    track, rig, rate, K = plan.track, plan.rig, plan.rate, plan.n_samples
    V, A, J, lo, hi = plan.V, plan.A, plan.J, plan.lo, plan.hi
    time_s, dist, ok = np.zeros(b - a), np.zeros(b - a), np.ones(b - a, dtype=bool)
    todo = plan.moving[(plan.moving >= a) & (plan.moving < b)]
    if todo.size == 0:
        return SafeStops(time_s, dist, ok)
    # the rows a stop from [a, b) can reach: [a, e) and the padding row after them
    e = min(K, b + plan.reach + 1)
    rows = e - a + 1
    # static tensions t_s and S⁺W_v, only where a stop can pass
    idx = a + np.flatnonzero(plan.need[a:e])
    Rm, pm = rotations_from_quaternions(np.asarray(track.q)[idx]), np.asarray(track.p)[idx]
    S = structure_matrices(rig, Rm, pm)
    n = plan.speeds.shape[1]
    t_s, P_v = np.zeros((e - a, n)), np.zeros((e - a, n))
    static_ok = np.zeros(e - a, dtype=bool)
    t_s[idx - a], static_ok[idx - a] = bounded_tensions(S, required_wrenches(rig, Rm), lo, hi)
    W_v = required_wrenches(rig, Rm, acc=np.asarray(track.v)[idx], alpha=np.asarray(track.omega)[idx], gravity=False)
    P_v[idx - a] = particular_tensions(S, W_v)
    t_s = np.where(static_ok[:, None], t_s, np.nan)
    t_n = np.asarray(track.tensions)[a:e]
    # one gather per instant: [t_s, t_n, S⁺W_v] per sample; NaN marks samples without a
    # feasible static distribution, so every comparison with them fails
    TEN = np.stack([t_s, t_n, P_v], axis=1)  # (rows − 1, 3, n)
    # and their extremes over the cables, for the screen: [min t_s, max t_s, min t_n, max t_n, max |S⁺W_v|]
    TEN_X = np.stack([t_s.min(axis=1), t_s.max(axis=1), t_n.min(axis=1), t_n.max(axis=1), np.abs(P_v).max(axis=1)], axis=1)
    ten_eps = 1e-9 * max(1.0, abs(lo), abs(hi))  # far above the rounding of a three-term sum
    # window-maximum tables of |ℓ'|, |ℓ''|, |ℓ'''| per cable, and of their maxima over the cables
    local = [x[a : e + 1] for x in (plan.speeds, plan.accels, plan.jerks)]
    W1t, W2t, W3t = (sparse_table(x, plan.longest).reshape(-1, n) for x in local)
    X1t, X2t, X3t = (sparse_table(x.max(axis=1), plan.longest).ravel() for x in local)
    time_s[todo - a], dist[todo - a], ok[todo - a] = np.inf, np.inf, False
    arc = plan.arc

    for T in STOP_TIMES_S:
        if todo.size == 0:
            break
        d, sv, sa, sj = warp_states(T, stop_instants(T))  # the same for every sample
        m = d.size
        # the first window holds the sample itself, so its own |ℓ'|, |ℓ''|, |ℓ'''| are lower
        # bounds of that window's maxima: whoever fails the first window with them fails it
        # anyway, without a gather (the jerk of a short stop, |ℓ'| 16/(3T²), rules out most)
        a0, j0 = max(abs(sa[0]), abs(sa[1])), max(abs(sj[0]), abs(sj[1]))
        s1, s2, s3 = plan.speeds[todo], plan.accels[todo], plan.jerks[todo]
        first = ((s1 * sv[0] <= V) & _accel_jerk_ok(s1, s2, s3, sv[0], a0, j0, A, J)).all(axis=1)
        if np.floor(d[0] * rate + INDEX_SLACK) != 0:  # (the first instant past the sample: no screen)
            first[:] = True
        alive = np.flatnonzero(first)  # candidates (into todo) that pass every block so far
        # blocks of instants in stop order: a sample that fails early is not gathered further
        for w0 in range(0, m - 1, BLOCK_INSTANTS):
            if alive.size == 0:
                break
            w1 = min(w0 + BLOCK_INSTANTS, m - 1)
            kk = todo[alive]
            # nominal samples at the instants w0..w1 (sample k is at t = k / rate)
            j = np.maximum.accumulate(np.clip(np.floor(kk[:, None] + d[None, w0 : w1 + 1] * rate + INDEX_SLACK).astype(int), 0, K - 1), axis=1)
            ia, ib = window_rows(j[:, :-1] - a, j[:, 1:] + 1 - a, rows)  # windows [j_m, j_{m+1} + 1], inclusive
            v_l = sv[None, w0:w1]  # σ̇ decreases: its window maximum is at the left instant
            a_m = np.maximum(np.abs(sa[w0:w1]), np.abs(sa[w0 + 1 : w1 + 1]))[None, :]  # σ̈ piecewise linear
            j_m = np.maximum(np.abs(sj[w0:w1]), np.abs(sj[w0 + 1 : w1 + 1]))[None, :]  # σ⃛ constant in between
            last = w1 == m - 1
            inst = slice(w0, w1 + 1) if last else slice(w0, w1)
            ji = (j if last else j[:, :-1]) - a
            coef = np.stack([1.0 - sv[inst] ** 2, sv[inst] ** 2, sa[inst]], axis=-1)  # (instants, 3)
            # speed, exactly with the cables' maximum (a product by σ̇ ≥ 0 keeps the order)
            X1 = range_max_at(X1t, ia, ib)
            g = np.flatnonzero(np.all(X1 * v_l <= V, axis=1))
            # screen: acceleration and jerk with the cables' maxima (passing it passes every
            # cable: `_accel_jerk_ok`), and the tensions bounded by the extremes over the cables
            # (with ten_eps for the summation order)
            X1 = X1[g]
            X2 = range_max_at(X2t, ia[g], ib[g])
            X3 = range_max_at(X3t, ia[g], ib[g])
            c0, c1, c2 = coef[None, :, 0], coef[None, :, 1], np.abs(coef[None, :, 2])
            TX = np.take(TEN_X, ji[g], axis=0)  # (g, instants, 5)
            screened = (np.all(_accel_jerk_ok(X1, X2, X3, v_l, a_m, j_m, A, J), axis=1)
                        & np.all(c0 * TX[..., 0] + c1 * TX[..., 2] - c2 * TX[..., 4] >= lo + ten_eps, axis=1)
                        & np.all(c0 * TX[..., 1] + c1 * TX[..., 3] + c2 * TX[..., 4] <= hi - ten_eps, axis=1))
            good = np.zeros(alive.size, dtype=bool)
            good[g[screened]] = True
            # the others cable by cable (the check itself)
            g = g[~screened]
            if g.size:
                W1, W2, W3 = (range_max_at(Wt, ia[g], ib[g]) for Wt in (W1t, W2t, W3t))
                g = g[np.all(_accel_jerk_ok(W1, W2, W3, v_l[..., None], a_m[..., None], j_m[..., None], A, J), axis=(1, 2))]
                # tensions at the instants w0..w1−1 (and the last one with the last block): the
                # nominal sample at or before each σ
                ten = np.einsum("kiqn,iq->kin", np.take(TEN, ji[g], axis=0), coef)
                good[g[np.all((ten >= lo) & (ten <= hi), axis=(1, 2))]] = True
            alive = alive[good]
            if last:
                jend = j[good, -1]
        passed = np.zeros(todo.size, dtype=bool)
        passed[alive] = True
        k = todo[passed]
        time_s[k - a] = T
        if alive.size:
            dist[k - a] = arc[jend] - arc[k]
        ok[k - a] = True
        todo = todo[~passed]
    return SafeStops(time_s, dist, ok)
