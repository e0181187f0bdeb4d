"""Time scalings s(t) of a path: values with `duration` and `at_time` (ruckig's split of
calculation from sampling). TOPP-RA computes the time-optimal one from canonical constraints.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from .constraints import make_cable_constraints, make_cable_path, make_tension_constraint
from .path import PosePath
from .rig import Limits, Rig


@dataclass(frozen=True, eq=False)
class TimeScaling:
    """Piecewise-constant path acceleration: knots s_i, path speeds sd_i, times t_i.

    Between knots s̈ = u_i = (sd_{i+1}² − sd_i²) / (2 Δs_i) (TOPP-RA's constant-acceleration
    parameterisation, exact for its Interpolation discretisation).
    """

    s: np.ndarray
    sd: np.ndarray
    t: np.ndarray
    u: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    @classmethod
    def from_grid(cls, s: np.ndarray, sd: np.ndarray) -> TimeScaling:
        s = np.asarray(s, dtype=float)
        sd = np.clip(np.asarray(sd, dtype=float), 0.0, None)
        ds = np.diff(s)
        dt = 2 * ds / (sd[:-1] + sd[1:])
        u = (sd[1:] ** 2 - sd[:-1] ** 2) / (2 * ds)
        return cls(s=s, sd=sd, t=np.concatenate([[0.0], np.cumsum(dt)]), u=u)

    @classmethod
    def identity(cls, duration: float) -> TimeScaling:
        """s = t (authored timing, canned motions, holds)."""
        return cls(s=np.array([0.0, duration]), sd=np.array([1.0, 1.0]), t=np.array([0.0, duration]), u=np.array([0.0]))

    @property
    def is_identity(self) -> bool:
        return self.s.size == 2 and self.sd[0] == 1.0 and self.sd[1] == 1.0

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s, ṡ, s̈) at times t (clipped to [0, duration])."""
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        if self.is_identity:
            return t.copy(), np.ones_like(t), np.zeros_like(t)
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, self.u.size - 1)
        tau = t - self.t[i]
        u = self.u[i]
        sd = self.sd[i] + u * tau
        s = self.s[i] + self.sd[i] * tau + 0.5 * u * tau**2
        return np.minimum(s, self.s[-1]), np.clip(sd, 0.0, None), u


class TimingFailed(Exception):
    """TOPP-RA found no parameterisation (the path leaves the feasible set somewhere)."""


def grid_for(path: PosePath, n_points: int | None) -> np.ndarray:
    if n_points is None:
        n_points = int(np.clip(120 * path.s_end + 100, 150, 1500))
    return np.linspace(0.0, path.s_end, n_points + 1)


def time_optimal(
    rig: Rig, path: PosePath, limits: Limits, *, tension_margin: float, limit_fraction: float, n_points: int | None = None
) -> TimeScaling:
    """The time-optimal rest-to-rest scaling of `path` under cable speed, acceleration and
    tension (with dynamics) limits. Raises `TimingFailed`."""
    import toppra.algorithm as ta

    logging.getLogger("toppra").setLevel(logging.ERROR)
    cable_path = make_cable_path(rig, path)
    cons = make_cable_constraints(limit_fraction * limits.cable_speed_max_m_s, limit_fraction * limits.cable_accel_max_m_s2, rig.n_cables)
    cons.append(make_tension_constraint(rig, path, limits.tension_min_N, limits.tension_max_N, tension_margin))
    grid = grid_for(path, n_points)
    algo = ta.TOPPRA(cons, cable_path, gridpoints=grid, solver_wrapper="seidel", parametrizer="ParametrizeConstAccel")
    _, sd, _, _ = algo.compute_parameterization(0.0, 0.0, return_data=True)
    if algo.problem_data.return_code != ta.ParameterizationReturnCode.Ok or sd is None:
        raise TimingFailed(str(algo.problem_data.return_code))
    return TimeScaling.from_grid(grid, sd)
