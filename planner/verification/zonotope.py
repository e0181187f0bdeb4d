"""The verifier's own exact wrench feasibility: the facets of the zonotope of wrenches that
tensions in [t_min, t_max] can hold (a deliberate duplicate of `planner.physics.feasibility`,
written so that verification never runs the planner's code; tested against it).

For S (6, 9) with a 3-dimensional null space N, the facet vectors c = Sᵀν of the zonotope lie
in the row space of S and vanish on five of the nine cables; on the other four, K, they are
the generalised cross product of the three columns of N_K (four signed 3×3 minors), scaled to
Σ|c| = 1. A wrench with particular tensions t_p (any S t_p = w) is feasible within the box
[t_min + m, t_max − m] iff |c·(t_p − t_mid)| ≤ (t_max − t_min)/2 − m for every facet, so

    margin(w) = (t_max − t_min)/2 − max_k |c_k·(t_p − t_mid)|     [N].
"""

from __future__ import annotations

from functools import cache
from itertools import combinations

import numpy as np

#: A facet vector whose ℓ1 norm is below this times the largest of its pose is rank-deficient.
RANK_REL_TOL = 1e-9


@cache
def _tables(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For n = 9 cables: the triples of rows of N, the 4-subsets K, and for each K and slot j
    the triple of the other three rows and the cofactor's sign."""
    if n != 9:
        raise ValueError(f"the verifier's facets need nine cables, not {n}")
    triples = list(combinations(range(n), 3))
    index = {t: i for i, t in enumerate(triples)}
    Ks = np.array(list(combinations(range(n), 4)), dtype=int)
    tri = np.array([[index[tuple(int(x) for x in K if x != K[j])] for j in range(4)] for K in Ks], dtype=int)
    sign = np.tile((-1.0) ** np.arange(4), (len(Ks), 1))
    return np.array(triples, dtype=int), Ks, tri, sign


def _null_spaces(S: np.ndarray) -> np.ndarray:
    """Bases (K, 9, 3) of the null spaces of S (K, 6, 9), not orthonormal (the facet vectors are
    normalised, and a change of basis scales all of a pose's minors alike): [−S₆⁻¹ S_r; I]
    with S₆ the first six columns, or from an SVD where S₆ is ill-conditioned."""
    with np.errstate(all="ignore"):
        try:
            E = np.linalg.solve(S[:, :, :6], S[:, :, 6:])
        except np.linalg.LinAlgError:
            E = np.full(S.shape[:1] + (6, 3), np.nan)
    N = np.concatenate([-E, np.broadcast_to(np.eye(3), E.shape[:1] + (3, 3))], axis=1)
    bad = ~np.all(np.isfinite(E), axis=(1, 2)) | (np.abs(E).max(axis=(1, 2), initial=0.0) > ILL_CONDITIONED)
    if bad.any():
        N[bad] = np.swapaxes(np.linalg.svd(S[bad])[2][:, 6:, :], -1, -2)
    return N


#: Entries of S₆⁻¹ S_r beyond this mark an ill-conditioned S₆ (the SVD is taken instead).
ILL_CONDITIONED = 1e6


def facet_vectors(S: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(K, 6, 9) structure matrices → (c (K, 126, 4) facet vectors on their cables, K (126, 4)
    the cables, valid (K, 126); rank-deficient facets are exactly zero and not valid)."""
    triples, Ks, tri, sign = _tables(S.shape[-1])
    N = _null_spaces(S)
    x, y, z = (np.ascontiguousarray(N[..., i]) for i in range(3))
    i, j, k = triples.T
    det = (x[..., i] * (y[..., j] * z[..., k] - z[..., j] * y[..., k])
           + y[..., i] * (z[..., j] * x[..., k] - x[..., j] * z[..., k])
           + z[..., i] * (x[..., j] * y[..., k] - y[..., j] * x[..., k]))
    c = det[..., tri] * sign
    l1 = np.abs(c).sum(axis=-1)
    valid = l1 > RANK_REL_TOL * np.max(l1, axis=-1, keepdims=True)
    c = np.where(valid[..., None], c / np.where(valid, l1, 1.0)[..., None], 0.0)
    return c, Ks, valid


def facet_values(c: np.ndarray, Ks: np.ndarray, t: np.ndarray) -> np.ndarray:
    """c·t per facet: facet vectors (K, 126, 4) on cables Ks, tensions (K, ..., 9) with any
    axes between → (K, ..., 126)."""
    tk = t[..., Ks]  # (K, ..., 126, 4)
    cc = c.reshape(c.shape[:1] + (1,) * (t.ndim - 2) + c.shape[1:])
    return np.sum(cc * tk, axis=-1)


#: Poses per block of the margin computation (bounds the temporaries).
BLOCK = 4096


def margins(S: np.ndarray, t_p: np.ndarray, t_min: float, t_max: float) -> np.ndarray:
    """Exact tension margins [N] of the wrenches S t_p: S (K, 6, 9), t_p (K, ..., 9) particular
    tensions (any S t_p = w; several per pose share its facets) → (K, ...), negative where
    infeasible."""
    out = np.empty(t_p.shape[:-1])
    mid, half = 0.5 * (t_min + t_max), 0.5 * (t_max - t_min)
    for a in range(0, t_p.shape[0], BLOCK):
        c, Ks, valid = facet_vectors(S[a : a + BLOCK])
        v = np.abs(facet_values(c, Ks, t_p[a : a + BLOCK] - mid))
        ok = valid.reshape(valid.shape[:1] + (1,) * (t_p.ndim - 2) + valid.shape[1:])
        out[a : a + BLOCK] = half - np.max(np.where(ok, v, -np.inf), axis=-1)
    return out
