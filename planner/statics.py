"""Statics and dynamics of the platform (paper §4, extended with rigid-body dynamics).

Shapes: structure matrices S (..., 6, n); wrenches w (..., 6) = [force N; moment about P N·m],
expressed in {B}; tensions t (..., n) [N].

Sign convention: S t is the wrench the cables exert on the platform at P. The wrench that the
cables must supply is `required_wrenches(...)`: for the paper's static case with zero external
wrench it is [0, 0, m g, 0, 0, 0] (eq. 9 with W_R = 0).
"""

from __future__ import annotations

import numpy as np

from .kinematics import unit_vectors_from_transforms
from .rig import Rig
from .transforms import accelerations_of_points, cross


def structure_matrices_from_transforms(rig: Rig, T: np.ndarray) -> np.ndarray:
    """Eq. (10): (..., 4, 4) → (..., 6, n); column i = [û_i ; (R p_i) × û_i]."""
    u, _, r = unit_vectors_from_transforms(rig, T)
    return structure_matrices_from_unit_vectors(u, r)


def structure_matrices_from_unit_vectors(u: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Eq. (10) from its ingredients: û (..., 3, n) and r = R a_i (..., 3, n) → (..., 6, n)."""
    return np.concatenate([u, cross(r, u, axis=-2)], axis=-2)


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


# --------------------------------------------------------------------------------------------
# Tension distribution (eqs. 11–13 and a bounded, continuous QP)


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


#: Bound and KKT tolerance of the bounded distribution, relative to t_max.
BOUNDED_REL_TOL = 1e-9


def tensions_bounded(
    S: np.ndarray,
    w: np.ndarray,
    t_min: float | np.ndarray,
    t_max: float | np.ndarray,
    t_ref: float | np.ndarray | None = None,
    *,
    chunk: int = 512,
) -> tuple[np.ndarray, np.ndarray]:
    """The unique minimiser of ‖t − t_ref‖² s.t. S t = w, t_min ≤ t ≤ t_max, batched.

    Strictly convex, hence continuous along a feasible trajectory (hardware needs that).
    Exact: stage 0 is Pott's closed form t_ref + S⁺(w − S t_ref); rows that violate a bound are
    solved in the (n−6)-dimensional null space of S by enumerating active sets of growing size
    and accepting the first one that satisfies the KKT conditions (feasible, multipliers ≥ 0).
    Returns (t (..., n), feasible (...)). Infeasible rows get the closed form (bounds broken).
    """
    S = np.asarray(S, dtype=float)
    w = np.asarray(w, dtype=float)
    n = S.shape[-1]
    batch = w.shape[:-1]
    lo = np.broadcast_to(np.asarray(t_min, dtype=float), (n,))
    hi = np.broadcast_to(np.asarray(t_max, dtype=float), (n,))
    ref = 0.5 * (lo + hi) if t_ref is None else np.broadcast_to(np.asarray(t_ref, dtype=float), (n,))
    Sf = np.broadcast_to(S, batch + S.shape[-2:]).reshape(-1, 6, n)
    wf = w.reshape(-1, 6)
    t0 = ref + tensions_particular(Sf, wf - Sf @ ref)
    tol = BOUNDED_REL_TOL * max(1.0, float(np.max(np.abs(hi))))
    ok0 = np.all((t0 >= lo - tol) & (t0 <= hi + tol), axis=-1)
    t = t0.copy()
    feasible = ok0.copy()
    rest = np.flatnonzero(~ok0)
    for start in range(0, rest.size, chunk):
        idx = rest[start : start + chunk]
        ti, fi = _bounded_nullspace(Sf[idx], t0[idx], lo, hi, tol)
        t[idx] = np.where(fi[:, None], ti, t0[idx])
        feasible[idx] = fi
    return t.reshape(batch + (n,)), feasible.reshape(batch)


def _active_set_candidates(n: int, k: int) -> list[np.ndarray]:
    """Per size s = 1..k: arrays (C, s) of constraint ids in 0..2n-1 (id = cable + n·[upper]),
    no cable twice."""
    from itertools import combinations, product

    out = []
    for s in range(1, k + 1):
        rows = []
        for cables in combinations(range(n), s):
            for sides in product((0, 1), repeat=s):
                rows.append([c + n * side for c, side in zip(cables, sides)])
        out.append(np.array(rows, dtype=int))
    return out


_CANDIDATES: dict[tuple[int, int], list[np.ndarray]] = {}


def _bounded_nullspace(S, t0, lo, hi, tol, *, iterations: int = 25):
    """Projection of the origin onto {z : lo − t0 ≤ N z ≤ hi − t0} for the rows of a chunk.

    A batched primal–dual active-set iteration (add the most violated bound, drop the most
    negative multiplier) finds the KKT point of almost every row in a few steps; rows that do
    not settle go to an exhaustive enumeration of active sets. Either way a row is accepted only
    at a verified KKT point, so the result is exact.
    """
    m, _, n = S.shape
    N = nullspace_bases_from_structure_matrices(S)  # (m, n, k)
    k = N.shape[-1]
    G = np.concatenate([-N, N], axis=1)  # (m, 2n, k): g·z ≤ h
    h = np.concatenate([t0 - lo, hi - t0], axis=1)  # (m, 2n)
    act = np.full((m, k), -1, dtype=int)
    cnt = np.zeros(m, dtype=int)
    act[:, 0] = np.argmin(h, axis=1)
    cnt[:] = 1
    z = np.zeros((m, k))
    done = np.zeros(m, dtype=bool)
    fail = np.zeros(m, dtype=bool)
    for _ in range(iterations):
        live = np.flatnonzero(~done & ~fail)
        if live.size == 0:
            break
        a = act[live]
        pad = a < 0
        ai = np.where(pad, 0, a)
        GA = np.where(pad[..., None], 0.0, G[live[:, None], ai])  # (r, k, k)
        hA = np.where(pad, 0.0, h[live[:, None], ai])
        M = GA @ np.swapaxes(GA, -1, -2) + np.eye(k) * pad[:, None, :]
        det = np.linalg.det(M)
        sing = np.abs(det) < 1e-12
        M[sing] = np.eye(k)
        mu = -np.linalg.solve(M, hA[..., None])[..., 0]
        zl = -np.einsum("rsk,rs->rk", GA, mu)
        mu_real = np.where(pad, np.inf, mu)
        jdrop = np.argmin(mu_real, axis=1)
        drop = mu_real[np.arange(live.size), jdrop] < -tol
        viol = np.einsum("rjk,rk->rj", G[live], zl) - h[live]
        jadd = np.argmax(viol, axis=1)
        add = ~drop & (viol[np.arange(live.size), jadd] > tol)
        ok = ~drop & ~add & ~sing
        fail[live[sing]] = True
        z[live[ok]] = zl[ok]
        done[live[ok]] = True
        # drop: move the last real slot into the dropped one
        rd = live[drop & ~sing]
        if rd.size:
            jd = jdrop[drop & ~sing]
            last = cnt[rd] - 1
            act[rd, jd] = act[rd, last]
            act[rd, last] = -1
            cnt[rd] -= 1
        ra = live[add & ~sing]
        if ra.size:
            full = cnt[ra] >= k
            fail[ra[full]] = True
            rr = ra[~full]
            act[rr, cnt[rr]] = jadd[add & ~sing][~full]
            cnt[rr] += 1
    rest = np.flatnonzero(~done)
    if rest.size:
        # infeasible rows have no KKT point: the exact margin test spares them the enumeration
        from .feasibility import tension_margins_from_particular

        feas = tension_margins_from_particular(N[rest], t0[rest], float(lo.min()), float(hi.max())) >= -tol
        if np.any(lo != lo[0]) or np.any(hi != hi[0]):  # per-cable bounds: no shortcut
            feas[:] = True
        rest = rest[feas]
    if rest.size:
        zr, fr = _enumerate_active_sets(G[rest], h[rest], tol)
        z[rest] = zr
        done[rest] = fr
    t = t0 + np.einsum("mnk,mk->mn", N, z)
    t = np.where(done[:, None], np.clip(t, lo, hi), t)
    return t, done


def _enumerate_active_sets(G, h, tol):
    """Exhaustive KKT search (fallback): every active set of size 1..k, smallest first."""
    m, nc, k = G.shape
    n = nc // 2
    key = (n, k)
    if key not in _CANDIDATES:
        _CANDIDATES[key] = _active_set_candidates(n, k)
    z_best = np.zeros((m, k))
    found = np.zeros(m, dtype=bool)
    for cand in _CANDIDATES[key]:
        todo = np.flatnonzero(~found)
        if todo.size == 0:
            break
        GA = G[todo][:, cand, :]  # (r, C, s, k)
        hA = h[todo][:, cand]  # (r, C, s)
        M = GA @ np.swapaxes(GA, -1, -2)
        good = np.abs(np.linalg.det(M)) > 1e-12
        M = np.where(good[..., None, None], M, np.eye(M.shape[-1]))
        mu = -np.linalg.solve(M, hA[..., None])[..., 0]
        z = -np.einsum("rcsk,rcs->rck", GA, mu)
        viol = np.einsum("rjk,rck->rcj", G[todo], z) - h[todo][:, None, :]
        valid = good & np.all(mu >= -tol, axis=-1) & np.all(viol <= tol, axis=-1)
        anyv = valid.any(axis=1)
        if np.any(anyv):
            dist = np.where(valid, np.sum(z * z, axis=-1), np.inf)
            j = np.argmin(dist, axis=1)
            z_best[todo[anyv]] = z[np.flatnonzero(anyv), j[anyv]]
            found[todo[anyv]] = True
    return z_best, found
