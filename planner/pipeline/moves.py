"""Planned moves (TOPP-RA, then jerk-limited, checked and retried) and PTP moves, as steps of
the segment build."""

from __future__ import annotations

import numpy as np

from ..base.errors import InfeasibleError
from ..trajectory.canonical import TimingFailed
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.scaling import TimeScaling, jerk_for_phases
from ..trajectory.topp import time_optimal
from .checks import _check_path_only, is_envelope_run, rate_violations, timed_violations
from .context import Context, Place, Violation, report


#: The jerk of a PTP move planned again (`Context.slower`) is this power of its rung of what the
#: limits allow: a lower jerk lengthens the jerk phases, which the output rate may not resolve
#: (measured: two rest-to-rest moves of a random rig met with 12 ms jerk phases, and their
#: samples at 50 Hz verified from a quarter of the jerk on, not at a half).
PTP_REPLAN_JERK = 0.5
#: The first rung a PTP move is planned again from, its last, and the rungs each later pass
#: steps: a quarter of the jerk again, and MIN_PHASE_S doubled (a tiny move, 0.1 mm and 1e-4° at
#: 250 Hz, is jerk phases and little else: by the jerk alone its samples verified at 1/64, rung
#: 6, not at 1/16; with phases of at least MIN_PHASE_S, at rung 2).
PTP_REPLAN_RUNG, PTP_MAX_RUNG, PTP_REPLAN_STEP = 2, 8, 2
#: The share of the cable speed, acceleration and jerk limits a PTP move of its own timing is
#: checked against, as a planned move keeps STOP_RESERVE: its limits are raised to where its
#: check passes (`trajectory.ptp._raised`), and at the check's very edge the samples between its
#: instants broke them (measured: a random rig's move from home at 0.341001 m/s, limit 0.341, and
#: 19 samples without a safe stop). A move of a requested duration is checked at the limits
#: themselves, as before: it is not raised, and a tighter check could refuse its time.
PTP_RESERVE = 0.97


def ptp_args(ctx: Context, p0, R0, p1, R1, requested: float | None) -> tuple:
    """The arguments of the `_ptp` step between two poses: with the rung it is planned at."""
    from ..trajectory.ptp import ptp_key

    return (ctx, p0, R0, p1, R1, requested, ctx.first_rung(ptp_key(p0, R0, p1, R1, requested)))


def _ptp(ctx: Context, p0, R0, p1, R1, requested: float | None, rung: int, place: Place):
    """A Ruckig PTP move that passes every check of a timed segment, and the TOPP-RA optimum of
    its path under the same constraints (what the ratio to optimal is measured against); or an
    InfeasibleError naming why. Its path is checked like every other (`_check_path_only`:
    lengths, static feasibility, interference), then timed, its jerk within PTP_REPLAN_JERK^rung
    of the limits' (`rung` 0 but where the compile plans it again). A move of its own timing
    (no `requested` duration) keeps PTP_RESERVE of the cable speed, acceleration and jerk limits
    in its checks."""
    import dataclasses

    from ..trajectory.ptp import PtpInfeasible, plan_ptp

    lim = ctx.limits
    held = ctx if requested else dataclasses.replace(ctx, limits=dataclasses.replace(
        lim, cable_speed_max_m_s=PTP_RESERVE * lim.cable_speed_max_m_s, cable_accel_max_m_s2=PTP_RESERVE * lim.cable_accel_max_m_s2,
        cable_jerk_max_m_s3=PTP_RESERVE * lim.cable_jerk_max_m_s3))

    def check(path):
        _check_path_only(ctx, path, place)
        return timed_violations(held, path, TimeScaling.identity(path.s_end), place)

    def screen(path):
        return rate_violations(held, path, TimeScaling.identity(path.s_end), place)

    try:
        path, _, _ = plan_ptp(ctx.rig, ctx.limits, check, p0, R0, p1, R1, limit_fraction=ctx.opts.limit_fraction, requested=requested,
                              jerk_scale=PTP_REPLAN_JERK**rung, min_phase_s=min_phase_s("ptp", rung), screen=screen)
    except PtpInfeasible as exc:
        raise InfeasibleError(
            f"{place.name()}: {exc}",
            report=report("ptp infeasible", segment=place.segment, keyframe=place.last, constraint="ptp", value=requested,
                          limit=None, time_s=place.t_start, requested_duration_s=requested, min_feasible_duration_s=exc.minimum_s),
        ) from None
    opts = ctx.opts
    try:
        optimum = time_optimal(ctx.rig, path, ctx.limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                               n_points=opts.grid_points, rider=ctx.rider).duration
    except TimingFailed:
        optimum = None
    return path, optimum


#: What the dry pass of `_Ahead` assumes of a planned move: it takes no time.
_NO_PLAN = (TimeScaling.identity(0.0), TimeScaling.identity(0.0), None)


def _planned_move(ctx: Context, path: PosePath, first: int, place: Place):
    """A planned move: the checks no timing can fix, then `_plan_move` from the retry rung
    `first` (0, or later where the compile found the samples of an earlier timing unresolved:
    `Context.slower`)."""
    _check_path_only(ctx, path, place)
    return _plan_move(ctx, path, place, first)


#: The share of the speed and acceleration limits the jerk-limited timing of a planned move uses
#: at first: a stop from any instant slows the clock along the path, and its deceleration adds
#: ℓ′σ̈ to the cable acceleration ℓ″σ̇² the move already uses, so the move leaves this headroom
#: (measured: at 100 % every move of the 180 s benchmark ride failed its stop check, at 97 % none).
STOP_RESERVE = 0.97
#: Fractions of the limits a planned move is timed at (speed and acceleration, jerk), the next
#: one when the check of the one before fails: the discrete plan can overshoot between grid
#: points, and a stop may need more headroom (slower always helps: every term of a stop shrinks
#: with speed). The first reuses TOPP-RA's optimum at the ride's own fraction as its warm start.
#: The last rungs are for stops near the static workspace's edge: a stop's tension condition
#: (1 − σ̇²) m_s + σ̇² m_n ≥ |σ̈| κ needs κ (the velocity's inertial wrench, in proportion to the
#: speed) small beside the static margin m_s, which the path checks keep above the ride's
#: tension margin (measured: a random rig's 12-keyframe move, 13 N of static margin, passed its
#: stops at 35 % and at no rung above). The last three are for limits far below the stops' needs
#: (measured: a rig with a cable acceleration limit of 0.001 m/s², whose 0.1 m move had no stop
#: within the longest stop time at 15 % and has one at 8 %).
RETRY_FRACTIONS = ((STOP_RESERVE, 1.0), (0.97, 0.9), (0.93, 0.8), (0.85, 0.65), (0.7, 0.5), (0.5, 0.3), (0.35, 0.2), (0.25, 0.12),
                   (0.15, 0.06), (0.08, 0.03), (0.04, 0.015), (0.02, 0.006))
#: The first rung a planned move is planned again from when the output rate did not resolve its
#: timing: the rungs before it lower the fractions by 3-7 %, which left the dips of the three
#: moves found (each verified from this one: 85 % of the speed and acceleration limits, 65 % of
#: the jerk).
REPLAN_RUNG = 3


#: The shortest jerk phase of a move planned again, at its first replanned rung [s], doubling with
#: each later pass: what the output rate resolves does not scale with the move. A tiny move (10 µm
#: to 0.3 mm) is jerk phases and little else, of (s / 2j)^(1/3) = 2-20 ms at full jerk, and its
#: samples at 50-250 Hz missed their velocities' differences at every lower fraction of the jerk
#: the ladder has (measured: 6 of 60 such rides; a phase of a few samples resolves).
MIN_PHASE_S = 0.02


def min_phase_s(kind: str, rung: int) -> float:
    """The shortest jerk phase [s] of a move of `kind` timed at `rung`: none below the rung the
    kind is first planned again from, then MIN_PHASE_S doubling per pass of `replan_rung`."""
    first, _, step = _replan_ladder(kind)
    return 0.0 if rung < first else MIN_PHASE_S * 2.0 ** ((rung - first) // step)


def _replan_ladder(kind: str) -> tuple[int, int, int]:
    """(first, last, step) of the rungs a move of `kind` is planned again at."""
    return (REPLAN_RUNG, len(RETRY_FRACTIONS) - 1, 1) if kind == "move" else (PTP_REPLAN_RUNG, PTP_MAX_RUNG, PTP_REPLAN_STEP)


def replan_rung(kind: str, rung: int) -> int | None:
    """The rung a move of `kind` ("move": a planned one, "ptp"), timed at `rung`, is planned
    again from when the output rate did not resolve its samples (`Context.slower`); None when it
    has no later one."""
    first, last, step = _replan_ladder(kind)
    return min(max(rung + step, first), last) if rung < last else None


def _plan_move(ctx: Context, path: PosePath, place: Place, first: int = 0):
    """TOPP-RA's optimum, then the jerk-limited timing warm-started from it, checked against
    every limit (retried at lower fractions of the limits when the check fails, from
    RETRY_FRACTIONS[first] on). A move whose retries all keep the rider beyond an envelope level
    for longer than it allows (where its path's own G is at or beyond a sustained level, a tilt,
    slower only dwells there longer) is planned once more letting G there go up to just below
    the next level (`RiderLimits.hurry`)."""
    opts = ctx.opts
    got, problems = _retried(ctx, path, place, ctx.rider, first)
    hurried = ctx.rider.hurrying()
    if got is None and hurried is not None and any(is_envelope_run(v) for v in problems):
        try:
            got, _ = _retried(ctx, path, place, hurried, first)
        except InfeasibleError:  # (not timed at all so: the first planning's violations say more)
            got = None
    if got is not None:
        return got
    p0 = problems[0]
    if all(is_envelope_run(v) for v in problems):  # (what the path's own G does, which slower only prolongs)
        raise InfeasibleError(
            f"{place.name()}: the rider feels {p0.constraint.removeprefix('rider ').removesuffix(' for [s]')} for {p0.value:.2f} s from "
            f"t = {p0.time_s:.2f} s in every timing tried (down to {opts.limit_fraction * RETRY_FRACTIONS[-1][0]:.0%} of the limits), where "
            f"the envelope allows {p0.limit:g} s: the path's own G there (its tilt, with the rig's gravity of "
            f"{ctx.rig.gravity:g} m/s²) keeps it beyond that level, and slower only dwells there longer; tilt the keyframes there less",
            report=report("rider envelope along the path", segment=place.segment, keyframe=place.first,
                          violations=[v.to_dict() for v in problems], timing_can_help=False, **p0.to_dict()),
        )
    cable = f" cable {p0.cable}" if p0.cable else ""
    raise InfeasibleError(
        f"{place.name()}: internal planner defect — the path passed every check no timing can fix, yet the jerk-limited "
        f"timing still breaks {p0.constraint}{cable} ({p0.value:.3f} vs limit {p0.limit} at t = {p0.time_s:.3f} s) even planned at "
        f"{opts.limit_fraction * RETRY_FRACTIONS[-1][0]:.0%} of the speed and acceleration limits and "
        f"{opts.jerk_fraction * RETRY_FRACTIONS[-1][1]:.0%} of the jerk limit; please report the ride",
        report=report("timing failed", segment=place.segment, keyframe=place.first, violations=[v.to_dict() for v in problems], **p0.to_dict()),
    )


#: A planned move that passes only at a later rung is timed again between that rung's fractions
#: and the failing rung's before it, bisected this many times; the fastest timing that passes
#: wins (the rung's own among them). The rungs are coarse: the first later one lowers the jerk
#: to 90 %, where a move that failed a stop at full jerk passed at 97.5 % (measured: the roller
#: coaster's move 1.7596 s at 90 %, 1.7505 s at 97.5 %; a random ride's 0.975 s and 0.9384 s,
#: where the same move with the acceleration limit a third lower had passed at full jerk in
#: 0.9613 s: a looser limit gave the longer move). Both failed at 98.75 %: a third bisection
#: cost each a timing (about 0.1 CPU-s) and found nothing.
REFINE_STEPS = 2


def _retried(ctx: Context, path: PosePath, place: Place, rider, first: int = 0):
    """(timing, optimum, stats) of the first of RETRY_FRACTIONS[first:] whose jerk-limited timing
    passes every check, planned with `rider`, or None; and the last attempt's violations. Past
    `first`, the timing is refined toward the rung that failed before it (`_refined`).
    `stats["rung"]` is the index of the fractions it was planned at."""
    opts = ctx.opts
    problems: list[Violation] = []
    optimum = None  # TOPP-RA at the ride's own fraction: what the result is compared with
    optima: dict[float, object] = {}  # TOPP-RA by fraction of the limits: the warm start at that fraction

    def timed(f_va: float, f_j: float, rung: int):
        """The jerk-limited timing at f_va of the speed and acceleration limits and f_j of the
        jerk's (of the ride's own fractions); rung 0 warm-starts from `optimum`. Raises TimingFailed."""
        fraction = opts.limit_fraction * f_va
        if rung == 0:
            opt = optimum
        elif (opt := optima.get(fraction)) is None:
            opt = optima[fraction] = time_optimal(ctx.rig, path, ctx.limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction,
                                                  n_points=opts.grid_points, rider=rider)
        ts, stats = jerk_limited(ctx.rig, path, ctx.limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction,
                                 jerk_fraction=opts.jerk_fraction * f_j, n_points=opts.grid_points, optimal=opt, rider=rider,
                                 tension_reference=ctx.tension_reference)
        return ts, {"limit_fraction": fraction, "jerk_fraction": opts.jerk_fraction * f_j, **stats}

    for attempt, (f_va, f_j) in enumerate(RETRY_FRACTIONS[first:], start=first):
        try:
            if optimum is None:
                optimum = time_optimal(ctx.rig, path, ctx.limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                                       n_points=opts.grid_points, rider=rider)
            ts, stats = timed(f_va, f_j, attempt)
        except TimingFailed as exc:  # (then a profile along the path, which any path that passed its checks has)
            fraction = opts.limit_fraction * f_va
            ts, stats, problems = _along_path(ctx, path, place, fraction, opts.jerk_fraction * f_j, min_phase_s("move", attempt))
            if ts is None:
                raise _untimed(place, exc, stats, problems) from None
            # (a profile along the path says the fractions it met, lowered from the rung's)
            stats = {"limit_fraction": fraction, "jerk_fraction": opts.jerk_fraction * f_j} | stats
        else:
            problems = _violations(ctx, path, ts, place)
            if problems:
                continue
            if attempt > first:
                ts, stats = _refined(ctx, path, place, timed, RETRY_FRACTIONS[attempt - 1], (f_va, f_j), attempt, ts, stats)
        return (ts, optimum, {**stats, "hurried": rider.hurry, "rung": attempt}), []
    return None, problems


def _refined(ctx: Context, path: PosePath, place: Place, timed, failed: tuple, passed: tuple, rung: int, ts, stats: dict):
    """(timing, stats) of the fastest passing timing of a move whose fractions `passed` (of the
    speed and acceleration, of the jerk) pass at `rung` and `failed` did not at the rung before:
    `ts`, `stats`, or one of REFINE_STEPS bisected between the two (`timed`)."""
    lo, hi = 0.0, 1.0  # from `failed` (0) to `passed` (1): lo fails, hi passes
    best = (ts, stats)
    tries = 0
    for _ in range(REFINE_STEPS):
        mid = 0.5 * (lo + hi)
        f_va, f_j = (a + mid * (b - a) for a, b in zip(failed, passed, strict=True))
        tries += 1
        try:
            trial, trial_stats = timed(f_va, f_j, rung)
        except TimingFailed:
            lo = mid
            continue
        if _violations(ctx, path, trial, place):
            lo = mid
            continue
        hi = mid
        if trial.duration < best[0].duration:
            best = (trial, trial_stats)
    return best[0], best[1] | {"refine_tries": tries}


def _untimed(place: Place, exc: TimingFailed, stats: dict, problems: list[Violation]) -> InfeasibleError:
    """The error of a move neither the LPs (`exc`) nor a profile along its path (`_along_path`'s
    last try: `stats`, `problems`) could time."""
    if not problems:
        return InfeasibleError(f"{place.name()} could not be timed: {exc}; {stats['why']}",
                               report=report("timing failed", segment=place.segment, keyframe=place.first, constraint="timing",
                                             value=None, limit=None, time_s=place.t_start))
    p0 = problems[0]
    return InfeasibleError(
        f"{place.name()} could not be timed: {exc}; and a rest-to-rest profile along the path still breaks {p0.constraint}"
        f"{f' cable {p0.cable}' if p0.cable else ''} ({p0.value:.3f} vs limit {p0.limit} at t = {p0.time_s:.3f} s) at "
        f"{stats['limit_fraction']:.2%} of the limits",
        report=report("timing failed", segment=place.segment, keyframe=place.first, violations=[v.to_dict() for v in problems], **p0.to_dict()),
    )


def _violations(ctx: Context, path: PosePath, ts, place: Place) -> list[Violation]:
    """`timed_violations` of a planned move, its tensions also at the midpoints of the timing's pieces."""
    return timed_violations(ctx, path, ts, place, tension_times=np.concatenate([ts.t, 0.5 * (ts.t[1:] + ts.t[:-1])]))


#: Path positions where the cables' derivatives bound a profile along the path, and how often
#: its limits are lowered (by PTP's factor) when its check fails.
ALONG_POINTS, ALONG_TRIES = 400, 30


def _along_path(ctx: Context, path: PosePath, place: Place, fraction: float, jerk_fraction: float, phase_s: float = 0.0):
    """A rest-to-rest jerk-limited profile along the path (`SmoothTimeScaling.rest_to_rest`)
    for a move whose jerk-limited LPs found no timing: its ṡ, s̈, s⃛ bounded so that the cables
    keep `fraction` of the speed and acceleration limits and `jerk_fraction` of the jerk's
    (`path_rate_limits_from_path`), checked like every planned move and slowed by PTP's
    SCALE_STEP until it passes. Those LPs lose their way on short moves (measured: every move of
    two keyframes under about 2 mm apart failed, its ṡ² of order 1e-5 beside their fixed
    total-variation weight), where such a profile is close to the fastest. A path that passed its
    checks has one (slower helps every term). Its jerk phases last at least `phase_s`
    (`jerk_for_phases`). Returns (timing, stats, []) or (None, stats, the last try's violations)."""
    from ..trajectory.constraints import path_rate_limits_from_path
    from ..trajectory.ptp import SCALE_STEP
    from ..trajectory.scaling import SmoothTimeScaling

    lim = ctx.limits
    problems: list[Violation] = []
    scale = 1.0
    for tries in range(1, ALONG_TRIES + 1):
        f = fraction * scale
        stats = {"solver": "ruckig along the path", "tries": tries, "limit_fraction": f, "jerk_fraction": jerk_fraction * scale}
        try:
            v, a, j = path_rate_limits_from_path(ctx.rig, path, f * lim.cable_speed_max_m_s, f * lim.cable_accel_max_m_s2,
                                                 jerk_fraction * scale * lim.cable_jerk_max_m_s3, ALONG_POINTS)
            ts = SmoothTimeScaling.rest_to_rest(path.s_end, v, a, jerk_for_phases(j, a, v, path.s_end, phase_s))
        except (TimingFailed, ValueError) as exc:  # (no bounds, or no profile: nothing slower would have one either)
            return None, stats | {"why": f"no profile along the path either ({exc})"}, []
        problems = _violations(ctx, path, ts, place)
        if not problems:
            return ts, stats, []
        scale *= SCALE_STEP
    return None, stats, problems
