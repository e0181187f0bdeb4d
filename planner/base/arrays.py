"""Array helpers of every layer: dot and cross products and norms of batches of 3-vectors,
and the acceleration of rigid-body points."""

from __future__ import annotations

import numpy as np


def _components(x: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three components of the 3-vectors along `axis` of x, as views (np.moveaxis's
    argument checks cost more than the products for the planner's small batches)."""
    head = (slice(None),) * (axis % x.ndim)
    return x[head + (0,)], x[head + (1,)], x[head + (2,)]


def cross(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    """Cross products of 3-vectors along `axis` of each operand (as `dot`): np.cross computed
    component-wise into one array, which is several times faster for large batches of small
    vectors. (The result is a view of a component-major array with the components moved to
    `axis`.)"""
    a = _components(np.asarray(a, dtype=float), axis)
    b = _components(np.asarray(b, dtype=float), axis)
    out = np.empty((3,) + np.broadcast_shapes(a[0].shape, b[0].shape))
    for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        o = out[i, ...]  # (a view even for single vectors)
        np.multiply(a[j], b[k], out=o)
        o -= a[k] * b[j]
    n = out.ndim
    at = axis % n
    return out.transpose(tuple(range(1, at + 1)) + (0,) + tuple(range(at + 1, n)))


def dot(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    """Dot products of vectors along `axis` of each operand (broadcast like numpy after that
    axis is moved last: give operands of one rank, or a negative axis) by one einsum, without the
    product array of np.sum(a * b, axis): 1.5 to 4 times faster on the planner's batches of
    3-vectors; the same sums to rounding (einsum adds along an axis contiguous in memory in
    its own order)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if axis != -1:
        a, b = np.moveaxis(a, axis, -1), np.moveaxis(b, axis, -1)
    return np.einsum("...i,...i->...", a, b)


def norms(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """Lengths of vectors along `axis`: np.linalg.norm(x, axis=axis) by `dot`."""
    return np.sqrt(dot(x, x, axis))


def accelerations_of_points(a, alpha, omega, r):
    """Acceleration of the body points at offsets r (in {B}) from P: a + α × r + ω × (ω × r)."""
    return a + cross(alpha, r) + cross(omega, cross(omega, r))
