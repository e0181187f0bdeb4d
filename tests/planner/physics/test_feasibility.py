import numpy as np
import pytest
from scipy.optimize import linprog

from planner.physics.feasibility import facets_from_structure_matrices, tension_margins_from_wrenches, wrench_feasible
from planner.physics.kinematics import structure_matrices_from_transforms
from planner.physics.statics import static_wrenches, tensions_particular
from planner.physics.transforms import transforms_from_poses
from tests.strategies import sample_poses

T_MIN, T_MAX = 20.0, 2500.0


def _lp_margin(S, w, lo, hi):
    """Oracle: max δ s.t. S t = w, lo + δ ≤ t ≤ hi − δ (variables t, δ)."""
    n = S.shape[1]
    c = np.zeros(n + 1)
    c[-1] = -1.0
    A_eq = np.hstack([S, np.zeros((6, 1))])
    A_ub = np.vstack([np.hstack([-np.eye(n), np.ones((n, 1))]), np.hstack([np.eye(n), np.ones((n, 1))])])
    b_ub = np.concatenate([-np.full(n, lo), np.full(n, hi)])
    r = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=w, bounds=[(None, None)] * (n + 1), method="highs")
    return -r.fun if r.status == 0 else -np.inf


def _cases(rig, rng, n):
    T = transforms_from_poses(sample_poses(rng, n))
    S = structure_matrices_from_transforms(rig, T)
    w = static_wrenches(rig, T) + rng.normal(0, 500.0, size=(n, 6)) * np.array([1, 1, 1, 0.3, 0.3, 0.3])
    return S, w


def test_margin_equals_linprog(rig, rng):
    S, w = _cases(rig, rng, 400)
    m = tension_margins_from_wrenches(S, w, T_MIN, T_MAX)
    verdicts = 0
    for k in range(len(w)):
        lp = _lp_margin(S[k], w[k], T_MIN, T_MAX)
        assert m[k] == pytest.approx(lp, abs=1e-6 * T_MAX)
        verdicts += (m[k] >= 0) == (lp >= 0)
    assert verdicts == len(w)
    assert 0.05 < (m >= 0).mean() < 0.95


def test_feasibility_verdicts_equal_linprog_feasibility(rig, rng):
    """The plain LP feasibility problem (no margin variable) agrees too."""
    S, w = _cases(rig, rng, 300)
    ok = wrench_feasible(S, w, T_MIN, T_MAX)
    for k in range(len(w)):
        r = linprog(np.zeros(9), A_eq=S[k], b_eq=w[k], bounds=[(T_MIN, T_MAX)] * 9, method="highs")
        assert ok[k] == (r.status == 0)


def test_facets_form_matches_margin(rig, rng):
    S, w = _cases(rig, rng, 200)
    for margin in (0.0, 25.0):
        F, g = facets_from_structure_matrices(S, T_MIN, T_MAX, margin)
        v = tensions_particular(S, w)
        inside = np.all(np.einsum("nkj,nj->nk", F, v) <= g + 1e-9, axis=-1)
        m = tension_margins_from_wrenches(S, w, T_MIN, T_MAX)
        np.testing.assert_array_equal(inside, m >= margin - 1e-9)


def test_paper_snapshot_is_feasible_and_tilted_far_is_not(rig):
    from planner.physics.transforms import poses_from_poses_deg

    T = transforms_from_poses(poses_from_poses_deg([[0.2, 0.6, 1.5, 15, 10, 5], [0.0, 0.0, 1.5, 0, 80, 0]]))
    S = structure_matrices_from_transforms(rig, T)
    m = tension_margins_from_wrenches(S, static_wrenches(rig, T), T_MIN, T_MAX)
    assert m[0] > 0 and m[1] < 0


@pytest.mark.parametrize("floor", [-50.0, 0.0, 25.0, 400.0])
def test_margins_with_a_floor_are_exact_below_it(rig, rng, floor):
    """With `floor` a margin is exact or a lower bound that clears the floor: every verdict,
    and the minimum and its index when below the floor, are the exact ones."""
    S, w = _cases(rig, rng, 600)
    exact = tension_margins_from_wrenches(S, w, T_MIN, T_MAX)
    fast = tension_margins_from_wrenches(S, w, T_MIN, T_MAX, floor=floor)
    below = exact < floor
    assert 0 < below.sum() < below.size  # both kinds of case
    np.testing.assert_array_equal(fast[below], exact[below])
    assert np.all(fast[~below] >= floor) and np.all(fast <= exact + 1e-9)
    assert (fast < floor).tolist() == below.tolist()
    assert np.argmin(fast) == np.argmin(exact) and fast.min() == exact.min()
    assert 0 < np.mean(fast != exact)  # and the bound stood in for some


def test_margins_with_a_floor_take_single_poses_and_broadcast_batches(rig, rng):
    S, w = _cases(rig, rng, 40)
    exact = tension_margins_from_wrenches(S, w, T_MIN, T_MAX)
    k = int(np.argmin(exact))
    single = tension_margins_from_wrenches(S[k], w[k], T_MIN, T_MAX)
    assert np.shape(single) == () and single == pytest.approx(exact[k], abs=1e-9)
    for floor in (exact[k] + 1.0, -1e9):  # below and above the floor
        one = tension_margins_from_wrenches(S[k], w[k], T_MIN, T_MAX, floor=floor)
        assert np.shape(one) == () and (one == single if floor > exact[k] else one >= floor)
    shared = tension_margins_from_wrenches(S, w[k], T_MIN, T_MAX)  # one wrench, many poses
    np.testing.assert_array_equal(tension_margins_from_wrenches(S, w[k], T_MIN, T_MAX, floor=1e9), shared)
    assert tension_margins_from_wrenches(S[:6].reshape(2, 3, 6, 9), w[:6].reshape(2, 3, 6), T_MIN, T_MAX, floor=0.0).shape == (2, 3)
