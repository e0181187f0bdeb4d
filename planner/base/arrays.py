"""Array helpers of every layer: dot and cross products and norms of batches of 3-vectors,
and the acceleration of rigid-body points."""

from __future__ import annotations

import numpy as np


def cross(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    """Cross products of 3-vectors along `axis` of each operand (as `dot`): np.cross computed
    component-wise into one array, which is several times faster for large batches of small
    vectors."""
    a = np.moveaxis(np.asarray(a, dtype=float), axis, 0)
    b = np.moveaxis(np.asarray(b, dtype=float), axis, 0)
    out = np.empty((3,) + np.broadcast_shapes(a.shape[1:], b.shape[1:]))
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        o = out[i, ...]  # (a view even for single vectors)
        np.multiply(a[j], b[k], out=o)
        o -= a[k] * b[j]
    return np.moveaxis(out, 0, axis)


def dot(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    """Dot products of vectors along `axis` of each operand (broadcast like numpy after that
    axis is moved last: give operands of one rank, or a negative axis) by one einsum, without the
    product array of np.sum(a * b, axis): 1.5 to 4 times faster on the planner's batches of
    3-vectors; the same sums to rounding (einsum adds along an axis contiguous in memory in
    its own order)."""
    a = np.moveaxis(np.asarray(a, dtype=float), axis, -1)
    b = np.moveaxis(np.asarray(b, dtype=float), axis, -1)
    return np.einsum("...i,...i->...", a, b)


def norms(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """Lengths of vectors along `axis`: np.linalg.norm(x, axis=axis) by `dot`."""
    return np.sqrt(dot(x, x, axis))


def accelerations_of_points(a, alpha, omega, r):
    """Acceleration of the body points at offsets r (in {B}) from P: a + α × r + ω × (ω × r)."""
    return a + cross(alpha, r) + cross(omega, cross(omega, r))
