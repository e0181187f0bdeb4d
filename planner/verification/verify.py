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
from .checks import CheckList, _argmax2
from .memo import TRACK_ARRAYS, RangeMemo, direct
from .rigid_body import RigArrays, transforms_from_lengths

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
#: Per-sample checks with large temporaries (FK, equilibrium, interference) run over ranges of
#: RANGE_SAMPLES samples, and the safe stops over ranges of STOP_RANGE_SAMPLES (both fixed
#: ranges from sample 0, whatever the threads: the unit of an incremental verification): the
#: memory of a long track's verification stays bounded (the report is the same for any ranges:
#: tested).
RANGE_SAMPLES = 32768
STOP_RANGE_SAMPLES = 8192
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
    """A track's arrays as the checks read them, and what several checks compute from them once:
    t (K,) [s], rate [Hz], h = 1/rate [s]; p, v, a (K, 3) of P, q (K, 4), omega, alpha (K, 3), in {B};
    L, Ld, ten (K, n): sampled lengths, speeds, tensions; R (K, 3, 3) from q; P = r + p the
    attachment points (r (K, n, 3) the rotated attachments), L_ik = |d| with d = anchors − P
    (r and d by range: `rotated`, `cables`)."""

    t: np.ndarray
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
    same: np.ndarray  # (K,) bool: every array of the sample equals the one before (holds)

    @property
    def K(self) -> int:
        return self.t.size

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


def _fk_checks(rig: RigArrays, s: _Samples, memo=direct) -> CheckList:
    """FK of the sampled lengths (the verifier's own, `rigid_body.transforms_from_lengths`)
    must reproduce the platform points P (per sample: by ranges, each through `memo`)."""
    chk = CheckList(s.t)
    e = np.concatenate([memo("fk", functools.partial(_distinct_map, s, r, lambda i: _fk_errors(rig, s.L[i], s.P[i])), r.start, r.stop,
                             TRACK_ARRAYS) for r in sample_ranges(s.K)])
    k = int(np.argmax(e))
    chk.add("fk_pose", e[k], FK_TOL_M, "m", k=k, what="FK of the lengths reproduces the pose (platform points)")
    return chk


def _cable_checks(s: _Samples, limits: dict, chk: CheckList) -> None:
    """Length range; cable speed, acceleration and jerk by finite differences of the lengths;
    the sampled speeds against the lengths."""
    L, h = s.L, s.h
    lo = L.min(axis=0)
    c = int(np.argmin(lo))
    chk.add("length_min", lo[c], limits["length_min_m"], "m", kind="min", k=int(np.argmin(L[:, c])), cable=c + 1, what="shortest cable")
    hi = L.max(axis=0)
    c = int(np.argmax(hi))
    chk.add("length_max", hi[c], limits["length_max_m"], "m", k=int(np.argmax(L[:, c])), cable=c + 1, what="longest cable")
    vel = np.gradient(L, h, axis=0, edge_order=2)
    k, c = _argmax2(np.abs(vel))
    chk.add("cable_speed", abs(vel[k, c - 1]), limits["cable_speed_max_m_s"], "m/s", k=k, cable=c, what="cable speed (finite differences)")
    acc = np.zeros_like(L)
    acc[1:-1] = (L[2:] - 2 * L[1:-1] + L[:-2]) / h**2
    k, c = _argmax2(np.abs(acc))
    chk.add("cable_accel", abs(acc[k, c - 1]), limits["cable_accel_max_m_s2"], "m/s²", k=k, cable=c, what="cable acceleration (finite differences)")
    jerk = np.zeros_like(L)
    jerk[2:-1] = (L[3:] - 3 * L[2:-1] + 3 * L[1:-2] - L[:-3]) / h**3
    k, c = _argmax2(np.abs(jerk))
    chk.add("cable_jerk", abs(jerk[k, c - 1]), limits["cable_jerk_max_m_s3"], "m/s³", k=k, cable=c, what="cable jerk (finite differences)")
    e = np.abs(vel - s.Ld)[1:-1]
    k, c = _argmax2(e)
    chk.add("speed_consistency", e[k, c - 1], h * limits["cable_accel_max_m_s2"], "m/s", k=k + 1, cable=c, what="sampled speeds match the lengths")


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


def _consistency_checks(s: _Samples, chk: CheckList) -> None:
    """Pose derivatives match the pose samples. A central difference (x[i+1] − x[i−1]) / 2h is
    the mean of dx over [t−h, t+h]; it can differ from dx[i] by as much as dx varies near t_i.
    Accelerations change within a sample period, so the allowance is the largest change of dx
    within ±2 samples (plus, for the velocities, h times that of the accelerations) and
    CONSISTENCY_REL of the largest value. A wrong or missing term shows up far above that."""
    h, p, q, v, om, a, al = s.h, s.p, s.q, s.v, s.om, s.a, s.al
    fd_q = _relative_rotvecs(q[2:], q[:-2]) / (2 * h)
    for name, fd, dx, ddx, rel_tol, unit, what in (
        ("velocity_consistency", (p[2:] - p[:-2]) / (2 * h), v, a, CONSISTENCY_REL, "m/s", "velocity matches the positions"),
        ("angular_velocity_consistency", fd_q, om, al, CONSISTENCY_REL, "rad/s", "angular velocity matches the orientations"),
        ("acceleration_consistency", (v[2:] - v[:-2]) / (2 * h), a, None, ACCEL_CONSISTENCY_REL, "m/s²", "acceleration matches the velocities"),
        ("angular_acceleration_consistency", (om[2:] - om[:-2]) / (2 * h), al, None, ACCEL_CONSISTENCY_REL, "rad/s²",
         "angular acceleration matches the angular velocities"),
    ):
        local = _spread(dx) + (0.0 if ddx is None else h * _spread(ddx))
        e = norms(fd - dx[1:-1]) - local
        k = int(np.argmax(e))
        chk.add(name, max(e[k], 0.0), rel_tol * (1 + np.abs(dx).max()), unit, k=k + 1, what=what + " (beyond the local variation)")


def _rest_and_tension_checks(s: _Samples, limits: dict, chk: CheckList) -> None:
    """Rest at both ends; tensions within their bounds and (when limited) their rate."""
    v, om, Ld, ten = s.v, s.om, s.Ld, s.ten
    rest = max(np.abs(v[[0, -1]]).max(), np.abs(om[[0, -1]]).max(), np.abs(Ld[[0, -1]]).max())
    chk.add("rest_at_ends", rest, REST_TOL, "m/s", k=0 if np.abs(v[0]).max() > np.abs(v[-1]).max() else s.K - 1, what="first and last sample at rest")
    k, c = _argmax2(-ten)
    chk.add("tension_min", ten[k, c - 1], limits["tension_min_N"], "N", kind="min", k=k, cable=c, what="lowest tension")
    k, c = _argmax2(ten)
    chk.add("tension_max", ten[k, c - 1], limits["tension_max_N"], "N", k=k, cable=c, what="highest tension")
    if limits.get("tension_rate_max_N_s"):
        rate_t = np.abs(np.diff(ten, axis=0)) * s.rate
        k, c = _argmax2(rate_t)
        chk.add("tension_rate", rate_t[k, c - 1], limits["tension_rate_max_N_s"], "N/s", k=k + 1, cable=c, what="tension rate")


def _equilibrium_errors(s: _Samples, rig: RigArrays, w: slice) -> np.ndarray:
    """‖S t − w‖ / max(‖w‖, 1) of the samples in range w."""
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


def _equilibrium_check(s: _Samples, rig: RigArrays, chk: CheckList, memo=direct) -> None:
    """Dynamic equilibrium with the verifier's own Newton–Euler:
    S t = [m(a_cg − g) − F ẑ ; r×(…) + I α + ω×Iω] (per sample: by ranges, through `memo`)."""
    rel_e = np.concatenate([memo("equilibrium", functools.partial(_distinct_map, s, w, lambda i: _equilibrium_errors(s, rig, i)), w.start,
                                 w.stop, TRACK_ARRAYS) for w in sample_ranges(s.K)])
    k = int(np.argmax(rel_e))
    chk.add("equilibrium", rel_e[k], EQUILIBRIUM_REL_TOL, "", k=k, what="dynamic equilibrium ‖S t − w‖/‖w‖")


def _plain_checks(s: _Samples, rig: RigArrays, limits: dict, memo=direct) -> CheckList:
    chk = CheckList(s.t)
    _cable_checks(s, limits, chk)
    _consistency_checks(s, chk)
    _rest_and_tension_checks(s, limits, chk)
    _equilibrium_check(s, rig, chk, memo)
    return chk


@blas_single_threaded()
def verify_track(track, rig_doc: dict, limits: dict, *, threads: int | None = None, cache=None) -> dict[str, Any]:
    """Verify `track` (a `planner.model.track.Track` or anything with the same arrays) against
    a rig document and limits (the keys of a rig file's `limits`). From
    `planner.base.parallel.PARALLEL_MIN_SAMPLES` samples, FK, the safety checks and the safe
    stops share `threads` threads (default two) with the other checks; the report is the same.
    With a `cache` (`planner.base.cache.ContentCache`) the range checks whose samples it has
    seen take their stored results (`memo.RangeMemo`): the report is the same."""
    from ..base.parallel import resolve, thread_map, threads_for
    from .safestop import SafeStopPlan
    from .safety import safety_checks

    threads = resolve(threads)
    t = np.asarray(track.t, dtype=float)
    K = t.size
    chk = CheckList(t)
    rate = float(track.rate_hz)
    h = 1.0 / rate
    rig = RigArrays.from_document(rig_doc)
    arrays = {k: np.asarray(getattr(track, k), dtype=float) for k in TRACK_ARRAYS}
    finite = all(np.all(np.isfinite(a)) for a in arrays.values())
    chk.add("finite", 0.0 if finite else 1.0, 0.0, "", what="all samples finite")
    if not finite or K < 2:
        return {"ok": False, "samples": K, "duration_s": float(t[-1]) if K else 0.0, "checks": [c.to_dict() for c in chk.items]}
    dt_err = np.abs(t - np.arange(K) * h)
    chk.add("time_base", dt_err.max(), TIME_TOL_S, "s", k=int(np.argmax(dt_err)), what=f"uniform samples at {rate:g} Hz from 0")
    memo = RangeMemo(cache, arrays, (rig_doc, limits, rate)) if cache is not None else direct
    same = _repeats(arrays.values(), K)  # repeats of the sample before (holds): computed once
    first = np.flatnonzero(~same)
    inv = np.cumsum(~same) - 1
    R = _rot(arrays["q"][first])
    P = (_rotated(R, rig.attach) + arrays["p"][first][:, None, :])[inv]  # (K, n, 3)
    R = R[inv]
    L_ik = norms(rig.anchors[None] - P)
    s = _Samples(t=t, rate=rate, h=h, p=arrays["p"], q=arrays["q"], v=arrays["v"], om=arrays["omega"], a=arrays["a"], al=arrays["alpha"],
                 L=arrays["lengths"], Ld=arrays["speeds"], ten=arrays["tensions"], R=R, P=P, L_ik=L_ik, attach=rig.attach, anchors=rig.anchors, same=same)
    e = np.abs(s.L_ik - s.L)
    k, c = _argmax2(e)
    chk.add("ik_lengths", e[k, c - 1], IK_TOL_M, "m", k=k, cable=c, what="lengths match the pose (IK)")

    # FK, the plain checks, the safety checks and the safe stops (from the samples and the rig
    # alone, in contiguous ranges) fill lists of their own, side by side in threads on long
    # tracks; joined (and of several errors, raised) in the serial order.
    safety_chk = CheckList(t)
    n_threads = threads_for(K, threads)
    plan = SafeStopPlan.from_track(rig, limits, track)
    # the ranges of safe stops last: they are the smallest items, so the threads end together
    stop_parts = plan.fixed_parts(STOP_RANGE_SAMPLES)
    halo = plan.reach + 5  # what a range of stops reads beyond itself: its stops' reach, the differences of the speeds
    parts = (
        functools.partial(_plain_checks, s, rig, limits, memo),
        lambda: safety_checks(safety_chk, rig.safety, h=h, R=R, p=s.p, P=P, d=None, L=s.L_ik, omega=s.om,  # rider, dose, interference
                              a=s.a, alpha=s.al, anchors=rig.anchors, attach=rig.attach, gravity=rig.gravity, ranges=sample_ranges(K),
                              same=same, memo=memo),
        functools.partial(_fk_checks, rig, s, memo),
        *(functools.partial(memo, "safe_stops", functools.partial(plan.solve, part), part[0] - halo, part[1] + halo,
                            ("speeds", "q", "p", "v", "omega", "tensions"), part) for part in stop_parts),
    )
    plain_chk, safety_report, fk_chk, *stop_results = thread_map(lambda part: part(), parts, n_threads)
    chk.items += fk_chk.items + plain_chk.items + safety_chk.items

    # a safe stop from every sample
    stops = plan.join(stop_parts, stop_results)
    worst = stops.worst(t)
    k = worst["first_failure_index"] if worst["failed_samples"] else worst["at_index"]
    chk.add("safe_stop", worst["failed_samples"], 0, "samples", k=k,
            what=f"samples without a safe stop within the cable and tension limits (longest stop {worst['max_stop_time_s']:.3f} s at "
                 f"t = {worst['at_time_s']:.3f} s, farthest {worst['max_stop_distance_m']:.3f} m)")
    ok = all(c.ok for c in chk.items if c.enforced)
    return {"ok": bool(ok), "samples": int(K), "duration_s": float(t[-1]), "checks": [c.to_dict() for c in chk.items],
            "safe_stop": worst, "safety": safety_report}


def verify_bundle(bundle, *, threads: int | None = None, cache=None) -> dict[str, Any]:
    """The verification report of a `planner.model.bundle.TrackBundle`: its track against its
    own rig document and limits (what a track file carries), nothing else."""
    return verify_track(bundle.track, bundle.rig_doc, bundle.limits, threads=threads, cache=cache)
