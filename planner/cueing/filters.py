"""Linear filters of the washout, as transfer functions simulated exactly on sampled inputs.

A filter is H(s) = N(s) / D(s), proper (deg N ≤ deg D), realised in controllable canonical
form and discretised exactly for an input linear between samples (first-order hold):

    x_{k+1} = Φ x_k + (Γ₁ − Γ₂) u_k + Γ₂ u_{k+1},   [Φ Γ₁ Γ₂] from expm([[A h, B h, 0], [0, 0, I], [0, 0, 0]]),

so the response at the samples is that of the continuous filter to the piecewise-linear input
(the tests hold it to `scipy.signal.lsim`, which interpolates the same way). Filters start at
rest (zero state). Batched over columns: u (N,) or (N, m), one filter per call.

The washout's transfer functions (README "Motion cueing"), all unit-free or in the units of
their input:

* `highpass_position` s / ((s² + 2ζω s + ω²)(s + ω_b)): platform position [m] from an
  acceleration [m/s²] (a third-order high-pass of the acceleration, integrated twice; it washes
  a sustained acceleration out to zero position);
* `highpass_angle` s / (s² + 2ζω s + ω²): platform angle [rad] from an angular velocity [rad/s];
* `lowpass2` ω² / (s² + 2ζω s + ω²): unit DC gain (the tilt channel and the input prefilter).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TransferFunction:
    """num, den: polynomial coefficients in s, highest power first (numpy.polyval order)."""

    num: tuple[float, ...]
    den: tuple[float, ...]

    def __post_init__(self):
        if len(self.num) > len(self.den) or self.den[0] == 0:
            raise ValueError("a transfer function must be proper with a nonzero leading denominator")

    def at(self, s: np.ndarray) -> np.ndarray:
        """H at complex frequencies s."""
        return np.polyval(self.num, s) / np.polyval(self.den, s)

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(A, B, C, D) in controllable canonical form."""
        den = np.asarray(self.den, dtype=float) / self.den[0]
        num = np.asarray(self.num, dtype=float) / self.den[0]
        n = den.size - 1
        num = np.concatenate([np.zeros(n + 1 - num.size), num])
        d = float(num[0])
        b = num[1:] - d * den[1:]  # strictly proper part, highest power first
        A = np.zeros((n, n))
        A[:-1, 1:] = np.eye(n - 1)
        A[-1, :] = -den[1:][::-1]
        B = np.zeros((n, 1))
        B[-1, 0] = 1.0
        C = b[::-1][None, :]
        return A, B, C, d

    def response(self, u: np.ndarray, dt: float) -> np.ndarray:
        """y at the samples of u (N,) or (N, m) [input units × H], sampled every dt [s], from rest."""
        from scipy.linalg import expm

        u = np.asarray(u, dtype=float)
        U = u.reshape(u.shape[0], -1)
        A, B, C, D = self.state_space()
        n = A.shape[0]
        M = np.zeros((n + 2, n + 2))
        M[:n, :n], M[:n, n : n + 1], M[n, n + 1] = A * dt, B * dt, 1.0
        E = expm(M)
        Phi, G1, G2 = E[:n, :n], E[:n, n : n + 1], E[:n, n + 1 : n + 2]
        x = np.zeros((n, U.shape[1]))
        Y = np.empty_like(U)
        Y[0] = (C @ x)[0] + D * U[0]
        Ga = G1 - G2
        for k in range(U.shape[0] - 1):
            x = Phi @ x + Ga * U[k] + G2 * U[k + 1]
            Y[k + 1] = (C @ x)[0] + D * U[k + 1]
        return Y.reshape(u.shape)


def highpass_position(omega: float, zeta: float, omega_b: float) -> TransferFunction:
    """s / ((s² + 2ζω s + ω²)(s + ω_b)): position [m] from acceleration [m/s²]."""
    den = np.polymul([1.0, 2 * zeta * omega, omega**2], [1.0, omega_b])
    return TransferFunction((1.0, 0.0), tuple(float(c) for c in den))


def highpass_angle(omega: float, zeta: float) -> TransferFunction:
    """s / (s² + 2ζω s + ω²): angle [rad] from angular velocity [rad/s]."""
    return TransferFunction((1.0, 0.0), (1.0, 2 * zeta * omega, omega**2))


def lowpass2(omega: float, zeta: float = 1.0) -> TransferFunction:
    """ω² / (s² + 2ζω s + ω²): unit DC gain."""
    return TransferFunction((omega**2,), (1.0, 2 * zeta * omega, omega**2))


def rate_limited(x: np.ndarray, dt: float, rate_max: float) -> np.ndarray:
    """x (N,) followed with |Δx| ≤ rate_max dt per sample, from x[0] [x units, x units/s]."""
    y = np.empty_like(np.asarray(x, dtype=float))
    y[0] = x[0]
    step = rate_max * dt
    for k in range(1, y.size):
        y[k] = y[k - 1] + min(step, max(-step, x[k] - y[k - 1]))
    return y
