"""`compile_ride`: the single entry from a ride to a verified track (the CLI and the service
only parse, call this, and map errors). Export is a separate step (`planner.export`).

Stages: segments (ride → paths) → timing (authored s = t, or planned: TOPP-RA's optimum, then
jerk-limited) → sampling at the output rate → tension distribution → independent verification.

Timing semantics (README "Ride files"): the ride is cut into segments at *stops* (the first
and last keyframe, keyframes with `hold` or `stop`, and both ends of canned motions). Between
stops, keyframes form one C⁴ path. If every keyframe after the first of a segment has a `t`,
the segment is *authored*: the path is the time spline through (t, pose) and is checked
against every limit; otherwise it is *planned*: as fast as the limits allow, jerk included
(TOPP-RA's time-optimal scaling warm-starts the jerk-limited one, `planner.trajectory`).
A `t` on the closing stop of a planned segment alone is an arrival time: the platform waits
there until then (an error names the earliest possible arrival when it cannot make it).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

from .. import __version__
from ..base.cache import ContentCache
from ..base.errors import InputError, VerificationError
from ..base.parallel import blas_single_threaded, call_all, threads_for
from ..base.parallel import resolve as resolve_threads
from ..model.bundle import TrackBundle
from ..model.limits import Limits
from ..model.ride import RideFile, ride_sha256
from ..model.rig import Rig
from ..model.track import Track
from ..rigs.loading import load_rig
from .context import Context
from .progress import Progress, _noop
from .ride_checks import check_dose, check_envelope_runs
from .sampling import MIN_TRACK_SAMPLES, sample_segments, samples_of
from .segments import Segment, build_segments


#: What a compile holds in memory per track sample (arrays of the track, tensions, verification
#: temporaries, the track file's chunks), and what it needs besides (imports, solvers) [bytes]:
#: upper bounds of what benchmarks/bench_service.py measures (README "Cost model": 205 MB +
#: 2.2 KB per sample from 30 000 to 900 000 samples, planner 0.9.0), with a quarter to spare.
BYTES_PER_SAMPLE = 2_800
BASE_BYTES = 300 * 2**20


@dataclass(frozen=True)
class Budget:
    """Bounds on one compile's cost, checked after the segments are timed and before any
    sampling: the planned duration [s], the samples (duration × rate) and the estimated
    memory [MB] (`BASE_BYTES + BYTES_PER_SAMPLE` per sample, plus `reserved_mb` the process
    holds besides: a service worker's cache). None: unbounded."""

    max_duration_s: float | None = None
    max_samples: int | None = None
    max_memory_mb: float | None = None
    reserved_mb: float = 0.0

    @staticmethod
    def memory_mb(samples: int) -> float:
        return (BASE_BYTES + BYTES_PER_SAMPLE * samples) / 2**20

    def check(self, duration_s: float, rate_hz: float) -> None:
        """Raise `BudgetError` if a track of `duration_s` at `rate_hz` exceeds a bound."""
        samples = int(duration_s * rate_hz) + 2
        errors = []
        if self.max_duration_s is not None and duration_s > self.max_duration_s:
            errors.append({"loc": "keyframes", "msg": f"the planned track lasts {duration_s:.1f} s, over the limit of {self.max_duration_s:g} s"})
        if self.max_samples is not None and samples > self.max_samples:
            errors.append({"loc": "output_rate_hz", "msg": f"the planned track has {samples} samples ({duration_s:.1f} s at {rate_hz:g} Hz), "
                                                           f"over the limit of {self.max_samples}"})
        mem = self.memory_mb(samples) + self.reserved_mb
        if self.max_memory_mb is not None and mem > self.max_memory_mb:
            beside = f" (with the {self.reserved_mb:.0f} MB the worker's cache may hold)" if self.reserved_mb else ""
            errors.append({"loc": "output_rate_hz", "msg": f"compiling {samples} samples needs about {mem:.0f} MB{beside}, over the "
                                                           f"limit of {self.max_memory_mb:g} MB"})
        if errors:
            raise BudgetError(errors, duration_s=duration_s, samples=samples, memory_mb=mem)


class BudgetError(InputError):
    """The planned track exceeds a `Budget` bound (raised before sampling)."""

    def __init__(self, errors: list[dict], *, duration_s: float, samples: int, memory_mb: float):
        self.duration_s, self.samples, self.memory_mb = duration_s, samples, memory_mb
        msg = "; ".join(e["msg"] for e in errors)
        super().__init__(msg, location=errors[0]["loc"], errors=errors)
        self.args = (msg,)

    def to_dict(self) -> dict[str, Any]:
        return {"error": "BudgetExceeded", "message": str(self), "errors": self.errors,
                "planned_duration_s": self.duration_s, "samples": self.samples, "memory_mb": round(self.memory_mb, 1)}


@dataclass(frozen=True, eq=False)
class CompiledRide:
    """What `compile_ride` returns: the `TrackBundle` the exporter writes, and beside it the
    planner's own view (the numeric rig and limits, the segments with their timings, and how
    long each stage took)."""

    ride: RideFile
    rig: Rig
    limits: Limits
    segments: tuple[Segment, ...]
    bundle: TrackBundle
    timings_s: dict[str, float] = field(default_factory=dict)

    @property
    def track(self) -> Track:
        return self.bundle.track

    @property
    def verification(self) -> dict[str, Any]:
        return self.bundle.verification

    @property
    def planning(self) -> dict[str, Any]:
        return self.bundle.planning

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
            "verification": {"ok": self.bundle.verified, "checks": self.verification.get("checks", [])},
            "planning": self.planning,
            **({"cue": self.bundle.cue.scorecard} if self.bundle.cue is not None else {}),
        }


#: How often a compile plans its moves again from later rungs (`_moves_unresolved`).
MAX_REPLANS = 4


def _near(segments, check: dict, reach: float) -> list[Segment]:
    """The segments within `reach` [s] of the worst sample of a failed check (none without one)."""
    t = check.get("time_s")
    return [] if t is None else [g for g in segments if g.start - reach <= t <= g.end + reach]


def _replan_key(g: Segment) -> str:
    """What a move the planner timed is planned from, as `Context.slower` names it: a planned
    move's path, a PTP move's poses (`trajectory.ptp.ptp_key`)."""
    from ..base.cache import fingerprint

    return fingerprint(g.path if g.kind == "move" else g.path.planned_from)


def _moves_unresolved(ride: RideFile, segments, bad: list[dict], slower: dict[str, int]) -> dict[str, int]:
    """The moves to plan again from a later rung (`moves.replan_rung`), by `_replan_key`: when
    every failed check is one of the verifier's consistency checks (`verify.CONSISTENCY_CHECKS`)
    and the samples it reads (two either side of its worst) reach a move the planner timed (a
    planned move or a PTP move). Such a timing varies faster than the output rate resolves
    (measured on random rigs at 50 Hz: a planned move's s̈ that dips and recovers within two
    knots 0.021 s apart, 0.04 → −1.07 → 0.28, where a limit is at its bound; two rest-to-rest
    PTP moves whose 12 ms jerk phases met; each sample's acceleration 0.05-0.2 m/s² from its
    velocities' differences, 0.002-0.008 allowed). The samples are those the verifier checks,
    so the replanning is exact, and a track that verified at once is never replanned. Else {}
    (the defect is reported as such)."""
    from ..verification.verify import CONSISTENCY_CHECKS
    from .moves import replan_rung

    later: dict[str, int] = {}
    for c in bad:
        if c["name"] not in CONSISTENCY_CHECKS:
            return {}
        found = False
        for g in _near(segments, c, 2.0 / ride.output_rate_hz):
            if (g.kind == "move" and not g.authored and g.stats) or g.kind == "ptp":
                key = _replan_key(g)
                rung = replan_rung(g.kind, g.stats["rung"] if g.kind == "move" else slower.get(key, 0))
                if rung is not None:
                    later[key], found = rung, True
        if not found:
            return {}
    return later


def _samples_unresolved(ride: RideFile, segments, bad: list[dict]):
    """An InfeasibleError when every failed check is one of the verifier's consistency checks of
    the track's derivatives against its samples (`verify.CONSISTENCY_CHECKS`) and fails inside
    an authored segment (a canned motion or a run with keyframe times): its motion, as the author
    timed it, varies faster than the output rate resolves. Found so: a `motion: samples` whose
    samples' quantisation at small motions (the cue of a parked vehicle written to 1e-7 m); a
    0.2 s sine at 60 rad/s sampled at 20 Hz. That is the motion as authored, not a planner
    defect; else None (the defect is reported as such)."""
    from ..base.errors import InfeasibleError
    from ..model.ride import SamplesMotion, SineMotion
    from ..verification.verify import CONSISTENCY_CHECKS
    from .context import report

    where = []
    for c in bad:
        seg = next((g for g in _near(segments, c, 1.0 / ride.output_rate_hz) if g.authored and g.kind in ("motion", "move")), None)
        if c["name"] not in CONSISTENCY_CHECKS or seg is None:
            return None
        where.append(seg)
    c, seg = bad[0], where[0]
    item = ride.keyframes[seg.items[0]] if seg.kind == "motion" else None
    if isinstance(item, SamplesMotion):
        what, fix = "the spline through its samples varies", "write its poses to more decimals (1e-9 m and 1e-8 deg), smooth them, or raise output_rate_hz"
    elif isinstance(item, SineMotion):
        what, fix = "its sines vary", "lower its omega_rad_s, or raise output_rate_hz"
    else:
        what, fix = "the spline through its timed keyframes varies", "give its keyframes later times, or raise output_rate_hz"
    name = f"segment {seg.index} (the motion, keyframes[{seg.items[0]}])" if item is not None else \
        f"segment {seg.index} (keyframes {seg.items[0]}–{seg.items[-1]}, as authored)"
    return InfeasibleError(
        f"{name}: {what} faster than {ride.output_rate_hz:g} Hz resolves: {c['message']}. To fix: {fix}",
        report=report("samples unresolved at the output rate", segment=seg.index, keyframe=seg.items[0], constraint=c["name"],
                      value=c["worst"], limit=c["limit"], time_s=c["time_s"]),
    )


def _plan_sample_verify(ride: RideFile, rig: Rig, limits: Limits, ctx: Context, planning: dict, clock: dict, t0: float, *, progress,
                        threads: int, cache, processes: bool, budget, verify: bool, slower: tuple):
    """One pass of `compile_ride`: the segments (planned moves in `slower` from their later rung),
    the ride-spanning checks, the samples, and the verification. Returns (segments, bundle, the
    failed checks: empty when verified or not verified at all)."""
    import time

    progress("segments", 0.0)
    segments = build_segments(ride, rig, limits, progress=progress, threads=threads, cache=cache, processes=processes, slower=slower)
    if slower:  # (the track says which moves it planned again, and from which rung)
        rungs = dict(slower)
        keys = {g.index: _replan_key(g) for g in segments if g.kind in ("move", "ptp")}
        planning = planning | {"replanned_moves": [{"segment": i, "kind": segments[i].kind, "retry_rung": rungs[k]}
                                                   for i, k in keys.items() if k in rungs]}
    # what spans the whole ride, before sampling (with `processes`, for a long ride, side by side; the first one's error first)
    ride_checks = (functools.partial(check_envelope_runs, ctx, segments, cache), functools.partial(check_dose, ctx, segments, cache))
    end = segments[-1].end if segments else 0.0
    samples = samples_of(end, ride.output_rate_hz)
    if samples < MIN_TRACK_SAMPLES:
        raise InputError(
            f"the ride lasts {end:.6g} s: at {ride.output_rate_hz:g} Hz that is {samples} samples, and a track needs at least "
            f"{MIN_TRACK_SAMPLES} (a ride longer than {(MIN_TRACK_SAMPLES - 2) / ride.output_rate_hz:g} s); hold a keyframe longer or "
            f"raise output_rate_hz",
            location="output_rate_hz",
        )
    call_all(ride_checks, threads_for(samples, threads) if processes else 1, processes=processes)
    clock["segments_and_timing"] = time.perf_counter() - t0
    if budget is not None:
        budget.check(end, ride.output_rate_hz)
    t1 = time.perf_counter()
    progress("sampling", 0.0)
    track = sample_segments(rig, segments, ride.output_rate_hz, threads=threads, limits=limits, margin=ride.planning.tension_margin_N,
                             t_ref=ctx.tension_reference, cache=cache)
    progress("tensions", 1.0)
    clock["sampling_and_tensions"] = time.perf_counter() - t1
    bundle = TrackBundle(track=track, rig_doc=rig.to_json_dict(), limits=limits.to_dict(), ride_doc=ride.model_dump(mode="json"),
                         ride_sha256=ride_sha256(ride), planning=planning, cable_names=rig.cable_names)
    if not verify:  # (unverified bundles are never exported: the exporter refuses them)
        return segments, bundle, []
    from ..verification.verify import verify_bundle

    t3 = time.perf_counter()
    progress("verification", 0.0)
    bundle = bundle.with_verification(verify_bundle(bundle, threads=threads, cache=cache, processes=processes))
    clock["verification"] = time.perf_counter() - t3
    return segments, bundle, [] if bundle.verified else [c for c in bundle.verification["checks"] if not c["ok"]]


@blas_single_threaded()
def compile_ride(
    ride: RideFile,
    *,
    rig: Rig | None = None,
    progress: Progress | None = None,
    verify: bool = True,
    threads: int | None = None,
    budget: Budget | None = None,
    cache: ContentCache | None = None,
    processes: bool = False,
) -> CompiledRide:
    """Ride → verified track. Raises `InputError`, `InfeasibleError` or `VerificationError`.

    `threads` (default: `planner.base.parallel.default_threads()`) plan the segments side by side
    and share the sampling, tensions and verification; the result is the same for any number.
    `budget` bounds the planned track before it is sampled (`BudgetError`, an InputError).
    With a `cache` (`planner.base.cache.ContentCache`), every costly step whose exact inputs it
    has seen (planned segments, sampled segments, ranges of the verification) takes the result
    stored then, so a recompile after an edit redoes only what the edit reaches; the track and
    its report are those of a compile without one. With `processes` (and no `cache`: its
    results would stay in the workers), the steps that are mostly Python (the planned moves'
    timing, the ride-spanning rider checks, the verification's blocks and safe stops) run in
    `threads` processes forked from this one instead of threads (`planner.base.parallel`):
    faster on a cold compile, the same result; for a process that may fork, such as the CLI's
    (not a server's worker that holds a cache).
    The ride's `limits` may only tighten the rig's (`Limits.for_ride`)."""
    import time

    progress = progress or _noop
    clock: dict[str, float] = {}
    t0 = time.perf_counter()
    base_rig = rig if rig is not None else load_rig(ride.rig)
    limits = base_rig.limits.for_ride(ride.limits, widest=base_rig.file.ride_limits_widest)
    rig = base_rig if limits is base_rig.limits else base_rig.with_limits(limits)
    if ride.safety.model_dump(exclude_none=True):
        from ..model.safety import effective_safety

        try:
            safety, _ = effective_safety(rig.file.safety, ride.safety)
        except ValueError as exc:
            raise InputError(str(exc), location="safety") from None
        rig = rig.with_safety(safety)
    opts = ride.planning
    ctx = Context(rig, limits, opts)
    t_ref = ctx.tension_reference
    planning = {
        "tension_margin_N": opts.tension_margin_N,
        "tension_reference_N": t_ref,
        "limit_fraction": opts.limit_fraction,
        "grid_points": opts.grid_points,
    }
    if 2 * opts.tension_margin_N >= limits.tension_max_N - limits.tension_min_N:
        raise InputError("the tension margin leaves no tension range", location="planning.tension_margin_N")
    if not limits.tension_min_N <= t_ref <= limits.tension_max_N:
        raise InputError(f"{t_ref} N is outside the tension range [{limits.tension_min_N}, {limits.tension_max_N}] N",
                         location="planning.tension_reference_N")
    threads = resolve_threads(threads)
    processes = processes and cache is None
    slower: dict[str, int] = {}
    for replan in range(MAX_REPLANS + 1):
        segments, bundle, bad = _plan_sample_verify(ride, rig, limits, ctx, planning, clock, t0, progress=progress, threads=threads,
                                                    cache=cache, processes=processes, budget=budget, verify=verify,
                                                    slower=tuple(sorted(slower.items())))
        if not bad:
            break
        # the planner's own timings first (where a failure reaches both, the authored motion may not be the cause)
        later = _moves_unresolved(ride, segments, bad, slower)
        if not later or replan == MAX_REPLANS:
            unresolved = _samples_unresolved(ride, segments, bad)
            if unresolved is not None:
                raise unresolved
            raise VerificationError(
                "internal planner defect: the sampled track failed its independent verification although every segment "
                "passed the planner's own checks (please report the ride): " + "; ".join(c["message"] for c in bad),
                report=bundle.verification
            )
        slower |= later
    progress("done", 1.0)
    clock["compile_total"] = time.perf_counter() - t0
    return CompiledRide(ride=ride, rig=rig, limits=limits, segments=tuple(segments), bundle=bundle, timings_s=clock)
