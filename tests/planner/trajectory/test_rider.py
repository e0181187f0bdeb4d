"""The rider envelope as the timing plans it (planner/trajectory/rider.py): its levels, and the
next ones a hurried timing may use where the path's own G is beyond them."""

import numpy as np

from planner.model.safety import SafetyFile
from planner.physics.transforms import rotations_from_euler_zyx
from planner.trajectory.path import StationaryPath
from planner.trajectory.rider import (
    STATIC_HEADROOM_G,
    RiderLimits,
    rider_canonical_from_path,
)


def test_the_next_levels_are_just_inside_the_envelopes_next_entries(rig):
    r = RiderLimits.from_safety(rig.file.safety, rig.gravity)  # the default envelope
    np.testing.assert_allclose(r.hi, [0.5, 0.4, 1.5])
    np.testing.assert_allclose(r.lo, [-0.5, -0.4, 0.5])
    np.testing.assert_allclose(r.next_hi, np.array([0.7, 0.6, 1.8]) - STATIC_HEADROOM_G)
    np.testing.assert_allclose(r.next_lo, np.array([-0.7, -0.6, 0.2]) + STATIC_HEADROOM_G)
    assert not r.hurry and r.hurrying().hurry and r.hurrying().hurrying() is None


def test_an_envelope_of_one_level_per_side_has_nothing_to_hurry_to(rig):
    one = {ax: {"max": [[0.0, g]], "min": [[0.0, -g if ax != "z" else 0.5]]} for ax, g in (("x", 0.5), ("y", 0.4), ("z", 1.5))}  # never beyond
    r = RiderLimits.from_safety(SafetyFile(envelope=one), rig.gravity)
    np.testing.assert_array_equal(r.next_hi, r.hi)
    assert r.hurrying() is None


def _bounds(rider, roll_deg):
    path = StationaryPath(np.array([0.0, 0.0, 1.5]), rotations_from_euler_zyx(np.deg2rad(np.array([0.0, 0.0, roll_deg]))), 1.0)
    _, _, c, _, g = rider_canonical_from_path(path.evaluate(np.array([0.0, 0.5])), rider)
    return c, g[:, :3], -g[:, 3:]


def test_hurried_bounds_move_only_where_the_pose_moved_a_level(rig):
    r = RiderLimits.from_safety(rig.file.safety, rig.gravity)
    c, hi, lo = _bounds(r, 27.0)  # rolled: the static Gy beyond the sustained 0.4 g
    assert abs(c[0, 1]) > 0.4
    _, hi_h, lo_h = _bounds(r.hurrying(), 27.0)
    side = 1 if c[0, 1] > 0 else None
    if side:
        np.testing.assert_allclose(hi[:, 1], c[:, 1] + STATIC_HEADROOM_G)
        np.testing.assert_allclose(hi_h[:, 1], 0.6 - STATIC_HEADROOM_G)
    else:
        np.testing.assert_allclose(lo[:, 1], c[:, 1] - STATIC_HEADROOM_G)
        np.testing.assert_allclose(lo_h[:, 1], -0.6 + STATIC_HEADROOM_G)
    for axis in (0, 2):  # the other axes' levels as they were
        np.testing.assert_array_equal(hi_h[:, axis], hi[:, axis])
        np.testing.assert_array_equal(lo_h[:, axis], lo[:, axis])
    level = [_bounds(x, 5.0) for x in (r, r.hurrying())]  # upright enough: nothing moved, nothing hurried
    for x, y in zip(level[0], level[1]):
        np.testing.assert_array_equal(x, y)
