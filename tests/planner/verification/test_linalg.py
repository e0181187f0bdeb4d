"""The verifier's batched small linear algebra (planner.verification.linalg) against LAPACK
(numpy's solve, scipy's Cholesky) and against the pseudo-inverse formulation it replaces."""

import numpy as np
import pytest
import scipy.linalg

from planner.verification.linalg import particular_tensions_of, spd_solve
from planner.verification.rigid_body import (
    RigArrays,
    _rotations_from_euler_zyx,
    particular_tensions,
    required_wrenches,
    structure_matrices,
)
from tests.strategies import sample_poses


@pytest.mark.parametrize("n, m, seed", [(1, 1, 0), (3, 2, 1), (6, 4, 2), (7, 1, 3)])
def test_spd_solve_matches_lapack(n, m, seed):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(200, n, n + 3))
    G = A @ np.swapaxes(A, -1, -2)
    B = rng.normal(size=(200, n, m))
    X = spd_solve(G, B)
    np.testing.assert_allclose(X, np.linalg.solve(G, B), rtol=1e-9, atol=1e-12)
    for k in range(0, 200, 37):
        np.testing.assert_allclose(X[k], scipy.linalg.cho_solve(scipy.linalg.cho_factor(G[k], lower=True), B[k]), rtol=1e-9, atol=1e-12)


def test_spd_solve_reads_the_lower_triangle_and_gives_nan_where_not_positive_definite():
    rng = np.random.default_rng(4)
    A = rng.normal(size=(3, 6, 9))
    G = A @ np.swapaxes(A, -1, -2)
    B = rng.normal(size=(3, 6, 2))
    upper_garbage = G + np.triu(np.full((6, 6), 1e3), 1)
    np.testing.assert_allclose(spd_solve(upper_garbage, B), np.linalg.solve(G, B), rtol=1e-9)
    G[1] = -G[1]  # negative definite
    G[2, :, 5] = G[2, 5, :] = 0.0  # singular
    X = spd_solve(G, B)
    assert np.all(np.isfinite(X[0])) and np.all(np.isnan(X[1])) and np.all(np.isnan(X[2]))


def test_particular_tensions_of_several_wrenches_match_one_by_one(rig):
    r = RigArrays.from_document(rig.to_json_dict())
    poses = sample_poses(np.random.default_rng(5), 300)
    R = _rotations_from_euler_zyx(poses[:, 3:])
    S = structure_matrices(r, R, poses[:, :3])
    rng = np.random.default_rng(6)
    W = np.stack([required_wrenches(r, R), required_wrenches(r, R, acc=rng.normal(size=(300, 3)), gravity=False),
                  rng.normal(size=(300, 6)) * 100], axis=-1)
    X = particular_tensions_of(S, W)
    for q in range(W.shape[-1]):
        ref = particular_tensions(S, W[..., q])
        np.testing.assert_allclose(X[..., q], ref, rtol=0, atol=1e-9 * np.abs(ref).max())
        np.testing.assert_allclose(np.einsum("kij,kj->ki", S, X[..., q]), W[..., q], rtol=0, atol=1e-8 * np.abs(W[..., q]).max())
        np.testing.assert_allclose(X[..., q], np.einsum("kij,kj->ki", np.linalg.pinv(S), W[..., q]), rtol=0, atol=1e-9 * np.abs(ref).max())
