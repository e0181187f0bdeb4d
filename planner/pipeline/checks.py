"""Checks of the segment build: keyframes, paths (what no timing can fix), timed segments
(authored, planned, PTP), the stretch of authored segments and the minimum feasible duration."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..base.errors import InfeasibleError
from ..model.limits import Limits
from ..model.rig import Rig
from ..physics.feasibility import tension_margins_from_wrenches
from ..physics.kinematics import structure_matrices_from_transforms
from ..physics.statics import required_wrenches
from ..trajectory.canonical import TimingFailed
from ..trajectory.constraints import cable_derivatives_from_path, cable_jerk_terms_from_path, cable_rates_at_times, wrench_coefficients_from_path
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.scaling import TimeScaling
from ..trajectory.topp import time_optimal

#: Instants per second at which a timed segment (authored, planned or PTP) is checked before
#: sampling (for the error report; the final word is the verification of the sampled track).
CHECK_RATE_HZ = 1000.0


def _report(kind: str, **fields) -> dict[str, Any]:
    return {"kind": kind, **{k: v for k, v in fields.items()}}


def _check_keyframe(rig: Rig, limits: Limits, margin: float, i: int, p: np.ndarray, R: np.ndarray) -> None:
    """A keyframe must be a reachable, statically wrench-feasible pose."""
    from ..physics.transforms import transforms_from_rotations

    T = transforms_from_rotations(R, p)
    from ..physics.kinematics import lengths_from_transforms
    from ..physics.statics import static_wrenches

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
