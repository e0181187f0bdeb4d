"""Safe stops: from every sample of a track, a jerk-limited stop along the path within the cable
speed, acceleration and jerk limits and with tensions in [t_min, t_max] (a tension-rate limit,
when set, is not checked for the stop), with its stopping time and distance.

The stop follows the track's own path by slowing its clock: the platform is at the nominal
state of time σ(τ), with σ̇ going from 1 to 0 in a jerk-limited three-phase profile of length T
(σ⃛ = −β for T/4, σ̈ = −α for T/2, σ⃛ = +β for T/4; α = 4/(3T), β = 16/(3T²), so the stop covers
T/2 of nominal time). Then, with ℓ the nominal cable lengths as functions of nominal time,

    cable speed  ℓ' σ̇,   acceleration  ℓ'' σ̇² + ℓ' σ̈,   jerk  ℓ''' σ̇³ + 3 ℓ'' σ̇ σ̈ + ℓ' σ⃛

and the required wrench is w = w_s + σ̇² (w_n − w_s) + σ̈ W_v (static, nominal, and the inertial
wrench of accelerating along the velocity). The stop is tension-feasible when that wrench can
be held with tensions in [t_min, t_max]: it lies in the zonotope of the box, checked exactly at
every instant against the facets (`zonotope`, in newtons of margin), with the particular
tensions S⁺w_s, the track's own t_n and S⁺W_v: per facet c·t = (1 − σ̇²) c·S⁺w_s + σ̇² c·t_n +
σ̈ c·S⁺W_v. This assumes what the MCAP contract asks of a player: during a stop its controller
redistributes the tensions within [t_min, t_max] every cycle (for example with the bounded
QP of `planner.physics.distribution`), rather than keeping a fixed combination. A screen with
the margins m_s, m_n of w_s, w_n and κ = max_c |c·S⁺W_v| passes most samples without the
facets: (1 − σ̇²) m_s + σ̇² m_n ≥ |σ̈| κ bounds every facet (triangle inequality).
Cable speed, acceleration and jerk are bounded over the whole stop: between consecutive
checked instants (`stop_instants`) the nominal |ℓ'|, |ℓ''|, |ℓ'''| are taken at their worst
over the samples the stop passes, and σ̇, |σ̈|, |σ⃛| at their worst over the window, so
nothing peaks unchecked. The wrench is checked at the instants (the nominal sample at or
before each σ). A stop whose nominal time reaches a rest of the track (every cable at rest:
the end of a segment, with zero acceleration there) ends there: the platform holds that pose.
Each sample gets the shortest T of STOP_TIMES_S that passes. Samples at rest need no stop.
Everything is computed from the samples and the rig alone (the verifier's own
`planner.verification.rigid_body`), so `planner.verification.verify` runs it on
any track, including one read back from an MCAP file.
"""

from __future__ import annotations

import functools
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
#: Stops whose tensions are checked against the facets at once (bounds the temporaries).
TENSION_BLOCK = 2048


def stop_reach(rate: float) -> int:
    """Samples of nominal time the longest stop from a sample can pass (at `rate` Hz)."""
    return int(np.ceil(max(STOP_TIMES_S) / 2 * rate)) + 1


def stop_instants(T: float) -> np.ndarray:
    """Fractions of a stop of length T where it is checked (always both sides of the switches)."""
    m = int(np.clip(np.ceil(T * INSTANTS_PER_S), STOP_INSTANTS.size, 600))
    return np.unique(np.concatenate([STOP_INSTANTS, np.linspace(_E, 1 - _E, m)]))


@dataclass(frozen=True)
class SafeStops:
    time_s: np.ndarray  # (K,) stopping time per sample (0 at rest, inf where none passed)
    distance_m: np.ndarray  # (K,) platform travel until rest [m]
    ok: np.ndarray  # (K,) bool

    @classmethod
    def concat(cls, parts: list[SafeStops]) -> SafeStops:
        """The stops of consecutive ranges of samples, in order, as one."""
        return cls(np.concatenate([p.time_s for p in parts]), np.concatenate([p.distance_m for p in parts]),
                   np.concatenate([p.ok for p in parts]))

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


@functools.cache
def stop_profile(T: float) -> tuple[np.ndarray, ...]:
    """`warp_states` at the checked instants of a stop of length T (computed once; read-only)."""
    out = warp_states(T, stop_instants(T))
    [x.setflags(write=False) for x in out]
    return out


def sparse_table(x: np.ndarray, longest: int) -> np.ndarray:
    """Range-maximum table along axis 0 for windows of up to `longest` rows: level L holds
    max(x[i : i + 2^L]) (clipped at the end); (levels, *x.shape)."""
    levels = 1
    while (1 << levels) <= min(longest, x.shape[0]):
        levels += 1
    out = np.empty((levels,) + x.shape, dtype=x.dtype)  # filled in place (no list to stack)
    out[0] = x
    for lev in range(1, levels):
        prev, nxt, step = out[lev - 1], out[lev], 1 << (lev - 1)
        nxt[-step:] = prev[-step:]
        np.maximum(prev[:-step], prev[step:], out=nxt[:-step])
    return out


def window_rows(lo: np.ndarray, hi: np.ndarray, rows: int) -> tuple[np.ndarray, np.ndarray]:
    """The two rows of a flattened `sparse_table(x, longest)` ((levels · rows), ...) whose
    maximum is max(x[lo : hi + 1]) for index arrays lo ≤ hi, windows of at most `longest` rows
    (two overlapping power-of-two blocks; computed once, used for every table of that length)."""
    n = hi - lo + 1
    lev = np.take(np.floor(np.log2(np.arange(1, n.max() + 1))).astype(np.intp), n - 1)  # floor(log2 n), from a table
    return lev * rows + lo, lev * rows + hi - (1 << lev) + 1


def range_max_at(flat: np.ndarray, ia: np.ndarray, ib: np.ndarray) -> np.ndarray:
    return np.maximum(np.take(flat, ia, axis=0), np.take(flat, ib, axis=0))


@dataclass(frozen=True, eq=False)
class SafeStopPlan:
    """What every part of a track's safe-stop check shares (computed once, cheap): the nominal
    ℓ', ℓ'', ℓ''' per sample, the moving samples and the limits. `parts` (and `fixed_parts`) split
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
    rest_at: np.ndarray  # (K,) the first sample at rest at or after each sample (K − 1 if none)
    reach: int
    longest: int
    V: float
    A: float
    J: float
    lo: float
    hi: float
    K: int = 0  # the track's samples
    offset: int = 0  # the sample of the tables' first row (a plan of a window of the track)

    @classmethod
    def from_track(cls, rig: RigArrays, limits: dict, track, *, margin: float = 0.0, window: tuple[int, int] | None = None) -> SafeStopPlan:
        """`limits` as a dict; the track's time base must be uniform (verification checks it first).
        With a `window` [w0, w1): the tables of just those samples, for ranges [a, b) of stops with
        w0 ≤ a − reach − 2 (or 0), b + reach + 4 ≤ w1 (or K): their stops are the whole track's."""
        K = np.asarray(track.t).size
        w0, w1 = window or (0, K)
        rate = float(track.rate_hz)
        # the nominal first derivative ℓ' and, by differences of the samples, the second and third
        # (the same for a track read back from a file)
        speeds = np.asarray(track.speeds, dtype=float)[w0:w1]
        accels = np.gradient(speeds, 1.0 / rate, axis=0) if K > 2 else np.zeros_like(speeds)
        jerks = np.gradient(accels, 1.0 / rate, axis=0) if K > 2 else np.zeros_like(speeds)
        n = w1 - w0
        moving = np.flatnonzero(np.abs(speeds).max(axis=1) > MOVING_M_S)
        reach = stop_reach(rate)
        count = np.zeros(n + 1, dtype=np.int64)  # moving samples before each index
        count[moving + 1] = 1
        count = np.cumsum(count)
        need = count[1:] > count[np.maximum(np.arange(1, n + 1) - reach, 0)]  # one moving in the last `reach`
        at_rest = np.ones(n, dtype=bool)
        at_rest[moving] = False
        # (none at or after: K − 1, which no stop's nominal sample exceeds)
        rest_at = np.minimum.accumulate(np.where(at_rest, np.arange(w0, w1), K - 1)[::-1])[::-1]
        # the longest window between two checked instants sets the tables' depth
        longest = 2 + int(np.ceil(rate * max(np.diff(stop_profile(T)[0]).max() for T in STOP_TIMES_S)))
        pad = (lambda x: np.abs(np.concatenate([x, x[-1:]]))) if w1 == K else np.abs  # noqa: E731
        return cls(rig=rig, track=track, rate=rate, speeds=pad(speeds), accels=pad(accels), jerks=pad(jerks), moving=moving + w0,
                   need=need, rest_at=rest_at, reach=reach, longest=longest,
                   V=limits["cable_speed_max_m_s"], A=limits["cable_accel_max_m_s2"], J=limits["cable_jerk_max_m_s3"],
                   lo=limits["tension_min_N"] + margin, hi=limits["tension_max_N"] - margin, K=K, offset=w0)

    @property
    def n_samples(self) -> int:
        return self.K

    def parts(self, n: int) -> list[tuple[int, int]]:
        """Up to n contiguous sample ranges [a, b) covering the track, with equal numbers of
        moving samples."""
        K, M = self.n_samples, self.moving.size
        n = max(1, min(n, M))
        cuts = [0] + [int(self.moving[(i * M) // n]) for i in range(1, n)] + [K]
        return [(a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]

    def fixed_parts(self, size: int) -> list[tuple[int, int]]:
        """The ranges [a, b) of `size` samples from sample 0 (the last one shorter): fixed by the
        track's length alone, so a range's stops are a function of the samples it reads."""
        K = self.n_samples
        return [(a, min(K, a + size)) for a in range(0, max(K, 1), size)]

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


#: Samples between the anchors from which the platform's path length is summed.
ARC_ANCHOR = 1024


def path_lengths(p: np.ndarray, k: np.ndarray, j: np.ndarray) -> np.ndarray:
    """The platform's path length [m] from sample k to sample j ≥ k (elementwise) of the
    positions p (K, 3): the steps summed from fixed anchors every ARC_ANCHOR samples, so a
    length has the same bits whichever range of samples asks for it (and reads no sample
    before the anchor at or below k)."""
    if k.size == 0:
        return np.zeros(0)
    A = ARC_ANCHOR
    lo, hi = (int(k.min()) // A) * A, int(j.max())
    steps = norms(np.diff(p[lo : hi + 1], axis=0))  # steps[i]: from sample lo + i to lo + i + 1
    n_blocks = (hi - lo) // A + 1  # up to the block of hi (also when hi is an anchor itself)
    padded = np.zeros(n_blocks * A)
    padded[: steps.size] = steps
    cs = np.cumsum(padded.reshape(n_blocks, A), axis=1)  # cs[b, i]: from anchor lo + bA to sample lo + bA + i + 1

    def since_anchor(x: np.ndarray) -> np.ndarray:
        blk, r = np.divmod(x - lo, A)
        return np.where(r > 0, cs[blk, np.maximum(r - 1, 0)], 0.0)

    bk, bj = (k - lo) // A, (j - lo) // A
    sk, sj = since_anchor(k), since_anchor(j)
    out = cs[bk, -1] - sk  # to the anchor after k, then the blocks in between, in order
    for m in range(1, int((bj - bk).max(initial=0))):
        out = out + np.where(bk + m < bj, cs[np.minimum(bk + m, n_blocks - 1), -1], 0.0)
    return np.where(bj > bk, out + sj, sj - sk)


def _stops_in_range(plan: SafeStopPlan, a: int, b: int) -> SafeStops:
    from .rigid_body import rotations_from_quaternions, structure_matrices
    from .stop_statics import stop_statics
    from .zonotope import facet_values, facet_vectors, margins

    track, rig, rate, K = plan.track, plan.rig, plan.rate, plan.n_samples
    V, A, J, lo, hi = plan.V, plan.A, plan.J, plan.lo, plan.hi
    time_s, dist, ok = np.zeros(b - a), np.zeros(b - a), np.ones(b - a, dtype=bool)
    todo = plan.moving[(plan.moving >= a) & (plan.moving < b)]
    if todo.size == 0:
        return SafeStops(time_s, dist, ok)
    # the rows a stop from [a, b) can reach: [a, e) and the padding row after them
    e = min(K, b + plan.reach + 1)
    rows = e - a + 1
    # particular tensions of the static wrench and of the velocity wrench W_v, and the track's
    # own tensions (a particular solution of the nominal wrench), only where a stop can pass
    o = plan.offset  # the tables' rows are samples from o on
    idx = a + np.flatnonzero(plan.need[a - o : e - o])
    n = plan.speeds.shape[1]
    P = np.zeros((e - a, 3, n))  # [S⁺w_s, t_n, S⁺W_v] per sample
    P[:, 1] = np.asarray(track.tensions)[a:e]
    # with one factorisation of S Sᵀ per sample: S⁺w_s, S⁺W_v, S⁺(S t_n) and S⁺(S 1)
    X = stop_statics(rig, np.asarray(track.q)[idx], np.asarray(track.p)[idx], np.asarray(track.v)[idx], np.asarray(track.omega)[idx], P[idx - a, 1])
    P[idx - a, 0], P[idx - a, 2] = X[..., 0], X[..., 1]

    def structure(rows: np.ndarray) -> np.ndarray:
        """S of the samples a + rows (the few that the facets are needed for)."""
        return structure_matrices(rig, rotations_from_quaternions(np.asarray(track.q)[a + rows]), np.asarray(track.p)[a + rows])

    # the screen of the stop's tensions per sample: the margins [N] of the static and nominal
    # wrenches in the box [lo, hi] and κ = max over the facets of |c·S⁺W_v|. First bounds that
    # need no facets (margin ≥ h − ‖t₀ − t_mid‖∞ with the mid-range tensions t₀ = S⁺(w − S t_mid)
    # of the wrench; κ ≤ ‖S⁺W_v‖∞, since Σ|c| = 1), exact values only for the samples a screen
    # then needs
    mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
    MX = np.full((e - a, 3), np.nan)  # (rows − 1, 3): [m_s, m_n, κ]
    for q, x in ((0, X[..., 0]), (1, X[..., 2])):
        MX[idx - a, q] = half - np.abs(x - mid * X[..., 3]).max(axis=-1)
    MX[idx - a, 2] = np.abs(P[idx - a, 2]).max(axis=-1)
    exact = np.zeros(e - a, dtype=bool)

    def make_exact(rows: np.ndarray) -> None:
        rows = rows[~exact[rows]]
        if rows.size:
            shifted = P[rows] + np.array([0.0, 0.0, mid])[None, :, None]  # κ = h − margin of S⁺W_v + t_mid
            m = margins(structure(rows), shifted, lo, hi)
            MX[rows, 0], MX[rows, 1], MX[rows, 2] = m[:, 0], m[:, 1], half - m[:, 2]
            exact[rows] = True

    ten_eps = 1e-9 * max(1.0, abs(lo), abs(hi))  # far above the rounding of a three-term sum

    def stop_tensions_ok(ji: np.ndarray, coef: np.ndarray) -> np.ndarray:
        """Exactly: is the stop's wrench (1 − σ̇²) w_s + σ̇² w_n + σ̈ W_v, at the nominal sample
        ji (g, instants) of each instant, in the zonotope of [lo, hi]? coef (instants, 3).
        In blocks of TENSION_BLOCK stops (the facets of a sample are ~12 KB)."""
        return np.concatenate([stop_tensions_block(ji[i : i + TENSION_BLOCK], coef) for i in range(0, ji.shape[0], TENSION_BLOCK)])

    def stop_tensions_block(ji: np.ndarray, coef: np.ndarray) -> np.ndarray:
        u, inv = np.unique(ji, return_inverse=True)
        c, Ks, valid = facet_vectors(structure(u))
        E = facet_values(c, Ks, P[u] - np.array([mid, mid, 0.0])[None, :, None])  # (u, 3, 126)
        v = np.einsum("giqf,iq->gif", E[inv.reshape(ji.shape)], coef)
        return np.all(np.where(valid[inv.reshape(ji.shape)], np.abs(v), 0.0) <= half + ten_eps, axis=(1, 2))

    # window-maximum tables of |ℓ'|, |ℓ''|, |ℓ'''| per cable, and of their maxima over the cables
    local = [x[a - o : e + 1 - o] for x in (plan.speeds, plan.accels, plan.jerks)]
    W1t, W2t, W3t = (sparse_table(x, plan.longest).reshape(-1, n) for x in local)
    Xt = sparse_table(np.stack([x.max(axis=1) for x in local], axis=-1), plan.longest).reshape(-1, 3)  # [|ℓ'|, |ℓ''|, |ℓ'''|] per row
    localT = [np.ascontiguousarray(x.T) for x in local]  # (n, rows): the screen of the samples themselves
    time_s[todo - a], dist[todo - a], ok[todo - a] = np.inf, np.inf, False

    # (the arrays of the blocks below have the instants first: their reductions over the
    # instants run along the long axis, many times faster than over a short last axis)
    for T in STOP_TIMES_S:
        if todo.size == 0:
            break
        d, sv, sa, sj = stop_profile(T)  # the same for every sample
        m = d.size
        # the first window holds the sample itself, so its own |ℓ'|, |ℓ''|, |ℓ'''| are lower
        # bounds of that window's maxima: whoever fails the first window with them fails it
        # anyway, without a gather (the jerk of a short stop, |ℓ'| 16/(3T²), rules out most)
        a0, j0 = max(abs(sa[0]), abs(sa[1])), max(abs(sj[0]), abs(sj[1]))
        s1, s2, s3 = (x[:, todo - a] for x in localT)
        first = ((s1 * sv[0] <= V) & _accel_jerk_ok(s1, s2, s3, sv[0], a0, j0, A, J)).all(axis=0)
        if np.floor(d[0] * rate + INDEX_SLACK) != 0:  # (the first instant past the sample: no screen)
            first[:] = True
        alive = np.flatnonzero(first)  # candidates (into todo) that pass every block so far
        # blocks of instants in stop order: a sample that fails early is not gathered further
        for w0 in range(0, m - 1, BLOCK_INSTANTS):
            if alive.size == 0:
                break
            w1 = min(w0 + BLOCK_INSTANTS, m - 1)
            kk = todo[alive]
            # nominal samples at the instants w0..w1 (sample k is at t = k / rate), (instants, alive)
            j = np.maximum.accumulate(np.clip(np.floor(kk[None, :] + d[w0 : w1 + 1, None] * rate + INDEX_SLACK).astype(int), 0, K - 1), axis=0)
            j = np.minimum(j, plan.rest_at[kk - o][None, :])  # a stop that reaches a rest of the track ends there
            ia, ib = window_rows(j[:-1] - a, j[1:] + 1 - a, rows)  # windows [j_m, j_{m+1} + 1], inclusive
            v_l = sv[w0:w1, None]  # σ̇ decreases: its window maximum is at the left instant
            a_m = np.maximum(np.abs(sa[w0:w1]), np.abs(sa[w0 + 1 : w1 + 1]))[:, None]  # σ̈ piecewise linear
            j_m = np.maximum(np.abs(sj[w0:w1]), np.abs(sj[w0 + 1 : w1 + 1]))[:, None]  # σ⃛ constant in between
            last = w1 == m - 1
            inst = slice(w0, w1 + 1) if last else slice(w0, w1)
            ji = (j if last else j[:-1]) - a
            coef = np.stack([1.0 - sv[inst] ** 2, sv[inst] ** 2, sa[inst]], axis=-1)  # (instants, 3)
            # speed, exactly with the cables' maximum (a product by σ̇ ≥ 0 keeps the order)
            XX = range_max_at(Xt, ia, ib)  # (windows, alive, 3)
            g = np.flatnonzero(np.all(XX[..., 0] * v_l <= V, axis=0))
            # acceleration and jerk: a screen with the cables' maxima (passing it passes every
            # cable: `_accel_jerk_ok`), then cable by cable where it does not (the check itself)
            if g.size < alive.size:
                XX = XX[:, g]
            X1, X2, X3 = XX[..., 0], XX[..., 1], XX[..., 2]
            kin = np.all(_accel_jerk_ok(X1, X2, X3, v_l, a_m, j_m, A, J), axis=0)
            rest = np.flatnonzero(~kin)
            if rest.size:  # cable by cable at the windows whose screen failed (the others pass for every cable)
                w, r = np.nonzero(~_accel_jerk_ok(X1[:, rest], X2[:, rest], X3[:, rest], v_l, a_m, j_m, A, J))
                W1, W2, W3 = (range_max_at(Wt, ia[w, g[rest[r]]], ib[w, g[rest[r]]]) for Wt in (W1t, W2t, W3t))
                bad = ~np.all(_accel_jerk_ok(W1, W2, W3, v_l[w], a_m[w], j_m[w], A, J), axis=1)
                kin[rest] = True
                kin[rest[r[bad]]] = False
            g = g[kin]
            # tensions: a screen by the margins, per facet
            # |(1 − σ̇²) e_s + σ̇² e_n + σ̈ e_v| ≤ (1 − σ̇²)(h − m_s) + σ̇² (h − m_n) + |σ̈| κ, so
            # (1 − σ̇²) m_s + σ̇² m_n ≥ |σ̈| κ passes every facet (with ten_eps for the rounding);
            # where the bounds are not enough, again with the exact margins of the samples these
            # stops pass, and where that does not pass either, the stop's wrench at the instants
            # w0..w1−1 (and the last one with the last block), with the nominal sample at or
            # before each σ, against every facet (the check itself)
            c0, c1, c2 = coef[:, 0, None], coef[:, 1, None], np.abs(coef[:, 2, None])

            def tension_screen(rows: np.ndarray) -> np.ndarray:
                MM = np.take(MX, ji[:, rows], axis=0)  # (instants, g, 3)
                return np.all(c0 * MM[..., 0] + c1 * MM[..., 1] - c2 * MM[..., 2] >= ten_eps, axis=0)

            ten_ok = tension_screen(g)
            redo = np.flatnonzero(~ten_ok)
            if redo.size:
                make_exact(np.unique(ji[:, g[redo]]))
                ten_ok[redo] = tension_screen(g[redo])
                rest = redo[~ten_ok[redo]]
                if rest.size:
                    ten_ok[rest] = stop_tensions_ok(np.ascontiguousarray(ji[:, g[rest]].T), coef)
            good = np.zeros(alive.size, dtype=bool)
            good[g[ten_ok]] = True
            alive = alive[good]
            if last:
                jend = j[-1, good]
        passed = np.zeros(todo.size, dtype=bool)
        passed[alive] = True
        k = todo[passed]
        time_s[k - a] = T
        if alive.size:
            dist[k - a] = path_lengths(np.asarray(track.p), k, jend)
        ok[k - a] = True
        todo = todo[~passed]
    return SafeStops(time_s, dist, ok)
