"""Jerk-limited timing (planner.trajectory.jerk: ThirdOrderProblem, third_order_timing, jerk_limited)."""

import numpy as np
import pytest

from planner.trajectory.constraints import cable_rates_at_times, third_order_problem_from_path
from planner.trajectory.jerk import _ThirdOrderLP, jerk_grid_for, jerk_limited, third_order_timing
from planner.trajectory.scaling import SmoothTimeScaling
from planner.trajectory.topp import time_optimal
from tests.planner.trajectory.test_topp import MARGIN, PATH, RIG

LIM = RIG.limits


@pytest.fixture(scope="module")
def timed():
    opt = time_optimal(RIG, PATH, LIM, tension_margin=MARGIN, limit_fraction=0.99)
    jl, stats = jerk_limited(RIG, PATH, LIM, tension_margin=MARGIN, limit_fraction=0.99, optimal=opt)
    return opt, jl, stats


def test_constant_jerk_from_rest_is_reproduced_exactly():
    # s = j t³/6: the end interval's relation x₁ = (3/2) Δs u₁ and the knot-time rule are exact
    j, t1 = 3.0, 0.4
    s1, sd1, sdd1 = j * t1**3 / 6, j * t1**2 / 2, j * t1
    assert sd1**2 == pytest.approx(1.5 * s1 * sdd1)
    sc = SmoothTimeScaling.from_nodes(np.array([0.0, s1]), np.array([0.0, sd1**2]), np.array([0.0, sdd1]))
    assert sc.duration == pytest.approx(t1, rel=1e-12)
    t = np.linspace(0, t1, 11)
    np.testing.assert_allclose(sc.jerk_at(t), j, rtol=1e-9)
    np.testing.assert_allclose(sc.at_time(t)[0], j * t**3 / 6, atol=1e-12)


def test_smooth_scaling_is_the_quintic_hermite_through_its_knots():
    """Each piece meets s, ṡ, s̈ of both its knots (C² joins), and its derivatives are those of
    scipy's Bernstein form of the same interpolant (an independent construction)."""
    from scipy.interpolate import BPoly

    rng = np.random.default_rng(5)
    s = np.concatenate([[0.0], np.cumsum(rng.uniform(0.01, 0.05, 60))])
    x, u = rng.uniform(0.01, 1.0, s.size), rng.normal(size=s.size)
    x[[0, -1]] = u[[0, -1]] = 0.0
    sc = SmoothTimeScaling.from_nodes(s, x, u)
    for side, tol in ((-1e-13, 1e-7), (0.0, 1e-9)):  # knot times from the left piece and from the right one
        got = sc.at_time(sc.t + side * sc.duration)
        for g, want in zip(got, (s, np.sqrt(x), u)):
            np.testing.assert_allclose(g, want, atol=tol)
    ref = BPoly.from_derivatives(sc.t, np.stack([s, np.sqrt(x), u], axis=1))
    t = np.linspace(0.0, sc.duration, 3001)
    for k, g in enumerate((*sc.at_time(t), sc.jerk_at(t))):
        np.testing.assert_allclose(g, ref(t, k), atol=1e-9 * (1 + np.abs(ref(t, k)).max()))


def test_jerk_limited_is_slower_than_toppra_but_meets_every_cable_limit(timed):
    opt, jl, _ = timed
    assert opt.duration < jl.duration < 1.8 * opt.duration
    t = np.linspace(0, jl.duration, int(jl.duration * 4000) + 1)
    _, vel, acc, jerk = cable_rates_at_times(RIG, PATH, jl, t)
    assert np.abs(vel).max() <= LIM.cable_speed_max_m_s
    assert np.abs(acc).max() <= LIM.cable_accel_max_m_s2
    assert np.abs(jerk).max() <= LIM.cable_jerk_max_m_s3
    # rest to rest with zero path acceleration at both ends (joins holds continuously)
    s, sd, sdd = jl.at_time(np.array([0.0, jl.duration]))
    np.testing.assert_allclose([sd[0], sd[1], sdd[0], sdd[1]], 0.0, atol=1e-12)
    assert s[1] == pytest.approx(PATH.s_end)


def test_jerk_limited_timing_is_monotone_and_c2(timed):
    _, jl, _ = timed
    t = np.linspace(0, jl.duration, 20001)
    s, sd, sdd = jl.at_time(t)
    assert np.all(np.diff(s) >= -1e-12) and sd.min() >= -1e-9
    # C²: the acceleration has no jumps (a step would show as a finite difference ≫ the jerk)
    assert np.abs(np.diff(sdd)).max() / (t[1] - t[0]) < 1.01 * np.abs(jl.jerk_at(t)).max() + 1e-6


def test_a_tighter_jerk_limit_is_never_faster(timed):
    opt, jl, _ = timed
    tight = LIM.with_overrides({"cable_jerk_max_m_s3": 0.5 * LIM.cable_jerk_max_m_s3})
    jt, _ = jerk_limited(RIG, PATH, tight, tension_margin=MARGIN, limit_fraction=0.99, optimal=opt)
    assert jt.duration > jl.duration


def _problem_and_start():
    opt = time_optimal(RIG, PATH, LIM, tension_margin=MARGIN, limit_fraction=0.99)
    grid = jerk_grid_for(PATH, None)
    prob = third_order_problem_from_path(RIG, PATH, grid, LIM, tension_margin=MARGIN, speed_fraction=0.99, accel_fraction=0.99,
                                         jerk_fraction=0.97)
    return prob, np.interp(grid, opt.s, opt.sd**2)


@pytest.mark.parametrize("solver", ["highs", "casadi"])
def test_lp_matches_scipy_linprog_oracle(solver):
    prob, x0 = _problem_and_start()
    cap = np.minimum(prob.x_max, x0)
    sd_ref = np.sqrt(np.maximum(cap[:-1], cap[1:]))
    c = -np.ones(cap.size)
    zs = [_ThirdOrderLP(prob, s, 1.05 * cap).solve(c, cap, sd_ref) for s in (solver, "scipy")]
    assert all(z is not None for z in zs)
    assert c @ zs[0][: cap.size] == pytest.approx(c @ zs[1][: cap.size], rel=1e-7)


def test_warm_started_highs_lp_has_the_optima_of_cold_solves():
    """`lp_highs.WarmLP` keeps one HiGHS model and its basis across solves with new costs and
    bounds: each optimum equals a fresh (cold) solve's and scipy's, an infeasible LP in the
    sequence answers None and the next solve recovers; the same sequence gives the same bytes."""
    prob, x0 = _problem_and_start()
    cap0 = np.minimum(prob.x_max, x0)
    warm, again = _ThirdOrderLP(prob, "highs", 1.05 * cap0), _ThirdOrderLP(prob, "highs", 1.05 * cap0)
    rng = np.random.default_rng(3)
    for i in range(6):
        cap = cap0 * rng.uniform(0.6, 1.0, cap0.size)
        sd_ref = np.sqrt(np.maximum(cap[:-1], cap[1:]))
        c = -rng.uniform(0.5, 1.0, cap0.size)
        if i == 3:  # rate bounds no profile can meet with the ends at rest: infeasible
            warm.set_scales(np.full(cap0.size - 1, -1.0), None)
            assert warm.solve(c, cap, sd_ref) is None
            warm.set_scales(None, None)
            again.set_scales(np.full(cap0.size - 1, -1.0), None)
            assert again.solve(c, cap, sd_ref) is None
            again.set_scales(None, None)
            continue
        z_warm = warm.solve(c, cap, sd_ref)
        z_cold = _ThirdOrderLP(prob, "highs", 1.05 * cap0).solve(c, cap, sd_ref)
        z_ref = _ThirdOrderLP(prob, "scipy", 1.05 * cap0).solve(c, cap, sd_ref)
        assert c @ z_warm[: cap.size] == pytest.approx(c @ z_cold[: cap.size], rel=1e-7)
        assert c @ z_warm[: cap.size] == pytest.approx(c @ z_ref[: cap.size], rel=1e-7)
        assert np.array_equal(z_warm, again.solve(c, cap, sd_ref))
    assert warm._highs.solves == 6


def test_jerk_limited_timing_is_the_same_with_highs_and_casadi():
    prob, x0 = _problem_and_start()
    (a, sa), (b, sb) = (third_order_timing(prob, x0, solver=s) for s in ("highs", "casadi"))
    assert a.duration == pytest.approx(b.duration, rel=1e-6)
    assert sa["iterations"] == sb["iterations"]


def test_pruned_rows_never_bind_in_the_full_lp():
    # pruning is exact: the LP over all node rows (nothing pruned) has the same optimum
    prob, x0 = _problem_and_start()
    cap = np.minimum(prob.x_max, x0)
    sd_ref = np.sqrt(np.maximum(cap[:-1], cap[1:]))
    c = -np.ones(cap.size)
    pruned = _ThirdOrderLP(prob, "scipy", 1.05 * cap)
    full = _ThirdOrderLP(prob, "scipy", np.full(cap.size, 1e12))
    assert pruned.rows_kept < full.rows_kept
    a, b = pruned.solve(c, cap, sd_ref), full.solve(c, cap, sd_ref)
    assert c @ a[: cap.size] == pytest.approx(c @ b[: cap.size], rel=1e-7)


def test_every_iterate_is_feasible_for_the_exact_rate_rows():
    # the conservative linearisation: |√x · G| ≤ r_max holds with the true ṡ, not only ṡ_ref
    prob, x0 = _problem_and_start()
    sc, stats = third_order_timing(prob, x0)
    x, u, ds = sc.sd**2, sc.sdd, np.diff(prob.s)
    ends = np.zeros(ds.size)
    ends[[0, -1]] = 1
    us = (u[1:] - u[:-1]) / (ds * (1 + 2 * ends))[:, None].ravel()
    um = 0.5 * (u[1:] + u[:-1]) * (1 + ends)
    xm = 0.5 * (x[1:] + x[:-1]) * (1 + ends)
    G = prob.r_us * us[:, None] + prob.r_u * um[:, None] + prob.r_x * xm[:, None] + prob.r_c
    sd_true = np.sqrt(np.maximum(x[1:], x[:-1]))
    assert np.abs(sd_true[:, None] * G).max() <= prob.r_max * (1 + 1e-6)
    np.testing.assert_allclose(x[1:] - x[:-1], ds * (1 + 0.5 * ends) * (u[1:] + u[:-1]), atol=1e-9)
    assert stats["iterations"] >= 2 and stats["rows_kept"] < stats["rows_total"]


def test_casadi_matrix_from_csc_is_casadis_own_conversion():
    """The LP matrix reaches CasADi through its index arrays: the same sparsity and values as
    `casadi.DM(A)`, duplicates summed, unsorted input too."""
    import casadi as ca
    import scipy.sparse as sp

    from planner.trajectory.lp_cold import dm_from_csc

    rng = np.random.default_rng(0)
    rows, cols, vals = rng.integers(0, 50, 400), rng.integers(0, 30, 400), rng.normal(size=400)
    A = sp.csc_matrix((vals, (rows, cols)), shape=(50, 30))
    # a CSC matrix as given: per column, row indices unsorted and repeated
    order = np.lexsort((rng.random(400), cols))
    counts = np.bincount(cols, minlength=30)
    raw = sp.csc_matrix((vals[order], rows[order], np.concatenate([[0], np.cumsum(counts)])), shape=(50, 30))
    assert not raw.has_canonical_format
    for M in (A, sp.coo_matrix((vals, (rows, cols)), shape=(50, 30)), raw):
        D = dm_from_csc(M)
        assert D.sparsity() == ca.DM(A).sparsity()
        np.testing.assert_allclose(np.array(D.full()), A.toarray(), rtol=1e-15, atol=1e-15)


def test_a_move_whose_warm_path_loses_its_way_is_timed_on_casadis_path(monkeypatch):
    """Warm highspy first; when a refinement round's first LP has no solution (as on random
    spline ride 12), the whole move is timed on CasADi's cold path: exactly what `solver="casadi"`
    gives, and the stats say so. Forced here by refusing the first LP of a refinement round."""
    import planner.trajectory.jerk as jerk

    opt = time_optimal(RIG, PATH, LIM, tension_margin=MARGIN, limit_fraction=0.99)
    kw = dict(tension_margin=MARGIN, limit_fraction=0.99, optimal=opt, jerk_fraction=0.5)  # (a tight jerk: refinement rounds)
    warm, ws = jerk_limited(RIG, PATH, LIM, **kw)
    cold, cs = jerk_limited(RIG, PATH, LIM, solver="casadi", **kw)
    assert ws["solver"] == "highs" and cs["solver"] == "casadi" and ws["rounds"] > 1
    assert warm.duration == pytest.approx(cold.duration, rel=2e-3)  # (the same duration, by another path)
    real = jerk.third_order_timing

    def lost(prob, x_start, **k):
        if k.get("x_warm") is not None and k.get("solver") == "highs":
            k["lp"].solve = lambda *a: None  # a refinement round whose LPs have no solution
        return real(prob, x_start, **k)

    monkeypatch.setattr(jerk, "third_order_timing", lost)
    fell, fs = jerk_limited(RIG, PATH, LIM, **kw)
    assert fs["solver"] == "casadi" and fs == cs
    assert np.array_equal(fell.t, cold.t) and np.array_equal(fell.sd, cold.sd)


@pytest.mark.parametrize("solver", ["highs", "casadi"])
def test_a_profile_at_rest_inside_the_path_is_no_timing(solver):
    """Caps of zero at two interior nodes leave every LP only profiles at rest between them
    (the platform never arrives): that is no timing (`TimingFailed`, naming the grid), not a
    duration of 1e300 s whose pieces overflow."""
    from planner.trajectory.canonical import TimingFailed

    prob, x0 = _problem_and_start()
    x0 = x0.copy()
    x0[40:42] = 0.0
    with pytest.raises(TimingFailed, match=rf"keeps moving on a grid of {prob.s.size} points"):
        third_order_timing(prob, x0, solver=solver)


def test_knot_times_keep_the_quintic_pieces_as_smooth_as_their_nodes():
    """A cruise at ṡ ≈ 0.527 with s̈ rising by 5e-7 per node (a random ride's planned move): the
    knot times solve the trapezoid rule with its end correction without cancelling, so the
    quintic through (s, ṡ, s̈) at the knots keeps s̈ between its nodes' values (the textbook root
    made one piece's Δs 2.5e-7 off, and s̈ swung to −0.024 inside it)."""
    n = 153
    ds = 0.5572585574954627 / (n - 1)
    u = np.linspace(0.00316, 0.00323, n)
    x = 0.2775 + np.concatenate([[0.0], np.cumsum(ds * (u[:-1] + u[1:]))])  # the LP's node equations, exactly
    sc = SmoothTimeScaling.from_nodes(np.arange(n) * ds, x, u)
    t = np.linspace(0.0, sc.duration, 20 * n)
    sdd = sc.at_time(t)[2]
    assert u.min() - 1e-6 <= sdd.min() and sdd.max() <= u.max() + 1e-6
    np.testing.assert_allclose(sc.s[1:] - sc.s[:-1], np.diff(sc.at_time(sc.t)[0]), rtol=0, atol=1e-15)
