"""A ride may only tighten the rig's limits, unless the rig file names a wider value (issue 16)."""

import pytest

from planner.base.errors import InputError
from planner.model.limits import LimitsOverride
from planner.model.ride import ride_from_document
from planner.pipeline.compile import compile_ride
from planner.rigs.loading import load_rig
from tests.conftest import ride_doc


def test_tightening_is_allowed_loosening_is_not(rig):
    lim = rig.limits.for_ride({"cable_speed_max_m_s": 1.0, "tension_min_N": 30.0, "length_max_m": 4.0})
    assert (lim.cable_speed_max_m_s, lim.tension_min_N, lim.length_max_m) == (1.0, 30.0, 4.0)
    assert rig.limits.for_ride({"cable_jerk_max_m_s3": rig.limits.cable_jerk_max_m_s3}).cable_jerk_max_m_s3 == 50.0
    for key, looser in [("cable_accel_max_m_s2", 30.0), ("cable_jerk_max_m_s3", 2000.0), ("tension_min_N", 10.0),
                        ("length_min_m", 0.1), ("tension_max_N", 3000.0), ("cable_speed_max_m_s", 2.01)]:
        with pytest.raises(InputError) as ei:
            rig.limits.for_ride({key: looser})
        assert ei.value.location == f"limits.{key}" and "only to tighten" in str(ei.value), key


def test_every_loosened_key_is_named(rig):
    with pytest.raises(InputError) as ei:
        rig.limits.for_ride(LimitsOverride(cable_accel_max_m_s2=30, cable_jerk_max_m_s3=2000))
    assert [e["loc"] for e in ei.value.errors] == ["limits.cable_accel_max_m_s2", "limits.cable_jerk_max_m_s3"]


def test_a_rate_limit_may_be_added_to_a_rig_without_one(rig):
    assert rig.limits.tension_rate_max_N_s is None
    assert rig.limits.for_ride({"tension_rate_max_N_s": 5000.0}).tension_rate_max_N_s == 5000.0


def test_the_rig_file_may_allow_wider_ride_values():
    doc = load_rig("williams2007").to_json_dict() | {"ride_limits_widest": {"cable_jerk_max_m_s3": 80.0}}
    wide = load_rig(doc)
    widest = wide.file.ride_limits_widest
    assert wide.limits.for_ride({"cable_jerk_max_m_s3": 80.0}, widest=widest).cable_jerk_max_m_s3 == 80.0
    with pytest.raises(InputError, match="only to tighten"):  # without the rig's allowance
        wide.limits.for_ride({"cable_jerk_max_m_s3": 80.0})
    with pytest.raises(InputError, match="up to 80.0"):
        wide.limits.for_ride({"cable_jerk_max_m_s3": 80.5}, widest=widest)
    with pytest.raises(InputError, match="only to tighten"):
        wide.limits.for_ride({"cable_accel_max_m_s2": 9.0}, widest=widest)
    assert wide.to_json_dict()["ride_limits_widest"]["cable_jerk_max_m_s3"] == 80.0
    assert "ride_limits_widest" not in load_rig("williams2007").to_json_dict()  # unset: the rig document is unchanged


def test_compile_refuses_a_ride_that_loosens_the_machine():
    """The issue's ride: accel 30 and jerk 2000 on williams2007 compiled and 'verified' with 62.7 m/s³."""
    doc = ride_doc(limits={"cable_accel_max_m_s2": 30, "cable_jerk_max_m_s3": 2000})
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(doc))
    assert ei.value.location == "limits.cable_accel_max_m_s2" and "50.0" in ei.value.errors[1]["msg"]


def test_compile_refuses_a_reference_tension_outside_the_range():
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(ride_doc(planning={"tension_reference_N": 5000})))
    assert ei.value.location == "planning.tension_reference_N"
