"""`compile_ride`: the single entry from a ride to a verified track (the CLI and the service
only parse, call this, and map errors). Export is a separate step (`planner.export`).

Stages: segments (ride → paths) → timing (authored s = t, or planned: TOPP-RA's optimum, then
jerk-limited) → sampling at the output rate → tension distribution → independent verification.

Timing semantics (README "Ride files"): the ride is cut into segments at *stops* (the first
and last keyframe, keyframes with `hold` or `stop`, and both ends of canned motions). Between
stops, keyframes form one C⁴ path. If every keyframe after the first of a segment has a `t`,
the segment is *authored*: the path is the time spline through (t, pose) and is checked
against every limit; otherwise it is *planned*: as fast as the limits allow, jerk included
(TOPP-RA's time-optimal scaling warm-starts the jerk-limited one, `planner.timing`).
A `t` on the closing stop of a planned segment alone is an arrival time: the platform waits
there until then (an error names the earliest possible arrival when it cannot make it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from . import __version__
from .constraints import cable_derivatives_from_path, cable_jerk_terms_from_path, cable_rates_at_times, time_derivatives, wrench_coefficients_from_path
from .errors import InfeasibleError, InputError, VerificationError
from .feasibility import tension_margins_from_wrenches
from .parallel import resolve as resolve_threads
from .parallel import blas_single_threaded, sample_chunks, thread_map, threads_for
from .path import PosePath, SinePath, SplinePath, StationaryPath, chord_knots
from .rig import Limits, Rig, load_rig
from .ride import Keyframe, RideFile, SineMotion
from .statics import required_wrenches, structure_matrices_from_transforms, structure_matrices_from_unit_vectors, tensions_bounded
from .timing import SmoothTimeScaling, TimeScaling, TimingFailed, jerk_limited, time_optimal
from .track import Track
from .transforms import poses_from_poses_deg, quaternions_from_rotations, rotations_from_euler_zyx

Progress = Callable[[str, float], None]

#: The stages `compile_ride` reports to its progress callback (plus "export" by the shells).
STAGES = ("segments", "timing", "sampling", "tensions", "verification", "export", "done")


def overall_progress(stage: str, fraction: float) -> float:
    """A stage and the fraction done within it → the fraction of the whole compile, 0..1."""
    i = STAGES.index(stage) if stage in STAGES else 0
    return min(1.0, (i + min(max(fraction, 0.0), 1.0)) / (len(STAGES) - 1))

#: Two keyframe times closer than this are the same instant [s].
TIME_EPS_S = 1e-9
#: Instants per second at which a timed segment (authored, planned or PTP) is checked before
#: sampling (for the error report; the final word is the verification of the sampled track).
CHECK_RATE_HZ = 1000.0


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
                "jerk-limited" if self.kind in ("move", "ptp") else "fixed"),
            "optimal_duration_s": self.optimal_duration,
            "ratio_to_optimal": None if not self.optimal_duration else self.duration / self.optimal_duration,
            "stretch_factor": self.stretch,
        }


@dataclass(frozen=True, eq=False)
class CompiledRide:
    ride: RideFile
    rig: Rig
    limits: Limits
    segments: tuple[Segment, ...]
    track: Track
    verification: dict[str, Any]
    planning: dict[str, Any] = field(default_factory=dict)
    timings_s: dict[str, float] = field(default_factory=dict)

    @property
    def duration(self) -> float:
        return self.track.duration

    def summary(self) -> dict[str, Any]:
        return {
            "ride": self.ride.name,
            "rig": self.rig.name,
            "planner_version": __version__,
            "duration_s": self.duration,
            "samples": self.track.n_samples,
            "output_rate_hz": self.track.rate_hz,
            "segments": [s.describe() for s in self.segments],
            "verification": {"ok": self.verification["ok"], "checks": self.verification["checks"]},
            "planning": self.planning,
        }


def _noop(stage: str, fraction: float) -> None:
    pass


# ----------------------------------------------------------------------------------- entry


@blas_single_threaded()
def compile_ride(
    ride: RideFile,
    *,
    rig: Rig | None = None,
    progress: Progress | None = None,
    verify: bool = True,
    threads: int | None = None,
) -> CompiledRide:
    """Ride → verified track. Raises `InputError`, `InfeasibleError` or `VerificationError`.

    `threads` (default: `planner.parallel.default_threads()`) plan the segments side by side
    and share the sampling, tensions and verification; the result is the same for any number."""
    import time

    progress = progress or _noop
    clock: dict[str, float] = {}
    t0 = time.perf_counter()
    base_rig = rig if rig is not None else load_rig(ride.rig)
    limits = base_rig.limits.with_overrides(ride.limits)
    rig = base_rig if limits is base_rig.limits else base_rig.with_limits(limits)
    if ride.safety.model_dump(exclude_none=True):
        from .safety import effective_safety

        try:
            safety, _ = effective_safety(rig.file.safety, ride.safety)
        except ValueError as exc:
            raise InputError(str(exc), location="safety") from None
        rig = rig.with_safety(safety)
    opts = ride.planning
    t_ref = opts.tension_reference_N
    if t_ref is None:
        t_ref = limits.tension_min_N + 0.1 * (limits.tension_max_N - limits.tension_min_N)
    planning = {
        "tension_margin_N": opts.tension_margin_N,
        "tension_reference_N": t_ref,
        "limit_fraction": opts.limit_fraction,
        "grid_points": opts.grid_points,
    }
    if 2 * opts.tension_margin_N >= limits.tension_max_N - limits.tension_min_N:
        raise InputError("the tension margin leaves no tension range", location="planning.tension_margin_N")
    progress("segments", 0.0)
    threads = resolve_threads(threads)
    segments = build_segments(ride, rig, limits, progress=progress, threads=threads)
    clock["segments_and_timing"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    progress("sampling", 0.0)
    track = sample_segments(rig, segments, ride.output_rate_hz, threads=threads, limits=limits, margin=opts.tension_margin_N, t_ref=t_ref)
    progress("tensions", 1.0)
    clock["sampling_and_tensions"] = time.perf_counter() - t1
    report: dict[str, Any] = {"ok": True, "checks": []}
    if verify:
        from .verify import verify_track

        t3 = time.perf_counter()
        progress("verification", 0.0)
        report = verify_track(track, rig.to_json_dict(), limits.to_dict(), threads=threads)
        clock["verification"] = time.perf_counter() - t3
        if not report["ok"]:
            bad = [c for c in report["checks"] if not c["ok"]]
            raise VerificationError(
                "the sampled track failed verification: " + "; ".join(c["message"] for c in bad), report=report
            )
    progress("done", 1.0)
    clock["compile_total"] = time.perf_counter() - t0
    return CompiledRide(
        ride=ride, rig=rig, limits=limits, segments=tuple(segments), track=track, verification=report,
        planning=planning, timings_s=clock,
    )


# -------------------------------------------------------------------------------- segments


def _pose(kf: Keyframe) -> tuple[np.ndarray, np.ndarray]:
    q = poses_from_poses_deg(np.array(kf.pose, dtype=float))
    return q[:3], rotations_from_euler_zyx(q[3:])


def _is_stop(items, i: int) -> bool:
    it = items[i]
    last = i == len(items) - 1
    nxt = None if last else items[i + 1]
    nxt_rest = isinstance(nxt, SineMotion) or (isinstance(nxt, Keyframe) and nxt.interpolation == "ptp")
    return last or it.hold > 0 or it.stop or nxt_rest or it.interpolation == "ptp"


def build_segments(ride: RideFile, rig: Rig, limits: Limits, *, progress: Progress = _noop, threads: int = 1) -> list[Segment]:
    """The ride's segments with their timings (see the module docstring).

    With `threads` > 1 the costly steps (planned moves, checks of authored segments, PTP moves)
    run ahead in that many threads (`_Ahead`); the segments, and any error, are the same as
    with one."""
    if threads <= 1:
        return _build_segments(ride, rig, limits, progress, _in_place)
    from concurrent.futures import ThreadPoolExecutor

    from .timing import load_lp_solver

    load_lp_solver()  # (loading a CasADi plugin from two threads at once is not known to be safe)
    pool = ThreadPoolExecutor(threads, thread_name_prefix="vss-plan")
    try:
        ahead = _Ahead(pool)
        try:
            _build_segments(ride, rig, limits, _noop, ahead)
        except Exception:  # noqa: BLE001  (and _StopDry) the real pass meets it again, in its place
            pass
        ahead.dry = False
        return _build_segments(ride, rig, limits, progress, ahead)
    finally:  # also on Ctrl-C: drop the queued steps, wait only for the running ones
        pool.shutdown(wait=True, cancel_futures=True)


_WAIT = object()


def _in_place(fn, args: tuple, where: tuple, guess=_WAIT):
    """Run a costly step where it is needed (the serial build): fn(*args, *where)."""
    return fn(*args, *where)


def _arg_key(x) -> Any:
    """A hashable stand-in for an argument of a costly step: its value (paths by the inputs
    they are built from, arrays by their bytes); the rig, limits and options by identity, as
    both passes share them."""
    if isinstance(x, (SplinePath, SinePath)):
        return _arg_key(x.key)
    if isinstance(x, np.ndarray):
        return (x.dtype.str, x.shape, x.tobytes())
    if isinstance(x, (list, tuple)):
        return tuple(_arg_key(v) for v in x)
    if x is None or isinstance(x, (bool, int, float, str)):
        return x
    return ("id", id(x))


class _StopDry(Exception):
    """The dry pass cannot go on without a result it may not guess."""


class _Ahead:
    """Runs build_segments' costly steps ahead of it in a thread pool.

    Each step is fn(*args, *where): `where` (segment index, keyframes, start time, wording) only
    names the place in reports and messages, so a successful result depends on `args` alone.
    A first, dry pass over the ride submits each step it meets, keyed by its args, and goes on
    with a guess (a move of no duration, an authored segment played as written). A step without
    a guess (a PTP move, whose end decides what follows) is waited for while nothing has been
    guessed yet, and ends the dry pass after that. The real pass takes each result from the
    future with the same args; a step that failed there is run again in place, so its error
    names this pass's place. Where a guess was wrong, later args differ: the first step
    without a future cancels the queued ones and is computed in place, as are all after it
    that find none. Either way the segments and errors are those of the serial build."""

    def __init__(self, pool):
        self.pool = pool
        self.futures: dict = {}
        self.dry = True
        self.guessed = False
        self.taken = self.computed = 0  # real-pass steps from a future, and in place

    def __call__(self, fn, args: tuple, where: tuple, guess=_WAIT):
        key = (fn.__name__, _arg_key(args))
        fut = self.futures.get(key)
        if self.dry:
            if guess is _WAIT and self.guessed:
                raise _StopDry
            if fut is None:
                fut = self.futures[key] = self.pool.submit(fn, *args, *where)
            if guess is _WAIT:
                return fut.result()
            self.guessed = True
            return guess
        if fut is None or fut.cancelled():
            self.cancel()
            self.computed += 1
            return fn(*args, *where)
        if fut.exception() is not None:
            return fn(*args, *where)  # the same error, named from here
        self.taken += 1
        return fut.result()

    def cancel(self) -> None:
        for fut in self.futures.values():
            fut.cancel()


def _build_segments(ride: RideFile, rig: Rig, limits: Limits, progress: Progress, call) -> list[Segment]:
    items = ride.keyframes
    opts = ride.planning
    segs: list[Segment] = []
    t_now = 0.0
    first = items[0]
    pos, rot = _pose(first)
    _check_keyframe(rig, limits, opts.tension_margin_N, 0, pos, rot)

    delay = 0.0  # how much later than authored the ride runs after stretched segments

    def add(kind, idx, path, timing, authored, opt=None, stretch=1.0, stats=None, until=None):
        nonlocal t_now, delay
        seg = Segment(len(segs), kind, tuple(idx), path, timing, t_now, authored, opt, stretch, stats)
        segs.append(seg)
        t_now = seg.end if until is None else until  # a wait ends exactly at its time
        delay += seg.duration - path.s_end if stretch != 1.0 else 0.0

    if ride.transitions.from_home:
        hp, hr = rig.home_pose[:3], rotations_from_euler_zyx(rig.home_pose[3:])
        path = call(_ptp, (rig, limits, opts, hp, hr, pos, rot, None), (len(segs), [0], t_now, "the transition from home"))
        add("ptp", [0], path, TimeScaling.identity(path.s_end), False, path.s_end)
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
            seg_index = len(segs)
            k = call(_check_authored, (rig, limits, opts, path), (seg_index, [i], t_now, "motion"), guess=1.0)
            add("motion", [i], path, _authored_timing(path, k), True, stretch=k)
            run = [i]  # the pose after the motion is its start pose
            continue
        pos_i, rot_i = _pose(it)
        _check_keyframe(rig, limits, opts.tension_margin_N, i, pos_i, rot_i)
        run.append(i)
        if _is_stop(items, i) and it.interpolation == "ptp":
            start = segs[-1].path.evaluate(np.array([segs[-1].path.s_end])) if segs else None
            p_from = start.p[0] if start is not None else _pose(items[0])[0]
            r_from = start.R[0] if start is not None else _pose(items[0])[1]
            requested = None if it.t is None else it.t + delay - t_now
            path = call(_ptp, (rig, limits, opts, p_from, r_from, pos_i, rot_i, requested), (len(segs), run, t_now, f"the PTP move into keyframes[{i}]"))
            add("ptp", run, path, TimeScaling.identity(path.s_end), requested is not None, None if requested is not None else path.s_end)
            pos, rot = pos_i, rot_i
            if it.hold > 0:
                add("hold", [i], StationaryPath(pos, rot, it.hold), TimeScaling.identity(it.hold), True)
            run = [i]
            continue
        if _is_stop(items, i):
            _move(ride, rig, limits, run, segs, add, lambda: t_now, delay, call)
            pos, rot = pos_i, rot_i
            # arrival at a timed stop keyframe earlier than its time: wait
            due = None if it.t is None else it.t + delay
            if due is not None and due > t_now + TIME_EPS_S:
                add("hold", [i], StationaryPath(pos, rot, due - t_now), TimeScaling.identity(due - t_now), True, until=due)
            elif due is not None and due < t_now - TIME_EPS_S:
                last = segs[-1]
                raise InfeasibleError(
                    f"keyframes[{i}].t = {it.t:.3f} s cannot be met: the platform arrives at {t_now:.3f} s at the earliest",
                    report=_report(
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
        hp, hr = rig.home_pose[:3], rotations_from_euler_zyx(rig.home_pose[3:])
        if chord_knots(np.array([p_from, hp]), np.array([r_from, hr]))[-1] > 1e-9:
            path = call(_ptp, (rig, limits, opts, p_from, r_from, hp, hr, None), (len(segs), [n_items - 1], t_now, "the transition to home"))
            add("ptp", [n_items - 1], path, TimeScaling.identity(path.s_end), False, path.s_end)
    return segs


def _ptp(rig, limits, opts, p0, R0, p1, R1, requested, seg_index, run, t_start, what):
    """A verified Ruckig PTP move, or an InfeasibleError naming why."""
    from .ptp import plan_ptp

    def check(path):
        return timed_violations(rig, limits, opts, path, TimeScaling.identity(path.s_end), seg_index, run, t_start)

    try:
        path, scale, tries = plan_ptp(rig, limits, check, p0, R0, p1, R1, limit_fraction=opts.limit_fraction, requested=requested)
    except ValueError as exc:
        msg, minimum = exc.args[0], (exc.args[1] if len(exc.args) > 1 else None)
        raise InfeasibleError(
            f"segment {seg_index} ({what}): {msg}",
            report=_report("ptp infeasible", segment=seg_index, keyframe=run[-1], constraint="ptp", value=requested,
                           limit=None, time_s=t_start, requested_duration_s=requested, min_feasible_duration_s=minimum),
        ) from None
    return path


def _euler_of(R: np.ndarray) -> np.ndarray:
    from .transforms import euler_zyx_from_rotations

    return euler_zyx_from_rotations(R)


def _authored_timing(path: PosePath, factor: float) -> TimeScaling:
    return TimeScaling.identity(path.s_end) if factor == 1.0 else TimeScaling.stretched(path.s_end, factor)


def _move(ride: RideFile, rig: Rig, limits: Limits, run: list[int], segs, add, now, delay: float, call=_in_place) -> None:
    items = ride.keyframes
    opts = ride.planning
    if len(run) < 2:
        return
    poses = [_pose(items[k]) if isinstance(items[k], Keyframe) else None for k in run]
    if poses[0] is None:  # run starts right after a motion: at the motion's start pose
        prev = segs[-1].path.evaluate(np.array([segs[-1].path.s_end]))
        poses[0] = (prev.p[0], prev.R[0])
    P = np.array([p for p, _ in poses])
    R = np.array([r for _, r in poses])
    knots = chord_knots(P, R)
    steps = np.diff(knots)
    if len(run) == 2 and steps[0] < 1e-9:
        return  # a stop at the pose the platform is already at (e.g. after a canned motion)
    for j, st in enumerate(steps):
        if st < 1e-9:
            raise InputError(
                f"keyframes[{run[j + 1]}] repeats the pose of keyframes[{run[j]}]; use hold to stay", location=f"keyframes[{run[j + 1]}].pose"
            )
    timed = [items[k].t is not None for k in run[1:]]
    seg_index = len(segs)
    t_start = now()
    if all(timed):
        times = np.array([items[k].t for k in run[1:]], dtype=float) + delay - t_start
        if times[0] <= TIME_EPS_S:
            raise InfeasibleError(
                f"keyframes[{run[1]}].t = {items[run[1]].t:.3f} s is not after the segment start at {t_start:.3f} s",
                report=_report("requested time too short", segment=seg_index, keyframe=run[1], constraint="keyframe time",
                               value=float(items[run[1]].t), limit=t_start, time_s=t_start),
            )
        path = SplinePath(np.concatenate([[0.0], times]), P, R, ends="rest")
        k = call(_check_authored, (rig, limits, opts, path), (seg_index, run, t_start, "move"), guess=1.0)
        add("move", run, path, _authored_timing(path, k), True, stretch=k)
        return
    if any(timed[:-1]):
        with_t = [run[1 + j] for j, x in enumerate(timed) if x]
        without = [run[1 + j] for j, x in enumerate(timed) if not x]
        raise InputError(
            f"keyframes {with_t} have a time and {without} do not, between the same stops; give t to all or none "
            f"of them (a time on the closing stop alone is an arrival time), or add stop: true",
            location=f"keyframes[{without[0]}].t",
        )
    path = SplinePath(knots, P, R, ends="free")
    ts, opt, stats = call(_planned_move, (rig, limits, opts, path), (seg_index, run, t_start), guess=_NO_PLAN)
    add("move", run, path, ts, False, opt.duration, stats=stats)


#: What the dry pass of `_Ahead` assumes of a planned move: it takes no time.
_NO_PLAN = (TimeScaling.identity(0.0), TimeScaling.identity(0.0), None)


def _planned_move(rig: Rig, limits: Limits, opts, path: PosePath, seg_index: int, run: list[int], t_start: float):
    """A planned move: the checks no timing can fix, then `_plan_move`."""
    _check_path_only(rig, limits, opts, path, seg_index, run)
    return _plan_move(rig, limits, opts, path, seg_index, run, t_start)


#: Fractions of the limits a planned move is retried at when its check fails (speed and
#: acceleration, jerk): the discrete plan can overshoot between grid points.
RETRY_FRACTIONS = ((1.0, 1.0), (0.97, 0.9), (0.93, 0.8))


def _plan_move(rig: Rig, limits: Limits, opts, path: PosePath, seg_index: int, run: list[int], t_start: float):
    """TOPP-RA's optimum, then the jerk-limited timing warm-started from it, checked against
    every limit (retried at lower fractions of the limits when the check fails)."""
    where = f"segment {seg_index} (keyframes {run[0]}–{run[-1]})"
    problems: list[dict] = []
    optimum = None  # TOPP-RA at the ride's own fraction: what the result is compared with
    for f_va, f_j in RETRY_FRACTIONS:
        fraction = opts.limit_fraction * f_va
        try:
            opt = time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction, n_points=opts.grid_points)
            if optimum is None:
                optimum = opt
            ts, stats = jerk_limited(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction,
                                     jerk_fraction=opts.jerk_fraction * f_j, n_points=opts.grid_points, optimal=opt)
        except TimingFailed as exc:
            raise InfeasibleError(
                f"{where} could not be timed: {exc}",
                report=_report("timing failed", segment=seg_index, keyframe=run[0], constraint="timing", value=None, limit=None, time_s=t_start),
            ) from None
        mids = 0.5 * (ts.t[1:] + ts.t[:-1])
        problems = timed_violations(rig, limits, opts, path, ts, seg_index, run, t_start, tension_times=np.concatenate([ts.t, mids]))
        if not problems:
            return ts, optimum, {**stats, "limit_fraction": fraction, "jerk_fraction": opts.jerk_fraction * f_j}
    p0 = problems[0]
    cable = f" cable {p0['cable']}" if p0["cable"] else ""
    raise InfeasibleError(
        f"{where}: the jerk-limited timing still breaks {p0['constraint']}{cable} ({p0['value']:.3f} vs limit {p0['limit']} at "
        f"t = {p0['time_s']:.3f} s) even planned at {opts.limit_fraction * RETRY_FRACTIONS[-1][0]:.0%} of the speed and "
        f"acceleration limits and {opts.jerk_fraction * RETRY_FRACTIONS[-1][1]:.0%} of the jerk limit",
        report=_report("timing failed", segment=seg_index, keyframe=run[0], violations=problems, **{k: p0[k] for k in ("constraint", "cable", "value", "limit", "time_s")}),
    )


# -------------------------------------------------------------------------------- checking


def _report(kind: str, **fields) -> dict[str, Any]:
    return {"kind": kind, **{k: v for k, v in fields.items()}}


def _check_keyframe(rig: Rig, limits: Limits, margin: float, i: int, p: np.ndarray, R: np.ndarray) -> None:
    """A keyframe must be a reachable, statically wrench-feasible pose."""
    from .transforms import transforms_from_rotations

    T = transforms_from_rotations(R, p)
    from .kinematics import lengths_from_transforms
    from .statics import static_wrenches

    L = lengths_from_transforms(rig, T)
    for c in range(rig.n_cables):
        for bound, name, bad in ((limits.length_min_m, "length_min_m", L[c] < limits.length_min_m), (limits.length_max_m, "length_max_m", L[c] > limits.length_max_m)):
            if bad:
                raise InfeasibleError(
                    f"keyframes[{i}]: cable {c + 1} would be {L[c]:.4f} m long, beyond {name} = {bound} m",
                    report=_report("length out of range", keyframe=i, cable=c + 1, constraint=name, value=float(L[c]), limit=bound),
                )
    S = structure_matrices_from_transforms(rig, T)
    m = float(tension_margins_from_wrenches(S, static_wrenches(rig, T), limits.tension_min_N, limits.tension_max_N))
    if m < margin:
        raise InfeasibleError(
            f"keyframes[{i}] is outside the wrench-feasible workspace: holding it needs a tension margin of {m:.1f} N, "
            f"the ride requires {margin} N within [{limits.tension_min_N}, {limits.tension_max_N}] N",
            report=_report("keyframe not wrench-feasible", keyframe=i, constraint="tension margin", value=m, limit=margin),
        )


def _check_path_only(rig: Rig, limits: Limits, opts, path: PosePath, seg_index: int, run: list[int]) -> None:
    """Limits that no timing can fix: length range and static feasibility along the path."""
    s = np.linspace(0.0, path.s_end, max(200, int(400 * path.s_end)) + 1)
    ps = path.evaluate(s)
    L, _, _ = cable_derivatives_from_path(rig, ps)
    _length_range(limits, L, seg_index, run, where=lambda k: {"path_fraction": float(s[k] / path.s_end)})
    S = structure_matrices_from_transforms(rig, ps.T)
    w = required_wrenches(rig, ps.T)
    m = tension_margins_from_wrenches(S, w, limits.tension_min_N, limits.tension_max_N, floor=opts.tension_margin_N)
    k = int(np.argmin(m))
    if m[k] < opts.tension_margin_N:
        raise InfeasibleError(
            f"segment {seg_index} (keyframes {run[0]}–{run[-1]}) leaves the wrench-feasible workspace at "
            f"{100 * s[k] / path.s_end:.0f} % of its path: static tension margin {m[k]:.1f} N < {opts.tension_margin_N} N",
            report=_report("path not wrench-feasible", segment=seg_index, keyframe=run[0], constraint="tension margin",
                           value=float(m[k]), limit=opts.tension_margin_N, path_fraction=float(s[k] / path.s_end)),
        )


def _length_range(limits: Limits, L: np.ndarray, seg_index: int, run, where) -> None:
    for name, bound, viol in (
        ("length_min_m", limits.length_min_m, limits.length_min_m - L),
        ("length_max_m", limits.length_max_m, L - limits.length_max_m),
    ):
        k, c = np.unravel_index(np.argmax(viol), viol.shape)
        if viol[k, c] > 0:
            raise InfeasibleError(
                f"segment {seg_index}: cable {c + 1} reaches {L[k, c]:.4f} m, beyond {name} = {bound} m",
                report=_report("length out of range", segment=seg_index, keyframe=run[0], cable=int(c) + 1, constraint=name,
                               value=float(L[k, c]), limit=bound, **where(k)),
            )


def timed_violations(rig: Rig, limits: Limits, opts, path: PosePath, timing, seg_index: int, run: list[int], t_start: float,
                     *, tension_times: np.ndarray | None = None) -> list[dict]:
    """Violations of a timed segment, checked at CHECK_RATE_HZ: exact cable speed, acceleration
    and jerk (the path's s-derivatives with the timing's), and the tension margin with full
    dynamics at `tension_times` (default: every other instant). Lengths out of range raise."""
    t = np.linspace(0.0, timing.duration, int(np.ceil(timing.duration * CHECK_RATE_HZ)) + 1)
    L, vel, acc, jerk, ps_t, sd_t, sdd_t = cable_rates_at_times(rig, path, timing, t, with_sample=True)
    _length_range(limits, L, seg_index, run, where=lambda k: {"time_s": float(t_start + t[k])})
    problems = []
    for name, val, lim in (
        ("cable_speed_max_m_s", np.abs(vel), limits.cable_speed_max_m_s),
        ("cable_accel_max_m_s2", np.abs(acc), limits.cable_accel_max_m_s2),
        ("cable_jerk_max_m_s3", np.abs(jerk), limits.cable_jerk_max_m_s3),
    ):
        k, c = np.unravel_index(np.argmax(val), val.shape)
        if val[k, c] > lim:
            problems.append(dict(constraint=name, cable=int(c) + 1, value=float(val[k, c]), limit=lim, time_s=float(t_start + t[k])))
    if tension_times is None:  # every other instant of the rate check: its path sample
        tt, ps, sd, sdd = t[::2], ps_t.take(slice(None, None, 2)), sd_t[::2], sdd_t[::2]
    else:
        tt = np.asarray(tension_times, dtype=float)
        s, sd, sdd = timing.at_time(tt)
        ps = path.evaluate(s)
    S = structure_matrices_from_transforms(rig, ps.T)
    A, B, C = wrench_coefficients_from_path(rig, ps)
    m = tension_margins_from_wrenches(S, A * sdd[:, None] + B * (sd**2)[:, None] + C, limits.tension_min_N, limits.tension_max_N,
                                      floor=opts.tension_margin_N)
    k = int(np.argmin(m))
    if m[k] < opts.tension_margin_N:
        problems.append(dict(constraint="tension margin", cable=None, value=float(m[k]), limit=opts.tension_margin_N, time_s=float(t_start + tt[k])))
    return problems


def _check_authored(rig: Rig, limits: Limits, opts, path: PosePath, seg_index: int, run: list[int], t_start: float, kind: str) -> float:
    """An authored segment (s = t) must meet every limit as written, jerk included. Returns the
    factor it is played slower by: 1, or with `planning.stretch_infeasible` the smallest uniform
    stretch (within STRETCH_TOL) that meets every limit. Otherwise the error names the worst
    violation and the minimum feasible duration of the same path: the shorter of the uniform
    stretch and the jerk-limited optimum (when the path can be retimed freely)."""
    problems = timed_violations(rig, limits, opts, path, TimeScaling.identity(path.s_end), seg_index, run, t_start)
    if not problems:
        return 1.0
    factor = _stretch(rig, limits, opts, path, seg_index, run, t_start)
    if opts.stretch_infeasible and factor is not None:
        return factor
    t_opt = minimum_duration(rig, limits, opts, path)
    if factor is not None:
        t_opt = factor * path.s_end if t_opt is None else min(t_opt, factor * path.s_end)
    what = "the motion" if kind == "motion" else f"keyframes {run[0]}–{run[-1]}"
    p0 = problems[0]
    cable = f" cable {p0['cable']}" if p0["cable"] else ""
    hint = f"; the same path needs at least {t_opt:.3f} s (asked {path.s_end:.3f} s)" if t_opt else ""
    if opts.stretch_infeasible:
        hint += f"; no stretch up to {MAX_STRETCH:g}× fixes it"
    elif factor is not None:
        hint += "; planning.stretch_infeasible: true would play it slower by that much"
    raise InfeasibleError(
        f"segment {seg_index} ({what}) as authored breaks {p0['constraint']}{cable}: {p0['value']:.3f} vs limit {p0['limit']} "
        f"at t = {p0['time_s']:.3f} s{hint}",
        report=_report("authored timing infeasible", segment=seg_index, keyframe=run[-1] if kind == "move" else run[0],
                       requested_duration_s=path.s_end, min_feasible_duration_s=t_opt, violations=problems, **{k: p0[k] for k in ("constraint", "cable", "value", "limit", "time_s")}),
    )


#: Authored segments stretch by at most this factor, found to this relative tolerance.
MAX_STRETCH = 8.0
STRETCH_TOL = 0.005


def _stretch(rig: Rig, limits: Limits, opts, path: PosePath, seg_index: int, run: list[int], t_start: float) -> float | None:
    """The smallest factor k ≤ MAX_STRETCH (to STRETCH_TOL) with which s = t / k meets every limit.

    Under s = t/k the cable speed, acceleration and jerk are exactly L'/k, L''/k², L'''/k³, so
    the kinematic limits give k in closed form; only the tension margin (the wrench is
    B/k² + C) needs the search, from there."""

    def ok(k: float) -> bool:
        return not timed_violations(rig, limits, opts, path, TimeScaling.stretched(path.s_end, k), seg_index, run, t_start)

    s = np.linspace(0.0, path.s_end, int(np.ceil(path.s_end * CHECK_RATE_HZ)) + 1)
    _, L1, L2, L3 = cable_jerk_terms_from_path(rig, path, s)
    k = max(1.0, float(np.abs(L1).max()) / limits.cable_speed_max_m_s, float(np.sqrt(np.abs(L2).max() / limits.cable_accel_max_m_s2)),
            float(np.cbrt(np.abs(L3).max() / limits.cable_jerk_max_m_s3)))
    if k > MAX_STRETCH:
        return None
    if k > 1.0 and ok(k):
        return k
    lo, hi = k, min(k * 1.25, MAX_STRETCH)
    while not ok(hi):
        if hi >= MAX_STRETCH:
            return None
        lo, hi = hi, min(hi * 1.6, MAX_STRETCH)
    while hi / lo > 1 + STRETCH_TOL:
        mid = np.sqrt(lo * hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return float(hi)


def minimum_duration(rig: Rig, limits: Limits, opts, path: PosePath) -> float | None:
    """The shortest duration of `path` within every limit: jerk-limited (or, failing that, the
    TOPP-RA optimum, a lower bound); None when no timing exists."""
    try:
        opt = time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction, n_points=opts.grid_points)
    except TimingFailed:
        return None
    try:
        return jerk_limited(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                            jerk_fraction=opts.jerk_fraction, n_points=opts.grid_points, optimal=opt)[0].duration
    except TimingFailed:
        return opt.duration


# -------------------------------------------------------------------------------- sampling


def sample_segments(rig: Rig, segments: list[Segment], rate_hz: float, *, threads: int = 1, limits: Limits | None = None,
                    margin: float = 0.0, t_ref: float | None = None) -> Track:
    """Sample the ride at `rate_hz` from t = 0; the end is padded at rest to the next tick
    (the segments in `threads` threads). With `limits`, also the tensions, from the same path
    samples: the bounded QP (continuous in time) within [t_min + margin, t_max − margin] around
    `t_ref`; samples where the timing grid left no margin fall back to the plain bounds. Raises
    `InfeasibleError` at the first sample without tensions in the plain bounds."""
    total = segments[-1].end if segments else 0.0
    K = int(np.ceil(total * rate_hz - 1e-9)) + 1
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
    past = t > total + 1e-12

    def one(seg: Segment) -> None:  # fills the segment's own rows
        sel = np.arange(bounds[seg.index], bounds[seg.index + 1])
        if sel.size == 0:
            return
        s, sd, sdd = seg.timing.at_time(t[sel] - seg.start)
        sd, sdd = np.where(past[sel], 0.0, sd), np.where(past[sel], 0.0, sdd)
        ps = seg.path.evaluate(s)
        L, L1, L2, u, r = cable_derivatives_from_path(rig, ps, geometry=True)
        out["p"][sel] = ps.p
        v, a = out["v"][sel], out["a"][sel] = time_derivatives(ps.dp, ps.ddp, sd, sdd)
        om, al = out["omega"][sel], out["alpha"][sel] = time_derivatives(ps.w, ps.dw, sd, sdd)
        q[sel] = quaternions_from_rotations(ps.R)
        Lk[sel] = L
        Ld[sel], Ldd[sel] = time_derivatives(L1, L2, sd, sdd)
        if limits is not None:  # the structure matrix from the same geometry
            S = structure_matrices_from_unit_vectors(u, r)
            w = required_wrenches(rig, ps.T, omega=om, acc=a, alpha=al)
            tensions[sel], feasible[sel] = _tensions(limits, S, w, margin, t_ref)

    thread_map(one, segments, threads_for(K, threads))
    if not feasible.all():
        _tension_infeasible(limits, segments, t, idx, int(np.flatnonzero(~feasible)[0]))
    for name in ("v", "a", "omega", "alpha"):
        out[name][past] = 0.0
    Ld[past] = 0.0
    Ldd[past] = 0.0
    # keep quaternions in one hemisphere along time (continuity for consumers)
    flip = np.concatenate([[False], np.sum(q[1:] * q[:-1], axis=-1) < 0])
    sign = np.where(np.logical_xor.accumulate(flip), -1.0, 1.0)
    q = q * sign[:, None]
    jerk = np.zeros_like(Ldd)
    if K > 1:
        jerk[1:] = np.diff(Ldd, axis=0) * rate_hz
    return Track(rate_hz=float(rate_hz), t=t, p=out["p"], q=q, v=out["v"], omega=out["omega"], a=out["a"], alpha=out["alpha"],
                 lengths=Lk, speeds=Ld, accels=Ldd, jerks=jerk, tensions=tensions, segment=idx)


def _tensions(limits: Limits, S: np.ndarray, w: np.ndarray, margin: float, t_ref: float | None) -> tuple[np.ndarray, np.ndarray]:
    """The bounded QP's tensions (..., n) for S t = w within the margined bounds, falling back
    to the plain bounds where they leave none; and where any were found (...)."""
    lo, hi = limits.tension_min_N + margin, limits.tension_max_N - margin
    ref = np.clip(0.5 * (lo + hi) if t_ref is None else t_ref, lo, hi)
    t, ok = tensions_bounded(S, w, lo, hi, ref)
    if not ok.all():
        bad = ~ok
        t[bad], ok[bad] = tensions_bounded(S[bad], w[bad], limits.tension_min_N, limits.tension_max_N, ref)
    return t, ok


def _tension_infeasible(limits: Limits, segments, t: np.ndarray, segment_of: np.ndarray, k: int):
    seg = segments[int(segment_of[k])]
    raise InfeasibleError(
        f"segment {seg.index}: no tensions within [{limits.tension_min_N}, {limits.tension_max_N}] N hold the "
        f"platform on its trajectory at t = {t[k]:.4f} s",
        report=_report("tension infeasible", segment=seg.index, keyframe=seg.items[0], constraint="tension bounds",
                       value=None, limit=[limits.tension_min_N, limits.tension_max_N], time_s=float(t[k])),
    )


def distribute_tensions(rig: Rig, limits: Limits, track: Track, segments, *, margin: float, t_ref: float, threads: int = 1) -> Track:
    """The tensions of an existing track's samples: the problem `sample_segments` solves with
    `limits`, posed from the track's own arrays (in `threads` threads: each sample is its own
    problem)."""
    from .transforms import rotations_from_quaternions, transforms_from_rotations

    def chunk(sl: slice) -> tuple[np.ndarray, np.ndarray]:
        T = transforms_from_rotations(rotations_from_quaternions(track.q[sl]), track.p[sl])
        w = required_wrenches(rig, T, omega=track.omega[sl], acc=track.a[sl], alpha=track.alpha[sl])
        return _tensions(limits, structure_matrices_from_transforms(rig, T), w, margin, t_ref)

    parts = thread_map(chunk, sample_chunks(track.n_samples, threads), threads)
    t, ok = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    if not ok.all():
        _tension_infeasible(limits, segments, track.t, track.segment, int(np.flatnonzero(~ok)[0]))
    return track.replace(tensions=t)
