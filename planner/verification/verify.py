"""Independent verification of a sampled track.

Trusts nothing from the planner but the samples: it takes the track arrays, the rig document
and the limits (both as JSON-able dicts, exactly what an MCAP file carries) and recomputes every
quantity with its own, deliberately plain code (this package imports the model layer, numpy and
scipy only; `lint-imports` holds it to that): rotation conversions (scipy, and quaternion
algebra for the orientation differences), inverse and forward kinematics, the structure
matrix, Newton–Euler and a static tension distribution (`rigid_body`, deliberate duplicates of
the planner's physics, tested against it), finite differences of the samples for cable speed,
acceleration and jerk, the safe-stop certificate (`safestop`), the rider, dose and
interference checks (`safety`, `interference`).

By blocks (issue 17): every per-sample check runs per fixed block of RANGE_SAMPLES samples from
sample 0, reading the block and HALO neighbours each side (the track's first and last samples
are its only true ends), and keeps reductions only: each check's worst value with the first
sample (and cable) where it occurs, the envelope's runs at the block's edges, the dose's block
means (`_block`, `safety.safety_block`). The report joins them (`safety.first_best`: the first
of the largest over the blocks in order is numpy's argmax over the whole track), so it is the
whole track's, to the bit. A block is memoized by exactly the samples it reads (`memo`), so a
recompile after an edit computes the blocks and ranges of safe stops that read the edit.

Report: {"ok", "samples", "duration_s", "checks": [{"name", "ok", "enforced", "worst", "limit",
"margin", "unit", "time_s", "cable", "message"}], "safe_stop": {...}, "safety": {...}}; `ok` is
the AND of the enforced checks (all of them today; the key stays for readers of the format).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..base.arrays import accelerations_of_points, dot, norms
from ..base.parallel import blas_single_threaded
from .checks import CheckList
from .memo import TRACK_ARRAYS, RangeMemo, direct
from .rigid_body import RigArrays, transforms_from_lengths
from .safety import msdv_step

#: FK of the lengths must reproduce every platform point within this [m].
FK_TOL_M = 1e-6
#: IK of the pose must reproduce the lengths within this [m].
IK_TOL_M = 1e-9
#: ‖S t − w‖ / ‖w‖ must stay below this.
EQUILIBRIUM_REL_TOL = 1e-6
#: First and last sample: speeds below this count as rest [m/s, rad/s].
REST_TOL = 1e-9
#: Unresolved sub-sample steps allowed in the derivative checks, relative to the largest value
#: (velocities; accelerations, whose jerk-limited steps between samples are larger).
CONSISTENCY_REL = 1e-4
ACCEL_CONSISTENCY_REL = 1e-3
#: Sample times must match k / rate within this [s].
TIME_TOL_S = 1e-9
#: Every per-sample check runs per block of RANGE_SAMPLES samples (a multiple of
#: `memo.DIGEST_BLOCK`), the safe stops per block of STOP_RANGE_SAMPLES: fixed blocks from
#: sample 0, whatever the threads, each reduced to its worst values (`_block`): the unit of an
#: incremental verification, and the memory of a long track's verification stays bounded (the
#: report is the same for any blocks: tested).
RANGE_SAMPLES = 8192
STOP_RANGE_SAMPLES = 8192
#: A track needs this many samples: the derivative checks' differences span three.
MIN_SAMPLES = 3
#: Below this |vector part| a relative rotation is taken to first order [rad / 2].
SMALL_ANGLE_RAD = 1e-12


def _rot(q: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(q).as_matrix()


def _relative_rotvecs(q1: np.ndarray, q0: np.ndarray) -> np.ndarray:
    """Rotation vectors (K, 3) of q1 ⊗ q0⁻¹ for unit quaternions (K, 4), [x, y, z, w] (scipy's
    order): the rotation from q0 to q1, angle in [0, π]. Plain quaternion algebra (scipy's
    Rotation composition costs ten times as much on a long track; tested against it)."""
    q1 = q1 / np.linalg.norm(q1, axis=-1, keepdims=True)
    q0 = q0 / np.linalg.norm(q0, axis=-1, keepdims=True)
    v1, w1, v0, w0 = q1[:, :3], q1[:, 3], -q0[:, :3], q0[:, 3]  # q0⁻¹ = (−v0, w0)
    w = w1 * w0 - np.sum(v1 * v0, axis=-1)
    v = w1[:, None] * v0 + w0[:, None] * v1 + np.cross(v1, v0)
    sign = np.where(w < 0, -1.0, 1.0)  # the shorter way round
    w, v = w * sign, v * sign[:, None]
    n = np.linalg.norm(v, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(n > SMALL_ANGLE_RAD, 2 * np.arctan2(n, w) / n, 2 / w)
    return v * scale[:, None]


@dataclass(frozen=True, eq=False)
class _Samples:
    """The arrays of a block's window of samples as the checks read them, and what several
    checks compute from them once: rate [Hz], h = 1/rate [s]; p, v, a (k, 3) of P, q (k, 4),
    omega, alpha (k, 3), in {B}; L, Ld, ten (k, n): sampled lengths, speeds, tensions; R (k, 3, 3)
    from q; P = r + p the attachment points (r (k, n, 3) the rotated attachments), L_ik = |d|
    with d = anchors − P (r and d by range: `rotated`, `cables`)."""

    rate: float
    h: float
    p: np.ndarray
    q: np.ndarray
    v: np.ndarray
    om: np.ndarray
    a: np.ndarray
    al: np.ndarray
    L: np.ndarray
    Ld: np.ndarray
    ten: np.ndarray
    R: np.ndarray
    P: np.ndarray
    L_ik: np.ndarray
    attach: np.ndarray
    anchors: np.ndarray
    same: np.ndarray  # (k,) bool: every array of the sample equals the one before (holds)

    def distinct(self, w: slice) -> tuple[np.ndarray, np.ndarray]:
        """The samples of range w that are not repeats of the one before (the range's first
        always counts) as indices into the range, and for each sample of the range the index
        of its distinct one among them: per-sample results of the distinct samples, indexed
        so, are those of every sample (each is a function of that sample's arrays alone)."""
        new = ~self.same[w]
        new[0] = True
        return np.flatnonzero(new), np.cumsum(new) - 1

    def rotated(self, w: slice) -> np.ndarray:
        """r (k, n, 3) of the samples in range w (computed as for P)."""
        return _rotated(self.R[w], self.attach)

    def cables(self, w: slice) -> np.ndarray:
        """d = anchors − P (k, n, 3) of the samples in range w."""
        return self.anchors[None] - self.P[w]


def _rotated(R: np.ndarray, attach: np.ndarray) -> np.ndarray:
    return np.swapaxes(R @ attach.T, -1, -2)


def sample_ranges(K: int, size: int | None = None) -> list[slice]:
    """Contiguous slices of at most `size` (default RANGE_SAMPLES) samples covering range(K)."""
    size = size or RANGE_SAMPLES
    return [slice(a, min(K, a + size)) for a in range(0, max(K, 1), size)]


def _repeats(arrays, K: int) -> np.ndarray:
    """(K,) bool: the sample's entries of every array (K, ...) are bit for bit those of the
    sample before (so also in the sign of zeros); the first sample is no repeat."""
    same = np.zeros(K, dtype=bool)
    same[1:] = True
    for x in arrays:
        bits = np.ascontiguousarray(x).reshape(K, -1).view(np.uint64)
        same[1:] &= np.all(bits[1:] == bits[:-1], axis=1)
    return same


def _distinct_map(s: _Samples, w: slice, fn) -> np.ndarray:
    """fn(sample indices) (per-sample results) for the samples of range w, computed for the
    distinct ones (`_Samples.distinct`) only."""
    first, inv = s.distinct(w)
    return fn(w.start + first)[inv]


def _fk_errors(rig: RigArrays, L: np.ndarray, P: np.ndarray) -> np.ndarray:
    T_fk = transforms_from_lengths(rig, L)
    P_fk = np.swapaxes(T_fk[:, :3, :3] @ rig.attach.T, -1, -2) + T_fk[:, None, :3, 3]
    return norms(P_fk - P).max(axis=-1)


def _spread(x: np.ndarray) -> np.ndarray:
    """Largest difference among the neighbours x[i±1], x[i±2] (x[i] itself excluded, so a
    corrupted sample cannot excuse itself), interior samples i = 1..K−2."""
    xp = np.concatenate([x[:1], x[:1], x, x[-1:], x[-1:]])
    n = x.shape[0]
    nb = [xp[2 + o : n + 2 + o] for o in (-2, -1, 1, 2)]
    out = np.zeros(n)
    for i in range(4):
        for j in range(i + 1, 4):
            out = np.maximum(out, norms(nb[i] - nb[j]))
    return out[1:-1]


def _equilibrium_errors(s: _Samples, rig: RigArrays, w) -> np.ndarray:
    """‖S t − w‖ / max(‖w‖, 1) of the samples w (a range or indices)."""
    R, a, al, om, ten = s.R[w], s.a[w], s.al[w], s.om[w], s.ten[w]
    u = s.cables(w) / s.L_ik[w][..., None]
    S_f = (ten[:, None, :] @ u)[:, 0, :]
    S_n = (ten[:, None, :] @ np.cross(s.rotated(w), u))[:, 0, :]
    rc = R @ rig.cg
    a_cg = accelerations_of_points(a, al, om, rc)
    f = rig.mass * a_cg - rig.mass * np.array([0.0, 0.0, -rig.gravity]) - np.array([0.0, 0.0, rig.offload])
    IB = R @ rig.inertia @ np.swapaxes(R, -1, -2)
    n_req = np.cross(rc, f) + (IB @ al[..., None])[..., 0] + np.cross(om, (IB @ om[..., None])[..., 0])
    res = np.sqrt(dot(S_f - f, S_f - f) + dot(S_n - n_req, S_n - n_req))
    scale = np.sqrt(dot(f, f) + dot(n_req, n_req))
    return res / np.maximum(scale, 1.0)


#: Neighbours a block of the verification reads on each side (inside the track): the finite
#: differences of the lengths (jerk: two before, one after), `_spread` (±2 around the central
#: differences' ±1), the onset's gradient, the repeat test (the sample before).
HALO = 3

#: The consistency checks: name, position array, its derivative, the derivative's derivative
#: (velocities: its change enters the allowance), relative tolerance, unit, what.
_CONSISTENCY = (
    ("velocity_consistency", "p", "v", "a", CONSISTENCY_REL, "m/s", "velocity matches the positions"),
    ("angular_velocity_consistency", "q", "omega", "alpha", CONSISTENCY_REL, "rad/s", "angular velocity matches the orientations"),
    ("acceleration_consistency", "v", "a", None, ACCEL_CONSISTENCY_REL, "m/s²", "acceleration matches the velocities"),
    ("angular_acceleration_consistency", "omega", "alpha", None, ACCEL_CONSISTENCY_REL, "rad/s²",
     "angular acceleration matches the angular velocities"),
)
#: The names of those checks (what a track fails when its derivatives do not match its samples).
CONSISTENCY_CHECKS = tuple(c[0] for c in _CONSISTENCY)


@dataclass(frozen=True, eq=False)
class _Track:
    """What every block of a verification reads: the track's arrays (K, ...), the rig, the rate."""

    arrays: dict
    rig: RigArrays
    rate: float
    K: int

    @property
    def h(self) -> float:
        return 1.0 / self.rate


def _block(tr: _Track, b0: int, b1: int) -> dict:
    """The per-sample checks of the samples [b0, b1), from them and HALO neighbours each side
    (the track's first and last sample are its true ends), as reductions: for each check its
    worst value with the first sample (and cable) where it occurs ((value, k, column) of
    `safety.arg_best`), per cable for the lengths, the largest |dx| of the consistency checks'
    derivatives, and `safety.safety_block`'s. A pure function of those samples, the rig and
    the rate: the unit of memoization (`memo.RangeMemo`)."""
    from .safety import arg_best, safety_block

    K, h, rig = tr.K, tr.h, tr.rig
    lo, hi = max(0, b0 - HALO), min(K, b1 + HALO)
    w = {k: tr.arrays[k][lo:hi] for k in TRACK_ARRAYS}
    n = hi - lo
    inner = slice(b0 - lo, b1 - lo)
    same = _repeats(w.values(), n)  # the window's first counts as new: per-sample results are the same
    first = np.flatnonzero(~same)
    inv = np.cumsum(~same) - 1
    R = _rot(w["q"][first])
    P = (_rotated(R, rig.attach) + w["p"][first][:, None, :])[inv]  # (n, cables, 3)
    R = R[inv]
    L_ik = norms(rig.anchors[None] - P)
    s = _Samples(rate=tr.rate, h=h, p=w["p"], q=w["q"], v=w["v"], om=w["omega"], a=w["a"], al=w["alpha"], L=w["lengths"],
                 Ld=w["speeds"], ten=w["tensions"], R=R, P=P, L_ik=L_ik, attach=rig.attach, anchors=rig.anchors, same=same)
    out: dict = {}
    out["ik_lengths"] = arg_best(np.abs(L_ik[inner] - s.L[inner]), b0)
    out["fk_pose"] = arg_best(_distinct_map(s, inner, lambda i: _fk_errors(rig, s.L[i], s.P[i])), b0)
    out["equilibrium"] = arg_best(_distinct_map(s, inner, lambda i: _equilibrium_errors(s, rig, i)), b0)
    # the samples of the block where a check over 1..K−2 (1..K−1) applies, as window rows
    d0, d1 = max(b0, 1) - lo, min(b1, K - 1) - lo
    t1 = min(b1, K) - lo

    def interior(x: np.ndarray, rows: int, offset: int = 0):
        """arg_best of x (rows of the window from row `offset`) over the rows [d0, rows)."""
        return arg_best(x[d0 - offset : rows - offset], lo + d0) if rows > d0 else None

    # lengths, and cable speed, acceleration and jerk by finite differences (zero at the ends as
    # over the whole track: the window's own ends are the track's only where lo = 0, hi = K)
    L, Lb = s.L, s.L[inner]
    cables = np.arange(L.shape[1])
    kmin, kmax = np.argmin(Lb, axis=0), np.argmax(Lb, axis=0)
    out["length_min"] = [(Lb[kmin[c], c], b0 + int(kmin[c])) for c in cables]
    out["length_max"] = [(Lb[kmax[c], c], b0 + int(kmax[c])) for c in cables]
    vel = np.gradient(L, h, axis=0, edge_order=2)
    out["cable_speed"] = arg_best(np.abs(vel[inner]), b0)
    acc = np.zeros_like(L)
    acc[1:-1] = (L[2:] - 2 * L[1:-1] + L[:-2]) / h**2
    out["cable_accel"] = arg_best(np.abs(acc[inner]), b0)
    jerk = np.zeros_like(L)
    jerk[2:-1] = (L[3:] - 3 * L[2:-1] + 3 * L[1:-2] - L[:-3]) / h**3
    out["cable_jerk"] = arg_best(np.abs(jerk[inner]), b0)
    out["speed_consistency"] = interior(np.abs(vel - s.Ld), d1)
    # pose derivatives against the pose samples (central differences, rows 1..n−2 of the window)
    for name, x, dx, ddx, *_ in _CONSISTENCY:
        X, DX = w[x], w[dx]
        fd = _relative_rotvecs(X[2:], X[:-2]) / (2 * h) if x == "q" else (X[2:] - X[:-2]) / (2 * h)
        local = _spread(DX) + (0.0 if ddx is None else h * _spread(w[ddx]))
        out[name] = interior(norms(fd - DX[1:-1]) - local, d1, 1)
        out[name + ".scale"] = np.abs(DX[inner]).max()
    # tensions and their rate
    ten = s.ten
    out["tension_min"] = arg_best(ten[inner], b0, "min")
    out["tension_max"] = arg_best(ten[inner], b0)
    out["tension_rate"] = arg_best(np.abs(ten[d0:t1] - ten[d0 - 1 : t1 - 1]) * tr.rate, lo + d0) if t1 > d0 else None
    out["safety"] = safety_block(rig.safety, h=h, R=R, p=s.p, P=P, L=L_ik, omega=s.om, a=s.a, alpha=s.al, anchors=rig.anchors,
                                 attach=rig.attach, gravity=rig.gravity, same=same, inner=inner, offset=b0, used=(K // msdv_step(tr.rate)) * msdv_step(tr.rate))
    return out


def _stops_of_range(rig: RigArrays, limits: dict, track, part: tuple[int, int], halo: int):
    """The safe stops of the samples [a, b) = part, from the samples within `halo` of them."""
    from .safestop import SafeStopPlan

    K = np.asarray(track.t).size
    window = (max(0, part[0] - halo), min(K, part[1] + halo))
    return SafeStopPlan.from_track(rig, limits, track, window=window).solve(part)


def _block_finite(tr: _Track, b0: int, b1: int) -> bool:
    return all(bool(np.all(np.isfinite(x[b0:b1]))) for x in tr.arrays.values())


def _join_blocks(chk: CheckList, parts: list[dict], limits: dict, h: float) -> None:
    """The FK and plain checks from the blocks' reductions (in the report's order)."""
    from .safety import first_best

    def best(name: str, kind: str = "max"):
        return first_best([pt[name] for pt in parts if pt[name] is not None], kind)

    v, k, _ = best("fk_pose")
    chk.add("fk_pose", v, FK_TOL_M, "m", k=k, what="FK of the lengths reproduces the pose (platform points)")
    for name, kind, limit, what in (("length_min", "min", "length_min_m", "shortest cable"), ("length_max", "max", "length_max_m", "longest cable")):
        per_cable = [first_best([pt[name][c] for pt in parts], kind) for c in range(len(parts[0][name]))]
        values = np.array([x[0] for x in per_cable])
        c = int(np.argmin(values) if kind == "min" else np.argmax(values))
        chk.add(name, values[c], limits[limit], "m", kind=kind, k=per_cable[c][1], cable=c + 1, what=what)
    for name, limit, unit, what in (("cable_speed", "cable_speed_max_m_s", "m/s", "cable speed (finite differences)"),
                                    ("cable_accel", "cable_accel_max_m_s2", "m/s²", "cable acceleration (finite differences)"),
                                    ("cable_jerk", "cable_jerk_max_m_s3", "m/s³", "cable jerk (finite differences)")):
        v, k, c = best(name)
        chk.add(name, v, limits[limit], unit, k=k, cable=c + 1, what=what)
    v, k, c = best("speed_consistency")
    chk.add("speed_consistency", v, h * limits["cable_accel_max_m_s2"], "m/s", k=k, cable=c + 1, what="sampled speeds match the lengths")
    for name, _x, _dx, _ddx, rel_tol, unit, what in _CONSISTENCY:
        v, k, _ = best(name)
        scale = max(pt[name + ".scale"] for pt in parts)
        chk.add(name, max(v, 0.0), rel_tol * (1 + scale), unit, k=k, what=what + " (beyond the local variation)")


def _rest_check(arrays: dict, K: int, chk: CheckList) -> None:
    """Rest at both ends (the first and the last sample)."""
    v, om, Ld = arrays["v"], arrays["omega"], arrays["speeds"]
    rest = max(np.abs(v[[0, -1]]).max(), np.abs(om[[0, -1]]).max(), np.abs(Ld[[0, -1]]).max())
    chk.add("rest_at_ends", rest, REST_TOL, "m/s", k=0 if np.abs(v[0]).max() > np.abs(v[-1]).max() else K - 1, what="first and last sample at rest")


def _join_tensions(chk: CheckList, parts: list[dict], limits: dict) -> None:
    from .safety import first_best

    v, k, c = first_best([pt["tension_min"] for pt in parts], "min")
    chk.add("tension_min", v, limits["tension_min_N"], "N", kind="min", k=k, cable=c + 1, what="lowest tension")
    v, k, c = first_best([pt["tension_max"] for pt in parts])
    chk.add("tension_max", v, limits["tension_max_N"], "N", k=k, cable=c + 1, what="highest tension")
    if limits.get("tension_rate_max_N_s"):
        v, k, c = first_best([pt["tension_rate"] for pt in parts if pt["tension_rate"] is not None])
        chk.add("tension_rate", v, limits["tension_rate_max_N_s"], "N/s", k=k, cable=c + 1, what="tension rate")


@blas_single_threaded()
def verify_track(track, rig_doc: dict, limits: dict, *, threads: int | None = None, cache=None, processes: bool = False) -> dict[str, Any]:
    """Verify `track` (a `planner.model.track.Track` or anything with the same arrays) against
    a rig document and limits (the keys of a rig file's `limits`). Every per-sample check runs
    per fixed block of RANGE_SAMPLES samples from sample 0 (`_block`: the block and HALO
    neighbours each side, reduced to worst values and their first places), the safe stops per
    block of STOP_RANGE_SAMPLES (with their reach); the report joins the reductions, and is
    the same for any blocks. From `planner.base.parallel.PARALLEL_MIN_SAMPLES` samples the
    blocks share `threads` threads (default two), or with `processes` (and no `cache`) that
    many processes forked from this one (`planner.base.parallel.fork_map`); the report is the
    same. With a `cache` (`planner.base.cache.ContentCache`) the blocks whose samples it has
    seen take their stored results (`memo.RangeMemo`, keyed by exactly the samples a block
    reads): the report is the same."""
    from ..base.parallel import call_all, resolve, thread_map, threads_for
    from .safestop import SafeStops, stop_reach
    from .safety import first_best, safety_join

    threads = resolve(threads)
    t = np.asarray(track.t, dtype=float)
    K = t.size
    chk = CheckList(t)
    rate = float(track.rate_hz)
    h = 1.0 / rate
    rig = RigArrays.from_document(rig_doc)
    arrays = {k: np.asarray(getattr(track, k), dtype=float) for k in TRACK_ARRAYS}
    tr = _Track(arrays=arrays, rig=rig, rate=rate, K=K)
    memo = RangeMemo(cache, arrays, (rig_doc, limits, rate)) if cache is not None else direct
    n_threads = threads_for(K, threads)
    blocks = [(r.start, r.stop) for r in sample_ranges(K)]
    finite = K == 0 or all(thread_map(lambda b: memo("finite", functools.partial(_block_finite, tr, *b), b[0], b[1], TRACK_ARRAYS, b),
                                      blocks, n_threads))
    chk.add("finite", 0.0 if finite else 1.0, 0.0, "", what="all samples finite")
    if K < MIN_SAMPLES:  # (named only where it fails: every other report lists the checks it always did)
        chk.add("samples", K, MIN_SAMPLES, "samples", kind="min", what="samples in the track (the derivative checks need three)")
    if not finite or K < MIN_SAMPLES:
        return {"ok": False, "samples": K, "duration_s": float(t[-1]) if K else 0.0, "checks": [c.to_dict() for c in chk.items]}
    dt_err = np.abs(t - np.arange(K) * h)
    chk.add("time_base", dt_err.max(), TIME_TOL_S, "s", k=int(np.argmax(dt_err)), what=f"uniform samples at {rate:g} Hz from 0")

    stop_parts = [(a, min(K, a + STOP_RANGE_SAMPLES)) for a in range(0, K, STOP_RANGE_SAMPLES)]
    halo = stop_reach(rate) + 5  # what a range of stops reads beyond itself: its stops' reach, the differences of the speeds
    # the blocks, then the ranges of safe stops (the smallest items last, so the threads end together)
    parts = (
        *(functools.partial(memo, "block", functools.partial(_block, tr, b0, b1), b0 - HALO, b1 + HALO, TRACK_ARRAYS, (b0, b1, K))
          for b0, b1 in blocks),
        *(functools.partial(memo, "safe_stops", functools.partial(_stops_of_range, rig, limits, track, part, halo), part[0] - halo,
                            part[1] + halo, ("speeds", "q", "p", "v", "omega", "tensions"), part) for part in stop_parts),
    )
    results = call_all(parts, n_threads, processes=processes and cache is None)
    block_parts, stop_results = results[: len(blocks)], results[len(blocks):]

    v, k, c = first_best([pt["ik_lengths"] for pt in block_parts])
    chk.add("ik_lengths", v, IK_TOL_M, "m", k=k, cable=c + 1, what="lengths match the pose (IK)")
    _join_blocks(chk, block_parts, limits, h)
    _rest_check(arrays, K, chk)
    _join_tensions(chk, block_parts, limits)
    v, k, _ = first_best([pt["equilibrium"] for pt in block_parts])
    chk.add("equilibrium", v, EQUILIBRIUM_REL_TOL, "", k=k, what="dynamic equilibrium ‖S t − w‖/‖w‖")
    safety_report = safety_join(chk, rig.safety, h, blocks, [pt["safety"] for pt in block_parts])

    # a safe stop from every sample
    worst = SafeStops.concat(stop_results).worst(t)
    k = worst["first_failure_index"] if worst["failed_samples"] else worst["at_index"]
    chk.add("safe_stop", worst["failed_samples"], 0, "samples", k=k,
            what=f"samples without a safe stop within the cable and tension limits (longest stop {worst['max_stop_time_s']:.3f} s at "
                 f"t = {worst['at_time_s']:.3f} s, farthest {worst['max_stop_distance_m']:.3f} m)")
    ok = all(c.ok for c in chk.items if c.enforced)
    return {"ok": bool(ok), "samples": int(K), "duration_s": float(t[-1]), "checks": [c.to_dict() for c in chk.items],
            "safe_stop": worst, "safety": safety_report}


def verify_bundle(bundle, *, threads: int | None = None, cache=None, processes: bool = False) -> dict[str, Any]:
    """The verification report of a `planner.model.bundle.TrackBundle`: its track against its
    own rig document and limits (what a track file carries), nothing else."""
    return verify_track(bundle.track, bundle.rig_doc, bundle.limits, threads=threads, cache=cache, processes=processes)
