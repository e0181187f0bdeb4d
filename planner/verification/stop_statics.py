"""The statics the safe-stop check needs per sample, in one pass over a range of samples with the
batch last (each entry of a vector or matrix one contiguous array over the samples): the
structure matrix S, the static wrench w_s and the velocity wrench W_v (the verifier's own
Newton–Euler, as `rigid_body.required_wrenches`), and from one Cholesky factorisation of S Sᵀ
the minimum-norm tensions S⁺w_s, S⁺W_v, S⁺(S t_n) and S⁺(S 1). The same quantities as
`rigid_body`'s structure_matrices, required_wrenches and particular_tensions (tested against
them), at a fraction of the cost: no batched 3 × 3 products, no per-matrix LAPACK calls.
"""

from __future__ import annotations

import numpy as np

from .linalg import _spd_solve_soa
from .rigid_body import RigArrays


def _cross(a, b):
    """Cross products of 3-vectors stored component first: (3, ...) × (3, ...)."""
    return np.stack([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _rotations(q: np.ndarray) -> np.ndarray:
    """(k, 4) quaternions [x, y, z, w] (normalised here) → R (3, 3, k), as
    `rigid_body.rotations_from_quaternions`."""
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    x, y, z, w = (np.ascontiguousarray(q[:, i]) for i in range(4))
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _apply(R: np.ndarray, x: np.ndarray) -> np.ndarray:
    """R x for R (3, 3, k) and x (3, k)."""
    return np.stack([R[i, 0] * x[0] + R[i, 1] * x[1] + R[i, 2] * x[2] for i in range(3)])


def _apply_t(R: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Rᵀ x for R (3, 3, k) and x (3, k)."""
    return np.stack([R[0, i] * x[0] + R[1, i] * x[1] + R[2, i] * x[2] for i in range(3)])


def stop_statics(rig: RigArrays, q: np.ndarray, p: np.ndarray, v: np.ndarray, omega: np.ndarray, tensions: np.ndarray) -> np.ndarray:
    """`distinct_stop_statics` of the samples, computed once for each run of samples that
    repeat the one before bit for bit (the holds of a track)."""
    xs = [np.ascontiguousarray(x, dtype=float) for x in (q, p, v, omega, tensions)]
    k = xs[0].shape[0]
    new = np.ones(k, dtype=bool)
    if k > 1:
        new[1:] = False
        for x in xs:
            bits = x.reshape(k, -1).view(np.uint64)
            new[1:] |= np.any(bits[1:] != bits[:-1], axis=1)
    first = np.flatnonzero(new)
    return distinct_stop_statics(rig, *(x[first] for x in xs))[np.cumsum(new) - 1]


def distinct_stop_statics(rig: RigArrays, q: np.ndarray, p: np.ndarray, v: np.ndarray, omega: np.ndarray, tensions: np.ndarray) -> np.ndarray:
    """For k samples (q (k, 4), p, v, ω (k, 3), the track's tensions t_n (k, n)): the tensions
    (k, n, 4) [S⁺w_s, S⁺W_v, S⁺(S t_n), S⁺(S 1)], with w_s = [m g − F_offload] ẑ and its moment
    about P, W_v the inertial wrench of the acceleration v and angular acceleration ω at rest
    (`required_wrenches(rig, R, acc=v, alpha=ω, gravity=False)`); NaN where S is rank deficient."""
    R = _rotations(np.asarray(q, dtype=float))
    k = R.shape[-1]
    r = np.einsum("ijk,cj->ick", R, rig.attach)  # (3, n, k) attachments in {B} from P
    d = rig.anchors.T[:, :, None] - (r + np.asarray(p, dtype=float).T[:, None, :])
    u = d / np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    s = np.concatenate([u, _cross(r, u)])  # (6, n, k): S with the batch last
    # Newton–Euler: the static wrench and the inertial wrench of (v, ω) from rest
    rc = _apply(R, np.broadcast_to(rig.cg[:, None], (3, k)))
    f_s = np.zeros((3, k))
    f_s[2] = rig.mass * rig.gravity - rig.offload
    vv, ww = np.asarray(v, dtype=float).T, np.asarray(omega, dtype=float).T
    f_v = rig.mass * (vv + _cross(ww, rc))
    n_v = _cross(rc, f_v) + _apply(R, rig.inertia @ _apply_t(R, ww))
    t = np.ascontiguousarray(np.asarray(tensions, dtype=float).T)  # (n, k)
    W = np.empty((6, 4, k))
    W[:3, 0], W[3:, 0] = f_s, _cross(rc, f_s)
    W[:3, 1], W[3:, 1] = f_v, n_v
    W[:, 2] = np.einsum("ick,ck->ik", s, t)
    W[:, 3] = s.sum(axis=1)
    g = np.empty((6, 6, k))
    for i in range(6):
        for j in range(i + 1):
            g[i, j] = np.einsum("ck,ck->k", s[i], s[j])
    y = _spd_solve_soa(g, W)  # (6, 4, k)
    return np.moveaxis(np.einsum("ick,imk->cmk", s, y), -1, 0)
