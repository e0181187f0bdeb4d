"""Model-predictive cueing: the step QPs keep their constraints, the horizon's rest keeps every
step feasible, the plan ends at rest, and it is deterministic."""

import numpy as np
import pytest

from planner.cueing.mpc import MpcParams, mpc_cue
from planner.cueing.telemetry import GRAVITY_M_S2, Telemetry
from planner.cueing.workspace_box import workspace_box
from planner.rigs.loading import load_rig
from planner.trajectory.rider import RiderLimits

DT = 0.01


@pytest.fixture(scope="module")
def rig_box_rider():
    rig = load_rig("williams2007")
    return rig, workspace_box(rig, np.array([0, 0, 1.5, 0, 0, 0.0]), margin=5.0), RiderLimits.from_safety(rig.file.safety, rig.gravity)


def _harsh(seconds=10.0):
    t = np.arange(int(seconds / DT) + 1) * DT
    on = (t > 1) & (t < seconds - 1)
    sq = np.sign(np.sin(2 * np.pi * 0.4 * t)) * on
    f = np.c_[12 * sq, -8 * sq, GRAVITY_M_S2 + 5 * sq]
    return Telemetry(t=t, specific_force=f, angular_velocity=np.c_[0.6 * sq, 0.3 * sq, 1.0 * sq])


def test_the_plan_keeps_every_constraint_and_ends_at_rest(rig_box_rider):
    _, box, rider = rig_box_rider
    p = MpcParams()
    ch, stats = mpc_cue(_harsh(), box=box, box_fraction=0.8, rider=rider, params=p)
    assert stats["failures"] == 0 and stats["steps"] == 200
    x, ang = ch.translation, ch.angles  # [roll, pitch, yaw]
    over = 1.005  # the bounds hold at the steps; between them the constant jerk may pass them by a little
    assert np.all(np.abs(x) <= over * 0.8 * box[:3]) and np.all(np.abs(ang) <= over * 0.8 * box[[5, 4, 3]])
    t = np.arange(x.shape[0]) * DT
    inner = t < t[-1] - p.fade_s  # (the last fade scales the plan to rest at neutral)
    x, ang = x[inner], ang[inner]
    v = np.gradient(x, DT, axis=0)
    a = np.gradient(v, DT, axis=0)
    assert np.abs(v).max() <= p.v_max_m_s * 1.01 and np.abs(a).max() <= p.a_max_m_s2 * 1.05
    w = np.gradient(ang, DT, axis=0)
    assert np.abs(w).max() <= p.rate_max_rad_s * 1.03  # (finite differences of a constant-jerk plan)
    fx = a[:, 0] - GRAVITY_M_S2 * ang[:, 1]  # the model's rider force, within the envelope's sustained level
    assert np.abs(fx).max() <= p.rider_fraction * 0.5 * 9.80665 * 1.05
    for arr in (ch.translation, ch.angles):  # ends at rest, at the neutral pose
        assert np.abs(arr[-1]).max() < 1e-12 and np.abs(np.diff(arr[-3:], axis=0)).max() < 1e-4


def test_tracks_a_sustained_force_with_tilt_and_is_deterministic(rig_box_rider):
    _, box, rider = rig_box_rider
    t = np.arange(1501) * DT
    from planner.cueing.vehicles import _pulse

    f = np.c_[2.0 * _pulse(t, 1.0, 14.0, 1.0), 0 * t, GRAVITY_M_S2 + 0 * t]
    tel = Telemetry(t=t, specific_force=f, angular_velocity=np.zeros((t.size, 3)))
    ch, stats = mpc_cue(tel, box=box, box_fraction=0.8, rider=rider)
    again, _ = mpc_cue(tel, box=box, box_fraction=0.8, rider=rider)
    np.testing.assert_array_equal(ch.translation, again.translation)
    np.testing.assert_array_equal(ch.angles, again.angles)
    k = np.searchsorted(t, 10.0)  # the sustained part is tilt: −g sin β ≈ 2 m/s², the surge back at neutral
    assert -GRAVITY_M_S2 * np.sin(ch.angles[k, 1]) == pytest.approx(2.0, abs=0.1)
    assert abs(ch.translation[k, 0]) < 0.05
    assert stats["solve_s_median"] < stats["step_s"]  # (the p99 and real-time claim: benchmarks/bench_cueing.py)


def test_the_step_must_be_whole_samples(rig_box_rider):
    _, box, rider = rig_box_rider
    with pytest.raises(ValueError, match="whole number"):
        mpc_cue(_harsh(2.0), box=box, box_fraction=0.8, rider=rider, params=MpcParams(step_s=0.055))
