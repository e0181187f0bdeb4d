"""The time-optimal stage: TOPP-RA (`toppra`, Interpolation discretisation, seidel solver) on
the canonical constraints of `planner.trajectory.constraints`."""

from __future__ import annotations

import logging

import numpy as np

from ..model.limits import Limits
from ..model.rig import Rig
from .canonical import TimingFailed
from .constraints import make_cable_constraints, make_cable_path, make_rider_constraint, make_tension_constraint
from .path import PosePath
from .rider import RiderLimits
from .scaling import TimeScaling


def grid_for(path: PosePath, n_points: int | None) -> np.ndarray:
    """TOPP-RA's grid: `n_points` intervals, never fewer than its default for the path's length
    (150–1500). On a coarser grid the interpolation discretisation's profile can dip to rest
    where the path allows speed (random ride: ṡ² 3e-7 at 60 intervals, 0 at 29, 0.05 at its
    default), and the jerk-limited stage, whose caps it sets, follows it: 7.6 s and 9061 s for
    a move of 2.35 s."""
    default = int(np.clip(120 * path.s_end + 100, 150, 1500))
    return np.linspace(0.0, path.s_end, max(default, n_points or 0) + 1)


def time_optimal(
    rig: Rig, path: PosePath, limits: Limits, *, tension_margin: float, limit_fraction: float, n_points: int | None = None,
    rider: RiderLimits | None = None,
) -> TimeScaling:
    """The time-optimal rest-to-rest scaling of `path` under cable speed, acceleration and
    tension (with dynamics) limits, and with `rider` the rider envelope's sustained levels.
    Raises `TimingFailed`."""
    from .toppra_import import import_toppra

    ta = import_toppra().algorithm

    logging.getLogger("toppra").setLevel(logging.ERROR)
    cable_path = make_cable_path(rig, path)
    cons = make_cable_constraints(limit_fraction * limits.cable_speed_max_m_s, limit_fraction * limits.cable_accel_max_m_s2, rig.n_cables)
    cons.append(make_tension_constraint(rig, path, limits.tension_min_N, limits.tension_max_N, tension_margin))
    if rider is not None:
        cons.append(make_rider_constraint(path, rider))
    grid = grid_for(path, n_points)
    algo = ta.TOPPRA(cons, cable_path, gridpoints=grid, solver_wrapper="seidel", parametrizer="ParametrizeConstAccel")
    _, sd, _, _ = algo.compute_parameterization(0.0, 0.0, return_data=True)
    if algo.problem_data.return_code != ta.ParameterizationReturnCode.Ok or sd is None:
        raise TimingFailed(str(algo.problem_data.return_code))
    return TimeScaling.from_grid(grid, sd)
