"""The canonical third-order form between the physics and the jerk-limited solver (no cables
here), and the one failure of the timing stages."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


class TimingFailed(Exception):
    """No timing was found (TOPP-RA found no parameterisation, or no jerk-limited LP solved)."""


@dataclass(frozen=True, eq=False)
class ThirdOrderProblem:
    """A rest-to-rest time-scaling problem of third order in canonical form (no cables here).

    Variables at the N+1 grid nodes s_i: x_i = ṡ², u_i = s̈. The path acceleration is linear in
    s between nodes, so x_{i+1} − x_i = Δs_i (u_i + u_{i+1}) (d(ṡ²)/ds = 2 s̈). Limits:

        speed type      0 ≤ x_i ≤ x_max_i                                   (N+1,)
        node rows       Hu_ik u_i + Hx_ik x_i ≤ h_ik                        (N+1, K)
        midpoint rows   |m_u u + m_x x| ≤ m_max                             (N, J), per interval
        rate rows       |ṡ (r_us u_s + r_u u + r_x x + r_c)| ≤ r_max        (N, J), per interval

    A rate row bounds the time derivative of a node quantity q = a u + b x + c:
    dq/dt = ṡ (a u_s + (a' + 2b) u + b' x + c') with u_s = du/ds; it is imposed at each interval's
    midpoint with u_s = Δu/Δs and u, x the interval means (so are the midpoint rows). For cable
    acceleration m_u = L', m_x = L''; for cable jerk a = L', b = L''.
    Both ends are at rest with zero path acceleration (x = u = 0), so segments join with
    continuous acceleration.
    """

    s: np.ndarray
    x_max: np.ndarray
    Hu: np.ndarray
    Hx: np.ndarray
    h: np.ndarray
    r_us: np.ndarray
    r_u: np.ndarray
    r_x: np.ndarray
    r_c: np.ndarray
    r_max: float | np.ndarray  # scalar or one bound per interval (N,)
    m_u: np.ndarray
    m_x: np.ndarray
    m_max: float | np.ndarray  # scalar or one bound per interval (N,)
