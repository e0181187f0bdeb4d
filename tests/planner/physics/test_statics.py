import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import minimize, nnls

from planner.physics.distribution import tensions_bounded
from planner.physics.feasibility import tension_margins_from_wrenches
from planner.physics.kinematics import structure_matrices_from_transforms
from planner.physics.statics import (
    required_wrenches,
    static_wrenches,
    tensions_lower_specified,
    tensions_nnls,
    tensions_nullspace,
    tensions_particular,
    wrenches_from_tensions,
)
from planner.physics.transforms import poses_from_poses_deg, transforms_from_poses
from planner.rigs.loading import load_rig
from tests.strategies import poses, sample_poses


def _snapshot(paper_cases, rig):
    p = paper_cases["snapshot_5_1"]["pose"]
    T = transforms_from_poses(poses_from_poses_deg([p["x"], p["y"], p["z"], p["alpha_deg"], p["beta_deg"], p["gamma_deg"]]))
    return structure_matrices_from_transforms(rig, T), static_wrenches(rig, T)


def test_static_wrench_is_weight(rig):
    w = static_wrenches(rig, transforms_from_poses(rig.home_pose))
    np.testing.assert_allclose(w, [0, 0, 100 * 9.81, 0, 0, 0])


def test_paper_particular_tensions(rig, paper_cases):
    S, w = _snapshot(paper_cases, rig)
    # 165.68 prints as 165.67 at full precision (paper_cases tolerance note)
    np.testing.assert_allclose(tensions_particular(S, w), paper_cases["snapshot_5_1"]["tensions_particular_N"], atol=0.011)


def test_paper_lower_specified_tensions(rig, paper_cases):
    S, w = _snapshot(paper_cases, rig)
    np.testing.assert_allclose(
        tensions_lower_specified(S, w, [50, 50, 50]), paper_cases["snapshot_5_1"]["tensions_lower_specified_50N"], atol=0.006
    )


def _paper_trajectory(rig, n=401):
    t = np.linspace(0, 10, n)
    q = np.zeros((n, 6))
    q[:, 2] = 1.5 + 1.0 * np.sin(1.0 * t)
    q[:, 3] = np.deg2rad(30) * np.sin(2.0 * t)
    T = transforms_from_poses(q)
    return T, structure_matrices_from_transforms(rig, T), static_wrenches(rig, T)


def test_paper_5_3_symmetries(rig):
    from planner.physics.kinematics import lengths_from_transforms

    T, _, _ = _paper_trajectory(rig)
    L = lengths_from_transforms(rig, T)
    for group in ((0, 2, 4), (1, 3, 5), (6, 7, 8)):
        np.testing.assert_allclose(L[:, group], np.repeat(L[:, group[:1]], 3, axis=1), atol=1e-12)


def test_paper_5_3_particular_lower_negative(rig):
    _, S, w = _paper_trajectory(rig)
    t = tensions_particular(S, w)
    assert np.all(t[:, 6:] < 0)
    assert np.all(t[:, :6] > 0)


def test_paper_5_3_nnls_is_lower_specified_with_zero(rig):
    _, S, w = _paper_trajectory(rig)
    t, res = tensions_nnls(S, w)
    assert np.all(res < 1e-9)
    np.testing.assert_array_equal(t[:, 6:], 0.0)
    np.testing.assert_allclose(t, tensions_lower_specified(S, w, [0, 0, 0]), atol=1e-8)


def test_paper_5_3_lower_specified_mostly_greater(rig):
    _, S, w = _paper_trajectory(rig)
    t0 = tensions_lower_specified(S, w, [0, 0, 0])
    t1 = tensions_lower_specified(S, w, [30, 20, 10])
    greater = t1[:, :6] > t0[:, :6]
    assert greater.mean() > 0.95
    assert np.all(t1[:, :6] - t0[:, :6] > -2.0)  # the few smaller ones: by under 2 N


@given(poses, st.lists(st.floats(-200, 200), min_size=9, max_size=9))
def test_every_method_reproduces_the_wrench(q, z):
    rig = load_rig("williams2007")
    T = transforms_from_poses(q)
    S, w = structure_matrices_from_transforms(rig, T), static_wrenches(rig, T)
    for t in (
        tensions_particular(S, w),
        tensions_nullspace(S, w, np.array(z)),
        tensions_lower_specified(S, w, [40, 25, 60]),
        tensions_bounded(S, w, 20, 2500, 300)[0],
    ):
        np.testing.assert_allclose(wrenches_from_tensions(S, t), w, atol=1e-8 * 981)


def test_nnls_matches_scipy_directly(rig, rng):
    T = transforms_from_poses(sample_poses(rng, 20))
    S, w = structure_matrices_from_transforms(rig, T), static_wrenches(rig, T)
    t, _ = tensions_nnls(S, w)
    for k in range(20):
        np.testing.assert_allclose(t[k], nnls(S[k], w[k])[0], atol=1e-9)


def test_dynamic_wrench_newton_euler(rig):
    """Pure translation: f = m (a − g); spin about z at constant rate: no moment (principal axis)."""
    T = transforms_from_poses(rig.home_pose)
    w = required_wrenches(rig, T, acc=[1.0, 0, 2.0])
    np.testing.assert_allclose(w, [100.0, 0, 100 * (2.0 + 9.81), 0, 0, 0])
    w = required_wrenches(rig, T, omega=[0, 0, 3.0])
    np.testing.assert_allclose(w, [0, 0, 981.0, 0, 0, 0], atol=1e-12)
    w = required_wrenches(rig, T, omega=[1.0, 0, 1.0])  # gyroscopic: ω × I ω
    I = rig.inertia
    np.testing.assert_allclose(w[3:], np.cross([1.0, 0, 1.0], I @ [1.0, 0, 1.0]), atol=1e-12)


def _random_cases(rig, rng, n, scale=400.0):
    T = transforms_from_poses(sample_poses(rng, n))
    S = structure_matrices_from_transforms(rig, T)
    w = static_wrenches(rig, T) + rng.normal(0, scale, size=(n, 6)) * np.array([1, 1, 1, 0.3, 0.3, 0.3])
    return S, w


def _qp_oracle(S, w, lo, hi, ref):
    from scipy.optimize import linprog

    n = S.shape[1]
    start = linprog(np.zeros(n), A_eq=S, b_eq=w, bounds=[(lo, hi)] * n, method="highs").x  # a feasible start
    k = 1e-3  # work in kN: SLSQP dislikes objectives of 1e6
    res = minimize(
        lambda x: 0.5 * np.sum((x - k * ref) ** 2),
        k * start,
        jac=lambda x: x - k * ref,
        constraints=[{"type": "eq", "fun": lambda x: S @ x - k * w, "jac": lambda x: S}],
        bounds=[(k * lo, k * hi)] * n,
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    res.x = res.x / k
    return res


def test_bounded_matches_scipy_qp(rig, rng):
    S, w = _random_cases(rig, rng, 300)
    t, ok = tensions_bounded(S, w, 20.0, 2500.0, 150.0)
    margins = tension_margins_from_wrenches(S, w, 20.0, 2500.0)
    checked = 0
    for k in range(len(w)):
        if margins[k] < 1.0:  # near the boundary SLSQP is not a reliable oracle
            continue
        ref = _qp_oracle(S[k], w[k], 20.0, 2500.0, 150.0)
        assert ref.success
        np.testing.assert_allclose(t[k], ref.x, atol=1e-3 * 2500)
        checked += 1
    assert checked > 50
    assert np.any(np.isclose(t, 20.0)) and ok.any()  # some bounds were active


def test_bounded_within_bounds_iff_feasible(rig, rng):
    S, w = _random_cases(rig, rng, 3000)
    t, ok = tensions_bounded(S, w, 20.0, 2500.0, 150.0)
    margins = tension_margins_from_wrenches(S, w, 20.0, 2500.0)
    clear = np.abs(margins) > 1e-6
    assert 0.1 < (margins > 0).mean() < 0.95  # the sample straddles the boundary
    np.testing.assert_array_equal(ok[clear], margins[clear] > 0)
    tol = 1e-6
    assert np.all(t[ok] >= 20.0 - tol) and np.all(t[ok] <= 2500.0 + tol)
    np.testing.assert_allclose(wrenches_from_tensions(S[ok], t[ok]), w[ok], atol=1e-6)


def test_bounded_is_continuous_along_a_path(rig):
    """A fine path: the solution moves by O(step), never jumps."""
    n = 2001
    q = np.zeros((n, 6))
    q[:, 2] = np.linspace(0.9, 2.2, n)
    q[:, 3] = np.deg2rad(np.linspace(-30, 30, n))
    T = transforms_from_poses(q)
    S, w = structure_matrices_from_transforms(rig, T), static_wrenches(rig, T)
    t, ok = tensions_bounded(S, w, 20.0, 2500.0, 100.0)
    assert ok.all()
    assert np.max(np.abs(np.diff(t, axis=0))) < 5.0
