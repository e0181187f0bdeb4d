"""The segment build: sampled motions (`motion: samples`, issue 19), keyframe times the ride arrives after."""

import numpy as np
import pytest

from planner.base.errors import InfeasibleError, InputError
from planner.model.ride import ride_from_document
from planner.pipeline.compile import compile_ride
from tests.conftest import ride_doc


def _cue(duration=6.0, rate=100.0, x=0.15, pitch_deg=4.0, end_offset=False, w=2.0):
    t = np.arange(int(round(duration * rate)) + 1) / rate
    e = np.sin(np.pi * t / duration) ** 4
    q = np.zeros((t.size, 6))
    q[:, 0] = x * e * np.sin(w * t)
    q[:, 4] = pitch_deg * e * np.sin(1.3 * t)
    if end_offset:  # ends 5 cm higher, at rest
        q[:, 2] = 0.05 * (t / duration) ** 3 * (10 - 15 * t / duration + 6 * (t / duration) ** 2)
    return {"motion": "samples", "rate_hz": rate, "poses": np.round(q, 7).tolist()}


def test_a_sampled_motion_is_authored_verified_and_the_ride_continues_from_its_last_pose():
    doc = ride_doc(output_rate_hz=200, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0], "hold": 0.5}, _cue(end_offset=True),
                                                  {"pose": [0, 0, 1.55, 0, 0, 0], "hold": 0.5}, {"pose": [0, 0, 1.5, 0, 0, 0]}])
    c = compile_ride(ride_from_document(doc), threads=1)
    assert c.bundle.verified
    kinds = [(s.kind, s.authored) for s in c.segments]
    assert kinds[:2] == [("hold", True), ("motion", True)]
    motion = c.segments[1]
    assert motion.duration == pytest.approx(6.0) and motion.start == pytest.approx(0.5)
    # the track passes through the samples at their times
    tr = c.track
    k = np.searchsorted(tr.t, 0.5 + 3.0)
    assert tr.t[k] == pytest.approx(3.5)
    q = np.array(doc["keyframes"][1]["poses"])[300]
    np.testing.assert_allclose(tr.p[k], [q[0], q[1], 1.5 + q[2]], atol=1e-9)
    # the stop after the motion is where it ended: no move, the hold follows at once
    assert c.segments[2].kind == "hold" and c.segments[2].start == pytest.approx(6.5)


def test_an_infeasible_sampled_motion_names_itself_and_the_stretch():
    doc = ride_doc(output_rate_hz=200, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, _cue(duration=3.0, x=0.3, w=8.0)])
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc), threads=1)
    r = ei.value.report
    assert "the motion" in str(ei.value) and r["segment"] == 0 and r["stretch_factor"] > 1


@pytest.mark.parametrize("interpolation", ["spline", "ptp"])
def test_a_keyframe_time_before_its_segment_starts_names_the_keyframe_and_the_start(interpolation):
    # the untimed move into keyframes[1] ends after 0.3 s, where keyframes[2] wants to be already
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0], "t": 0}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0], "stop": True},
                              {"pose": [0.0, 0.1, 1.4, 0, 0, 0], "t": 0.3, "interpolation": interpolation}])
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc), threads=1)
    r = ei.value.report
    assert str(ei.value).startswith("keyframes[2].t = 0.300 s is not after the segment start at ")
    assert r["kind"] == "requested time too short" and r["keyframe"] == 2 and r["segment"] == 1
    assert r["value"] == 0.3 and r["limit"] > 0.3 and r["time_s"] == r["limit"]


HOME = [0, 0, 1.5, 0, 0, 0]  # williams2007's home pose


@pytest.mark.parametrize("second", [{"pose": HOME}, {"pose": HOME, "interpolation": "ptp"}, {"pose": HOME, "stop": True}])
def test_a_ride_that_never_moves_nor_holds_is_refused_by_name(second):
    """Two keyframes at one pose (a spline or a PTP "move") were an empty track that crashed the
    ride checks (spline) or Ruckig's checks (PTP: a move of no duration)."""
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(ride_doc(keyframes=[{"pose": HOME}, second])), threads=1)
    assert ei.value.location == "keyframes" and "never moves and never holds" in str(ei.value)


def test_a_ptp_keyframe_at_the_pose_the_platform_is_at_is_no_move_and_its_time_a_wait():
    doc = ride_doc(keyframes=[{"pose": [0.1, 0, 1.5, 0, 0, 0], "t": 0}, {"pose": [0.1, 0, 1.5, 0, 0, 0], "interpolation": "ptp", "t": 1.0},
                              {"pose": [0.1, 0, 1.5, 0, 0, 0], "interpolation": "ptp"}, {"pose": HOME, "interpolation": "ptp"}])
    c = compile_ride(ride_from_document(doc), threads=1)
    assert c.bundle.verified
    assert [(s.kind, s.items) for s in c.segments] == [("hold", (1,)), ("ptp", (2, 3))]
    assert c.segments[0].duration == pytest.approx(1.0) and c.segments[1].start == pytest.approx(1.0)


def test_transitions_from_and_to_home_at_home_are_no_moves():
    """A ride that starts (or ends) at the rig's home pose needs no transition: planning one was
    a PTP move of no duration, which crashed its checks."""
    doc = ride_doc(transitions={"from_home": True, "to_home": True},
                   keyframes=[{"pose": HOME, "hold": 0.5}, {"pose": [0.1, 0, 1.5, 0, 0, 0]}, {"pose": HOME}])
    c = compile_ride(ride_from_document(doc), threads=1)
    assert c.bundle.verified and [s.kind for s in c.segments] == ["hold", "move"]


def test_equal_rotations_are_one_pose_whatever_the_rounding():
    """The arccos of the trace of RᵀR puts ~1e-8 rad between two equal rotations (its rounding):
    three keyframes at one tilted pose passed for a move of 1e-8 m."""
    tilted = [0.0246, 0.2307, 1.3359, -6.3684, 6.0154, -3.3415]  # (found so: a random ride's pose)
    from planner.physics.transforms import (
        poses_from_poses_deg,
        rotations_from_euler_zyx,
    )
    from planner.trajectory.path import chord_knots, pose_steps

    R = rotations_from_euler_zyx(poses_from_poses_deg(np.array([tilted, tilted]))[:, 3:])
    P = np.array([tilted[:3], tilted[:3]])
    assert pose_steps(P, R)[0] == 0.0 and chord_knots(P, R)[-1] > 0.0  # (the arccos: why pose_steps decides)
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(ride_doc(keyframes=[{"pose": tilted}, {"pose": tilted, "interpolation": "ptp", "stop": True},
                                                            {"pose": tilted}])), threads=1)
    assert "never moves" in str(ei.value)
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(ride_doc(keyframes=[{"pose": HOME}, {"pose": tilted}, {"pose": tilted}])), threads=1)
    assert ei.value.location == "keyframes[2].pose" and "repeats the pose of keyframes[1]" in str(ei.value)
