"""Exact wrench feasibility: the zonotope of wrenches reachable with bounded tensions.

For tensions in a box [t_min, t_max]^n the reachable wrenches {S t} form a zonotope in 6-D.
Its facet normals ν are orthogonal to 5-subsets J of the columns of S (C(9,5) = 126 for the
VSS; rank-deficient subsets are skipped), and w is feasible iff for every normal

    |ν·(w − S t_mid)| ≤ Σ_i |ν·S_i| h,        t_mid = (t_min + t_max)/2, h = (t_max − t_min)/2

("hyperplane shifting", Gouttefarde & Krut). Shrinking the box by δ on both ends replaces h
with h − δ, so the largest δ that keeps w feasible — the *tension margin* [N] — is exact:

    δ* = min_ν  h − |ν·(w − S t_mid)| / Σ_i |ν·S_i|.

Computation in tension space: write c = Sᵀν (c_i = ν·S_i). c vanishes on J and lies in the row
space of S, so on the complementary 4-subset K it solves N_Kᵀ c_K = 0 for any null-space basis
N of S: c_K is the generalised cross product of the three columns of N_K (four signed 3×3
minors). With any particular solution t_p of S t = w, ν·(w − S t_mid) = c·(t_p − t_mid). That
replaces 126 6-D normals by 84 triple products of the rows of N — exact and cheap.

Feasible with a safety margin m iff δ* ≥ m: linear in t_p, hence in w (`planner.trajectory.constraints`).
"""

from __future__ import annotations

from functools import cache
from itertools import combinations

import numpy as np

from .statics import nullspace_bases_from_structure_matrices, tensions_particular

#: A facet vector smaller than this times the largest of its pose is rank-deficient.
RANK_REL_TOL = 1e-9


@cache
def _facet_tables(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For n cables with an (n−6)-dim null space (n − 6 = 3 supported here): the triples of rows,
    the 4-subsets K, and for each K and slot j the triple index and sign of its cofactor."""
    if n - 6 != 3:
        raise NotImplementedError("the exact facet computation here needs exactly three redundant cables (n = 9)")
    triples = list(combinations(range(n), 3))
    index = {t: k for k, t in enumerate(triples)}
    Ks = np.array(list(combinations(range(n), 4)), dtype=int)
    tri = np.empty((len(Ks), 4), dtype=int)
    sign = np.empty((len(Ks), 4))
    for r, K in enumerate(Ks):
        for j in range(4):
            rest = tuple(int(x) for x in K if x != K[j])
            tri[r, j] = index[rest]
            sign[r, j] = (-1.0) ** j
    return np.array(triples, dtype=int), Ks, (tri, sign)  # type: ignore[return-value]


def facet_vectors_from_nullspaces(N: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(..., n, 3) null-space bases → (c (..., C, 4), K (C, 4) cable indices, valid (..., C)).

    c[..., r, :] are the nonzero entries (on cables K[r]) of the facet vector Sᵀν of facet r,
    scaled so that Σ|c| = 1.
    """
    triples, Ks, (tri, sign) = _facet_tables(N.shape[-2])
    x, y, z = (np.ascontiguousarray(N[..., i]) for i in range(3))  # (..., n) each: component-wise is ~10× np.cross here
    i, j, k = triples.T
    det = (x[..., i] * (y[..., j] * z[..., k] - z[..., j] * y[..., k])
           + y[..., i] * (z[..., j] * x[..., k] - x[..., j] * z[..., k])
           + z[..., i] * (x[..., j] * y[..., k] - y[..., j] * x[..., k]))  # (..., 84) triple products
    c = det[..., tri] * sign  # (..., C, 4)
    l1 = np.abs(c).sum(axis=-1)
    valid = l1 > RANK_REL_TOL * np.max(l1, axis=-1, keepdims=True)
    c = np.where(valid[..., None], c * (1.0 / np.where(valid, l1, 1.0))[..., None], 0.0)  # rank-deficient: exactly 0
    return c, Ks, valid


#: Poses per block in the margin computation (bounds the temporaries to ~30 MB).
CHUNK = 4096


def tension_margins_from_particular(
    N: np.ndarray, t_p: np.ndarray, t_min: float, t_max: float, spread: np.ndarray | None = None
) -> np.ndarray:
    """Exact tension margin δ* [N] (...) from null bases (..., n, 3) and any S t_p = w (..., n).

    With `spread` (..., m, n), the particular tensions of the half-axes of a box of wrenches
    around w (w + Σ_j λ_j S spread_j, |λ_j| ≤ 1), the margin is the worst over the whole box,
    exactly: each facet's value is linear in λ, so its worst case is |c·d| + Σ_j |c·spread_j|.
    """
    N = np.asarray(N, dtype=float)
    t_p = np.asarray(t_p, dtype=float)
    batch = t_p.shape[:-1]
    Nf = np.broadcast_to(N, batch + N.shape[-2:]).reshape(-1, *N.shape[-2:])
    tf = t_p.reshape(-1, t_p.shape[-1])
    sf = None if spread is None else np.broadcast_to(spread, batch + spread.shape[-2:]).reshape(-1, *spread.shape[-2:])
    out = np.empty(tf.shape[0])
    mid, half = 0.5 * (t_min + t_max), 0.5 * (t_max - t_min)
    for a in range(0, tf.shape[0], CHUNK):
        c, Ks, valid = facet_vectors_from_nullspaces(Nf[a : a + CHUNK])
        d = tf[a : a + CHUNK] - mid
        s = np.abs(np.einsum("...rj,...rj->...r", c, d[..., Ks]))
        if sf is not None:
            s = s + np.abs(np.einsum("...rj,...mrj->...mr", c, sf[a : a + CHUNK][..., Ks])).sum(axis=-2)
        out[a : a + CHUNK] = np.min(np.where(valid, half - s, np.inf), axis=-1)
    return out.reshape(batch)


#: A lower bound must clear the floor by this much to stand for the exact margin [N] (far above
#: the rounding of either form).
FLOOR_SLACK_N = 1e-6


def tension_margins_from_wrenches(S: np.ndarray, w: np.ndarray, t_min: float, t_max: float, *, floor: float | None = None) -> np.ndarray:
    """Exact tension margin δ* [N] (...): the largest δ with w = S t, t ∈ [t_min+δ, t_max−δ].

    S (..., 6, 9), w (..., 6). Negative when w is infeasible (−δ* is how far the box would have
    to grow).

    With `floor`, only margins below it are exact. The tensions nearest the middle of the
    range, t₀ = t_mid + S⁺(w − S t_mid), hold w, so h − max|t₀ − t_mid| ≤ δ*; where that lower bound
    clears `floor` it is returned instead (the facets are computed only for the rest). So
    every comparison with `floor`, the minimum when it is below `floor` and its first index are
    those of the exact margins — what a check against a required margin needs, for a tenth of
    the work where the tensions are far from their bounds.
    """
    S = np.asarray(S, dtype=float)
    w = np.asarray(w, dtype=float)
    if floor is None:
        return tension_margins_from_particular(nullspace_bases_from_structure_matrices(S), tensions_particular(S, w), t_min, t_max)
    mid, half = 0.5 * (t_min + t_max), 0.5 * (t_max - t_min)
    batch = np.broadcast_shapes(S.shape[:-2], w.shape[:-1])
    Sb = np.broadcast_to(S, batch + S.shape[-2:]).reshape(-1, *S.shape[-2:])
    wb = np.broadcast_to(w, batch + w.shape[-1:]).reshape(-1, w.shape[-1])
    out = half - np.abs(tensions_particular(Sb, wb - mid * Sb.sum(axis=-1))).max(axis=-1)
    low = out < floor + FLOOR_SLACK_N
    if low.any():
        out[low] = tension_margins_from_wrenches(Sb[low], wb[low], t_min, t_max)
    return out.reshape(batch)


def wrench_feasible(S: np.ndarray, w: np.ndarray, t_min: float, t_max: float, margin: float = 0.0) -> np.ndarray:
    """(...) bool: w reachable with tensions in [t_min + margin, t_max − margin]."""
    return tension_margins_from_wrenches(S, w, t_min, t_max) >= margin


def facets_from_structure_matrices(
    S: np.ndarray, t_min: float, t_max: float, margin: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """The feasible set as F v ≤ g on the minimum-norm particular tensions v = S⁺ w.

    (..., 2C, n), (..., 2C); one unit of g is one newton of tension margin. Rank-deficient
    facets become the trivially true row 0 ≤ 1. With v = S⁺ w this is the wrench condition.
    """
    S = np.asarray(S, dtype=float)
    n = S.shape[-1]
    c, Ks, valid = facet_vectors_from_nullspaces(nullspace_bases_from_structure_matrices(S))
    F = np.zeros(c.shape[:-1] + (n,))
    np.put_along_axis(F, np.broadcast_to(Ks, c.shape), c, axis=-1)
    t_mid = 0.5 * (t_min + t_max)
    h = 0.5 * (t_max - t_min) - margin
    off = t_mid * c.sum(axis=-1)
    g_pos = np.where(valid, off + h, 1.0)
    g_neg = np.where(valid, -off + h, 1.0)
    return np.concatenate([F, -F], axis=-2), np.concatenate([g_pos, g_neg], axis=-1)


def static_tension_margins(rig, T: np.ndarray, t_min: float, t_max: float, *, floor: float | None = None) -> np.ndarray:
    """Exact tension margins [N] (...) of holding poses T (..., 4, 4) still (the paper's static
    case: gravity, offload and CG offset, no external wrench); `floor` as in
    `tension_margins_from_wrenches`."""
    from .kinematics import structure_matrices_from_transforms
    from .statics import static_wrenches

    return tension_margins_from_wrenches(structure_matrices_from_transforms(rig, T), static_wrenches(rig, T), t_min, t_max, floor=floor)
