"""The verifier's own rigid-body code against the planner's physics (they share no code)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from planner.physics.distribution import tensions_bounded
from planner.physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms, transforms_from_lengths
from planner.physics.statics import required_wrenches, tensions_particular
from planner.physics.transforms import quaternions_from_rotations, rotations_from_quaternions, transforms_from_poses
from planner.verification import rigid_body as vb
from tests.strategies import poses


@pytest.fixture(scope="module")
def arrays(rig):
    return vb.RigArrays.from_document(rig.to_json_dict())


def _batch(rng, n=64):
    q = np.column_stack([rng.uniform(-0.4, 0.4, n), rng.uniform(-0.4, 0.4, n), rng.uniform(1.1, 1.9, n),
                         np.deg2rad(rng.uniform(-15, 15, (n, 3)))])
    return transforms_from_poses(q)


def test_the_rig_document_gives_the_planners_arrays(rig, arrays):
    np.testing.assert_array_equal(arrays.anchors, rig.anchors)
    np.testing.assert_array_equal(arrays.attach, rig.attachments)
    np.testing.assert_array_equal(arrays.home_pose, rig.home_pose)
    assert (arrays.mass, arrays.gravity, arrays.offload) == (rig.mass, rig.gravity, rig.offload_force)
    np.testing.assert_array_equal(arrays.inertia, rig.inertia)
    assert arrays.safety == rig.file.safety


def test_rotations_lengths_and_structure_matrices_match_the_planners(rig, arrays, rng):
    T = _batch(rng)
    q = quaternions_from_rotations(T[:, :3, :3]) * rng.uniform(0.5, 2.0, (T.shape[0], 1))  # not normalised
    np.testing.assert_allclose(vb.rotations_from_quaternions(q), rotations_from_quaternions(q), atol=1e-15)
    R, p = T[:, :3, :3], T[:, :3, 3]
    np.testing.assert_allclose(vb.lengths(arrays, R, p), lengths_from_transforms(rig, T), atol=1e-14)
    np.testing.assert_allclose(vb.structure_matrices(arrays, R, p), structure_matrices_from_transforms(rig, T), atol=1e-14)


def test_newton_euler_matches_the_planners(rig, arrays, rng):
    T = _batch(rng)
    om, acc, al = (rng.normal(0, s, (T.shape[0], 3)) for s in (0.5, 2.0, 1.5))
    for gravity in (True, False):
        mine = vb.required_wrenches(arrays, T[:, :3, :3], omega=om, acc=acc, alpha=al, gravity=gravity)
        theirs = required_wrenches(rig, T, omega=om, acc=acc, alpha=al, gravity=gravity)
        np.testing.assert_allclose(mine, theirs, rtol=1e-12, atol=1e-9)


def test_static_tensions_are_the_planners_unique_qp_solution(rig, arrays, rng):
    T = _batch(rng, 200)
    S = structure_matrices_from_transforms(rig, T)
    w = required_wrenches(rig, T, acc=rng.normal(0, 3.0, (200, 3)))
    lo, hi = rig.limits.tension_min_N, rig.limits.tension_max_N
    active = 0
    for a, b in ((lo, hi), (150.0, hi)):  # 150 N: many rows with an active lower bound
        mine, ok_m = vb.bounded_tensions(S, w, a, b)
        active += int(np.sum(np.isclose(mine[ok_m], a, atol=1e-9)))
        theirs, ok_t = tensions_bounded(S, w, a, b)
        np.testing.assert_array_equal(ok_m, ok_t)
        np.testing.assert_allclose(mine[ok_m], theirs[ok_t], atol=1e-7)
        assert np.all(mine[ok_m] >= a - 1e-9) and np.all(mine[ok_m] <= b + 1e-9)
        np.testing.assert_allclose(np.einsum("kij,kj->ki", S[ok_m], mine[ok_m]), w[ok_m], atol=1e-6)
    assert active > 0  # the active-set path was taken
    np.testing.assert_allclose(vb.particular_tensions(S, w), tensions_particular(S, w), rtol=1e-12, atol=1e-9)


@given(poses)
def test_forward_kinematics_matches_the_planners(rig, arrays, pose):
    T = transforms_from_poses(pose)[None]
    L = lengths_from_transforms(rig, T)
    mine = vb.transforms_from_lengths(arrays, L)
    theirs, _ = transforms_from_lengths(rig, L)
    np.testing.assert_allclose(mine, theirs, atol=1e-9)
    np.testing.assert_allclose(mine, T, atol=1e-8)


@given(st.lists(st.floats(-0.02, 0.02), min_size=9, max_size=9))
def test_forward_kinematics_of_inexact_lengths_polishes_like_the_planners(rig, arrays, noise):
    T = transforms_from_poses(np.array([0.1, -0.2, 1.4, 0.1, 0.05, -0.1]))[None]
    L = lengths_from_transforms(rig, T) + np.array(noise)
    mine = vb.transforms_from_lengths(arrays, L)
    theirs, _ = transforms_from_lengths(rig, L)
    np.testing.assert_allclose(mine, theirs, atol=1e-9)
