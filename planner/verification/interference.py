"""Interference geometry of the verifier: cable–cable, cable–body and floor/ceiling clearances,
exact, batched over poses (also used by the workspace map and the rig's home-pose check)."""

from __future__ import annotations

import numpy as np

from ..base.arrays import dot, norms
from ..base.units import DIVISOR_FLOOR, POINT_TOL_M
from ..model.safety import SafetyFile


def segment_distances(p1, q1, p2, q2) -> np.ndarray:
    """Closest distances between segments [p1, q1] and [p2, q2], batched (..., 3) → (...)
    (Ericson, Real-Time Collision Detection §5.1.9, with the degenerate cases)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = dot(d1, d1)
    e = dot(d2, d2)
    f = dot(d2, r)
    c = dot(d1, r)
    b = dot(d1, d2)
    den = a * e - b * b
    eps = 1e-14
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(den > eps * np.maximum(a * e, eps), np.clip((b * f - c * e) / den, 0.0, 1.0), 0.0)
        t = np.where(e > eps, (b * s + f) / e, 0.0)
        s = np.where(t < 0, np.where(a > eps, np.clip(-c / a, 0, 1), 0.0), np.where(t > 1, np.where(a > eps, np.clip((b - c) / a, 0, 1), 0.0), s))
        t = np.clip(t, 0.0, 1.0)
        # a point for the second segment: t = 0 and the nearest point of the first
        s = np.where(e > eps, s, np.where(a > eps, np.clip(-c / a, 0.0, 1.0), 0.0))
    diff = (p1 + s[..., None] * d1) - (p2 + t[..., None] * d2)
    return norms(diff)


def point_box_distances(x: np.ndarray, center, half) -> np.ndarray:
    """Distance from points (..., 3) to an axis-aligned box (0 inside)."""
    d = np.maximum(np.abs(x - np.asarray(center)) - np.asarray(half), 0.0)
    return norms(d)


def segment_box_distances(p: np.ndarray, q: np.ndarray, center, half) -> np.ndarray:
    """Least distance from segments [p, q] (..., 3) to an axis-aligned box, exactly.

    Along the segment the squared distance is a convex piecewise quadratic whose pieces start
    where a coordinate crosses a face plane (≤ 6 points). The minimum is at an end, at a
    crossing, or at the stationary point of a piece (computed from the faces active there)."""
    c, h = np.asarray(center, dtype=float), np.asarray(half, dtype=float)
    lo, hi = c - h, c + h
    e = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        tc = np.concatenate([(lo - p) / e, (hi - p) / e], axis=-1)  # where the face planes are crossed
    tc = np.clip(np.where(np.isfinite(tc), tc, 0.0), 0.0, 1.0)
    ts = np.sort(np.concatenate([np.zeros(p.shape[:-1] + (1,)), np.ones(p.shape[:-1] + (1,)), tc], axis=-1), axis=-1)
    a, b = ts[..., :-1], ts[..., 1:]
    xm = p[..., None, :] + (0.5 * (a + b))[..., None] * e[..., None, :]  # piece midpoints (..., 7, 3)
    bound = np.where(xm > hi, hi, np.where(xm < lo, lo, np.nan))  # the faces the piece is outside of
    act = np.isfinite(bound)
    ee = np.where(act, e[..., None, :], 0.0)
    num = dot(ee, np.where(act, bound - p[..., None, :], 0.0))
    den = dot(ee, ee)
    with np.errstate(divide="ignore", invalid="ignore"):
        tstar = np.clip(np.where(den > 0, num / den, a), a, b)
    t = np.concatenate([ts, tstar], axis=-1)
    return point_box_distances(p[..., None, :] + t[..., None] * e[..., None, :], c, h).min(axis=-1)


#: Subtracted from the cheap lower bounds: far above their rounding [m].
BOUND_SLACK_M = 1e-12


def segment_box_bounds(p: np.ndarray, q: np.ndarray, center, half) -> tuple[np.ndarray, np.ndarray]:
    """Cheap (lower, upper) bounds of `segment_box_distances`: below, the larger of the gap
    between the segment's and the box's extents along an axis (projections are 1-Lipschitz)
    and the distance to the centre less the circumradius (less BOUND_SLACK_M for the rounding);
    above, the nearer end's distance."""
    c, h = np.asarray(center, dtype=float), np.asarray(half, dtype=float)
    gap = np.maximum(np.maximum(c - h - np.maximum(p, q), np.minimum(p, q) - (c + h)), 0.0).max(axis=-1)
    e = q - p
    tc = np.clip(dot(c - p, e) / np.maximum(dot(e, e), DIVISOR_FLOOR), 0.0, 1.0)
    sphere = norms(p + tc[..., None] * e - c) - np.linalg.norm(h)
    return np.maximum(gap, sphere) - BOUND_SLACK_M, np.minimum(point_box_distances(p, c, h), point_box_distances(q, c, h))


def cable_body_distances(p: np.ndarray, q: np.ndarray, center, half, threshold: float | None = None) -> np.ndarray:
    """`segment_box_distances` where it can matter; elsewhere the distance to the box centre,
    an upper bound of the exact value (which is at least that bound minus the box's
    circumradius). Without `threshold` "can matter" means "can be the smallest", so min and
    argmin are exact; with it, "can be ≤ threshold", so every comparison with it is exact."""
    c, h = np.asarray(center, dtype=float), np.asarray(half, dtype=float)
    e = q - p
    tc = np.clip(dot(c - p, e) / np.maximum(dot(e, e), DIVISOR_FLOOR), 0.0, 1.0)
    upper = norms(p + tc[..., None] * e - c)  # the centre is inside the box
    lower = upper - np.linalg.norm(h)
    out = upper.copy()
    near = lower <= (upper.min() if threshold is None else threshold)
    out[near] = segment_box_distances(p[near], q[near], c, h)
    return out


#: Samples between the exact evaluations of `coherent_minimum` (the rest are bounded).
COHERENCE_STRIDE = 16


def coherent_minimum(distance, moves, K: int, m: int, stride: int = COHERENCE_STRIDE, bounds=None) -> np.ndarray:
    """Distances (K, m) along a sampled motion with exact minimum and argmin, at a fraction of
    the cost of computing them all.

    `distance(k, j)` is the exact distance of entry j at sample k (index arrays of one shape);
    `moves(k0)` (K, m) bounds how much each distance can differ between sample k and sample
    k0[k]. For a segment's distance to a fixed convex set, or to another segment, the largest
    endpoint displacement (summed over the two segments) is such a bound: the distance is
    1-Lipschitz in it. Exact values at every `stride`-th sample (and the last), then exactly
    wherever d(k0) − moves does not clear the least exact value: the minimum and where it is
    are exact; every other entry is a lower bound of its own value that lies above it.
    `bounds(k, j)`, when given, is a cheap (lower, upper) bound of `distance(k, j)`: at the
    stride samples the exact value is then computed only where the lower bound does not clear
    the least upper bound, and the lower bound stands in for it elsewhere (it clears the least
    exact value, which is at most that upper bound: the same minimum and argmin)."""
    D = np.unique(np.r_[np.arange(0, K, stride), K - 1])
    pos = np.minimum(np.rint(np.arange(K) / stride).astype(int), D.size - 1)  # nearest exact sample
    kD, jD = np.repeat(D[:, None], m, axis=1), np.broadcast_to(np.arange(m), (D.size, m))
    if bounds is None:
        exact = distance(kD, jD)
        done = np.ones(exact.shape, dtype=bool)
    else:
        exact, upper = bounds(kD, jD)
        done = exact <= upper.min()
        exact[done] = distance(kD[done], jD[done])
    least = exact[done].min()
    out = exact[pos] - moves(D[pos])
    out[D] = exact
    need = out <= least
    need[D] = False
    kk, jj = np.nonzero(need)
    if kk.size:
        out[kk, jj] = distance(kk, jj)
    return out


def displacements(x: np.ndarray, k0: np.ndarray) -> np.ndarray:
    """|x[k] − x[k0[k]]| over the last axis: (K, ..., 3) → (K, ...)."""
    return norms(x - x[k0])


def cable_pairs(anchors: np.ndarray, attachments: np.ndarray, tol: float = POINT_TOL_M) -> list[tuple[int, int]]:
    """Cable pairs that can touch away from their ends: pairs sharing an anchor or an
    attachment point meet there by construction and are left out."""
    n = anchors.shape[0]
    return [(i, j) for i in range(n) for j in range(i + 1, n)
            if np.linalg.norm(anchors[i] - anchors[j]) > tol and np.linalg.norm(attachments[i] - attachments[j]) > tol]


def floor_and_ceiling(sf: SafetyFile, anchors: np.ndarray) -> tuple[float, float]:
    """Floor and ceiling heights in {B} [m]: as set, else the lowest and highest anchor."""
    return (float(anchors[:, 2].min()) if sf.floor_z_m is None else sf.floor_z_m,
            float(anchors[:, 2].max()) if sf.ceiling_z_m is None else sf.ceiling_z_m)


def interference_distances(sf: SafetyFile, anchors, attach, R, p, *, P=None, d=None, L=None, body_threshold: float | None = None) -> dict:
    """Clearances of K poses (R (K, 3, 3), p (K, 3) of P in {B}) [m]:
    "cable_cable" (K, pairs) between the `cable_pairs`, "cable_body" (K, n) from each cable
    (less its `attachment_exclusion_m`) to the body box, "floor" and "ceiling" (K) from the box
    corners and the attachment points (the cockpit and its fittings). Without `body_threshold`
    the poses are a sampled motion and the two distance arrays are exact in their minimum and
    its place (`coherent_minimum`); with it every pose is on its own, the cable–cable
    distances are exact and the cable–body ones wherever they can be ≤ the threshold.
    P (K, n, 3) attachment points in {B}, d = anchors − P and L = |d| are computed unless given."""
    if P is None:
        P = attach @ np.swapaxes(R, -1, -2) + p[:, None, :]
    if d is None:
        d = anchors[None] - P
    if L is None:
        L = norms(d)
    pairs = cable_pairs(anchors, attach)
    out: dict = {"pairs": pairs}
    # along a track (no threshold) only the least distances matter: `coherent_minimum`
    along = body_threshold is None
    K = P.shape[0]
    if pairs:
        I, J = np.array(pairs).T
        if along:  # the anchors stay put: a pair's distance moves at most as far as its two attachments
            out["cable_cable"] = coherent_minimum(
                lambda k, j: segment_distances(anchors[I[j]], P[k, I[j]], anchors[J[j]], P[k, J[j]]),
                lambda k0: (dP := displacements(P, k0))[:, I] + dP[:, J], K, len(pairs))
        else:
            B = np.broadcast_to(anchors, P.shape)
            out["cable_cable"] = segment_distances(B[:, I], P[:, I], B[:, J], P[:, J])
    box = sf.body_box
    d_P = d @ R  # the cables in {P}, from their attachments (Rᵀ d per cable)
    start = attach[None] + (np.minimum(sf.attachment_exclusion_m, L) / L)[..., None] * d_P
    far = attach[None] + d_P  # the anchors in {P}
    if along:
        out["cable_body"] = coherent_minimum(
            lambda k, j: segment_box_distances(far[k, j], start[k, j], box.center_m, box.half_extents_m),
            lambda k0: np.maximum(displacements(far, k0), displacements(start, k0)), K, attach.shape[0],
            bounds=lambda k, j: segment_box_bounds(far[k, j], start[k, j], box.center_m, box.half_extents_m))
    else:
        out["cable_body"] = cable_body_distances(far, start, box.center_m, box.half_extents_m, body_threshold)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * np.asarray(box.half_extents_m) + np.asarray(box.center_m)
    zc = np.concatenate([corners @ R[:, 2, :, None] + p[:, None, 2:3], P[..., 2:3]], axis=1)[..., 0]  # box corners, attachments
    out["floor_z"], out["ceiling_z"] = floor_and_ceiling(sf, anchors)
    out["floor"] = zc.min(axis=1) - out["floor_z"]
    out["ceiling"] = out["ceiling_z"] - zc.max(axis=1)
    return out
