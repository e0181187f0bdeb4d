"""Inverse and forward pose kinematics (paper §3), batched over leading axes.

Shapes: transforms T (..., 4, 4); cable lengths L (..., n) [m]; platform points (..., n, 3) in
{B} [m] (one per cable, so shared attachments repeat). Pose vectors (..., 6) are [m, rad].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from ..base.arrays import cross, dot
from ..base.errors import UnreachableError
from ..base.units import POINT_TOL_M, RANK_TOL
from ..model.rig import Rig
from .transforms import poses_from_transforms, rotations_from_euler_zyx, transforms_from_poses, transforms_from_rotations

#: Target accuracy of FK on exact lengths: refinement runs when the residual exceeds this [m].
FK_RESIDUAL_TOL_M = 1e-9
#: Lengths whose best-fit pose misses them by more than this are "unreachable" [m]. Lengths
#: measured or printed to 0.1 mm (the paper's §5.2) fit to ~3e-5 m.
FK_UNREACHABLE_TOL_M = 1e-3
#: Levenberg–Marquardt: the first damping, and the residual [m] at which every pose is done.
LM_DAMPING = 1e-3
LM_DONE_M = 1e-13


def rotated_attachments(rig: Rig, R: np.ndarray) -> np.ndarray:
    """R a_i: (..., 3, 3) → (..., 3, n), as one matrix product over the whole batch (numpy's
    stacked 3×3 products cost twice as much; the same values)."""
    R = np.ascontiguousarray(R, dtype=float)
    A = rig.attachments.T
    return (R.reshape(-1, 3) @ A).reshape(R.shape[:-1] + A.shape[-1:])


def cable_vectors_from_rotations(rig: Rig, R: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotations (..., 3, 3) and positions (..., 3) of P → (d (..., 3, n) the cables from their
    attachments to their anchors, r (..., 3, n) = R a_i), vectors along axis -2 [m]."""
    r = rotated_attachments(rig, R)
    return rig.anchors.T - (r + np.asarray(p, dtype=float)[..., :, None]), r


def lengths_from_cable_vectors(d: np.ndarray) -> np.ndarray:
    """(..., 3, n) cable vectors → (..., n) lengths [m]."""
    return np.sqrt(np.einsum("...in,...in->...n", d, d))


def platform_points_from_transforms(rig: Rig, T: np.ndarray) -> np.ndarray:
    """Eq. (1): (..., 4, 4) → (..., n, 3) attachment points in {B} [m]."""
    T = np.asarray(T, dtype=float)
    return np.swapaxes(rotated_attachments(rig, T[..., :3, :3]) + T[..., :3, 3:4], -1, -2)


def lengths_from_transforms(rig: Rig, T: np.ndarray) -> np.ndarray:
    """Eq. (2): (..., 4, 4) → (..., n) cable lengths [m]."""
    T = np.asarray(T, dtype=float)
    return lengths_from_cable_vectors(cable_vectors_from_rotations(rig, T[..., :3, :3], T[..., :3, 3])[0])


def lengths_from_poses(rig: Rig, poses: np.ndarray) -> np.ndarray:
    """(..., 6) pose vectors [m, rad] → (..., n) cable lengths [m]."""
    q = np.asarray(poses, dtype=float)
    return lengths_from_cable_vectors(cable_vectors_from_rotations(rig, rotations_from_euler_zyx(q[..., 3:]), q[..., :3])[0])


def unit_vectors_from_transforms(rig: Rig, T: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(..., 4, 4) → (û (..., 3, n) from attachment to anchor, L (..., n), r (..., 3, n) = R a_i).

    Column-major (vectors along axis -2) so that the structure matrix is a concatenation.
    """
    T = np.asarray(T, dtype=float)
    d, r = cable_vectors_from_rotations(rig, T[..., :3, :3], T[..., :3, 3])
    L = lengths_from_cable_vectors(d)
    return d / L[..., None, :], L, r


def structure_matrices_from_transforms(rig: Rig, T: np.ndarray) -> np.ndarray:
    """Eq. (10): (..., 4, 4) → (..., 6, n); column i = [û_i ; (R p_i) × û_i]."""
    u, _, r = unit_vectors_from_transforms(rig, T)
    return structure_matrices_from_unit_vectors(u, r)


def structure_matrices_from_unit_vectors(u: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Eq. (10) from its ingredients: û (..., 3, n) and r = R a_i (..., 3, n) → (..., 6, n)."""
    return np.concatenate([u, cross(r, u, axis=-2)], axis=-2)


@dataclass(frozen=True)
class Topology:
    """Paper topology: three cables share the lower point; three pairs share the upper points.

    lower: indices of the three cables at the lower point; upper: three (cable, cable) pairs;
    lower_point, upper_points: attachments in {P}.
    """

    lower: tuple[int, int, int]
    upper: tuple[tuple[int, int], tuple[int, int], tuple[int, int]]
    lower_point: np.ndarray
    upper_points: np.ndarray


@cache
def paper_topology(rig: Rig) -> Topology | None:
    """The closed-form FK topology of `rig`, or None when the rig is not of the paper's kind."""
    return _detect_topology(rig)


def _detect_topology(rig: Rig) -> Topology | None:
    if rig.n_cables != 9:
        return None
    a = rig.attachments
    groups: list[list[int]] = []
    for i in range(9):
        for g in groups:
            if np.linalg.norm(a[g[0]] - a[i]) < POINT_TOL_M:
                g.append(i)
                break
        else:
            groups.append([i])
    sizes = sorted(len(g) for g in groups)
    if sizes != [2, 2, 2, 3]:
        return None
    lower = next(g for g in groups if len(g) == 3)
    upper = [g for g in groups if len(g) == 2]
    anchors_distinct = all(
        np.linalg.norm(rig.anchors[g[i]] - rig.anchors[g[j]]) > POINT_TOL_M
        for g in groups
        for i in range(len(g))
        for j in range(i + 1, len(g))
    )
    if not anchors_distinct:
        return None
    ups = np.array([a[g[0]] for g in upper])
    if np.linalg.matrix_rank(ups - ups.mean(axis=0), tol=RANK_TOL) < 2:
        return None
    return Topology(
        lower=tuple(lower),  # type: ignore[arg-type]
        upper=tuple(tuple(g) for g in upper),  # type: ignore[arg-type]
        lower_point=a[lower[0]].copy(),
        upper_points=ups,
    )


def sphere_intersections(c1, c2, c3, r1, r2, r3) -> np.ndarray:
    """Both intersections of three spheres, batched, components first: centres (3, ...),
    radii (...) (broadcast together; constant centres cost nothing per item).

    Returns (3, ..., 2): the two points, either side of the centres' plane (the same point
    twice where the spheres only touch or miss each other).
    """
    d12 = c2 - c1
    d = np.sqrt(dot(d12, d12, 0))
    ex = d12 / d
    d13 = c3 - c1
    i = dot(ex, d13, 0)
    ey = d13 - i * ex
    j = np.sqrt(dot(ey, ey, 0))
    ey = ey / j
    ez = cross(ex, ey, axis=0)
    x = (r1**2 - r2**2 + d**2) / (2 * d)
    y = (r1**2 - r3**2 + i**2 + j**2) / (2 * j) - i * x / j
    z2 = r1**2 - x**2 - y**2
    z = np.sqrt(np.clip(z2, 0.0, None))
    base = c1 + x * ex + y * ey
    return np.stack([base + z * ez, base - z * ez], axis=-1)


def _frames(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Orthonormal frame (..., 3, 3) of a triangle given components first (3, ...), eq. (3)
    generalised: x̂ along a − b, ẑ normal to the triangle, ŷ = ẑ × x̂ (columns)."""
    x = a - b
    x = x / np.sqrt(dot(x, x, 0))
    z = cross(x, c - b, axis=0)
    z = z / np.sqrt(dot(z, z, 0))
    y = cross(z, x, axis=0)
    return np.moveaxis(np.stack([x, y, z], axis=1), (0, 1), (-2, -1))


def transforms_from_lengths_closed_form(rig: Rig, L: np.ndarray) -> np.ndarray:
    """Paper eqs. (3)–(5): four three-sphere intersections with branch selection.

    (..., 9) lengths → (..., 4, 4). Of the 16 combinations, keeps the one whose upper triangle
    best preserves the platform's side lengths (which the sphere steps do not use) and its
    handedness, then builds R from the upper triangle (eq. 3) and p from the loop closure at
    P4 (eq. 4), T (eq. 5). Check the residual. Points are components first (3, ...) inside.
    """
    topo = paper_topology(rig)
    if topo is None:
        raise ValueError(f"rig {rig.name!r} is not of the paper's topology; use transforms_from_lengths")
    L = np.moveaxis(np.asarray(L, dtype=float), -1, 0)  # (n, ...)
    batch = L.shape[1:]
    B = rig.anchors.T.reshape((3, rig.n_cables) + (1,) * len(batch))  # (3, n, 1…)
    lo = topo.lower
    # P4 (3, ..., 2[i4]); the upper points U_k (3, ..., 2[i4], 2[i_k])
    p4 = sphere_intersections(B[:, lo[0]], B[:, lo[1]], B[:, lo[2]], *(L[c] for c in lo))
    lp = np.linalg.norm(topo.upper_points - topo.lower_point, axis=-1)  # (3,)
    U = [sphere_intersections(p4, B[:, ca][..., None], B[:, cb][..., None], lp[k], L[ca][..., None], L[cb][..., None])
         for k, (ca, cb) in enumerate(topo.upper)]
    up = topo.upper_points
    # side errors of the three sides, each over its two points' branches: (..., i4, ia, ib)
    def side_err(a, b, ref):
        diff = a[..., :, None] - b[..., None, :]
        return (np.sqrt(dot(diff, diff, 0)) - ref) ** 2

    e12 = side_err(U[0], U[1], np.linalg.norm(up[0] - up[1]))  # (..., i4, i1, i2)
    e23 = side_err(U[1], U[2], np.linalg.norm(up[1] - up[2]))  # (..., i4, i2, i3)
    e31 = side_err(U[2], U[0], np.linalg.norm(up[2] - up[0]))  # (..., i4, i3, i1)
    err = e12[..., :, :, :, None] + e23[..., :, None, :, :] + np.swapaxes(e31, -1, -2)[..., :, :, None, :]  # (..., i4, i1, i2, i3)
    # also keep the handedness of the triangle (mirror images preserve side lengths):
    # sign of (U2 − U1) × (U3 − U1) · (P4 − U1) = −det[U1 − P4, U2 − P4, U3 − P4]
    n_ref = cross(up[1] - up[0], up[2] - up[0])
    h_ref = np.dot(n_ref, topo.lower_point - up[0])
    a, b, c = (u - p4[..., None] for u in U)  # (3, ..., i4, ik)
    bxc = cross(b[..., :, None], c[..., None, :], axis=0)  # (3, ..., i4, i2, i3)
    h = -dot(a[..., :, None, None], bxc[..., None, :, :], 0)  # (..., i4, i1, i2, i3)
    err = err + np.where(np.sign(h) == np.sign(h_ref), 0.0, 1e6)
    best = np.argmin(err.reshape(batch + (16,)), axis=-1)
    i4, i1, i2, i3 = np.unravel_index(best, (2, 2, 2, 2))
    ix = np.indices(batch)
    P4 = p4[(slice(None), *ix, i4)]
    P1, P2, P3 = (u[(slice(None), *ix, i4, ik)] for u, ik in zip(U, (i1, i2, i3)))
    F_body = _frames(*(up[k][:, None] for k in range(3)))[0]
    R = _frames(P1, P2, P3) @ F_body.T
    return transforms_from_rotations(R, np.moveaxis(P4, 0, -1) - R @ topo.lower_point)


def transforms_from_lengths_numerical(
    rig: Rig, L: np.ndarray, T0: np.ndarray | None = None, *, iterations: int = 60
) -> np.ndarray:
    """Levenberg–Marquardt on the IK residual, any rig: (..., n) → (..., 4, 4).

    The Jacobian of the lengths with respect to [δp, δθ] (base-frame increments) is −Sᵀ.
    Starts from `T0` (default: the rig's home pose).
    """
    L = np.asarray(L, dtype=float)
    batch = L.shape[:-1]
    if T0 is None:
        T0 = transforms_from_poses(rig.home_pose)
    T = np.array(np.broadcast_to(T0, batch + (4, 4)), dtype=float)
    lam = np.full(batch, LM_DAMPING)
    pass  # (import now local)

    def cost(T):
        r = lengths_from_transforms(rig, T) - L
        return r, np.sum(r * r, axis=-1)

    r, c = cost(T)
    for _ in range(iterations):
        J = -np.swapaxes(structure_matrices_from_transforms(rig, T), -1, -2)  # (..., n, 6)
        JtJ = np.einsum("...ni,...nj->...ij", J, J)
        g = np.einsum("...ni,...n->...i", J, r)
        A = JtJ + lam[..., None, None] * (np.eye(6) + np.eye(6) * np.diagonal(JtJ, axis1=-2, axis2=-1)[..., None, :])
        delta = -np.linalg.solve(A, g[..., None])[..., 0]
        Tn = _apply_increment(T, delta)
        rn, cn = cost(Tn)
        better = cn < c
        T = np.where(better[..., None, None], Tn, T)
        r = np.where(better[..., None], rn, r)
        c = np.where(better, cn, c)
        lam = np.where(better, lam * 0.3, lam * 10.0)
        if np.all(np.sqrt(c) < LM_DONE_M):
            break
    return T


def _apply_increment(T: np.ndarray, delta: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    dR = Rotation.from_rotvec(delta[..., 3:].reshape(-1, 3)).as_matrix().reshape(delta.shape[:-1] + (3, 3))
    out = T.copy()
    out[..., :3, :3] = dR @ T[..., :3, :3]
    out[..., :3, 3] = T[..., :3, 3] + delta[..., :3]
    return out


def transforms_from_lengths(rig: Rig, L: np.ndarray, *, refine: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics, any rig: (..., n) lengths → (T (..., 4, 4), residual (...) [m]).

    Paper topology: closed form, then (where the residual exceeds `FK_RESIDUAL_TOL_M`, e.g.
    for lengths that match no pose exactly) Levenberg–Marquardt from it. Other rigs: LM from
    the home pose. The residual is max_i |L_i(T) − L_i|.
    """
    L = np.asarray(L, dtype=float)
    if L.shape[-1] != rig.n_cables:
        raise ValueError(f"expected {rig.n_cables} lengths, got {L.shape[-1]}")
    if paper_topology(rig) is not None:
        with np.errstate(invalid="ignore", divide="ignore"):
            T = transforms_from_lengths_closed_form(rig, L)
        bad = ~np.all(np.isfinite(T), axis=(-2, -1))
        if np.any(bad):
            T[bad] = transforms_from_poses(rig.home_pose)
    else:
        T = transforms_from_lengths_numerical(rig, L)
    res = np.max(np.abs(lengths_from_transforms(rig, T) - L), axis=-1)
    if refine and np.any(res > FK_RESIDUAL_TOL_M):
        idx = res > FK_RESIDUAL_TOL_M
        T[idx] = transforms_from_lengths_numerical(rig, L[idx], T[idx], iterations=30)
        res = np.max(np.abs(lengths_from_transforms(rig, T) - L), axis=-1)
    return T, res


def pose_from_lengths(rig: Rig, L: np.ndarray, *, tol_m: float = FK_UNREACHABLE_TOL_M) -> tuple[np.ndarray, np.ndarray, float]:
    """One set of lengths → (pose [m, rad] (6,), T (4, 4), residual [m]).

    Nine lengths over-determine six pose coordinates: the pose is the least-squares fit and the
    residual says how well it fits. Raises `UnreachableError` when it exceeds `tol_m`.
    """
    T, res = transforms_from_lengths(rig, np.asarray(L, dtype=float)[None])
    if not res[0] <= tol_m:
        raise UnreachableError("no platform pose has these cable lengths", residual_m=float(res[0]))
    return poses_from_transforms(T[0]), T[0], float(res[0])


__all__ = [
    "FK_RESIDUAL_TOL_M",
    "FK_UNREACHABLE_TOL_M",
    "lengths_from_poses",
    "lengths_from_transforms",
    "platform_points_from_transforms",
    "pose_from_lengths",
    "rotations_from_euler_zyx",
    "transforms_from_lengths",
    "transforms_from_lengths_closed_form",
    "transforms_from_lengths_numerical",
    "unit_vectors_from_transforms",
]
