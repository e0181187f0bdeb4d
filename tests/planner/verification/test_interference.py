"""Interference geometry (planner.verification.interference): the cheap bounds that let the
least distances along a track skip exact evaluations, against the exact distances."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planner.verification.interference import (
    coherent_minimum,
    displacements,
    segment_box_bounds,
    segment_box_distances,
)

BOX = (np.array([0.1, 0.0, 0.2]), np.array([0.3, 0.2, 0.25]))


@settings(max_examples=200, deadline=None)
@given(arrays(np.float64, (2, 3), elements=st.floats(-2, 2, allow_nan=False)))
def test_segment_box_bounds_enclose_the_exact_distance(pq):
    p, q = pq[:1], pq[1:]
    lower, upper = segment_box_bounds(p, q, *BOX)
    exact = segment_box_distances(p, q, *BOX)
    assert lower[0] <= exact[0] <= upper[0]


def test_segment_box_bounds_enclose_the_exact_distance_in_batches():
    rng = np.random.default_rng(8)
    p, q = rng.uniform(-2, 2, (4000, 9, 3)), rng.uniform(-2, 2, (4000, 9, 3))
    q[::7] = p[::7]  # points
    lower, upper = segment_box_bounds(p, q, *BOX)
    exact = segment_box_distances(p, q, *BOX)
    assert np.all(lower <= exact) and np.all(exact <= upper)
    assert np.mean(lower > 0.5 * exact) > 0.5  # and they are not trivial


@pytest.mark.parametrize("seed", range(4))
def test_coherent_minimum_with_bounds_gives_the_same_minimum_and_place(seed):
    """Smooth random motions of nine segments with holds (repeated poses: ties): with the cheap
    bounds the least distance and its first place are exactly those of every exact distance
    and of the search without bounds, and every entry stays a lower bound of its value."""
    rng = np.random.default_rng(seed)
    K = 3000
    t = np.linspace(0, 1, K)
    t[1000:1400] = t[1000]  # a hold
    t = t[:, None, None]
    freq = rng.uniform(0.5, 6, (1, 9, 3))
    a = rng.uniform(-1.5, 1.5, (1, 9, 3)) + 0.6 * np.sin(2 * np.pi * freq * t + rng.uniform(0, 6, (1, 9, 3)))
    b = 0.3 * rng.uniform(-1.5, 1.5, (1, 9, 3)) + 0.3 * np.cos(2 * np.pi * freq[:, ::-1] * t)
    exact = segment_box_distances(a, b, *BOX)
    dist = lambda k, j: segment_box_distances(a[k, j], b[k, j], *BOX)
    moves = lambda k0: np.maximum(displacements(a, k0), displacements(b, k0))
    plain = coherent_minimum(dist, moves, K, 9, stride=16)
    got = coherent_minimum(dist, moves, K, 9, stride=16, bounds=lambda k, j: segment_box_bounds(a[k, j], b[k, j], *BOX))
    assert got.min() == exact.min() == plain.min() and np.argmin(got) == np.argmin(exact) == np.argmin(plain)
    assert np.all(got <= exact)
