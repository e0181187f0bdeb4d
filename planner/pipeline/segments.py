"""The ride cut into segments with their timings (README "Ride files": stops, authored and
planned segments, canned motions, PTP moves, holds and waits)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..base.cache import ContentCache, memo
from ..base.errors import InfeasibleError, InputError
from ..base.units import POSE_EPS_M, TIME_EPS_S
from ..model.limits import Limits
from ..model.ride import Keyframe, RideFile, SamplesMotion, SineMotion, is_stop
from ..model.rig import Rig
from ..physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
from ..trajectory.path import PosePath, SampledPath, SinePath, SplinePath, StationaryPath, chord_knots, pose_steps
from ..trajectory.scaling import SmoothTimeScaling, TimeScaling
from .ahead import _WAIT, _Ahead, _in_place
from .checks import _check_authored, _check_hold, _check_keyframe
from .context import Context, Place, report
from .moves import _NO_PLAN, _planned_move, _ptp, ptp_args
from .progress import Progress, _noop


@dataclass(frozen=True, eq=False)
class Segment:
    """One piece of the ride: a path, its timing and where it came from."""

    index: int
    kind: str  # "hold" | "move" | "motion" | "ptp"
    items: tuple[int, ...]  # indices into ride.keyframes
    path: PosePath
    timing: TimeScaling | SmoothTimeScaling
    start: float
    authored: bool
    optimal_duration: float | None = None  # TOPP-RA optimum of the same path (moves)
    stretch: float = 1.0  # authored segments played slower (planning.stretch_infeasible)
    stats: dict[str, Any] | None = None  # jerk-limited timing statistics

    @property
    def duration(self) -> float:
        return self.timing.duration

    @property
    def end(self) -> float:
        return self.start + self.duration

    def describe(self) -> dict[str, Any]:
        return {
            "segment": self.index,
            "kind": self.kind,
            "keyframes": list(self.items),
            "start_s": self.start,
            "duration_s": self.duration,
            "timing": ("authored" if self.stretch == 1.0 else "authored, stretched") if self.authored else (
                ("jerk-limited, hurried" if (self.stats or {}).get("hurried") else "jerk-limited") if self.kind in ("move", "ptp") else "fixed"),
            "optimal_duration_s": self.optimal_duration,
            "ratio_to_optimal": None if not self.optimal_duration else self.duration / self.optimal_duration,
            "stretch_factor": self.stretch,
        }


def _pose(kf: Keyframe) -> tuple[np.ndarray, np.ndarray]:
    q = poses_from_poses_deg(np.array(kf.pose, dtype=float))
    return q[:3], rotations_from_euler_zyx(q[3:])


def build_segments(ride: RideFile, rig: Rig, limits: Limits, *, progress: Progress = _noop, threads: int = 1,
                   cache: ContentCache | None = None, processes: bool = False, slower: tuple[tuple[str, int], ...] = ()) -> list[Segment]:
    """The ride's segments with their timings (see the module docstring).

    With `threads` > 1 the costly steps (planned moves, checks of authored segments, PTP moves)
    run ahead in that many threads (`_Ahead`), or with `processes` in that many processes forked
    from this one (`planner.base.parallel.fork_pool`); the segments, and any error, are the same
    as with one. With a `cache`, a costly step whose exact inputs it has seen returns the result
    it stored then (`_cached`): the same segments again. `slower`: see `Context`."""
    period = 1.0 / ride.output_rate_hz
    if threads <= 1:
        return _build_segments(ride, Context(rig, limits, ride.planning, slower, period), progress, _cached(_in_place, cache), cache)
    from concurrent.futures import ThreadPoolExecutor

    from ..base.parallel import fork_available, fork_pool, terminate_workers

    _load_step_modules()
    if processes and fork_available():
        pool = fork_pool(threads)
    else:
        pool = ThreadPoolExecutor(threads, thread_name_prefix="vss-plan")
    ctx = Context(rig, limits, ride.planning, slower, period)  # one for both passes: the steps are keyed by its identity
    try:
        ahead = _Ahead(pool)
        call = _cached(ahead, cache)
        try:
            _build_segments(ride, ctx, _noop, call, cache)
        except Exception:  # noqa: BLE001  (and _StopDry) the real pass meets it again, in its place
            pass
        ahead.dry = False
        return _build_segments(ride, ctx, progress, call, cache)
    except BaseException:  # (an error, Ctrl-C: forked workers stopped at once, not after their running steps)
        terminate_workers(pool)
        raise
    finally:  # also on Ctrl-C: drop the queued steps, wait only for the running ones (threads)
        pool.shutdown(wait=True, cancel_futures=True)


def _load_step_modules() -> None:
    """Import what the costly steps import at their first use, before the threads start and the
    workers fork: the LP solver (loading one from two threads at once is not known to be safe),
    toppra, the paths' splines and the PTP moves' rotations. Each forked worker would import
    them again (0.2-0.3 s of CPU apiece, beside the same imports here), and imports from several
    threads at once queue for the import lock anyway."""
    import scipy.interpolate  # noqa: F401
    import scipy.spatial.transform  # noqa: F401

    from ..trajectory.jerk import load_lp_solver
    from ..trajectory.toppra_import import import_toppra

    load_lp_solver()
    import_toppra()


def _cached(call, cache: ContentCache | None):
    """`call` (a way to run a costly step), answered from `cache` where it holds the step's
    result on the same args (its `where` only names places in messages). Results are stored
    when computed for real: not the guesses of the look-ahead's dry pass."""
    if cache is None:
        return call

    def run(fn, args: tuple, where: tuple, guess=_WAIT):
        return cache.memo(f"segments.{fn.__name__}", args, lambda: call(fn, args, where, guess), store=not getattr(call, "dry", False))

    return run


def _build_segments(ride: RideFile, ctx: Context, progress: Progress, call, cache: ContentCache | None = None) -> list[Segment]:
    items = ride.keyframes
    rig = ctx.rig
    segs: list[Segment] = []
    t_now = 0.0
    first = items[0]
    pos, rot = _pose(first)

    def check_keyframe(i: int, p: np.ndarray, R: np.ndarray) -> None:  # (passing does not depend on i)
        memo(cache, "segments.keyframe", (ctx, p, R), lambda: _check_keyframe(ctx, i, p, R), disk=False)

    check_keyframe(0, pos, rot)
    if not first.hold > 0:
        _check_hold(ctx, 0, rot, 0.0)  # (the ride starts at rest there; a hold is checked as it is added)

    delay = 0.0  # how much later than authored the ride runs after stretched segments

    def add(kind, idx, path, timing, authored, opt=None, stretch=1.0, stats=None, until=None):
        nonlocal t_now, delay
        if kind == "hold":
            _check_hold(ctx, idx[0], path.rotation, path.s_end)
        seg = Segment(len(segs), kind, tuple(idx), path, timing, t_now, authored, opt, stretch, stats)
        segs.append(seg)
        t_now = seg.end if until is None else until  # a wait ends exactly at its time
        delay += seg.duration - path.s_end if stretch != 1.0 else 0.0

    hp, hr = rig.home_pose[:3], rotations_from_euler_zyx(rig.home_pose[3:])
    if ride.transitions.from_home and not _already_there(hp, hr, pos, rot):
        path, opt = call(_ptp, ptp_args(ctx, hp, hr, pos, rot, None), (Place(len(segs), (0,), t_now, "the transition from home"),))
        add("ptp", [0], path, TimeScaling.identity(path.s_end), False, opt)
    if first.hold > 0:
        add("hold", [0], StationaryPath(pos, rot, first.hold), TimeScaling.identity(first.hold), True)
    run = [0]
    n_items = len(items)
    for i in range(1, n_items):
        it = items[i]
        progress("timing", i / n_items)
        if isinstance(it, SineMotion):
            start = np.concatenate([pos, _euler_of(rot)])
            amp = np.array(it.amplitude, dtype=float)
            amp[3:] = np.deg2rad(amp[3:])
            path = SinePath(start, amp, np.array(it.omega_rad_s), np.deg2rad(np.array(it.phase_deg)), it.duration, it.ramp)
            k = call(_check_authored, (ctx, path), (Place(len(segs), (i,), t_now), "motion"), guess=1.0)
            add("motion", [i], path, _authored_timing(path, k), True, stretch=k)
            run = [i]  # the pose after the motion is its start pose
            continue
        if isinstance(it, SamplesMotion):
            path = samples_path(it, pos, rot)
            k = call(_check_authored, (ctx, path), (Place(len(segs), (i,), t_now), "motion"), guess=1.0)
            add("motion", [i], path, _authored_timing(path, k), True, stretch=k)
            end = path.evaluate(np.array([path.s_end]))
            pos, rot = end.p[0], end.R[0]  # the ride continues from the motion's last pose
            run = [i]
            continue
        pos_i, rot_i = _pose(it)
        check_keyframe(i, pos_i, rot_i)
        if is_stop(items, i) and not it.hold > 0:
            _check_hold(ctx, i, rot_i, 0.0)  # (at rest there; a hold is checked as it is added)
        run.append(i)
        if is_stop(items, i) and it.interpolation == "ptp":
            start = segs[-1].path.evaluate(np.array([segs[-1].path.s_end])) if segs else None
            p_from = start.p[0] if start is not None else _pose(items[0])[0]
            r_from = start.R[0] if start is not None else _pose(items[0])[1]
            requested = None if it.t is None else it.t + delay - t_now
            if requested is not None and requested <= TIME_EPS_S:
                raise _not_after_start(i, it.t, len(segs), t_now)
            if _already_there(p_from, r_from, pos_i, rot_i):  # (as a stop at the pose it is at: no move, a wait for its time)
                if requested is not None:
                    add("hold", [i], StationaryPath(pos_i, rot_i, requested), TimeScaling.identity(requested), True, until=it.t + delay)
            else:
                path, opt = call(_ptp, ptp_args(ctx, p_from, r_from, pos_i, rot_i, requested),
                                 (Place(len(segs), tuple(run), t_now, f"the PTP move into keyframes[{i}]"),))
                add("ptp", run, path, TimeScaling.identity(path.s_end), requested is not None, None if requested is not None else opt)
            pos, rot = pos_i, rot_i
            if it.hold > 0:
                add("hold", [i], StationaryPath(pos, rot, it.hold), TimeScaling.identity(it.hold), True)
            run = [i]
            continue
        if is_stop(items, i):
            _move(ride, ctx, run, segs, add, lambda: t_now, delay, call)
            pos, rot = pos_i, rot_i
            # arrival at a timed stop keyframe earlier than its time: wait
            due = None if it.t is None else it.t + delay
            if due is not None and due > t_now + TIME_EPS_S:
                add("hold", [i], StationaryPath(pos, rot, due - t_now), TimeScaling.identity(due - t_now), True, until=due)
            elif due is not None and due < t_now - TIME_EPS_S:
                last = segs[-1]
                raise InfeasibleError(
                    f"keyframes[{i}].t = {it.t:.3f} s cannot be met: the platform arrives at {t_now:.3f} s at the earliest",
                    report=report(
                        "requested time too short", segment=last.index, keyframe=i, constraint="arrival time",
                        value=it.t, limit=t_now, time_s=t_now, min_feasible_duration_s=last.optimal_duration or last.duration,
                    ),
                )
            if it.hold > 0:
                add("hold", [i], StationaryPath(pos, rot, it.hold), TimeScaling.identity(it.hold), True)
            run = [i]
    if ride.transitions.to_home:
        end = segs[-1].path.evaluate(np.array([segs[-1].path.s_end])) if segs else None
        p_from, r_from = (end.p[0], end.R[0]) if end is not None else (pos, rot)
        if not _already_there(p_from, r_from, hp, hr):
            path, opt = call(_ptp, ptp_args(ctx, p_from, r_from, hp, hr, None), (Place(len(segs), (n_items - 1,), t_now, "the transition to home"),))
            add("ptp", [n_items - 1], path, TimeScaling.identity(path.s_end), False, opt)
    if not segs:
        raise InputError(
            f"the ride never moves and never holds: every keyframe is at the pose of keyframes[0] ({n_items} keyframes, none with a "
            f"hold); add a hold or a keyframe elsewhere", location="keyframes",
        )
    return segs


def _already_there(p0: np.ndarray, R0: np.ndarray, p1: np.ndarray, R1: np.ndarray) -> bool:
    """Is the pose (p1, R1) the pose (p0, R0) (`_one_pose`)?"""
    return bool(_one_pose(pose_steps(np.array([p0, p1]), np.array([R0, R1])))[0])


def _one_pose(steps: np.ndarray) -> np.ndarray:
    """Which steps of `pose_steps` join one pose to itself: at most POSE_EPS_M of chord."""
    return steps <= POSE_EPS_M


def _euler_of(R: np.ndarray) -> np.ndarray:
    from ..physics.transforms import euler_zyx_from_rotations

    return euler_zyx_from_rotations(R)


def samples_path(it: SamplesMotion, pos: np.ndarray, rot: np.ndarray) -> SampledPath:
    """The sampled motion as an authored path (s = t): a quintic spline at rest at both ends
    through start + poses[k] (pose coordinates, degrees converted) at t = k / rate_hz."""
    start = np.concatenate([pos, _euler_of(rot)])
    q = start + poses_from_poses_deg(np.array(it.poses, dtype=float))
    return SampledPath(it.rate_hz, q[:, :3], rotations_from_euler_zyx(q[:, 3:]))


def _authored_timing(path: PosePath, factor: float) -> TimeScaling:
    return TimeScaling.identity(path.s_end) if factor == 1.0 else TimeScaling.stretched(path.s_end, factor)


def _not_after_start(i: int, t: float, segment: int, t_start: float) -> InfeasibleError:
    """A keyframe time at or before the start of the segment into it (the ride arrives there later)."""
    return InfeasibleError(
        f"keyframes[{i}].t = {t:.3f} s is not after the segment start at {t_start:.3f} s",
        report=report("requested time too short", segment=segment, keyframe=i, constraint="keyframe time",
                      value=float(t), limit=t_start, time_s=t_start),
    )


def _move(ride: RideFile, ctx: Context, run: list[int], segs, add, now, delay: float, call=_in_place) -> None:
    items = ride.keyframes
    if len(run) < 2:
        return
    poses = [_pose(items[k]) if isinstance(items[k], Keyframe) else None for k in run]
    if poses[0] is None:  # run starts right after a motion: at the motion's start pose
        prev = segs[-1].path.evaluate(np.array([segs[-1].path.s_end]))
        poses[0] = (prev.p[0], prev.R[0])
    P = np.array([p for p, _ in poses])
    R = np.array([r for _, r in poses])
    knots = chord_knots(P, R)
    same = _one_pose(pose_steps(P, R))
    if len(run) == 2 and same[0]:
        return  # a stop at the pose the platform is already at (e.g. after a canned motion)
    for j, repeat in enumerate(same):
        if repeat:
            raise InputError(
                f"keyframes[{run[j + 1]}] repeats the pose of keyframes[{run[j]}]; use hold to stay", location=f"keyframes[{run[j + 1]}].pose"
            )
    timed = [items[k].t is not None for k in run[1:]]
    seg_index = len(segs)
    t_start = now()
    if all(timed):
        times = np.array([items[k].t for k in run[1:]], dtype=float) + delay - t_start
        if times[0] <= TIME_EPS_S:
            raise _not_after_start(run[1], items[run[1]].t, seg_index, t_start)
        path = SplinePath.shared(np.concatenate([[0.0], times]), P, R, ends="rest")
        k = call(_check_authored, (ctx, path), (Place(seg_index, tuple(run), t_start), "move"), guess=1.0)
        add("move", run, path, _authored_timing(path, k), True, stretch=k)
        return
    # (a run with some of its keyframes timed and others not is refused as the ride is read: model.ride.runs_of)
    path = SplinePath.shared(knots, P, R, ends="free")
    ts, opt, stats = call(_planned_move, (ctx, path, ctx.first_rung(path)), (Place(seg_index, tuple(run), t_start),), guess=_NO_PLAN)
    add("move", run, path, ts, False, None if opt is None else opt.duration, stats=stats)
