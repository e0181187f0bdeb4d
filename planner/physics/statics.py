"""Statics and dynamics of the platform (paper §4, extended with rigid-body dynamics).

Shapes: structure matrices S (..., 6, n); wrenches w (..., 6) = [force N; moment about P N·m],
expressed in {B}; tensions t (..., n) [N].

Sign convention: S t is the wrench the cables exert on the platform at P. The wrench that the
cables must supply is `required_wrenches(...)`: for the paper's static case with zero external
wrench it is [0, 0, m g, 0, 0, 0] (eq. 9 with W_R = 0).
"""

from __future__ import annotations

import numpy as np

from ..base.arrays import accelerations_of_points, cross
from ..model.rig import Rig


def wrenches_from_tensions(S: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Forward statics: (..., 6, n), (..., n) → (..., 6) wrench of the cables on the platform."""
    return np.einsum("...ij,...j->...i", S, t)


def required_wrenches(
    rig: Rig,
    T: np.ndarray,
    omega: np.ndarray | float = 0.0,
    acc: np.ndarray | float = 0.0,
    alpha: np.ndarray | float = 0.0,
    external: np.ndarray | float = 0.0,
    *,
    gravity: bool = True,
) -> np.ndarray:
    """Wrench (..., 6) the cables must apply at P for the given motion (Newton–Euler).

    T (..., 4, 4); omega (..., 3) angular velocity [rad/s], acc (..., 3) linear acceleration of
    P [m/s²], alpha (..., 3) angular acceleration [rad/s²], all in {B}; external (..., 6)
    wrench applied *to* the platform by anything but cables, gravity and offload [N, N·m at P].
    With CG offset r = R c and I_B = R I_cg Rᵀ:
        f = m (a_cg − g) − F_offload ẑ − f_ext,   a_cg = a + α × r + ω × (ω × r)
        n = r × (m (a_cg − g) − F_offload ẑ) + I_B α + ω × (I_B ω) − n_ext
    `gravity=False` drops g and the offload (used for the u, x coefficients of a path).
    """
    T = np.asarray(T, dtype=float)
    R = T[..., :3, :3]
    shape = T.shape[:-2] + (3,)
    no_omega, no_alpha = (np.ndim(x) == 0 and x == 0.0 for x in (omega, alpha))  # terms that vanish
    omega = np.broadcast_to(np.asarray(omega, dtype=float), shape)
    acc = np.broadcast_to(np.asarray(acc, dtype=float), shape)
    alpha = np.broadcast_to(np.asarray(alpha, dtype=float), shape)
    r = R @ rig.cg
    a_cg = accelerations_of_points(acc, alpha, omega, r)
    f = rig.mass * a_cg
    if gravity:
        f = f - rig.mass * rig.gravity_vector - np.array([0.0, 0.0, rig.offload_force])

    def inertia_times(x):  # I_B x = R (I (Rᵀ x)), without forming I_B per sample
        return np.einsum("...ij,...j->...i", R, np.einsum("...ji,...j->...i", R, x) @ rig.inertia.T)

    n = cross(r, f)
    if not no_alpha:
        n = n + inertia_times(alpha)
    if not no_omega:
        n = n + cross(omega, inertia_times(omega))
    w = np.concatenate([f, n], axis=-1)
    return w - np.asarray(external, dtype=float)


def static_wrenches(rig: Rig, T: np.ndarray) -> np.ndarray:
    """The paper's case: hold the platform still with zero external wrench. (..., 6)."""
    return required_wrenches(rig, T)


def tensions_particular(S: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Eq. (11), first term: t = S⁺ w = Sᵀ (S Sᵀ)⁻¹ w (minimum norm; may be negative)."""
    y = np.linalg.solve(S @ np.swapaxes(S, -1, -2), w[..., None])
    return (np.swapaxes(S, -1, -2) @ y)[..., 0]


def tensions_nullspace(S: np.ndarray, w: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Eq. (11): t = S⁺ w + (I − S⁺ S) z, with z (..., n) arbitrary."""
    z = np.broadcast_to(np.asarray(z, dtype=float), w.shape[:-1] + (S.shape[-1],))
    return tensions_particular(S, w) + z - tensions_particular(S, wrenches_from_tensions(S, z))


def tensions_nnls(S: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """MATLAB `lsqnonneg`: min ‖S t − w‖ s.t. t ≥ 0, per pose (scipy nnls).

    Returns (t (..., n), residual ‖S t − w‖ (...)).
    """
    from scipy.optimize import nnls

    S = np.asarray(S, dtype=float)
    w = np.asarray(w, dtype=float)
    batch = w.shape[:-1]
    Sf, wf = S.reshape(-1, *S.shape[-2:]), w.reshape(-1, 6)
    t = np.empty((wf.shape[0], S.shape[-1]))
    res = np.empty(wf.shape[0])
    for k in range(wf.shape[0]):
        t[k], res[k] = nnls(Sf[k], wf[k], maxiter=200)
    return t.reshape(batch + (S.shape[-1],)), res.reshape(batch)


def tensions_lower_specified(
    S: np.ndarray, w: np.ndarray, t_specified: np.ndarray, specified: tuple[int, ...] = (6, 7, 8)
) -> np.ndarray:
    """Eq. (13): fix the tensions of cables `specified` (0-based), solve the other six exactly."""
    n = S.shape[-1]
    spec = list(specified)
    rest = [i for i in range(n) if i not in spec]
    if len(rest) != 6:
        raise ValueError(f"specify exactly {n - 6} cables so that six remain, got {len(spec)}")
    t_spec = np.broadcast_to(np.asarray(t_specified, dtype=float), w.shape[:-1] + (len(spec),))
    rhs = w - np.einsum("...ij,...j->...i", S[..., :, spec], t_spec)
    t_rest = np.linalg.solve(S[..., :, rest], rhs[..., None])[..., 0]
    t = np.empty(w.shape[:-1] + (n,))
    t[..., rest] = t_rest
    t[..., spec] = t_spec
    return t


def nullspace_bases_from_structure_matrices(S: np.ndarray) -> np.ndarray:
    """Orthonormal bases (..., n, n−6) of the null spaces of S (..., 6, n).

    Fast path: N = [−S₆⁻¹ S_r; I] (S₆ the first six columns) orthonormalised with a small
    Cholesky; rows where S₆ is ill-conditioned fall back to a complete QR of Sᵀ.
    """
    S = np.asarray(S, dtype=float)
    n = S.shape[-1]
    k = n - 6
    with np.errstate(all="ignore"):
        try:
            E = np.linalg.solve(S[..., :, :6], S[..., :, 6:])  # (..., 6, k)
        except np.linalg.LinAlgError:
            E = np.full(S.shape[:-2] + (6, k), np.nan)
        Nr = np.concatenate([-E, np.broadcast_to(np.eye(k), E.shape[:-2] + (k, k))], axis=-2)
        H = np.swapaxes(Nr, -1, -2) @ Nr
        ok = np.all(np.isfinite(H), axis=(-2, -1)) & (np.abs(E).max(axis=(-2, -1), initial=0.0) < 1e6)
        H = np.where(ok[..., None, None], H, np.eye(k))
        Lc = np.linalg.cholesky(H)
        # N = Nr L⁻ᵀ has orthonormal columns
        N = np.swapaxes(np.linalg.solve(Lc, np.swapaxes(np.where(ok[..., None, None], Nr, 0.0), -1, -2)), -1, -2)
    if not np.all(ok):
        bad = ~ok
        Q, _ = np.linalg.qr(np.swapaxes(S[bad], -1, -2), mode="complete")
        N[bad] = Q[..., :, 6:]
    return N


def pseudo_inverses(S: np.ndarray) -> np.ndarray:
    """(..., 6, n) → S⁺ = Sᵀ (S Sᵀ)⁻¹ (..., n, 6)."""
    St = np.swapaxes(S, -1, -2)
    return np.swapaxes(np.linalg.solve(S @ St, S), -1, -2)


def wrenches_of_samples(rig: Rig, track, idx=slice(None)) -> tuple[np.ndarray, np.ndarray]:
    """Structure matrices (K, 6, n) and required wrenches (K, 6) of a sampled track's states
    `idx` (poses, velocities and accelerations as sampled)."""
    from .kinematics import structure_matrices_from_transforms
    from .transforms import rotations_from_quaternions, transforms_from_rotations

    T = transforms_from_rotations(rotations_from_quaternions(track.q[idx]), track.p[idx])
    return structure_matrices_from_transforms(rig, T), required_wrenches(rig, T, omega=track.omega[idx], acc=track.a[idx], alpha=track.alpha[idx])
