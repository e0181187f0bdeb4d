"""The segment build: sampled motions (`motion: samples`, issue 19), keyframe times the ride arrives after."""

import numpy as np
import pytest

from planner.base.errors import InfeasibleError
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
