"""Cable derivatives along a path (planner/constraints.py)."""

import numpy as np
import pytest

from planner.physics.transforms import rotations_from_euler_zyx
from planner.trajectory.constraints import cable_derivatives_from_path, cable_jerk_terms_from_path
from planner.trajectory.path import SinePath, SplinePath, StationaryPath
from planner.trajectory.ptp import PtpPath

P = np.array([[0, 0, 1.5], [0.2, 0.1, 1.6], [0.1, -0.1, 1.5], [-0.1, 0.05, 1.7]])
R = rotations_from_euler_zyx(np.deg2rad(np.array([[0, 0, 0], [10, 5, -3], [-5, 8, 4], [3, -6, 10]])))
PATHS = {
    "spline_free": lambda: SplinePath(np.array([0, 0.4, 0.9, 1.2]), P, R, ends="free"),
    "spline_rest": lambda: SplinePath(np.array([0, 1.0, 2.0, 3.5]), P, R, ends="rest"),
    "sine": lambda: SinePath(np.array([0, 0, 1.5, 0.05, -0.03, 0.02]), np.array([0.1, 0.05, 0.08, 0.1, 0.08, 0.12]),
                             np.array([1.3, 2.1, 0.7, 1.7, 2.9, 1.1]), np.array([0.3, 1.0, -0.4, 0.2, 0.9, -1.2]), 6.0, 1.0),
    "sine_large": lambda: SinePath(np.array([0, 0, 1.6, 0.0, 0.0, 0.0]), np.array([0.2, 0.15, 0.2, 1.2, 0.5, 0.6]),
                                   np.array([0.9, 1.4, 0.6, 1.1, 2.3, 1.7]), np.array([0.5, -1.0, 0.4, 0.7, -0.3, 1.2]), 5.0, 0.8),
    "hold": lambda: StationaryPath(P[1], R[1], 2.0),
}


@pytest.mark.parametrize("name", PATHS)
def test_closed_form_cable_jerk_terms_match_differences_of_the_exact_second_derivative(rig, name):
    """L‴ in closed form (splines, canned motions, holds) is the derivative of L″, ramps and
    path ends included; L, L′, L″ are those of the plain sample."""
    path = PATHS[name]()
    s = np.linspace(0.0, path.s_end, 301)[1:-1]
    assert path.evaluate(s, third=True).dddp is not None
    L, L1, L2, L3 = cable_jerk_terms_from_path(rig, path, s)
    h = 1e-6
    L2p, L2m = (cable_derivatives_from_path(rig, path.evaluate(s + d))[2] for d in (h, -h))
    np.testing.assert_allclose(L3, (L2p - L2m) / (2 * h), atol=1e-5 * (1 + np.abs(L3).max()))
    for a, b in zip((L, L1, L2), cable_derivatives_from_path(rig, path.evaluate(s))):
        np.testing.assert_array_equal(a, b)


def test_ruckig_moves_difference_their_exact_acceleration(rig):
    """A Ruckig move's jerk is piecewise constant: its third derivatives are the difference of
    Ruckig's exact acceleration, and L‴ from them, integrated between samples, gives back the
    change of L″ (away from the jerk switches)."""
    path = PtpPath(P[0], R[0], P[1], R[1], v=(1, 1), a=(3, 3), j=(20, 20))
    s = np.linspace(0.0, path.s_end, 301)[1:-1]
    ps = path.evaluate(s, third=True)
    h = 1e-7
    a, b = path.evaluate(s + h), path.evaluate(s - h)
    jerk_ok = np.abs(ps.dddp - (a.ddp - b.ddp) / (2 * h)).max(axis=-1) < 1e-6
    assert np.mean(jerk_ok) > 0.95 and np.all(np.abs(ps.dddp) <= 20 * np.sqrt(3) + 1e-6)
    np.testing.assert_allclose(np.cross(ps.ddw, path.k_base), 0.0, atol=1e-9)  # about the move's fixed axis
    L, L1, L2, L3 = cable_jerk_terms_from_path(rig, path, s)
    assert np.all(np.isfinite(L3))
    dL2 = np.diff(L2, axis=0)
    est = 0.5 * (L3[1:] + L3[:-1]) * np.diff(s)[:, None]
    assert np.median(np.abs(dL2 - est)) < 1e-3 * np.abs(dL2).max()


@pytest.mark.parametrize("name", ["spline_free", "spline_rest"])
@pytest.mark.parametrize("speed, accel, jerk", [(0.5, 4.0, 50.0), (0.2, 0.5, 2.0), (1.0, 10.0, 500.0)])
def test_path_rate_limits_keep_the_cables_within_their_limits(rig, name, speed, accel, jerk):
    """ṡ, s̈, s⃛ within `path_rate_limits_from_path` keep every cable's speed, acceleration and
    jerk within the limits (its bounds hold at its grid positions; a fine grid on a smooth path
    leaves the rest within a hair)."""
    from planner.trajectory.constraints import (
        cable_rates_at_times,
        path_rate_limits_from_path,
    )
    from planner.trajectory.scaling import SmoothTimeScaling

    path = PATHS[name]()
    v, a, j = path_rate_limits_from_path(rig, path, speed, accel, jerk, 2000)
    assert v > 0 and a > 0 and j > 0
    sc = SmoothTimeScaling.rest_to_rest(path.s_end, v, a, j)
    _, vel, acc, jrk = cable_rates_at_times(rig, path, sc, np.linspace(0.0, sc.duration, 4001))
    assert np.abs(vel).max() <= speed * (1 + 1e-3) and np.abs(acc).max() <= accel * (1 + 1e-3) and np.abs(jrk).max() <= jerk * (1 + 1e-3)
    # and not far below: some limit is within a factor 2.5 of its bound (the fastest of the bounds tried)
    assert max(np.abs(vel).max() / speed, np.abs(acc).max() / accel, np.abs(jrk).max() / jerk) >= 0.4
