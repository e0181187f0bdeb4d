"""The whole-ride checks' filter (`planner.pipeline.ride_checks`): the block form of the Wf
sections against the plain recursion and scipy's sosfilt."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.pipeline.ride_checks import DOSE_RATE_HZ, FILTER_BLOCK, _filtered, wf_sos


def recursion(sos: np.ndarray, x: np.ndarray) -> np.ndarray:
    """The sections one sample at a time (transposed direct form II, from rest): the oracle."""
    y = np.array(x, dtype=float)
    for col in range(y.shape[1]):
        v = y[:, col].tolist()
        for b0, b1, b2, _, a1, a2 in sos.tolist():
            z1 = z2 = 0.0
            for k, xk in enumerate(v):
                yk = b0 * xk + z1
                z1 = b1 * xk - a1 * yk + z2
                z2 = b2 * xk - a2 * yk
                v[k] = yk
        y[:, col] = v
    return y


@settings(max_examples=40, deadline=None)
@given(n=st.integers(1, 5 * FILTER_BLOCK + 7), seed=st.integers(0, 2**32 - 1))
def test_blocks_are_the_recursion(n, seed):
    x = np.random.default_rng(seed).normal(size=(n, 3)) * 5.0
    sos = wf_sos(DOSE_RATE_HZ)
    want = recursion(sos, x)
    got = _filtered(sos, x)
    assert got.shape == x.shape
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-11 * (1 + np.abs(want).max()))


def test_long_signal_matches_scipy():
    """9000 samples (180 s at 50 Hz): the block recursion stays on the filter (no drift)."""
    signal = pytest.importorskip("scipy.signal")
    t = np.arange(9000) / DOSE_RATE_HZ
    x = np.stack([np.sin(2 * np.pi * 0.2 * t), np.sign(np.sin(2 * np.pi * 0.05 * t)), 0.01 * t], axis=1)
    sos = wf_sos(DOSE_RATE_HZ)
    want = signal.sosfilt(sos, x, axis=0)
    np.testing.assert_allclose(_filtered(sos, x), want, rtol=0, atol=1e-10)
    assert np.abs(want).max() > 0.1  # the signal passes the band
