"""Rotations and poses: pure batch conversions (leading axes broadcast).

Conventions (../shared/design/PLANNER_NOTES.md §1): Z-Y-X Euler angles, R = Rz(alpha) · Ry(beta) · Rx(gamma);
a *pose vector* is ``[x, y, z, alpha, beta, gamma]`` with metres and **radians** inside the
library (degrees only at the file/CLI boundary, in fields that say so); a *transform* is a
homogeneous (..., 4, 4) matrix ``T = [[R, p], [0, 1]]`` of {P} in {B}.
Quaternions are ``[x, y, z, w]`` (scipy's order).
"""

from __future__ import annotations

import numpy as np


def rotations_from_euler_zyx(angles: np.ndarray) -> np.ndarray:
    """(..., 3) [alpha, beta, gamma] rad → (..., 3, 3) R = Rz(alpha) Ry(beta) Rx(gamma)."""
    a = np.asarray(angles, dtype=float)
    ca, cb, cg = np.cos(a[..., 0]), np.cos(a[..., 1]), np.cos(a[..., 2])
    sa, sb, sg = np.sin(a[..., 0]), np.sin(a[..., 1]), np.sin(a[..., 2])
    R = np.empty(a.shape[:-1] + (3, 3))
    R[..., 0, 0] = ca * cb
    R[..., 0, 1] = ca * sb * sg - sa * cg
    R[..., 0, 2] = ca * sb * cg + sa * sg
    R[..., 1, 0] = sa * cb
    R[..., 1, 1] = sa * sb * sg + ca * cg
    R[..., 1, 2] = sa * sb * cg - ca * sg
    R[..., 2, 0] = -sb
    R[..., 2, 1] = cb * sg
    R[..., 2, 2] = cb * cg
    return R


def euler_zyx_from_rotations(R: np.ndarray) -> np.ndarray:
    """(..., 3, 3) → (..., 3) [alpha, beta, gamma] rad, beta in [-pi/2, pi/2]."""
    R = np.asarray(R, dtype=float)
    beta = np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0))
    alpha = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    gamma = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    return np.stack([alpha, beta, gamma], axis=-1)


def transforms_from_rotations(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations and (..., 3) positions [m] → (..., 4, 4) homogeneous transforms."""
    R = np.asarray(R, dtype=float)
    T = np.zeros(R.shape[:-2] + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


def transforms_from_poses(poses: np.ndarray) -> np.ndarray:
    """(..., 6) pose vectors [m, rad] → (..., 4, 4) homogeneous transforms."""
    q = np.asarray(poses, dtype=float)
    return transforms_from_rotations(rotations_from_euler_zyx(q[..., 3:6]), q[..., :3])


def poses_from_transforms(T: np.ndarray) -> np.ndarray:
    """(..., 4, 4) → (..., 6) pose vectors [m, rad]."""
    T = np.asarray(T, dtype=float)
    return np.concatenate([T[..., :3, 3], euler_zyx_from_rotations(T[..., :3, :3])], axis=-1)


def poses_from_poses_deg(poses_deg: np.ndarray) -> np.ndarray:
    """(..., 6) [m, deg] → (..., 6) [m, rad]."""
    q = np.array(poses_deg, dtype=float)
    q[..., 3:6] = np.deg2rad(q[..., 3:6])
    return q


def poses_deg_from_poses(poses: np.ndarray) -> np.ndarray:
    """(..., 6) [m, rad] → (..., 6) [m, deg]."""
    q = np.array(poses, dtype=float)
    q[..., 3:6] = np.rad2deg(q[..., 3:6])
    return q


def quaternions_from_rotations(R: np.ndarray) -> np.ndarray:
    """(..., 3, 3) → (..., 4) unit quaternions [x, y, z, w] with w ≥ 0."""
    from scipy.spatial.transform import Rotation

    R = np.asarray(R, dtype=float)
    q = Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat().reshape(R.shape[:-2] + (4,))
    return np.where(q[..., 3:4] < 0, -q, q)


def rotations_from_quaternions(q: np.ndarray) -> np.ndarray:
    """(..., 4) quaternions [x, y, z, w] (normalised here) → (..., 3, 3)."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - z * w)
    R[..., 0, 2] = 2 * (x * z + y * w)
    R[..., 1, 0] = 2 * (x * y + z * w)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - x * w)
    R[..., 2, 0] = 2 * (x * z - y * w)
    R[..., 2, 1] = 2 * (y * z + x * w)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def hemisphere_aligned(q: np.ndarray) -> np.ndarray:
    """(K, 4) quaternions, each flipped into the hemisphere of the one before it (q and −q are
    one rotation): a sequence without sign jumps, for splines and for consumers of a track."""
    q = np.asarray(q, dtype=float)
    flip = np.concatenate([[False], np.sum(q[1:] * q[:-1], axis=-1) < 0])
    return q * np.where(np.logical_xor.accumulate(flip), -1.0, 1.0)[:, None]
