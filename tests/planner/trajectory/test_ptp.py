"""Point-to-point moves (Ruckig) and home transitions."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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


@settings(max_examples=40, deadline=None, derandomize=True)
@given(v=st.lists(st.floats(0.05, 3.0), min_size=4, max_size=4), a=st.lists(st.floats(0.05, 10.0), min_size=4, max_size=4),
       j=st.lists(st.floats(0.1, 100.0), min_size=4, max_size=4), goal=st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4),
       at_least=st.one_of(st.none(), st.floats(0.1, 10.0)), seed=st.integers(0, 2**32 - 1))
def test_ruckig_states_are_ruckigs_own_at_every_time(v, a, j, goal, at_least, seed):
    """The vectorised evaluation gives Ruckig's `at_time` bit for bit: at random times, the phase
    switches and both ends, for time-synchronised moves (a coordinate that stays put among them)."""
    import ruckig

    from planner.trajectory.ptp import ruckig_states

    inp = ruckig.InputParameter(4)
    inp.current_position = [0.0, 0.3, -0.2, 0.1]
    inp.target_position = [goal[0], 0.3, goal[2], goal[3]]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = v, a, j
    if at_least:
        inp.minimum_duration = at_least
    traj = ruckig.Trajectory(4)
    assert ruckig.Ruckig(4).calculate(inp, traj) in (ruckig.Result.Working, ruckig.Result.Finished)
    switches = np.concatenate([np.cumsum(p.t) for p in traj.profiles[0]])
    t = np.clip(np.concatenate([np.random.default_rng(seed).uniform(0, traj.duration, 50), switches, [0.0, traj.duration]]),
                0.0, traj.duration)
    assert np.array_equal(ruckig_states(traj, t), np.array([traj.at_time(float(x)) for x in t]))


def test_a_move_that_fails_on_one_kind_of_limit_gets_the_others_back():
    """plan_ptp scales every pose-space limit alike until the move passes, then raises each kind
    again as far as it passes: a check that only the acceleration fails ends with the speed and
    jerk as the limits allow and the acceleration within RAISE_REL of where it starts to fail."""
    from planner.rigs import load_rig
    from planner.trajectory.ptp import RAISE_REL, plan_ptp

    rig = load_rig("williams2007")
    lim = rig.limits
    a_ok = 0.37 * lim.cable_accel_max_m_s2  # (the check's own threshold on the pose-space acceleration)
    checked = []

    def check(path):
        checked.append(path.key[6][0])
        return ["acceleration"] if path.key[6][0] > a_ok else []

    R = np.eye(3)
    path, (sv, sa, sj), tries = plan_ptp(rig, lim, check, [0, 0, 1.5], R, [0.3, 0.1, 1.6], R, limit_fraction=1.0)
    assert (sv, sj) == (1.0, 1.0)
    assert a_ok / (1 + RAISE_REL) <= sa * lim.cable_accel_max_m_s2 <= a_ok
    assert path.key[6][0] == sa * lim.cable_accel_max_m_s2 and tries == len(checked) < 30


LOOSENABLE_PTP = ("cable_speed_max_m_s", "cable_accel_max_m_s2", "cable_jerk_max_m_s3")


@pytest.mark.slow
@settings(max_examples=30, deadline=None, derandomize=True)
@given(key=st.sampled_from(LOOSENABLE_PTP), factor=st.floats(1.05, 1.6), seed=st.integers(0, 10**6))
def test_loosening_a_limit_never_lengthens_a_ptp_move(rig, key, factor, seed):
    """A PTP move between random feasible poses, with one cable limit tightened by `factor` and
    then as the rig has it: the looser move lasts no longer, to RAISE_REL (0.10.8 scaled every
    pose-space limit alike when one kind failed; a random ride's move lasted 1.02 s at a cable
    acceleration limit of 7 m/s² and 0.93 s at 6)."""
    from planner.trajectory.ptp import RAISE_REL
    from tests.random_rides import feasible_pose

    rng = np.random.default_rng(seed)
    doc = {"format": "vss-ride/1", "name": "ptp-loosened", "rig": "williams2007", "output_rate_hz": 50.0,
           "keyframes": [{"pose": feasible_pose(rig, rng)}, {"pose": feasible_pose(rig, rng), "interpolation": "ptp"}]}
    tight = compile_ride(ride_from_document(doc | {"limits": {key: getattr(rig.limits, key) / factor}}), threads=1)
    loose = compile_ride(ride_from_document(doc), threads=1)
    (t_tight,), (t_loose,) = ([s.duration for s in c.segments if s.kind == "ptp"] for c in (tight, loose))
    assert t_loose <= t_tight * (1 + RAISE_REL), (key, factor, seed)


def test_a_looser_acceleration_limit_no_longer_lengthens_the_move_from_home():
    """The edge-case hunt's ride (any_ride 13 on the paper rig, at 100 Hz): a transition from home
    to a tilted pose. On 0.10.8 its PTP move took 0.93 s at a cable acceleration limit of 6 m/s²
    and 1.02 s at 7 (its first try failed there, and all three pose-space limits were scaled
    alike); now the looser limit's move is no longer, and both are shorter than either was."""
    doc = {"format": "vss-ride/1", "name": "random-any-13", "rig": "williams2007", "output_rate_hz": 100.0,
           "transitions": {"from_home": True, "to_home": False},
           "keyframes": [{"pose": [0.3283, 0.3878, 1.2934, 7.5279, -10.0222, -1.4813]},
                         {"pose": [-0.3064, 0.2512, 1.4732, -6.0413, 6.6405, 11.5015]}]}
    six, seven = ([s.duration for s in compile_ride(ride_from_document(doc | {"limits": {"cable_accel_max_m_s2": a}}), threads=1).segments
                   if s.kind == "ptp"][0] for a in (6.0, 7.0))
    assert seven <= six < 0.93
