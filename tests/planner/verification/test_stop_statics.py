"""The safe stops' statics in one pass (planner.verification.stop_statics) against the
formulation it replaces: rigid_body's structure matrices, Newton–Euler wrenches and
pseudo-inverse tensions, and numpy's pseudo-inverse as the oracle."""

import numpy as np

from planner.verification.rigid_body import (
    RigArrays,
    particular_tensions,
    required_wrenches,
    rotations_from_quaternions,
    structure_matrices,
)
from planner.verification.stop_statics import distinct_stop_statics, stop_statics


def test_stop_statics_match_the_rigid_body_formulation(rig):
    r = RigArrays.from_document(rig.to_json_dict())
    rng = np.random.default_rng(11)
    k = 500
    q = rng.normal(size=(k, 4)) * np.array([0.1, 0.1, 0.1, 1.0])  # moderate rotations, not normalised
    p = np.array([0.0, 0.0, 1.5]) + rng.uniform(-0.2, 0.2, size=(k, 3))
    v, om = rng.normal(size=(k, 3)), rng.normal(size=(k, 3))
    ten = rng.uniform(50, 900, size=(k, r.n))
    X = stop_statics(r, q, p, v, om, ten)
    R = rotations_from_quaternions(q)
    S = structure_matrices(r, R, p)
    refs = [particular_tensions(S, required_wrenches(r, R)),
            particular_tensions(S, required_wrenches(r, R, acc=v, alpha=om, gravity=False)),
            particular_tensions(S, np.einsum("kij,kj->ki", S, ten)),
            particular_tensions(S, S.sum(axis=-1))]
    pinv = np.linalg.pinv(S)
    for i, ref in enumerate(refs):
        scale = np.abs(ref).max()
        np.testing.assert_allclose(X[..., i], ref, rtol=0, atol=1e-9 * scale)
        if i >= 2:  # S⁺ S t: the projection of t onto the row space of S
            t = ten if i == 2 else np.ones_like(ten)
            np.testing.assert_allclose(X[..., i], np.einsum("kij,kj->ki", pinv @ S, t), rtol=0, atol=1e-9 * scale)


def test_stop_statics_are_nan_where_the_structure_matrix_is_singular(rig):
    r = RigArrays.from_document(rig.to_json_dict())
    # every anchor at one point and every attachment at P: all û parallel, S of rank 1
    r2 = RigArrays(anchors=np.tile([0.0, 0.0, 1e9], (r.n, 1)), attach=np.zeros_like(r.attach), mass=r.mass, cg=r.cg,
                   inertia=r.inertia, gravity=r.gravity, offload=r.offload, home_pose=r.home_pose, safety=r.safety)
    X = stop_statics(r2, np.array([[0.0, 0.0, 0.0, 1.0]]), np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 3)), np.ones((1, r.n)))
    assert np.all(np.isnan(X))


def test_repeated_samples_are_computed_once_with_the_same_result(rig):
    r = RigArrays.from_document(rig.to_json_dict())
    rng = np.random.default_rng(12)
    k = 60
    arrays = [rng.normal(size=(k, 4)) * np.array([0.1, 0.1, 0.1, 1.0]), np.array([0.0, 0.0, 1.5]) + rng.uniform(-0.2, 0.2, (k, 3)),
              rng.normal(size=(k, 3)), rng.normal(size=(k, 3)), rng.uniform(50, 900, (k, r.n))]
    rep = np.repeat(np.arange(k), rng.integers(1, 5, k))  # runs of repeats
    arrays = [x[rep] for x in arrays]
    arrays[2][5] = -0.0 * arrays[2][5]  # a signed zero is no repeat
    got = stop_statics(r, *arrays)
    np.testing.assert_array_equal(got, distinct_stop_statics(r, *arrays))
