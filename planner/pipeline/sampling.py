"""Sampling the segments at the output rate, with the bounded, continuous tension distribution."""

from __future__ import annotations

import numpy as np

from ..base.cache import ContentCache, memo
from ..base.errors import InfeasibleError
from ..base.parallel import sample_chunks, thread_map, threads_for
from ..model.limits import Limits
from ..model.rig import Rig
from ..model.track import Track
from ..physics.distribution import distributed_tensions
from ..physics.kinematics import structure_matrices_from_unit_vectors
from ..physics.statics import required_wrenches
from ..physics.transforms import hemisphere_aligned, quaternions_from_rotations
from ..trajectory.constraints import cable_derivatives_from_path, time_derivatives
from .context import report
from .segments import Segment

#: Rounding allowed when a duration becomes a number of output ticks [ticks], and when a tick
#: counts as past the end of the ride [s].
TICK_SLACK = 1e-9
PAST_END_S = 1e-12

#: A track has at least this many samples (the verifier's derivatives need three).
MIN_TRACK_SAMPLES = 3


def samples_of(total_s: float, rate_hz: float) -> int:
    """The samples of a ride of `total_s` seconds at `rate_hz`: from t = 0 to the tick at or
    after its end."""
    return int(np.ceil(total_s * rate_hz - TICK_SLACK)) + 1


def sample_segments(rig: Rig, segments: list[Segment], rate_hz: float, *, threads: int = 1, limits: Limits | None = None,
                    margin: float = 0.0, t_ref: float | None = None, cache: ContentCache | None = None) -> Track:
    """Sample the ride at `rate_hz` from t = 0; the end is padded at rest to the next tick
    (the segments in `threads` threads). With `limits`, also the tensions, from the same path
    samples: the bounded QP (continuous in time) within [t_min + margin, t_max − margin] around
    `t_ref`; samples where the timing grid left no margin fall back to the plain bounds. Raises
    `InfeasibleError` at the first sample without tensions in the plain bounds. With a `cache`,
    a segment sampled before on the same ticks (same path, timing, start and tick times) takes
    its rows from there (memory only: they are large and cheap beside a plan)."""
    total = segments[-1].end if segments else 0.0
    K = samples_of(total, rate_hz)
    t = np.arange(K) / rate_hz
    starts = np.array([s.start for s in segments])
    idx = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segments) - 1)
    n = rig.n_cables
    out = {k: np.zeros((K, 3)) for k in ("p", "v", "a", "omega", "alpha")}
    q = np.zeros((K, 4))
    Lk = np.zeros((K, n))
    Ld = np.zeros((K, n))
    Ldd = np.zeros((K, n))
    tensions = np.zeros((K, n))
    feasible = np.ones(K, dtype=bool)
    bounds = np.searchsorted(idx, np.arange(len(segments) + 1))  # idx is sorted
    # the final tick(s) past the end: at rest at the final pose
    past = t > total + PAST_END_S

    def rows(seg: Segment, sel: np.ndarray) -> dict[str, np.ndarray]:  # the segment's own rows
        s, sd, sdd = seg.timing.at_time(t[sel] - seg.start)
        sd, sdd = np.where(past[sel], 0.0, sd), np.where(past[sel], 0.0, sdd)
        ps = seg.path.evaluate(s)
        L, L1, L2, u, r = cable_derivatives_from_path(rig, ps, geometry=True)
        v, a = time_derivatives(ps.dp, ps.ddp, sd, sdd)
        om, al = time_derivatives(ps.w, ps.dw, sd, sdd)
        Ld, Ldd = time_derivatives(L1, L2, sd, sdd)
        row = {"p": ps.p, "v": v, "a": a, "omega": om, "alpha": al, "q": quaternions_from_rotations(ps.R), "L": L, "Ld": Ld, "Ldd": Ldd}
        if limits is not None:  # the structure matrix from the same geometry
            S = structure_matrices_from_unit_vectors(u, r)
            w = required_wrenches(rig, ps.T, omega=om, acc=a, alpha=al)
            row["tensions"], row["feasible"] = distributed_tensions(limits, S, w, margin, t_ref)
        return row

    def one(seg: Segment) -> None:  # fills the segment's own rows
        a, b = int(bounds[seg.index]), int(bounds[seg.index + 1])
        if b == a:
            return
        sel = slice(a, b)
        # the ticks are (a..b−1) / rate, the last of them past the end of the ride (t is
        # increasing): what the rows read of t and past, without hashing them
        ticks = (float(rate_hz), a, b, int(np.count_nonzero(past[sel])))
        got = memo(cache, "sampling.segment", (rig, seg.path, seg.timing, seg.start, ticks, limits, margin, t_ref),
                   lambda: rows(seg, sel), disk=False)
        for name in ("p", "v", "a", "omega", "alpha"):
            out[name][sel] = got[name]
        q[sel], Lk[sel], Ld[sel], Ldd[sel] = got["q"], got["L"], got["Ld"], got["Ldd"]
        if limits is not None:
            tensions[sel], feasible[sel] = got["tensions"], got["feasible"]

    thread_map(one, segments, threads_for(K, threads))
    if not feasible.all():
        _tension_infeasible(limits, segments, t, idx, int(np.flatnonzero(~feasible)[0]))
    for name in ("v", "a", "omega", "alpha"):
        out[name][past] = 0.0
    Ld[past] = 0.0
    Ldd[past] = 0.0
    q = hemisphere_aligned(q)  # continuity along time for consumers
    jerk = np.zeros_like(Ldd)
    if K > 1:
        jerk[1:] = np.diff(Ldd, axis=0) * rate_hz
    return Track(rate_hz=float(rate_hz), t=t, p=out["p"], q=q, v=out["v"], omega=out["omega"], a=out["a"], alpha=out["alpha"],
                 lengths=Lk, speeds=Ld, accels=Ldd, jerks=jerk, tensions=tensions, segment=idx)


def _tension_infeasible(limits: Limits, segments, t: np.ndarray, segment_of: np.ndarray, k: int):
    seg = segments[int(segment_of[k])]
    raise InfeasibleError(
        f"segment {seg.index}: no tensions within [{limits.tension_min_N}, {limits.tension_max_N}] N hold the "
        f"platform on its trajectory at t = {t[k]:.4f} s",
        report=report("tension infeasible", segment=seg.index, keyframe=seg.items[0], constraint="tension bounds",
                       value=None, limit=[limits.tension_min_N, limits.tension_max_N], time_s=float(t[k])),
    )


def distribute_tensions(rig: Rig, limits: Limits, track: Track, segments, *, margin: float, t_ref: float, threads: int = 1) -> Track:
    """The tensions of an existing track's samples: the problem `sample_segments` solves with
    `limits`, posed from the track's own arrays (in `threads` threads: each sample is its own
    problem)."""
    from ..physics.statics import wrenches_of_samples

    def chunk(sl: slice) -> tuple[np.ndarray, np.ndarray]:
        return distributed_tensions(limits, *wrenches_of_samples(rig, track, sl), margin, t_ref)

    parts = thread_map(chunk, sample_chunks(track.n_samples, threads), threads)
    t, ok = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    if not ok.all():
        _tension_infeasible(limits, segments, track.t, track.segment, int(np.flatnonzero(~ok)[0]))
    return track.replace(tensions=t)
