import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.physics.feasibility import tension_margins_from_particular
from planner.physics.kinematics import structure_matrices_from_transforms
from planner.physics.statics import nullspace_bases_from_structure_matrices, pseudo_inverses
from planner.physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
from planner.rigs.loading import load_rig
from planner.trajectory.constraints import cable_derivatives_from_path, wrench_coefficients_from_path
from planner.trajectory.path import SplinePath, chord_knots
from planner.trajectory.scaling import TimeScaling
from planner.trajectory.topp import time_optimal

RIG = load_rig("williams2007")
MARGIN = 5.0


def _path(pl):
    q = poses_from_poses_deg(np.array(pl, dtype=float))
    R = rotations_from_euler_zyx(q[:, 3:])
    return SplinePath(chord_knots(q[:, :3], R), q[:, :3], R, "free")


PATH = _path([[0, 0, 1.5, 0, 0, 0], [0.4, 0.1, 1.7, 10, 5, 0], [0.2, -0.3, 1.2, -20, 3, 8]])


def test_time_scaling_is_consistent():
    ts = TimeScaling.from_grid(np.linspace(0, 2, 5), np.array([0, 1.0, 1.5, 0.7, 0]))
    t = np.linspace(0, ts.duration, 2001)
    s, sd, sdd = ts.at_time(t)
    assert s[0] == 0 and s[-1] == pytest.approx(2.0) and sd[0] == 0 and sd[-1] == pytest.approx(0, abs=1e-12)
    np.testing.assert_allclose(np.gradient(s, t)[1:-1], sd[1:-1], atol=2e-3)
    np.testing.assert_allclose(ts.at_time(ts.t)[0], ts.s, atol=1e-12)


def test_optimal_timing_meets_every_limit_on_a_fine_sampling():
    lim = RIG.limits
    # planned to 99 % of the cable limits (the default): the 1 % absorbs what happens between
    # grid points, so the limits themselves hold on any sampling
    ts = time_optimal(RIG, PATH, lim, tension_margin=MARGIN, limit_fraction=0.99)
    t = np.linspace(0, ts.duration, 20001)
    s, sd, sdd = ts.at_time(t)
    ps = PATH.evaluate(s)
    L, L1, L2 = cable_derivatives_from_path(RIG, ps)
    assert np.max(np.abs(L1 * sd[:, None])) <= lim.cable_speed_max_m_s
    assert np.max(np.abs(L1 * sdd[:, None] + L2 * sd[:, None] ** 2)) <= lim.cable_accel_max_m_s2
    S = structure_matrices_from_transforms(RIG, ps.T)
    A, B, C = wrench_coefficients_from_path(RIG, ps)
    w = A * sdd[:, None] + B * (sd**2)[:, None] + C
    m = tension_margins_from_particular(nullspace_bases_from_structure_matrices(S), np.einsum("nij,nj->ni", pseudo_inverses(S), w), lim.tension_min_N, lim.tension_max_N)
    assert m.min() >= 0  # feasible everywhere, between grid points too (Interpolation scheme)
    # and time-optimal means some limit is active
    assert np.max(np.abs(L1 * sd[:, None])) > 0.95 * lim.cable_speed_max_m_s or m.min() < MARGIN + 1 or (
        np.max(np.abs(L1 * sdd[:, None] + L2 * sd[:, None] ** 2)) > 0.95 * lim.cable_accel_max_m_s2
    )


def test_duration_converged_against_a_ten_times_finer_grid():
    for n in (150, 300):
        coarse = time_optimal(RIG, PATH, RIG.limits, tension_margin=MARGIN, limit_fraction=0.99, n_points=n).duration
        fine = time_optimal(RIG, PATH, RIG.limits, tension_margin=MARGIN, limit_fraction=0.99, n_points=10 * n).duration
        assert abs(coarse - fine) / fine < 0.005


LIMIT_KEYS = ["cable_speed_max_m_s", "cable_accel_max_m_s2", "tension_max_N", "tension_min_N"]


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(LIMIT_KEYS), st.floats(1.0, 3.0))
def test_loosening_a_limit_never_lengthens_the_ride(key, factor):
    lim = RIG.limits
    base = time_optimal(RIG, PATH, lim, tension_margin=MARGIN, limit_fraction=0.99, n_points=200).duration
    value = getattr(lim, key)
    looser = value / factor if key == "tension_min_N" else value * factor
    loose = time_optimal(RIG, PATH, lim.with_overrides({key: looser}), tension_margin=MARGIN, limit_fraction=0.99, n_points=200).duration
    assert loose <= base * (1 + 1e-9)


def test_casadi_runs_under_one_lock_unless_its_build_is_thread_safe(monkeypatch):
    import threading

    import casadi

    from planner.trajectory import lp_cold as timing

    timing.casadi_guard.cache_clear()
    try:
        monkeypatch.setattr(casadi.CasadiMeta, "compiler_flags", staticmethod(lambda: "-DWITH_DL"))
        assert isinstance(timing.casadi_guard(), type(threading.Lock()))
    finally:
        timing.casadi_guard.cache_clear()
