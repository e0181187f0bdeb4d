"""Time scalings s(t) of a path: values with `duration` and `at_time` (ruckig's split of
calculation from sampling). `TimeScaling` is TOPP-RA's piecewise-constant path acceleration;
`SmoothTimeScaling` the jerk-limited stage's C² quintic Hermite pieces."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.units import DIVISOR_FLOOR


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

    @property
    def pieces(self) -> int:
        return self.t.size - 1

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

    @classmethod
    def stretched(cls, s_end: float, factor: float) -> TimeScaling:
        """s = t / factor: an authored s = t segment played `factor` times slower."""
        return cls.from_grid(np.array([0.0, s_end]), np.full(2, 1.0 / factor))

    @property
    def is_identity(self) -> bool:
        return self.s.size == 2 and self.sd[0] == 1.0 and self.sd[1] == 1.0

    def jerk_at(self, t: np.ndarray) -> np.ndarray:
        """s⃛ at times t (zero inside the constant-acceleration pieces)."""
        return np.zeros_like(np.asarray(t, dtype=float))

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


#: Ruckig phases shorter than this are none [s]: a quintic piece that short is all rounding (its
#: coefficients divide differences of its ends by h³ … h⁵; measured: a 1.3e-7 s phase of constant
#: acceleration evaluated to a jerk of 1934 m/s³ beside a profile's 1220). Its neighbour takes it.
PHASE_EPS_S = 1e-6

#: m!/(m−k)!: the factor of c_m τ^(m−k) in the k-th derivative of Σ c_m τ^m.
_FALLING = np.array([[float(np.prod(np.arange(m - k + 1, m + 1))) if m >= k else 0.0 for k in range(6)] for m in range(6)])


@dataclass(frozen=True, eq=False)
class SmoothTimeScaling:
    """A C² time scaling: quintic Hermite pieces through (s_i, ṡ_i, s̈_i) at knot times t_i, so
    the path jerk s⃛ is bounded and continuous inside pieces. A value: `duration`, `at_time`."""

    s: np.ndarray
    sd: np.ndarray
    sdd: np.ndarray
    t: np.ndarray
    is_identity = False

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    @property
    def pieces(self) -> int:
        return self.t.size - 1

    @property
    def _coefficients(self) -> np.ndarray:
        """(N, 6) monomial coefficients of each piece in its local time τ = t − t_i: the quintic
        with s, ṡ, s̈ of both knots (closed form; scipy's BPoly.from_derivatives, the same
        polynomial, loops over the pieces in Python)."""
        c = self.__dict__.get("_coef")
        if c is None:
            h = np.diff(self.t)
            s0, v0, a0 = self.s[:-1], self.sd[:-1], self.sdd[:-1]
            d = self.s[1:] - s0 - v0 * h - a0 * h**2 / 2
            v = (self.sd[1:] - v0 - a0 * h) * h
            a = (self.sdd[1:] - a0) * h**2
            with np.errstate(divide="ignore", invalid="ignore"):
                hh = np.where(h > 0, h, np.inf)
                c3 = (20 * d - 8 * v + a) / (2 * hh**3)
                c4 = (-30 * d + 14 * v - 2 * a) / (2 * hh**4)
                c5 = (12 * d - 6 * v + a) / (2 * hh**5)
            c = np.stack([s0, v0, a0 / 2, c3, c4, c5], axis=1)
            object.__setattr__(self, "_coef", c)
        return c

    def _eval(self, t: np.ndarray, orders: tuple[int, ...]) -> list[np.ndarray]:
        """The given derivatives (0: s) at times t ∈ [0, duration], by Horner per piece."""
        c = self._coefficients
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, c.shape[0] - 1)
        tau = t - self.t[i]
        ci = c[i]  # (..., 6)
        out = []
        for k in orders:
            # d^k/dτ^k Σ c_m τ^m = Σ_{m≥k} c_m m!/(m−k)! τ^(m−k)
            acc = np.zeros_like(tau)
            for m in range(5, k - 1, -1):
                acc = acc * tau + ci[..., m] * (_FALLING[m, k])
            out.append(acc)
        return out

    @classmethod
    def from_nodes(cls, s: np.ndarray, x: np.ndarray, u: np.ndarray) -> SmoothTimeScaling:
        """Knot times from (s, ṡ = √x, s̈ = u): each Δt solves Δs = Δt (ṡ₀ + ṡ₁)/2 − Δt² (s̈₁ − s̈₀)/12
        (the trapezoid rule with its end correction, exact when s is a quartic in t), as the
        smaller root of da Δt² − (vs/2) Δt + Δs = 0 written 2 Δs / (vs/2 + √disc): the textbook
        (vs/2 − √disc) / (2 da) cancels where da is small beside vs (a random ride's piece: Δs
        off by 2.5e-7 of 3.7e-3, and the quintic through the knots swung s̈ from 0.003 to −0.024
        inside it, which the verifier's acceleration consistency refused); the trapezoid rule
        where there is no root."""
        sd = np.sqrt(np.clip(x, 0.0, None))
        ds = np.diff(s)
        vs = sd[:-1] + sd[1:]
        da = (u[1:] - u[:-1]) / 12.0
        disc = vs**2 / 4 - 4 * da * ds
        trap = 2 * ds / np.maximum(vs, DIVISOR_FLOOR)
        denom = vs / 2 + np.sqrt(np.maximum(disc, 0.0))
        dt = np.where((disc >= 0) & (denom > DIVISOR_FLOOR), 2 * ds / np.maximum(denom, DIVISOR_FLOOR), trap)
        return cls(s=np.asarray(s, float), sd=sd, sdd=np.asarray(u, float), t=np.concatenate([[0.0], np.cumsum(dt)]))

    @classmethod
    def rest_to_rest(cls, s_end: float, v: float, a: float, j: float) -> SmoothTimeScaling:
        """The fastest rest-to-rest s(t) from 0 to `s_end` with |ṡ| ≤ v, |s̈| ≤ a, |s⃛| ≤ j
        (Ruckig on one coordinate: no waypoints), with a knot at each end of its phases. Within
        a phase the jerk is constant and s a cubic in t, which the quintic Hermite piece through
        the phase's ends reproduces. Raises ValueError when Ruckig finds none."""
        import ruckig

        inp = ruckig.InputParameter(1)
        inp.current_position, inp.target_position = [0.0], [float(s_end)]
        inp.current_velocity = inp.current_acceleration = inp.target_velocity = inp.target_acceleration = [0.0]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [float(v)], [float(a)], [float(j)]
        traj = ruckig.Trajectory(1)
        res = ruckig.Ruckig(1).calculate(inp, traj)
        if res not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise ValueError(f"Ruckig found no rest-to-rest profile over {s_end:g} (ṡ ≤ {v:g}, s̈ ≤ {a:g}, s⃛ ≤ {j:g}): {res}")
        prof = traj.profiles[0][0]
        dt = np.asarray(prof.t, dtype=float)
        ends = np.concatenate([[0], 1 + np.flatnonzero(dt > PHASE_EPS_S)])  # the boundaries of the phases that last
        t = np.concatenate([[0.0], np.cumsum(dt)])[ends]
        s, sd, sdd = (np.asarray(x, dtype=float)[ends] for x in (prof.p, prof.v, prof.a))
        s[-1], sd[[0, -1]], sdd[[0, -1]] = s_end, 0.0, 0.0  # (exactly at rest at the ends)
        return cls(s=np.clip(s, 0.0, s_end), sd=np.clip(sd, 0.0, None), sdd=sdd, t=t)

    def at_time(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        s, sd, sdd = self._eval(t, (0, 1, 2))
        return np.clip(s, self.s[0], self.s[-1]), sd, sdd

    def jerk_at(self, t: np.ndarray) -> np.ndarray:
        """s⃛ at times t."""
        return self._eval(np.clip(np.asarray(t, dtype=float), 0.0, self.duration), (3,))[0]


def jerk_for_phases(jerk: float, accel: float, speed: float, distance: float, phase_s: float) -> float:
    """The jerk bound (≤ `jerk`) under which the jerk phases of a rest-to-rest profile over
    `distance` with bounds `speed`, `accel` last at least `phase_s` (0, or no distance: `jerk`):
    each lasts a/j where the acceleration bound is reached, √(v/j) where the speed bound is
    reached first, (d / 2j)^(1/3) where neither is."""
    if phase_s <= 0.0 or distance <= 0.0:
        return jerk
    return min(jerk, accel / phase_s, speed / phase_s**2, distance / (2 * phase_s**3))
