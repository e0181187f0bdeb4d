"""The jerk-limited stage's LP solvers (planner.trajectory.lp_highs.WarmLP, and CasADi's conic
through jerk._ThirdOrderLP) against scipy's `linprog` (HiGHS through scipy: an independent path).

data/spline12_segment2_lps.npz holds three LPs of one `_ThirdOrderLP` (2602 rows, 302 columns:
segment 2 of random spline ride 12, tests/random_rides.py seed 1012) recorded when warm highspy
ran at HiGHS's default optimality tolerance: LP 0 and LP 1 (the first two of the SLP, the same
for every solver) and LP 6, the first LP of the first refinement round on warm highspy's path,
which it reported infeasible (the ride then failed to time, or timed 3× slower after halving
the caps). Warm from LP 0's basis, LP 1 stopped at another vertex than a cold solve (8e-8
apart in the objective, relative; 4e-5 in ṡ²), both optimal within HiGHS's tolerance: the
SLP's paths parted there."""

from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from planner.trajectory.jerk import _ThirdOrderLP
from planner.trajectory.lp_cold import dm_from_csc
from planner.trajectory.lp_highs import WarmLP

DATA = Path(__file__).parent / "data" / "spline12_segment2_lps.npz"


@pytest.fixture(scope="module")
def lps():
    d = np.load(DATA)
    A = sp.csc_matrix((d["data"], d["indices"], d["indptr"]), shape=tuple(d["shape"]))
    return A, int(d["m_eq"]), {k: tuple(d[f"{n}_{k}"] for n in ("g", "lba", "uba", "lbx", "ubx")) for k in (0, 1, 6)}


def linprog_status(A, m_eq, g, lba, uba, lbx, ubx):
    """scipy's linprog on the LP (rows lba ≤ A z ≤ uba, the first m_eq equalities): (status, x).
    Status 0 optimal, 2 infeasible (scipy's codes)."""
    from scipy.optimize import linprog

    A = sp.csr_matrix(A)
    ineq = np.arange(m_eq, A.shape[0])
    up, lo = ineq[np.isfinite(uba[ineq])], ineq[np.isfinite(lba[ineq])]
    res = linprog(g, A_ub=sp.vstack([A[up], -A[lo]]), b_ub=np.concatenate([uba[up], -lba[lo]]), A_eq=A[:m_eq], b_eq=uba[:m_eq],
                  bounds=list(zip(lbx, ubx)), method="highs")
    return res.status, res.x


def casadi_solve(A, g, lba, uba, lbx, ubx):
    lp = _ThirdOrderLP.__new__(_ThirdOrderLP)  # only the matrix: CasADi's path of the stage itself
    lp.A, lp._casadi = A, None
    return lp._solve_casadi(g, lba, uba, lbx, ubx)


def assert_claimed_infeasible_is_genuine(A, m_eq, data):
    """What every solver's "no solution" must be: linprog finds the LP infeasible too."""
    status, _ = linprog_status(A, m_eq, *data)
    assert status == 2, f"the LP a solver found infeasible is not infeasible for linprog (status {status})"


def test_the_lp_warm_highs_found_infeasible_is_infeasible(lps):
    """LP 6 has no solution for any solver (warm after LPs 0 and 1, cold, CasADi's conic), and
    linprog agrees: it was the SLP's path that led there, not a false report (rate rows with
    constant terms, the rider onset, whose bounds the round had tightened)."""
    import highspy

    A, m_eq, d = lps
    warm = WarmLP(A)
    for k in (0, 1):
        assert warm.solve(*d[k]) is not None
    assert warm.solve(*d[6]) is None
    assert warm.status == highspy.HighsModelStatus.kInfeasible
    assert warm.cold_retries == 1  # confirmed from a fresh basis before it was reported
    cold = WarmLP(A)
    assert cold.solve(*d[6]) is None and cold.status == highspy.HighsModelStatus.kInfeasible
    assert casadi_solve(A, *d[6]) is None
    assert_claimed_infeasible_is_genuine(A, m_eq, d[6])


def test_warm_and_cold_optima_of_one_lp_differ_only_within_the_tolerance(lps):
    """LP 1 warm from LP 0's basis and cold: both feasible, both within 1e-5 (relative) of the
    optimum linprog finds at a tenfold tighter tolerance, yet not the same vertex: the near-flat
    optimal face that sent warm highspy's SLP down another path than CasADi's (= a cold solve)."""
    from scipy.optimize import linprog

    A, m_eq, d = lps
    g, lba, uba, lbx, ubx = d[1]
    warm = WarmLP(A)
    warm.solve(*d[0])
    z_warm = warm.solve(*d[1])
    z_cold = WarmLP(A).solve(*d[1])
    z_cas = casadi_solve(A, *d[1])
    assert np.array_equal(z_cold, z_cas) or np.abs(z_cold - z_cas).max() < 1e-9  # CasADi's conic is a cold HiGHS solve
    Ar = sp.csr_matrix(A)
    ineq = np.arange(m_eq, A.shape[0])
    up, lo = ineq[np.isfinite(uba[ineq])], ineq[np.isfinite(lba[ineq])]
    ref = linprog(g, A_ub=sp.vstack([Ar[up], -Ar[lo]]), b_ub=np.concatenate([uba[up], -lba[lo]]), A_eq=Ar[:m_eq], b_eq=uba[:m_eq],
                  bounds=list(zip(lbx, ubx)), method="highs", options={"dual_feasibility_tolerance": 1e-8})
    assert ref.status == 0
    for z in (z_warm, z_cold):
        Az = A @ z
        assert np.all(Az >= lba - 1e-6) and np.all(Az <= uba + 1e-6) and np.all(z >= lbx - 1e-6) and np.all(z <= ubx + 1e-6)
        assert g @ z == pytest.approx(ref.fun, rel=1e-5)
    n1 = (A.shape[1] + 1) // 3
    assert np.abs(z_warm[:n1] - z_cold[:n1]).max() > 1e-6  # (if HiGHS ever resolves the face, warm may become the default)


@pytest.fixture(scope="module")
def rider_problem():
    """The trajectory tests' path with the rig's rider envelope: its onset rows have constant
    terms (gravity turning with the platform), so rate bounds scaled low enough leave no profile."""
    from planner.trajectory.constraints import third_order_problem_from_path
    from planner.trajectory.jerk import jerk_grid_for
    from planner.trajectory.rider import RiderLimits
    from planner.trajectory.topp import time_optimal
    from tests.planner.trajectory.test_topp import MARGIN, PATH, RIG

    rider = RiderLimits.from_safety(RIG.file.safety, RIG.gravity)
    grid = jerk_grid_for(PATH, 60)
    prob = third_order_problem_from_path(RIG, PATH, grid, RIG.limits, tension_margin=MARGIN, speed_fraction=0.99, accel_fraction=0.99,
                                         jerk_fraction=0.97, rider=rider)
    opt = time_optimal(RIG, PATH, RIG.limits, tension_margin=MARGIN, limit_fraction=0.99, n_points=60, rider=rider)
    return prob, np.interp(grid, opt.s, opt.sd**2)


@pytest.mark.parametrize("solver", ["highs", "casadi", "scipy"])
def test_every_infeasible_report_is_genuine(rider_problem, solver):
    """Rate bounds scaled to 1 % with the caps at TOPP-RA's ṡ²: no solution (the onset rows'
    constant terms alone exceed the bounds); each solver answers None, warm after a solved LP
    and cold, and linprog finds the same LP data infeasible."""
    prob, x0 = rider_problem
    cap = np.minimum(prob.x_max, x0)
    sd_ref = np.sqrt(np.maximum(cap[:-1], cap[1:]))
    c = -np.ones(cap.size)
    lp = _ThirdOrderLP(prob, solver, 1.05 * cap)
    assert lp.solve(c, cap, sd_ref) is not None
    lp.set_scales(np.full(cap.size - 1, 0.01), None)
    assert lp.solve(c, cap, sd_ref) is None
    assert_claimed_infeasible_is_genuine(lp.A, lp.m_eq, lp.lp_data(c, cap, sd_ref))
    cold = _ThirdOrderLP(prob, solver, 1.05 * cap)
    cold.set_scales(np.full(cap.size - 1, 0.01), None)
    assert cold.solve(c, cap, sd_ref) is None


def test_the_lp_data_is_what_the_solvers_solve():
    """`lp_data` is the LP `solve` passes on: linprog on it has the optimum of both solvers."""
    from tests.planner.trajectory.test_jerk import _problem_and_start

    prob, x0 = _problem_and_start()
    cap = np.minimum(prob.x_max, x0)
    sd_ref = np.sqrt(np.maximum(cap[:-1], cap[1:]))
    c = -np.ones(cap.size)
    lp = _ThirdOrderLP(prob, "highs", 1.05 * cap)
    data = lp.lp_data(c, cap, sd_ref)
    status, z_ref = linprog_status(lp.A, lp.m_eq, *data)
    assert status == 0
    for solver in ("highs", "casadi"):
        z = _ThirdOrderLP(prob, solver, 1.05 * cap).solve(c, cap, sd_ref)
        assert data[0] @ z == pytest.approx(data[0] @ z_ref, rel=1e-7)


def test_casadi_reports_success_only_at_an_optimum(lps):
    """CasADi's `success` (what `_solve_casadi` returns None on) is false when HiGHS stops early
    (an iteration limit) as well as on an infeasible LP: no last iterate passes as a solution."""
    import casadi as ca

    A, _, d = lps
    Adm = dm_from_csc(A)
    s = ca.conic("t", "highs", {"a": Adm.sparsity(), "h": ca.Sparsity(A.shape[1], A.shape[1])},
                 {"error_on_fail": False, "highs": {"output_flag": False, "presolve": "off", "simplex_iteration_limit": 5}})
    g, lba, uba, lbx, ubx = d[1]
    s(g=g, a=Adm, lba=lba, uba=uba, lbx=lbx, ubx=ubx)
    assert not s.stats()["success"] and s.stats()["return_status"] == "Iteration limit reached"
