"""Planned moves (TOPP-RA, then jerk-limited, checked and retried) and PTP moves, as steps of
the segment build."""

from __future__ import annotations

import numpy as np

from ..base.errors import InfeasibleError
from ..model.limits import Limits
from ..model.rig import Rig
from ..trajectory.canonical import TimingFailed
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.scaling import TimeScaling
from ..trajectory.topp import time_optimal
from .checks import _check_path_only, _report, timed_violations


def _ptp(rig, limits, opts, p0, R0, p1, R1, requested, seg_index, run, t_start, what):
    """A verified Ruckig PTP move, or an InfeasibleError naming why."""
    from ..trajectory.ptp import plan_ptp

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
