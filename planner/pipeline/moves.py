"""Planned moves (TOPP-RA, then jerk-limited, checked and retried) and PTP moves, as steps of
the segment build."""

from __future__ import annotations

import numpy as np

from ..base.errors import InfeasibleError
from ..trajectory.canonical import TimingFailed
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.scaling import TimeScaling
from ..trajectory.topp import time_optimal
from .checks import _check_path_only, is_envelope_run, timed_violations
from .context import Context, Place, Violation, report


#: The jerk of a PTP move planned again (`Context.slower`) is this power of its rung of what the
#: limits allow: a lower jerk lengthens the jerk phases, which the output rate may not resolve
#: (measured: two rest-to-rest moves of a random rig met with 12 ms jerk phases, and their
#: samples at 50 Hz verified from a quarter of the jerk on, not at a half).
PTP_REPLAN_JERK = 0.5
#: The first rung a PTP move is planned again from, and its last.
PTP_REPLAN_RUNG, PTP_MAX_RUNG = 2, 4


def ptp_args(ctx: Context, p0, R0, p1, R1, requested: float | None) -> tuple:
    """The arguments of the `_ptp` step between two poses: with the rung it is planned at."""
    from ..trajectory.ptp import ptp_key

    return (ctx, p0, R0, p1, R1, requested, ctx.first_rung(ptp_key(p0, R0, p1, R1, requested)))


def _ptp(ctx: Context, p0, R0, p1, R1, requested: float | None, rung: int, place: Place):
    """A Ruckig PTP move that passes every check of a timed segment, and the TOPP-RA optimum of
    its path under the same constraints (what the ratio to optimal is measured against); or an
    InfeasibleError naming why. Its path is checked like every other (`_check_path_only`:
    lengths, static feasibility, interference), then timed, its jerk within PTP_REPLAN_JERK^rung
    of the limits' (`rung` 0 but where the compile plans it again)."""
    from ..trajectory.ptp import PtpInfeasible, plan_ptp

    def check(path):
        _check_path_only(ctx, path, place)
        return timed_violations(ctx, path, TimeScaling.identity(path.s_end), place)

    try:
        path, _, _ = plan_ptp(ctx.rig, ctx.limits, check, p0, R0, p1, R1, limit_fraction=ctx.opts.limit_fraction, requested=requested,
                              jerk_scale=PTP_REPLAN_JERK**rung)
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
#: stops at 35 % and at no rung above).
RETRY_FRACTIONS = ((STOP_RESERVE, 1.0), (0.97, 0.9), (0.93, 0.8), (0.85, 0.65), (0.7, 0.5), (0.5, 0.3), (0.35, 0.2), (0.25, 0.12),
                   (0.15, 0.06))
#: The first rung a planned move is planned again from when the output rate did not resolve its
#: timing: the rungs before it lower the fractions by 3-7 %, which left the dips of the three
#: moves found (each verified from this one: 85 % of the speed and acceleration limits, 65 % of
#: the jerk).
REPLAN_RUNG = 3


def replan_rung(kind: str, rung: int) -> int | None:
    """The rung a move of `kind` ("move": a planned one, "ptp"), timed at `rung`, is planned
    again from when the output rate did not resolve its samples (`Context.slower`); None when it
    has no later one."""
    first, last = (REPLAN_RUNG, len(RETRY_FRACTIONS) - 1) if kind == "move" else (PTP_REPLAN_RUNG, PTP_MAX_RUNG)
    return max(rung + 1, first) if rung < last else None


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
    cable = f" cable {p0.cable}" if p0.cable else ""
    raise InfeasibleError(
        f"{place.name()}: internal planner defect — the path passed every check no timing can fix, yet the jerk-limited "
        f"timing still breaks {p0.constraint}{cable} ({p0.value:.3f} vs limit {p0.limit} at t = {p0.time_s:.3f} s) even planned at "
        f"{opts.limit_fraction * RETRY_FRACTIONS[-1][0]:.0%} of the speed and acceleration limits and "
        f"{opts.jerk_fraction * RETRY_FRACTIONS[-1][1]:.0%} of the jerk limit; please report the ride",
        report=report("timing failed", segment=place.segment, keyframe=place.first, violations=[v.to_dict() for v in problems], **p0.to_dict()),
    )


def _retried(ctx: Context, path: PosePath, place: Place, rider, first: int = 0):
    """(timing, optimum, stats) of the first of RETRY_FRACTIONS[first:] whose jerk-limited timing
    passes every check, planned with `rider`, or None; and the last attempt's violations.
    `stats["rung"]` is the index of the fractions it was planned at."""
    rig, limits, opts = ctx.rig, ctx.limits, ctx.opts
    problems: list[Violation] = []
    optimum = None  # TOPP-RA at the ride's own fraction: what the result is compared with
    for attempt, (f_va, f_j) in enumerate(RETRY_FRACTIONS[first:], start=first):
        fraction = opts.limit_fraction * f_va
        try:
            if optimum is None:
                optimum = time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                                       n_points=opts.grid_points, rider=rider)
            opt = optimum if attempt == 0 else time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction,
                                                            n_points=opts.grid_points, rider=rider)
            ts, stats = jerk_limited(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=fraction,
                                     jerk_fraction=opts.jerk_fraction * f_j, n_points=opts.grid_points, optimal=opt, rider=rider,
                                     tension_reference=ctx.tension_reference)
        except TimingFailed as exc:
            raise InfeasibleError(
                f"{place.name()} could not be timed: {exc}",
                report=report("timing failed", segment=place.segment, keyframe=place.first, constraint="timing", value=None, limit=None,
                              time_s=place.t_start),
            ) from None
        mids = 0.5 * (ts.t[1:] + ts.t[:-1])
        problems = timed_violations(ctx, path, ts, place, tension_times=np.concatenate([ts.t, mids]))
        if not problems:
            return (ts, optimum, {**stats, "limit_fraction": fraction, "jerk_fraction": opts.jerk_fraction * f_j, "hurried": rider.hurry,
                                  "rung": attempt}), []
    return None, problems
