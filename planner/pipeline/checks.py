"""Checks of the segment build: keyframes, paths (what no timing can fix), timed segments
(authored, planned, PTP), the stretch of authored segments and the minimum feasible duration."""

from __future__ import annotations

import numpy as np

from ..base.errors import InfeasibleError
from ..base.units import G0
from ..model.limits import Limits
from ..physics.distribution import distributed_tensions
from ..physics.feasibility import static_tension_margins, tension_margins_from_wrenches
from ..physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms
from ..physics.transforms import transforms_from_rotations
from ..trajectory.canonical import TimingFailed
from ..trajectory.constraints import cable_derivatives_from_path, cable_jerk_terms_from_path, cable_rates_at_times, wrench_coefficients_from_path
from ..trajectory.jerk import jerk_limited
from ..trajectory.path import PosePath
from ..trajectory.rider import rider_from_sample
from ..trajectory.scaling import TimeScaling
from ..trajectory.topp import time_optimal
from .context import Context, Place, Violation, report
from .stops import stop_failures, stop_tension_terms

#: The instants at which a timed segment (authored, planned or PTP) is checked before sampling:
#: CHECK_POINTS_PER_PIECE per smooth piece of its path and of its timing, at least
#: CHECK_MIN_RATE_HZ and at most CHECK_RATE_HZ (so the work follows what is checked, not the
#: duration: a slow authored segment of one spline piece is checked at 10 Hz). The final word
#: is the verification of the sampled track.
CHECK_RATE_HZ = 1000.0
CHECK_MIN_RATE_HZ = 10.0
CHECK_POINTS_PER_PIECE = 100
#: The tension rate is checked against this share of its limit (the samples' finite differences
#: at the output rate can see a little more than the check's).
TENSION_RATE_FRACTION = 0.95
#: Path positions per smooth piece (and at least PATH_CHECK_MIN) at which the checks that no
#: timing can fix are made.
PATH_CHECK_PER_PIECE = 60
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
    """What no timing can fix, for planned and authored segments alike: the length range, the
    static feasibility (holding the platform anywhere on the path, as a stop there would) and
    interference (cables, cockpit, floor and ceiling) along the path. Each error names the
    pose, the value, the limit, the nearest keyframes and what to change."""
    from ..verification.interference import interference_distances  # (the geometry; the track is verified anew)

    rig, limits, margin = ctx.rig, ctx.limits, ctx.opts.tension_margin_N
    n = getattr(path, "path_points", None) or PATH_CHECK_PER_PIECE * path.pieces  # (a sampled path says how many)
    s = np.linspace(0.0, path.s_end, max(PATH_CHECK_MIN, n) + 1)
    ps = path.evaluate(s)
    L, _, _ = cable_derivatives_from_path(rig, ps)
    _length_range(limits, L, place, where=lambda k: {"path_fraction": float(s[k] / path.s_end)})
    m = static_tension_margins(rig, ps.T, limits.tension_min_N, limits.tension_max_N, floor=margin)
    k = int(np.argmin(m))
    if m[k] < margin:
        raise _off_path(place, path, ps, s, k, "static tension margin", float(m[k]), margin, "N",
                        "holding the platform there needs tensions outside the margined range, so no timing can help (a stop "
                        "there would be impossible)", "move the keyframes toward the workspace centre, add a keyframe there, or "
                        "lower planning.tension_margin_N")
    sf = rig.file.safety
    gap = interference_distances(sf, rig.anchors, rig.attachments, ps.R, ps.p, body_threshold=sf.clearance_m)
    pairs = gap["pairs"]
    for name, d, what in (("cable_cable_clearance", gap["cable_cable"], lambda c: "cables {} and {} come closer than the clearance".format(
                              *(i + 1 for i in pairs[c]))),
                          ("cable_body_clearance", gap["cable_body"], lambda c: f"cable {c + 1} passes closer to the cockpit than the clearance"),
                          ("floor_clearance", gap["floor"][:, None], lambda c: "the cockpit comes closer to the floor than the clearance"),
                          ("ceiling_clearance", gap["ceiling"][:, None], lambda c: "the cockpit comes closer to the ceiling than the clearance")):
        if d.size and d.min() < sf.clearance_m:
            k, c = (int(x) for x in np.unravel_index(int(np.argmin(d)), d.shape))
            raise _off_path(place, path, ps, s, k, name, float(d.min()), sf.clearance_m, "m", what(c),
                            "move or re-orient the keyframes there (interference does not depend on the timing)")


def _check_hold(ctx: Context, i: int, R: np.ndarray, duration: float) -> None:
    """A held pose: the rider's static G there (gravity in the rider frame) must meet the
    envelope for as long as the hold lasts (a stop, `duration` 0: every level the envelope
    allows for no time at all); no timing can change that."""
    G = R.T @ np.array([0.0, 0.0, ctx.rig.gravity]) / G0
    env = ctx.rig.file.safety.envelope
    for n, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for allowed, g in getattr(env[ax], side):
                beyond = G[n] > g if side == "max" else G[n] < g
                if beyond and (duration > allowed or allowed == 0):
                    held = f"is held for {duration:g} s" if duration > 0 else "is a stop (the platform at rest there)"
                    raise InfeasibleError(
                        f"keyframes[{i}] {held} where the rider's static G{ax} is {G[n]:.3f} g (the rig's gravity "
                        f"{ctx.rig.gravity:g} m/s² in the rider's frame), {'above' if side == 'max' else 'below'} {g:g} g, which the "
                        f"envelope allows for at most {allowed:g} s; no timing can help: tilt the pose less, or hold it shorter",
                        report=report("held pose outside the rider envelope", keyframe=i, constraint=f"rider G{ax}", value=float(G[n]),
                                      limit=float(g), allowed_s=float(allowed), requested_duration_s=float(duration), timing_can_help=False),
                    )


def _nearest_keyframes(place: Place, path: PosePath, s: float) -> tuple[int, int]:
    """The keyframes (indices into ride.keyframes) on either side of path position s."""
    knots = getattr(path, "knots", None)
    if knots is None or len(knots) != len(place.keyframes):
        return place.first, place.last
    j = int(np.clip(np.searchsorted(knots, s, side="right") - 1, 0, len(knots) - 2))
    return place.keyframes[j], place.keyframes[j + 1]


def _off_path(place: Place, path: PosePath, ps, s: np.ndarray, k: int, constraint: str, value: float, limit: float, unit: str,
              why: str, fix: str) -> InfeasibleError:
    from ..physics.transforms import euler_zyx_from_rotations

    a, b = _nearest_keyframes(place, path, float(s[k]))
    pose = [*ps.p[k].tolist(), *np.rad2deg(euler_zyx_from_rotations(ps.R[k])).tolist()]
    pose_txt = ", ".join(f"{v:.3f}" for v in pose)
    where = f"during keyframes[{a}]" if a == b else f"between keyframes[{a}] and keyframes[{b}]"
    return InfeasibleError(
        f"{place.name()} leaves the feasible workspace {where}, at "
        f"{100 * s[k] / path.s_end:.0f} % of its path (pose [{pose_txt}] m, deg): {constraint} {value:.4g} {unit} < {limit:g} {unit}; "
        f"{why}. To fix: {fix}",
        report=report("path outside the feasible workspace", segment=place.segment, keyframe=a, keyframes=[a, b], constraint=constraint,
                      value=value, limit=limit, path_fraction=float(s[k] / path.s_end), pose=pose, timing_can_help=False),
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


def check_instants(path: PosePath, timing) -> np.ndarray:
    """Uniform instants [s] from 0 to the timing's end at which a timed segment is checked."""
    T = timing.duration
    n = min(CHECK_RATE_HZ * T, max(CHECK_POINTS_PER_PIECE * (path.pieces + timing.pieces), CHECK_MIN_RATE_HZ * T))
    return np.linspace(0.0, T, max(2, int(np.ceil(n))) + 1)


def _rate_violations(limits, t: np.ndarray, vel: np.ndarray, acc: np.ndarray, jerk: np.ndarray, place: Place) -> list[Violation]:
    """The cable speed, acceleration and jerk limits at the instants t (each its worst)."""
    problems = []
    for name, val, lim in (
        ("cable_speed_max_m_s", np.abs(vel), limits.cable_speed_max_m_s),
        ("cable_accel_max_m_s2", np.abs(acc), limits.cable_accel_max_m_s2),
        ("cable_jerk_max_m_s3", np.abs(jerk), limits.cable_jerk_max_m_s3),
    ):
        k, c = np.unravel_index(np.argmax(val), val.shape)
        if val[k, c] > lim:
            problems.append(Violation(name, int(c) + 1, float(val[k, c]), lim, float(place.t_start + t[k])))
    return problems


def rate_violations(ctx: Context, path: PosePath, timing, place: Place) -> list[Violation]:
    """The cable speed, acceleration and jerk of `timed_violations` alone (a screen: a fraction
    of its cost, and every one of these is one of its violations)."""
    t = check_instants(path, timing)
    _, vel, acc, jerk = cable_rates_at_times(ctx.rig, path, timing, t)
    return _rate_violations(ctx.limits, t, vel, acc, jerk, place)


def timed_violations(ctx: Context, path: PosePath, timing, place: Place, *, tension_times: np.ndarray | None = None) -> list[Violation]:
    """Violations of a timed segment at its `check_instants`: exact cable speed, acceleration
    and jerk (the path's s-derivatives with the timing's); the tension margin with full
    dynamics at `tension_times` (default: every other instant); the rider envelope with its
    durations and the onset limit at the rider point; and a safe stop from every other instant
    (`planner.pipeline.stops`). Lengths out of range raise."""
    rig, limits, margin = ctx.rig, ctx.limits, ctx.opts.tension_margin_N
    t = check_instants(path, timing)
    L, vel, acc, jerk, ps_t, sd_t, sdd_t = cable_rates_at_times(rig, path, timing, t, with_sample=True)
    _length_range(limits, L, place, where=lambda k: {"time_s": float(place.t_start + t[k])})
    problems = _rate_violations(limits, t, vel, acc, jerk, place)
    # tensions and stops from every other instant (a uniform time base for the stops' windows)
    every = slice(None, None, 2)
    ps2, sd2, sdd2 = ps_t.take(every), sd_t[every], sdd_t[every]
    S2 = structure_matrices_from_transforms(rig, ps2.T)
    A, B, C = wrench_coefficients_from_path(rig, ps2)
    w2 = A * sdd2[:, None] + B * (sd2**2)[:, None] + C
    if tension_times is None:
        tt, S, w = t[every], S2, w2
    else:
        tt = np.asarray(tension_times, dtype=float)
        s, sd, sdd = timing.at_time(tt)
        ps = path.evaluate(s)
        S = structure_matrices_from_transforms(rig, ps.T)
        At, Bt, Ct = wrench_coefficients_from_path(rig, ps)
        w = At * sdd[:, None] + Bt * (sd**2)[:, None] + Ct
    m = tension_margins_from_wrenches(S, w, limits.tension_min_N, limits.tension_max_N, floor=margin)
    k = int(np.argmin(m))
    if m[k] < margin:
        problems.append(Violation("tension margin", None, float(m[k]), margin, float(place.t_start + tt[k])))
    problems += _rider_violations(ctx, t, *rider_from_sample(ps_t, sd_t, sdd_t, timing.jerk_at(t), ctx.rider), place)
    if limits.tension_rate_max_N_s and t.size > 2:  # the planner's own distribution, as the samples will have it
        S1 = structure_matrices_from_transforms(rig, ps_t.T)  # at every instant: the peaks of a rate
        A1, B1, C1 = wrench_coefficients_from_path(rig, ps_t)
        ten, _ = distributed_tensions(limits, S1, A1 * sdd_t[:, None] + B1 * (sd_t**2)[:, None] + C1, margin, ctx.tension_reference)
        rate = np.abs(np.diff(ten, axis=0)) / (t[1] - t[0]) / TENSION_RATE_FRACTION
        k, c = np.unravel_index(int(np.argmax(rate)), rate.shape)
        if rate[k, c] > limits.tension_rate_max_N_s:
            problems.append(Violation("tension_rate_max_N_s", int(c) + 1, float(rate[k, c]), limits.tension_rate_max_N_s,
                                      float(place.t_start + t[k])))
    ms, mn, kappa = stop_tension_terms(rig, limits, S2, w2, C, A * sd2[:, None])
    failed = stop_failures(1.0 / (t[2] - t[0]) if t.size > 2 else CHECK_RATE_HZ, vel[every], acc[every], jerk[every], limits, ms, mn, kappa)
    if failed.any():
        k = int(np.argmax(failed))
        problems.append(Violation("safe stop", None, float(np.count_nonzero(failed)), 0.0, float(place.t_start + t[every][k])))
    return problems


def _longest_run(mask: np.ndarray) -> tuple[int, int]:
    """(length, start) of the longest run of True in a 1-D mask ((0, −1) for none)."""
    if not mask.any():
        return 0, -1
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(np.int8), [0]])))
    starts, ends = edges[::2], edges[1::2]
    k = int(np.argmax(ends - starts))
    return int(ends[k] - starts[k]), int(starts[k])


#: How a rider-envelope level held too long is named (`Violation.constraint`), and its test.
ENVELOPE_RUN = "rider G{axis} {side} {g:g} g for [s]"


def is_envelope_run(v: Violation) -> bool:
    """Whether `v` is a rider-envelope level held longer than the envelope allows."""
    return v.constraint.startswith("rider G") and v.constraint.endswith(" g for [s]")


#: How far short of an envelope level G is checked at a timed segment's instants, in instant
#: spacings times G's largest rate (|dG/dt| at them, per axis). Between two instants G can pass
#: the largest value they see by up to its rate times the spacing, and at a corner of a
#: jerk-limited acceleration it does: a PTP move raised to its check's edge
#: (`trajectory.ptp._raised`) saw 0.7996 g at its instants 1 ms apart, peaked at 0.8007 g between
#: them, and a 500 Hz sample read 0.80003 g, beyond the envelope's instant level of 0.8 g (a
#: random rig's ride, seed 40021). Checked so, G above a level at any instant makes both of its
#: neighbouring instants count: a run of them lasts at least as long as the motion beyond it.
RIDER_REACH = 1.0


def _rider_violations(ctx: Context, t: np.ndarray, G: np.ndarray, dG: np.ndarray, place: Place) -> list[Violation]:
    """The rider envelope (per axis and side, each level for at most its time, measured one
    instant long) and the onset limit at the instants t. Each level is checked short of itself
    by RIDER_REACH (how far G moves in one instant's spacing at its fastest rate there), so the
    output's samples, which fall between the instants, meet it too. A run of instants beyond a
    level lasts at least as long as the motion beyond it, less one spacing; the verifier counts
    a sample for each period h of the output (`ctx.sample_period_s`), up to one period more than
    the motion lasts, so a run of n instants lasts max(n + 1 spacings, n − 1 spacings + h)."""
    sf = ctx.rig.file.safety
    dt = float(t[1] - t[0])
    h = ctx.sample_period_s
    reach = RIDER_REACH * dt * np.abs(dG).max(axis=0)  # (3,) [g]
    out = []
    for i, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for allowed, g in getattr(sf.envelope[ax], side):
                run, start = _longest_run(G[:, i] > g - reach[i] if side == "max" else G[:, i] < g + reach[i])
                lasts = max(run + 1, run - 1 + h / dt) * dt if run else 0.0
                if lasts > allowed:
                    out.append(Violation(ENVELOPE_RUN.format(axis=ax, side="above" if side == "max" else "below", g=g), None, lasts,
                                         allowed, float(place.t_start + t[start])))
    k, c = np.unravel_index(int(np.argmax(np.abs(dG))), dG.shape)
    if abs(dG[k, c]) > sf.onset_max_g_s:
        out.append(Violation(f"rider onset |dG{'xyz'[c]}/dt| [g/s]", None, float(abs(dG[k, c])), sf.onset_max_g_s, float(place.t_start + t[k])))
    return out


def authored_violations(ctx: Context, path: PosePath, place: Place) -> list[Violation]:
    """What `_check_authored` finds in an authored path, without looking for a stretch: raises
    for what no timing can fix, returns the violations of the timed checks (empty: it passes)."""
    _check_path_only(ctx, path, place)
    return timed_violations(ctx, path, TimeScaling.identity(path.s_end), place)


def _check_authored(ctx: Context, path: PosePath, place: Place, kind: str) -> float:
    """An authored segment (s = t) must meet every check the verifier makes, as written: first
    what no timing can fix (`_check_path_only`), then `timed_violations`. Returns the factor it
    is played slower by: 1, or with `planning.stretch_infeasible` the smallest uniform stretch
    (within STRETCH_TOL) that meets every check. Otherwise the error names the worst violation
    and the minimum feasible duration of the segment as authored: its keyframe times scaled by
    that stretch (what `stretch_infeasible` would play, or the author can write), and, for a
    keyframe run that the planner could retime freely, the planned duration beside it."""
    opts = ctx.opts
    _check_path_only(ctx, path, place)
    problems = timed_violations(ctx, path, TimeScaling.identity(path.s_end), place)
    if not problems:
        return 1.0
    factor = _stretch(ctx, path, place)
    if opts.stretch_infeasible and factor is not None:
        return factor
    t_min = None if factor is None else factor * path.s_end
    t_planned = minimum_duration(ctx, path) if kind == "move" else None
    what = "the motion" if kind == "motion" else f"keyframes {place.first}–{place.last}"
    p0 = problems[0]
    cable = f" cable {p0.cable}" if p0.cable else ""
    hint = f"; it needs at least {t_min:.3f} s (asked {path.s_end:.3f} s: scale its times by {factor:.3f})" if t_min else ""
    if t_planned:
        hint += f"; untimed, the planner would take {t_planned:.3f} s (remove its t values)"
    if opts.stretch_infeasible:
        hint += f"; no stretch up to {MAX_STRETCH:g}× fixes it"
    elif factor is not None:
        hint += "; planning.stretch_infeasible: true would play it slower by that much"
    raise InfeasibleError(
        f"segment {place.segment} ({what}) as authored breaks {p0.constraint}{cable}: {p0.value:.3f} vs limit {p0.limit} "
        f"at t = {p0.time_s:.3f} s{hint}",
        report=report("authored timing infeasible", segment=place.segment, keyframe=place.last if kind == "move" else place.first,
                      keyframes=list(place.keyframes), requested_duration_s=path.s_end, min_feasible_duration_s=t_min,
                      stretch_factor=factor, planned_duration_s=t_planned, violations=[v.to_dict() for v in problems], **p0.to_dict()),
    )


#: Authored segments stretch by at most this factor, found to this relative tolerance.
MAX_STRETCH = 8.0
STRETCH_TOL = 0.005
#: The largest share of a limit a stretch plans to, whatever `planning.limit_fraction` and
#: `jerk_fraction` say: the closed form takes the peaks at the checked instants, and a peak
#: between them can be higher (measured: a random rig's sine, stretched at limit_fraction 1.0, had
#: a cable speed of 0.341001 m/s between its samples at 999.9 Hz, limit 0.341, and failed its
#: verification and its safe stops).
STRETCH_FRACTION_MAX = 0.999


def _stretch(ctx: Context, path: PosePath, place: Place) -> float | None:
    """The smallest factor k ≤ MAX_STRETCH (to STRETCH_TOL) with which s = t / k meets every
    check and keeps the cable speed and acceleration within `planning.limit_fraction` of their
    limits and the jerk within `planning.jerk_fraction`, each at most STRETCH_FRACTION_MAX (the
    margin a planned move keeps: a stretch is the planner's timing, and at the limits themselves
    the samples between the checked instants can pass them: by 1.5e-6 m/s in a random ride's
    verification).

    Under s = t/k the cable speed, acceleration and jerk are exactly L'/k, L''/k², L'''/k³, so
    the kinematic limits give k in closed form; only the tension margin (the wrench is
    B/k² + C) needs the search, from there (every k searched is at least that one)."""
    limits, opts = ctx.limits, ctx.opts

    def ok(k: float) -> bool:
        return not timed_violations(ctx, path, TimeScaling.stretched(path.s_end, k), place)

    _, L1, L2, L3 = cable_jerk_terms_from_path(ctx.rig, path, check_instants(path, TimeScaling.identity(path.s_end)))
    f, fj = min(opts.limit_fraction, STRETCH_FRACTION_MAX), min(opts.jerk_fraction, STRETCH_FRACTION_MAX)
    k = max(1.0, float(np.abs(L1).max()) / (f * limits.cable_speed_max_m_s),
            float(np.sqrt(np.abs(L2).max() / (f * limits.cable_accel_max_m_s2))),
            float(np.cbrt(np.abs(L3).max() / (fj * limits.cable_jerk_max_m_s3))))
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
        opt = time_optimal(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction, n_points=opts.grid_points,
                           rider=ctx.rider)
    except TimingFailed:
        return None
    try:
        return jerk_limited(rig, path, limits, tension_margin=opts.tension_margin_N, limit_fraction=opts.limit_fraction,
                            jerk_fraction=opts.jerk_fraction, n_points=opts.grid_points, optimal=opt, rider=ctx.rider,
                                     tension_reference=ctx.tension_reference)[0].duration
    except TimingFailed:
        return opt.duration
