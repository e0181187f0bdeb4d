"""The bounded, continuous tension distribution: the unique minimiser of ‖t − t_ref‖² with S t = w
and t_min ≤ t ≤ t_max (hardware needs tensions continuous in time), batched and exact."""

from __future__ import annotations

import numpy as np

from ..base.units import SINGULAR_DET
from .statics import nullspace_bases_from_structure_matrices, tensions_particular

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
        sing = np.abs(det) < SINGULAR_DET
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
        good = np.abs(np.linalg.det(M)) > SINGULAR_DET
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


def distributed_tensions(limits, S: np.ndarray, w: np.ndarray, margin: float, t_ref: float | None) -> tuple[np.ndarray, np.ndarray]:
    """The tensions a track carries (..., n): the bounded QP for S t = w within the margined
    bounds [t_min + margin, t_max − margin] around `t_ref`, falling back to the plain bounds
    where the margined ones leave none; and where any were found (...)."""
    lo, hi = limits.tension_min_N + margin, limits.tension_max_N - margin
    ref = np.clip(0.5 * (lo + hi) if t_ref is None else t_ref, lo, hi)
    t, ok = tensions_bounded(S, w, lo, hi, ref)
    if not ok.all():
        bad = ~ok
        t[bad], ok[bad] = tensions_bounded(S[bad], w[bad], limits.tension_min_N, limits.tension_max_N, ref)
    return t, ok
