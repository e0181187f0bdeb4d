"""The verifier's own rigid-body code: the rig as arrays from its document, rotations, cable
geometry, the structure matrix, Newton–Euler, forward kinematics and a static tension
distribution.

Deliberate duplicates of the planner's physics (`planner.physics`), written so that
verification depends on the model layer, numpy and scipy only and never trusts the code it
checks (`lint-imports` holds it to that). The closed-form forward kinematics is the paper's
method, as in `planner.physics.kinematics`; tests compare every function here with the
planner's.

Shapes: rotations R (K, 3, 3), positions p (K, 3) of P in {B}; lengths (K, n) [m];
structure matrices (K, 6, n); wrenches (K, 6) [N, N·m at P, in {B}].
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations, product

import numpy as np

from ..base.arrays import accelerations_of_points, cross, dot, norms
from ..base.units import POINT_TOL_M, RANK_TOL, SINGULAR_DET
from ..model.rig import RigFile
from ..model.safety import SafetyFile


@dataclass(frozen=True, eq=False)
class RigArrays:
    """What the verifier reads of a rig document: anchors (n, 3) in {B}, attachments (n, 3) in
    {P} [m], mass [kg], CG (3,) in {P} [m], inertia (3, 3) about the CG in {P} axes [kg m²],
    gravity [m/s²], offload force [N], home pose (6,) [m, rad] and the safety section."""

    anchors: np.ndarray
    attach: np.ndarray
    mass: float
    cg: np.ndarray
    inertia: np.ndarray
    gravity: float
    offload: float
    home_pose: np.ndarray
    safety: SafetyFile

    @classmethod
    def from_document(cls, doc: dict) -> RigArrays:
        """From a rig document (the keys of a rig file), validated by the file model only."""
        rf = RigFile.model_validate(doc)
        home = np.array(rf.home_pose, dtype=float)
        home[3:] = np.deg2rad(home[3:])
        return cls(anchors=np.array([c.anchor_m for c in rf.cables], dtype=float),
                   attach=np.array([c.attachment_m for c in rf.cables], dtype=float),
                   mass=float(rf.mass_kg), cg=np.array(rf.cg_m, dtype=float), inertia=np.array(rf.inertia_kg_m2, dtype=float),
                   gravity=float(rf.gravity_m_s2), offload=float(rf.offload_force_N),
                   home_pose=home, safety=rf.safety)

    @property
    def n(self) -> int:
        return self.anchors.shape[0]


# ------------------------------------------------------------------------------ rotations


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


def _rotations_from_euler_zyx(a: np.ndarray) -> np.ndarray:
    ca, cb, cg = np.cos(a[..., 0]), np.cos(a[..., 1]), np.cos(a[..., 2])
    sa, sb, sg = np.sin(a[..., 0]), np.sin(a[..., 1]), np.sin(a[..., 2])
    return np.stack([np.stack([ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg], -1),
                     np.stack([sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg], -1),
                     np.stack([-sb, cb * sg, cb * cg], -1)], -2)


def _transforms(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.zeros(R.shape[:-2] + (4, 4))
    T[..., :3, :3] = R
    T[..., :3, 3] = p
    T[..., 3, 3] = 1.0
    return T


# ---------------------------------------------------------------------- cables and statics


def cable_vectors(rig: RigArrays, R: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(d (..., 3, n) from each attachment to its anchor, r = R a_i (..., 3, n)) in {B}."""
    R = np.ascontiguousarray(R, dtype=float)
    r = (R.reshape(-1, 3) @ rig.attach.T).reshape(R.shape[:-1] + (rig.n,))
    return rig.anchors.T - (r + np.asarray(p, dtype=float)[..., None]), r


def lengths(rig: RigArrays, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(..., n) cable lengths [m]."""
    d, _ = cable_vectors(rig, R, p)
    return np.sqrt(np.einsum("...in,...in->...n", d, d))


def structure_matrices(rig: RigArrays, R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(..., 6, n): column i = [û_i ; (R a_i) × û_i] (the paper's eq. 10)."""
    d, r = cable_vectors(rig, R, p)
    u = d / np.sqrt(np.einsum("...in,...in->...n", d, d))[..., None, :]
    return np.concatenate([u, cross(r, u, axis=-2)], axis=-2)


def required_wrenches(rig: RigArrays, R: np.ndarray, omega=0.0, acc=0.0, alpha=0.0, *, gravity: bool = True) -> np.ndarray:
    """(..., 6) wrench the cables must supply at P (Newton–Euler, CG offset r = R c):
    f = m (a_cg − g) − F_offload ẑ, n = r × f + I_B α + ω × (I_B ω), I_B = R I Rᵀ; without
    `gravity` neither g nor the offload (the inertial part alone)."""
    R = np.asarray(R, dtype=float)
    shape = R.shape[:-2] + (3,)
    omega, acc, alpha = (np.broadcast_to(np.asarray(x, dtype=float), shape) for x in (omega, acc, alpha))
    rc = R @ rig.cg
    f = rig.mass * accelerations_of_points(acc, alpha, omega, rc)
    if gravity:
        f = f + rig.mass * np.array([0.0, 0.0, rig.gravity]) - np.array([0.0, 0.0, rig.offload])
    IB = R @ rig.inertia @ np.swapaxes(R, -1, -2)
    n = cross(rc, f) + (IB @ alpha[..., None])[..., 0] + cross(omega, (IB @ omega[..., None])[..., 0])
    return np.concatenate([f, n], axis=-1)


def particular_tensions(S: np.ndarray, w: np.ndarray) -> np.ndarray:
    """The minimum-norm tensions S⁺ w = Sᵀ (S Sᵀ)⁻¹ w (..., n) (may be negative)."""
    y = np.linalg.solve(S @ np.swapaxes(S, -1, -2), w[..., None])
    return (np.swapaxes(S, -1, -2) @ y)[..., 0]


#: Relative rounding allowance of the bound and KKT tests in `bounded_tensions` (the planner's
#: `physics.distribution.BOUNDED_REL_TOL`, the verifier's own).
KKT_REL_TOL = 1e-9


def bounded_tensions(S: np.ndarray, w: np.ndarray, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """The unique minimiser of ‖t − t_mid‖² s.t. S t = w and lo ≤ t ≤ hi, per row, and whether
    it exists: S (K, 6, n), w (K, 6) → (t (K, n), ok (K,)).

    Plainly: the closed form t₀ = t_mid + S⁺(w − S t_mid) where it is within the bounds, else
    every active set of one to n − 6 bounds, smallest first, is tried in the null space of S
    and the first KKT point (feasible, multipliers ≥ 0) of least norm is taken. Rows without
    one are infeasible and keep t₀."""
    S, w = np.asarray(S, dtype=float), np.asarray(w, dtype=float)
    n = S.shape[-1]
    mid = 0.5 * (lo + hi)
    t0 = mid + particular_tensions(S, w - mid * S.sum(axis=-1))
    tol = KKT_REL_TOL * max(1.0, abs(hi))
    ok = np.all((t0 >= lo - tol) & (t0 <= hi + tol), axis=-1)
    t = t0.copy()
    rest = np.flatnonzero(~ok)
    if rest.size:
        _, _, Vt = np.linalg.svd(S[rest])
        N = np.swapaxes(Vt[:, 6:, :], -1, -2)  # (r, n, k) null-space bases
        G = np.concatenate([-N, N], axis=1)  # g·z ≤ h: lo ≤ t0 + N z ≤ hi
        h = np.concatenate([t0[rest] - lo, hi - t0[rest]], axis=1)
        z, found = _least_active_set(G, h, n, tol)
        t[rest] = np.where(found[:, None], np.clip(t0[rest] + np.einsum("rnk,rk->rn", N, z), lo, hi), t0[rest])
        ok[rest] = found
    return t, ok


def _least_active_set(G: np.ndarray, h: np.ndarray, n: int, tol: float) -> tuple[np.ndarray, np.ndarray]:
    m, _, k = G.shape
    z_best, found = np.zeros((m, k)), np.zeros(m, dtype=bool)
    for size in range(1, k + 1):
        todo = np.flatnonzero(~found)
        if todo.size == 0:
            break
        cand = np.array([[c + n * side for c, side in zip(cables, sides)]
                         for cables in combinations(range(n), size) for sides in product((0, 1), repeat=size)])
        GA = G[todo][:, cand, :]  # (r, C, size, k)
        hA = h[todo][:, cand]
        M = GA @ np.swapaxes(GA, -1, -2)
        good = np.abs(np.linalg.det(M)) > SINGULAR_DET
        M = np.where(good[..., None, None], M, np.eye(size))
        mu = -np.linalg.solve(M, hA[..., None])[..., 0]
        z = -np.einsum("rcsk,rcs->rck", GA, mu)
        viol = np.einsum("rjk,rck->rcj", G[todo], z) - h[todo][:, None, :]
        valid = good & np.all(mu >= -tol, axis=-1) & np.all(viol <= tol, axis=-1)
        hit = valid.any(axis=1)
        if hit.any():
            best = np.argmin(np.where(valid, np.sum(z * z, axis=-1), np.inf), axis=1)
            z_best[todo[hit]] = z[np.flatnonzero(hit), best[hit]]
            found[todo[hit]] = True
    return z_best, found


# ----------------------------------------------------------------------- forward kinematics


#: FK polishes (Levenberg–Marquardt) wherever the closed form misses the lengths by more [m].
FK_POLISH_TOL_M = 1e-9
#: Levenberg–Marquardt: the first damping, and the residual [m] at which every pose is done.
LM_DAMPING = 1e-3
LM_DONE_M = 1e-13


def transforms_from_lengths(rig: RigArrays, L: np.ndarray) -> np.ndarray:
    """Forward kinematics (K, n) → (K, 4, 4): the paper's closed form (four three-sphere
    intersections; of the 16 branches the one that keeps the platform triangle's side lengths
    and handedness) for rigs of its topology, then Levenberg–Marquardt on the length residual
    where it misses by more than FK_POLISH_TOL_M (from the home pose for other rigs)."""
    L = np.asarray(L, dtype=float)
    topo = _paper_topology(rig)
    if topo is not None:
        with np.errstate(invalid="ignore", divide="ignore"):
            T = _closed_form(rig, topo, L)
        bad = ~np.all(np.isfinite(T), axis=(-2, -1))
        T[bad] = _home(rig)
    else:
        T = _levenberg_marquardt(rig, L, np.broadcast_to(_home(rig), L.shape[:-1] + (4, 4)), 60)
    res = np.max(np.abs(lengths(rig, T[..., :3, :3], T[..., :3, 3]) - L), axis=-1)
    if np.any(res > FK_POLISH_TOL_M):
        idx = res > FK_POLISH_TOL_M
        T[idx] = _levenberg_marquardt(rig, L[idx], T[idx], 30)
    return T


def _home(rig: RigArrays) -> np.ndarray:
    return _transforms(_rotations_from_euler_zyx(rig.home_pose[3:]), rig.home_pose[:3])


def _paper_topology(rig: RigArrays):
    """(lower cables (3,), upper cable pairs (3, 2), lower point, upper points (3, 3)) when the
    rig has the paper's topology (one point of three cables, three of two), else None."""
    if rig.n != 9:
        return None
    groups: list[list[int]] = []
    for i in range(9):
        for g in groups:
            if np.linalg.norm(rig.attach[g[0]] - rig.attach[i]) < POINT_TOL_M:
                g.append(i)
                break
        else:
            groups.append([i])
    if sorted(len(g) for g in groups) != [2, 2, 2, 3]:
        return None
    if any(np.linalg.norm(rig.anchors[g[i]] - rig.anchors[g[j]]) <= POINT_TOL_M for g in groups for i in range(len(g)) for j in range(i + 1, len(g))):
        return None
    lower = next(g for g in groups if len(g) == 3)
    upper = [g for g in groups if len(g) == 2]
    ups = np.array([rig.attach[g[0]] for g in upper])
    if np.linalg.matrix_rank(ups - ups.mean(axis=0), tol=RANK_TOL) < 2:
        return None
    return lower, upper, rig.attach[lower[0]].copy(), ups


def _spheres(c1, c2, c3, r1, r2, r3) -> np.ndarray:
    """Both intersections (3, ..., 2) of three spheres, centres components first (3, ...)."""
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
    z = np.sqrt(np.clip(r1**2 - x**2 - y**2, 0.0, None))
    base = c1 + x * ex + y * ey
    return np.stack([base + z * ez, base - z * ez], axis=-1)


def _frames(a, b, c) -> np.ndarray:
    x = a - b
    x = x / np.sqrt(dot(x, x, 0))
    z = cross(x, c - b, axis=0)
    z = z / np.sqrt(dot(z, z, 0))
    y = cross(z, x, axis=0)
    return np.moveaxis(np.stack([x, y, z], axis=1), (0, 1), (-2, -1))


def _closed_form(rig: RigArrays, topo, L: np.ndarray) -> np.ndarray:
    lower, upper, lower_point, up = topo
    L = np.moveaxis(L, -1, 0)
    batch = L.shape[1:]
    B = rig.anchors.T.reshape((3, rig.n) + (1,) * len(batch))
    p4 = _spheres(B[:, lower[0]], B[:, lower[1]], B[:, lower[2]], *(L[c] for c in lower))
    lp = np.linalg.norm(up - lower_point, axis=-1)
    U = [_spheres(p4, B[:, ca][..., None], B[:, cb][..., None], lp[k], L[ca][..., None], L[cb][..., None]) for k, (ca, cb) in enumerate(upper)]

    def side_err(a, b, ref):
        diff = a[..., :, None] - b[..., None, :]
        return (np.sqrt(dot(diff, diff, 0)) - ref) ** 2

    e12 = side_err(U[0], U[1], np.linalg.norm(up[0] - up[1]))
    e23 = side_err(U[1], U[2], np.linalg.norm(up[1] - up[2]))
    e31 = side_err(U[2], U[0], np.linalg.norm(up[2] - up[0]))
    err = e12[..., :, :, :, None] + e23[..., :, None, :, :] + np.swapaxes(e31, -1, -2)[..., :, :, None, :]
    h_ref = np.dot(cross(up[1] - up[0], up[2] - up[0]), lower_point - up[0])
    a, b, c = (u - p4[..., None] for u in U)
    h = -dot(a[..., :, None, None], cross(b[..., :, None], c[..., None, :], axis=0)[..., None, :, :], 0)
    err = err + np.where(np.sign(h) == np.sign(h_ref), 0.0, 1e6)  # mirror images keep the sides: keep the handedness too
    i4, i1, i2, i3 = np.unravel_index(np.argmin(err.reshape(batch + (16,)), axis=-1), (2, 2, 2, 2))
    ix = np.indices(batch)
    P4 = p4[(slice(None), *ix, i4)]
    P1, P2, P3 = (u[(slice(None), *ix, i4, ik)] for u, ik in zip(U, (i1, i2, i3)))
    R = _frames(P1, P2, P3) @ _frames(*(up[k][:, None] for k in range(3)))[0].T
    return _transforms(R, np.moveaxis(P4, 0, -1) - R @ lower_point)


def _levenberg_marquardt(rig: RigArrays, L: np.ndarray, T0: np.ndarray, iterations: int) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    T = np.array(T0, dtype=float)
    batch = L.shape[:-1]
    lam = np.full(batch, LM_DAMPING)

    def cost(T):
        r = lengths(rig, T[..., :3, :3], T[..., :3, 3]) - L
        return r, np.sum(r * r, axis=-1)

    r, c = cost(T)
    for _ in range(iterations):
        J = -np.swapaxes(structure_matrices(rig, T[..., :3, :3], T[..., :3, 3]), -1, -2)  # ∂L/∂[δp, δθ]
        JtJ = np.einsum("...ni,...nj->...ij", J, J)
        g = np.einsum("...ni,...n->...i", J, r)
        A = JtJ + lam[..., None, None] * (np.eye(6) + np.eye(6) * np.diagonal(JtJ, axis1=-2, axis2=-1)[..., None, :])
        delta = -np.linalg.solve(A, g[..., None])[..., 0]
        Tn = T.copy()
        Tn[..., :3, :3] = Rotation.from_rotvec(delta[..., 3:].reshape(-1, 3)).as_matrix().reshape(delta.shape[:-1] + (3, 3)) @ T[..., :3, :3]
        Tn[..., :3, 3] = T[..., :3, 3] + delta[..., :3]
        rn, cn = cost(Tn)
        better = cn < c
        T = np.where(better[..., None, None], Tn, T)
        r = np.where(better[..., None], rn, r)
        c = np.where(better, cn, c)
        lam = np.where(better, lam * 0.3, lam * 10.0)
        if np.all(np.sqrt(c) < LM_DONE_M):
            break
    return T


__all__ = ["RigArrays", "bounded_tensions", "cable_vectors", "lengths", "norms", "particular_tensions", "required_wrenches",
           "rotations_from_quaternions", "structure_matrices", "transforms_from_lengths"]
