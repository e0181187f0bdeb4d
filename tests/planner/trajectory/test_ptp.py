"""Point-to-point moves (Ruckig) and home transitions."""

import numpy as np
import pytest

from planner.base.errors import InfeasibleError
from planner.model.ride import ride_from_document
from planner.physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
from planner.pipeline.compile import compile_ride
from planner.trajectory.ptp import PtpPath

DOC = {
    "format": "vss-ride/1", "name": "ptp", "output_rate_hz": 1000,
    "keyframes": [{"pose": [0.2, 0, 1.6, 0, 0, 0], "hold": 0.3}, {"pose": [0.3, 0.2, 1.7, 10, 5, 0], "interpolation": "ptp"},
                  {"pose": [0, 0.1, 1.4, -5, 0, 5], "interpolation": "ptp", "t": 5.0}],
}


def test_ptp_path_is_a_geodesic_rest_to_rest_move():
    R0, R1 = rotations_from_euler_zyx(np.deg2rad([0, 0, 0])), rotations_from_euler_zyx(np.deg2rad([10, 5, -3]))
    p = PtpPath([0, 0, 1.5], R0, [0.3, 0.1, 1.7], R1, v=(1, 1), a=(3, 3), j=(20, 20))
    s = np.linspace(0.01, p.s_end - 0.01, 60)
    h = 1e-6
    a, b, c = p.evaluate(s), p.evaluate(s + h), p.evaluate(s - h)
    np.testing.assert_allclose((b.p - c.p) / (2 * h), a.dp, atol=1e-7)
    W = (b.R - c.R) / (2 * h) @ np.swapaxes(a.R, -1, -2)
    np.testing.assert_allclose(np.stack([W[..., 2, 1], W[..., 0, 2], W[..., 1, 0]], -1), a.w, atol=1e-7)
    np.testing.assert_allclose((b.w - c.w) / (2 * h), a.dw, atol=1e-6)
    ends = p.evaluate(np.array([0.0, p.s_end]))
    np.testing.assert_allclose(ends.R[1], R1, atol=1e-12)
    np.testing.assert_allclose(ends.p[1], [0.3, 0.1, 1.7], atol=1e-12)
    assert np.abs(ends.dp).max() < 1e-12 and np.abs(ends.w).max() < 1e-12 and np.abs(ends.ddp).max() < 1e-12
    # all axes are the same rotation axis (a geodesic): ω ∥ k̂ everywhere
    cross = np.cross(a.w, p.k_base)
    assert np.abs(cross).max() < 1e-12


@pytest.fixture(scope="module")
def ptp_ride():
    return compile_ride(ride_from_document(DOC | {"transitions": {"from_home": True, "to_home": True}}))


def test_ptp_ride_verifies_and_meets_the_authored_time(ptp_ride):
    c = ptp_ride
    assert c.verification["ok"]
    kinds = [s.kind for s in c.segments]
    assert kinds == ["ptp", "hold", "ptp", "ptp", "ptp"]
    authored = c.segments[3]
    assert authored.authored and authored.end == pytest.approx(5.0, abs=1e-9)  # t is absolute ride time
    k = int(round(5.0 * c.track.rate_hz))
    np.testing.assert_allclose(c.track.p[k], [0, 0.1, 1.4], atol=1e-9)


def test_ptp_segments_are_jerk_limited(ptp_ride):
    c = ptp_ride
    tr = c.track
    jerk = np.zeros_like(tr.accels)
    jerk[1:] = np.diff(tr.accels, axis=0) * tr.rate_hz
    for seg in c.segments:
        if seg.kind != "ptp":
            continue
        k = (tr.t > seg.start + 2e-3) & (tr.t < seg.end - 2e-3)
        assert np.abs(jerk[k]).max() <= c.limits.cable_jerk_max_m_s3
        # and the sampled lengths' third differences agree
        L = tr.lengths[k]
        fd3 = np.abs(np.diff(L, 3, axis=0)) * tr.rate_hz**3
        assert fd3.max() <= c.limits.cable_jerk_max_m_s3 * 1.01


def test_transitions_start_and_end_at_home(ptp_ride):
    home = poses_from_poses_deg([0, 0, 1.5, 0, 0, 0])
    tr = ptp_ride.track
    np.testing.assert_allclose(tr.p[0], home[:3], atol=1e-12)
    np.testing.assert_allclose(tr.p[-1], home[:3], atol=1e-9)
    np.testing.assert_allclose(np.abs(tr.q[[0, -1]]), [[0, 0, 0, 1]] * 2, atol=1e-9)


def test_ptp_time_too_short_names_the_minimum():
    doc = dict(DOC, keyframes=[DOC["keyframes"][0], dict(DOC["keyframes"][1], t=0.5)])
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc))
    rep = ei.value.report
    assert rep["min_feasible_duration_s"] > 0.2 and rep["keyframe"] == 1 and "at least" in str(ei.value)


def test_ptp_on_the_first_keyframe_is_refused():
    from planner.base.errors import InputError

    with pytest.raises(InputError, match="interpolation"):
        ride_from_document(dict(DOC, keyframes=[dict(DOC["keyframes"][0], interpolation="ptp")]))
