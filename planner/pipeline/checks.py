"""Checks of the segment build: keyframes, paths (what no timing can fix), timed segments
(authored, planned, PTP), the stretch of authored segments and the minimum feasible duration."""

from __future__ import annotations

import numpy as np

from ..base.errors import InfeasibleError
from ..model.limits import Limits
from ..physics.feasibility import static_tension_margins, tension_margins_from_wrenches
from ..physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms
from ..physics.transforms import transforms_from_rotations
from ..trajectory.canonical import TimingFailed
from ..trajectory.constraints import cable_derivatives_from_path, cable_jerk_terms_from_path, cable_rates_at_times, wrench_coefficients_from_path
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.scaling import TimeScaling
from ..trajectory.topp import time_optimal
from .context import Context, Place, Violation, report

#: Instants per second at which a timed segment (authored, planned or PTP) is checked before
#: sampling (for the error report; the final word is the verification of the sampled track).
CHECK_RATE_HZ = 1000.0
#: Path positions per unit of path parameter (and at least PATH_CHECK_MIN) at which the checks
#: that no timing can fix are made.
PATH_CHECK_PER_S = 400
PATH_CHECK_MIN = 200


def _check_keyframe(ctx: Context, i: int, p: np.ndarray, R: np.ndarray) -> None:
    """A keyframe must be a reachable, statically wrench-feasible pose."""
    rig, limits, margin = ctx.rig, ctx.limits, ctx.opts.tension_margin_N
    T = transforms_from_rotations(R, p)
    L = lengths_from_transforms(rig, T)
    for c in range(rig.n_cables):
        for bound, name, bad in ((limits.length_min_m, "length_min_m", L[c] < limits.length_min_m),
                                 (limits.length_max_m, "length_max_m", L[c] > limits.length_max_m)):
            if bad:
                raise InfeasibleError(
                    f"keyframes[{i}]: cable {c + 1} would be {L[c]:.4f} m long, beyond {name} = {bound} m",
                    report=report("length out of range", keyframe=i, cable=c + 1, constraint=name, value=float(L[c]), limit=bound),
                )
    m = float(static_tension_margins(rig, T, limits.tension_min_N, limits.tension_max_N))
    if m < margin:
        raise InfeasibleError(
            f"keyframes[{i}] is outside the wrench-feasible workspace: holding it needs a tension margin of {m:.1f} N, "
            f"the ride requires {margin} N within [{limits.tension_min_N}, {limits.tension_max_N}] N",
            report=report("keyframe not wrench-feasible", keyframe=i, constraint="tension margin", value=m, limit=margin),
        )


def _check_path_only(ctx: Context, path: PosePath, place: Place) -> None:
    """Limits that no timing can fix: length range and static feasibility along the path."""
    limits, margin = ctx.limits, ctx.opts.tension_margin_N
    s = np.linspace(0.0, path.s_end, max(PATH_CHECK_MIN, int(PATH_CHECK_PER_S * path.s_end)) + 1)
    ps = path.evaluate(s)
    L, _, _ = cable_derivatives_from_path(ctx.rig, ps)
    _length_range(limits, L, place, where=lambda k: {"path_fraction": float(s[k] / path.s_end)})
    m = static_tension_margins(ctx.rig, ps.T, limits.tension_min_N, limits.tension_max_N, floor=margin)
    k = int(np.argmin(m))
    if m[k] < margin:
        raise InfeasibleError(
            f"{place.name()} leaves the wrench-feasible workspace at {100 * s[k] / path.s_end:.0f} % of its path: "
            f"static tension margin {m[k]:.1f} N < {margin} N",
            report=report("path not wrench-feasible", segment=place.segment, keyframe=place.first, constraint="tension margin",
                          value=float(m[k]), limit=margin, path_fraction=float(s[k] / path.s_end)),
        )


def _length_range(limits: Limits, L: np.ndarray, place: Place, where) -> None:
    for name, bound, viol in (
        ("length_min_m", limits.length_min_m, limits.length_min_m - L),
        ("length_max_m", limits.length_max_m, L - limits.length_max_m),
    ):
        k, c = np.unravel_index(np.argmax(viol), viol.shape)
        if viol[k, c] > 0:
            raise InfeasibleError(
                f"segment {place.segment}: cable {c + 1} reaches {L[k, c]:.4f} m, beyond {name} = {bound} m",
                report=report("length out of range", segment=place.segment, keyframe=place.first, cable=int(c) + 1, constraint=name,
                              value=float(L[k, c]), limit=bound, **where(k)),
            )


def timed_violations(ctx: Context, path: PosePath, timing, place: Place, *, tension_times: np.ndarray | None = None) -> list[Violation]:
    """Violations of a timed segment, checked at CHECK_RATE_HZ: exact cable speed, acceleration
    and jerk (the path's s-derivatives with the timing's), and the tension margin with full
    dynamics at `tension_times` (default: every other instant). Lengths out of range raise."""
    rig, limits, margin = ctx.rig, ctx.limits, ctx.opts.tension_margin_N
    t = np.linspace(0.0, timing.duration, int(np.ceil(timing.duration * CHECK_RATE_HZ)) + 1)
    L, vel, acc, jerk, ps_t, sd_t, sdd_t = cable_rates_at_times(rig, path, timing, t, with_sample=True)
    _length_range(limits, L, place, where=lambda k: {"time_s": float(place.t_start + t[k])})
    problems = []
    for name, val, lim in (
        ("cable_speed_max_m_s", np.abs(vel), limits.cable_speed_max_m_s),
        ("cable_accel_max_m_s2", np.abs(acc), limits.cable_accel_max_m_s2),
        ("cable_jerk_max_m_s3", np.abs(jerk), limits.cable_jerk_max_m_s3),
    ):
        k, c = np.unravel_index(np.argmax(val), val.shape)
        if val[k, c] > lim:
            problems.append(Violation(name, int(c) + 1, float(val[k, c]), lim, float(place.t_start + t[k])))
    if tension_times is None:  # every other instant of the rate check: its path sample
        tt, ps, sd, sdd = t[::2], ps_t.take(slice(None, None, 2)), sd_t[::2], sdd_t[::2]
    else:
        tt = np.asarray(tension_times, dtype=float)
        s, sd, sdd = timing.at_time(tt)
        ps = path.evaluate(s)
    S = structure_matrices_from_transforms(rig, ps.T)
    A, B, C = wrench_coefficients_from_path(rig, ps)
    m = tension_margins_from_wrenches(S, A * sdd[:, None] + B * (sd**2)[:, None] + C, limits.tension_min_N, limits.tension_max_N, floor=margin)
    k = int(np.argmin(m))
    if m[k] < margin:
        problems.append(Violation("tension margin", None, float(m[k]), margin, float(place.t_start + tt[k])))
    return problems


def _check_authored(ctx: Context, path: PosePath, place: Place, kind: str) -> float:
    """An authored segment (s = t) must meet every limit as written, jerk included. Returns the
    factor it is played slower by: 1, or with `planning.stretch_infeasible` the smallest uniform
    stretch (within STRETCH_TOL) that meets every limit. Otherwise the error names the worst
    violation and the minimum feasible duration of the same path: the shorter of the uniform
    stretch and the jerk-limited optimum (when the path can be retimed freely)."""
    opts = ctx.opts
    problems = timed_violations(ctx, path, TimeScaling.identity(path.s_end), place)
    if not problems:
        return 1.0
    factor = _stretch(ctx, path, place)
    if opts.stretch_infeasible and factor is not None:
        return factor
    t_opt = minimum_duration(ctx, path)
    if factor is not None:
        t_opt = factor * path.s_end if t_opt is None else min(t_opt, factor * path.s_end)
    what = "the motion" if kind == "motion" else f"keyframes {place.first}–{place.last}"
    p0 = problems[0]
    cable = f" cable {p0.cable}" if p0.cable else ""
    hint = f"; the same path needs at least {t_opt:.3f} s (asked {path.s_end:.3f} s)" if t_opt else ""
    if opts.stretch_infeasible:
        hint += f"; no stretch up to {MAX_STRETCH:g}× fixes it"
    elif factor is not None:
        hint += "; planning.stretch_infeasible: true would play it slower by that much"
    raise InfeasibleError(
        f"segment {place.segment} ({what}) as authored breaks {p0.constraint}{cable}: {p0.value:.3f} vs limit {p0.limit} "
        f"at t = {p0.time_s:.3f} s{hint}",
        report=report("authored timing infeasible", segment=place.segment, keyframe=place.last if kind == "move" else place.first,
                      requested_duration_s=path.s_end, min_feasible_duration_s=t_opt, violations=[v.to_dict() for v in problems],
                      **p0.to_dict()),
    )


#: Authored segments stretch by at most this factor, found to this relative tolerance.
MAX_STRETCH = 8.0
STRETCH_TOL = 0.005


def _stretch(ctx: Context, path: PosePath, place: Place) -> float | None:
    """The smallest factor k ≤ MAX_STRETCH (to STRETCH_TOL) with which s = t / k meets every limit.

    Under s = t/k the cable speed, acceleration and jerk are exactly L'/k, L''/k², L'''/k³, so
    the kinematic limits give k in closed form; only the tension margin (the wrench is
    B/k² + C) needs the search, from there."""
    limits = ctx.limits

    def ok(k: float) -> bool:
        return not timed_violations(ctx, path, TimeScaling.stretched(path.s_end, k), place)

    s = np.linspace(0.0, path.s_end, int(np.ceil(path.s_end * CHECK_RATE_HZ)) + 1)
    _, L1, L2, L3 = cable_jerk_terms_from_path(ctx.rig, path, s)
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


def minimum_duration(ctx: Context, path: PosePath) -> float | None:
    """The shortest duration of `path` within every limit: jerk-limited (or, failing that, the
    TOPP-RA optimum, a lower bound); None when no timing exists."""
    rig, limits, opts = ctx.rig, ctx.limits, ctx.opts
    try:
        opt = time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction, n_points=opts.grid_points)
    except TimingFailed:
        return None
    try:
        return jerk_limited(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                            jerk_fraction=opts.jerk_fraction, n_points=opts.grid_points, optimal=opt)[0].duration
    except TimingFailed:
        return opt.duration
