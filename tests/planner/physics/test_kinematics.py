import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from planner.base.errors import UnreachableError
from planner.physics.kinematics import (
    lengths_from_poses,
    lengths_from_transforms,
    platform_points_from_transforms,
    pose_from_lengths,
    transforms_from_lengths,
    transforms_from_lengths_closed_form,
    transforms_from_lengths_numerical,
)
from planner.physics.transforms import poses_deg_from_poses, poses_from_poses_deg, transforms_from_poses
from planner.rigs.loading import load_rig
from tests.strategies import poses, sample_poses


def _snapshot(paper_cases):
    c = paper_cases["snapshot_5_1"]
    p = c["pose"]
    q = poses_from_poses_deg([p["x"], p["y"], p["z"], p["alpha_deg"], p["beta_deg"], p["gamma_deg"]])
    return c, q


def test_paper_5_1_transform(paper_cases):
    c, q = _snapshot(paper_cases)
    np.testing.assert_allclose(transforms_from_poses(q), np.array(c["T"]), atol=5e-5)


def test_paper_5_1_lengths_and_points(rig, paper_cases):
    c, q = _snapshot(paper_cases)
    T = transforms_from_poses(q)
    np.testing.assert_allclose(lengths_from_transforms(rig, T), c["lengths_m"], atol=5e-5)
    pts = platform_points_from_transforms(rig, T)
    # cables 1, 2, 4, 7 attach at P1, P2, P3, P4
    for name, cable in (("P1", 0), ("P2", 1), ("P3", 3), ("P4", 6)):
        np.testing.assert_allclose(pts[cable], c["platform_points_m"][name], atol=5e-5)


def test_paper_5_2_forward_check(rig, paper_cases):
    """FK of the printed (4-digit) lengths returns the pose and T at print precision."""
    c, q = _snapshot(paper_cases)
    pose, T, res = pose_from_lengths(rig, np.array(c["lengths_m"]))
    assert res < 1e-4  # the printed lengths are rounded to 0.1 mm
    np.testing.assert_allclose(T, np.array(c["T"]), atol=1e-4)
    np.testing.assert_allclose(pose[:3], q[:3], atol=1e-4)
    np.testing.assert_allclose(np.rad2deg(pose[3:]), np.rad2deg(q[3:]), atol=0.01)


@given(poses)
def test_fk_of_ik_is_identity_closed_form(q):
    rig = load_rig("williams2007")
    T = transforms_from_poses(q)
    T2 = transforms_from_lengths_closed_form(rig, lengths_from_transforms(rig, T))
    np.testing.assert_allclose(T2[:3, 3], T[:3, 3], atol=1e-9)
    np.testing.assert_allclose(T2[:3, :3], T[:3, :3], atol=1e-9)


def test_fk_of_ik_batched(rig, rng):
    q = sample_poses(rng, 5000)
    T = transforms_from_poses(q)
    T2, res = transforms_from_lengths(rig, lengths_from_transforms(rig, T))
    assert np.max(np.abs(T2 - T)) < 1e-9
    assert np.max(res) < 1e-9
    # angles round-trip through the pose vector too
    np.testing.assert_allclose(poses_deg_from_poses(q), poses_deg_from_poses(poses_from_poses_deg(poses_deg_from_poses(q))))


def _generic_rig():
    """The paper rig with every attachment moved 5 cm apart: nine distinct points, no closed form."""
    base = load_rig("williams2007").to_json_dict()
    ang = np.deg2rad(np.arange(9) * 40.0)
    for c, a in zip(base["cables"], ang):
        c["attachment_m"] = (np.array(c["attachment_m"]) + 0.05 * np.array([np.cos(a), np.sin(a), 0.0])).tolist()
    base["name"] = "generic9"
    return load_rig(base)


@given(poses)
def test_fk_of_ik_is_identity_numerical(q):
    rig = _generic_rig()
    from planner.physics.kinematics import paper_topology

    assert paper_topology(rig) is None
    T = transforms_from_poses(q)
    T2, res = transforms_from_lengths(rig, lengths_from_transforms(rig, T))
    np.testing.assert_allclose(T2, T, atol=1e-9)
    assert res < 1e-9


@given(poses)
def test_numerical_agrees_with_closed_form(q):
    rig = load_rig("williams2007")
    L = lengths_from_poses(rig, q)
    np.testing.assert_allclose(transforms_from_lengths_numerical(rig, L), transforms_from_poses(q), atol=1e-9)


@given(st.floats(0.3, 2.0))
def test_unreachable_lengths_name_the_residual(extra):
    rig = load_rig("williams2007")
    L = lengths_from_poses(rig, rig.home_pose)
    L[8] += extra
    with pytest.raises(UnreachableError) as ei:
        pose_from_lengths(rig, L)
    assert ei.value.residual_m > 1e-3
    assert "residual" in str(ei.value)


@given(arrays(np.float64, (2, 4, 3), elements=st.floats(-1e3, 1e3, allow_nan=False)))
def test_cross_equals_numpy(v):
    from planner.base.arrays import cross

    np.testing.assert_allclose(cross(v[0], v[1]), np.cross(v[0], v[1]), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(cross(v[0].T, v[1].T, axis=0), np.cross(v[0].T, v[1].T, axis=0), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(cross(v[0], v[1][0]), np.cross(v[0], v[1][0]), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(cross(v[0][0], v[1][0]), np.cross(v[0][0], v[1][0]), rtol=1e-12, atol=1e-9)  # single vectors


@given(arrays(np.float64, (2, 4, 3), elements=st.floats(-1e3, 1e3, allow_nan=False)))
def test_dot_and_norms_are_numpys_sums(v):
    """One einsum per dot product: numpy's sums, to rounding (einsum adds a contiguous axis in
    its own order)."""
    from planner.base.arrays import dot, norms

    close = dict(rtol=1e-14, atol=1e-9)  # products up to 1e6: an ulp of a sum is below 1e-9
    np.testing.assert_allclose(dot(v[0], v[1]), np.sum(v[0] * v[1], axis=-1), **close)
    np.testing.assert_allclose(dot(v[0], v[1][0]), np.sum(v[0] * v[1][0], axis=-1), **close)
    np.testing.assert_allclose(norms(v[0]), np.linalg.norm(v[0], axis=-1), **close)
    np.testing.assert_allclose(dot(v[0].T, v[1].T, axis=0), np.sum(v[0].T * v[1].T, axis=0), **close)
    w = np.swapaxes(v, 1, 2)  # (2, 3, 4): vectors along axis 1, as the cable arrays hold them
    np.testing.assert_allclose(norms(w, axis=1), np.linalg.norm(w, axis=1), **close)
    np.testing.assert_allclose(dot(w, w[:1], axis=1), np.sum(w * w[:1], axis=1), **close)
