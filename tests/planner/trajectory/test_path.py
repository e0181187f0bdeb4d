import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from planner.physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
from planner.trajectory.path import SinePath, SplinePath, chord_knots
from tests.strategies import poses_deg


def _fd_check(path, s, h=1e-6, tol=1e-6):
    """Every derivative a path returns, the third ones included, against central differences
    of the one below it; and the first and second the same with or without the third."""
    a, b, c = path.evaluate(s, third=True), path.evaluate(s + h), path.evaluate(s - h)
    np.testing.assert_allclose((b.p - c.p) / (2 * h), a.dp, atol=tol)
    np.testing.assert_allclose((b.dp - c.dp) / (2 * h), a.ddp, atol=tol)
    W = (b.R - c.R) / (2 * h) @ np.swapaxes(a.R, -1, -2)  # Ṙ Rᵀ = [w]×
    np.testing.assert_allclose(np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], -1), a.w, atol=tol)
    np.testing.assert_allclose((b.w - c.w) / (2 * h), a.dw, atol=tol)
    scale = 1.0 + max(np.abs(a.dddp).max(), np.abs(a.ddw).max())
    np.testing.assert_allclose((b.ddp - c.ddp) / (2 * h), a.dddp, atol=tol * scale)
    np.testing.assert_allclose((b.dw - c.dw) / (2 * h), a.ddw, atol=tol * scale)
    plain = path.evaluate(s)
    assert plain.dddp is None and plain.ddw is None
    for f in ("p", "dp", "ddp", "R", "w", "dw"):
        np.testing.assert_array_equal(getattr(plain, f), getattr(a, f))


def _spline(poses_deg_list, ends):
    q = poses_from_poses_deg(np.array(poses_deg_list))
    R = rotations_from_euler_zyx(q[:, 3:])
    return SplinePath(chord_knots(q[:, :3], R), q[:, :3], R, ends), q, R


@given(st.lists(poses_deg, min_size=2, max_size=5, unique_by=lambda p: tuple(np.round(p, 3))), st.sampled_from(["free", "rest"]))
def test_spline_derivatives_and_interpolation(pl, ends):
    path, q, R = _spline(pl, ends)
    s = np.linspace(1e-3, path.s_end - 1e-3, 40)
    _fd_check(path, s, tol=1e-4 * max(1.0, 1 / path.s_end**3))
    at = path.evaluate(path.knots)
    np.testing.assert_allclose(at.p, q[:, :3], atol=1e-9)
    np.testing.assert_allclose(at.R, R, atol=1e-9)
    np.testing.assert_allclose(np.einsum("nij,nkj->nik", at.R, at.R), np.broadcast_to(np.eye(3), at.R.shape), atol=1e-12)
    if ends == "rest":
        np.testing.assert_allclose(at.dp[[0, -1]], 0, atol=1e-12)
        np.testing.assert_allclose(at.w[[0, -1]], 0, atol=1e-12)


def test_sine_path_is_the_paper_motion_between_ramps():
    p = SinePath([0, 0, 1.5, 0, 0, 0], [0, 0, 1.0, np.deg2rad(30), 0, 0], [0, 0, 1.0, 2.0, 0, 0], [0] * 6, 10.0, 1.0)
    t = np.linspace(1.0, 9.0, 81)
    ps = p.evaluate(t)
    np.testing.assert_allclose(ps.p[:, 2], 1.5 + np.sin(t), atol=1e-12)
    np.testing.assert_allclose(ps.R, rotations_from_euler_zyx(np.stack([np.deg2rad(30) * np.sin(2 * t), 0 * t, 0 * t], -1)), atol=1e-12)
    _fd_check(p, np.linspace(0.01, 9.99, 300))
    ends = p.evaluate(np.array([0.0, 10.0]))
    np.testing.assert_allclose(ends.p, [[0, 0, 1.5]] * 2, atol=1e-12)
    np.testing.assert_allclose(ends.dp, 0, atol=1e-12)
    np.testing.assert_allclose(ends.ddp, 0, atol=1e-12)


@given(st.lists(st.floats(-1.2, 1.2), min_size=6, max_size=6), st.lists(st.floats(0.3, 3.0), min_size=6, max_size=6),
       st.lists(st.floats(-np.pi, np.pi), min_size=6, max_size=6))
def test_sine_path_derivatives_on_every_axis(amp, omega, phase):
    """All six coordinates moving, angles up to ±1.2 rad (β through large pitch), sampled across
    the ramps, their joins and the ends."""
    amp = np.array(amp) * np.array([0.2, 0.2, 0.2, 1.0, 1.0, 1.0])
    p = SinePath([0, 0, 1.6, 0, 0, 0], amp, omega, phase, 6.0, 1.0)
    s = np.concatenate([np.linspace(0.01, 5.99, 120), [1.0 - 1e-4, 1.0 + 1e-4, 5.0 - 1e-4, 5.0 + 1e-4]])
    _fd_check(p, s, tol=1e-5)


def test_sampled_path_passes_through_its_samples_at_rest_at_both_ends():
    from planner.trajectory.path import SampledPath

    t = np.arange(201) / 50.0
    q = np.zeros((t.size, 6))
    q[:, 0] = 0.1 * np.sin(np.pi * t / 4) ** 2
    q[:, 2] = 1.5 + 0.05 * np.sin(np.pi * t / 4) ** 3
    q[:, 4] = np.deg2rad(5) * np.sin(np.pi * t / 4) ** 2
    path = SampledPath(50.0, q[:, :3], rotations_from_euler_zyx(q[:, 3:]))
    ps = path.evaluate(t)
    assert path.s_end == 4.0 and path.pieces == 200 and path.path_points == 800
    np.testing.assert_allclose(ps.p, q[:, :3], atol=1e-12)
    np.testing.assert_allclose(ps.R, rotations_from_euler_zyx(q[:, 3:]), atol=1e-12)
    for k in (0, -1):
        assert np.abs(ps.dp[k]).max() < 1e-9 and np.abs(ps.ddp[k]).max() < 1e-9 and np.abs(ps.w[k]).max() < 1e-9
    _fd_check(path, np.linspace(0.05, 3.95, 17))


def test_a_shared_spline_is_the_one_built_before_for_the_same_inputs():
    """`SplinePath.shared`: equal inputs (by value, not identity) give the path built before;
    any other input, or other ends, a path of its own; the shared one evaluates as a new one."""
    P = np.array([[0.0, 0.0, 1.5], [0.2, 0.1, 1.6], [0.3, -0.1, 1.5]])
    R = rotations_from_euler_zyx(np.radians([[0, 0, 0], [5, 2, 0], [-3, 4, 1]]))
    knots = chord_knots(P, R)
    a = SplinePath.shared(knots, P, R)
    assert SplinePath.shared(knots.copy(), P.copy(), R.copy()) is a
    assert SplinePath.shared(knots, P, R, ends="rest") is not a
    moved = P.copy()
    moved[1, 0] += 1e-9
    assert SplinePath.shared(knots, moved, R) is not a
    s = np.linspace(0.0, a.s_end, 7)
    fresh = SplinePath(knots, P, R).evaluate(s)
    got = a.evaluate(s)
    for f in ("p", "dp", "ddp", "R", "w", "dw"):
        np.testing.assert_array_equal(getattr(got, f), getattr(fresh, f))
