import pytest

from planner.base.errors import InputError
from planner.model.ride import load_ride, ride_from_document, ride_json_schema, ride_sha256, runs_of
from tests.conftest import RIDES, ride_doc


def test_issue_example_is_accepted():
    r = ride_from_document(
        """
format: vss-ride/1
name: chicane
rig: williams2007
output_rate_hz: 1000
limits: {}
keyframes:
  - pose: [0, 0, 1.5, 0, 0, 0]
    hold: 1.0
  - pose: [0.4, 0.1, 1.7, 10, 5, 0]
    t: 3.0
"""
    )
    assert r.keyframes[1].t == 3.0 and r.keyframes[0].hold == 1.0


@pytest.mark.parametrize("path", RIDES, ids=lambda p: p.stem)
def test_sample_rides_parse(path):
    assert load_ride(path).format == "vss-ride/1"


@pytest.mark.parametrize(
    "over, loc, words",
    [
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [1, 2, 3]}]}, "keyframes[1].pose", "at least 6"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0], "speed": 3}]}, "keyframes[1].speed", "Extra inputs"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0], "hold": -1}]}, "keyframes[1].hold", "greater than or equal"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"motion": "sine", "duration": 2, "amplitude": [0] * 6, "omega_rad_s": [0] * 6, "ramp": 1.5}]},
         "keyframes[1]", "ramp"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"motion": "spiral", "duration": 2}]}, "keyframes[1].motion", "sine"),
        ({"output_rate_hz": 0}, "output_rate_hz", "greater than 0"),
        ({"output_rate_hz": 1e6}, "output_rate_hz", "less than or equal"),
        ({"limits": {"cable_speed_max_m_s": -1}}, "limits.cable_speed_max_m_s", "greater than 0"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0], "t": 3}, {"pose": [0, 0, 1.7, 0, 0, 0], "t": 2}]},
         "keyframes", "must not decrease"),
        ({"keyframes": []}, "keyframes", "at least 1"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0], "t": 1}, {"pose": [0, 0.1, 1.6, 0, 0, 0]},
                        {"pose": [0, 0.1, 1.5, 0, 0, 0]}]}, "keyframes[2].t", "keyframes [1] have a time and [2, 3] do not"),
        # every number is finite and within a physical range (issue 16)
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [float("nan"), 0, 1.6, 0, 0, 0]}]}, "keyframes[1].pose[0]", "finite"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1e308, 0, 0, 0]}]}, "keyframes[1].pose", "less than or equal"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 150, 0, 0, 0]}]}, "keyframes[1].pose", "outside ±100 m"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"motion": "sine", "duration": 4, "amplitude": [0, 0, float("inf"), 0, 0, 0],
                                                         "omega_rad_s": [0, 0, 1, 0, 0, 0]}]}, "keyframes[1].amplitude[2]", "finite"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"motion": "sine", "duration": 4, "amplitude": [0, 0, 0.1, 0, 0, 0],
                                                         "omega_rad_s": [0, 0, float("nan"), 0, 0, 0]}]}, "keyframes[1].omega_rad_s[2]", "finite"),
        ({"keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0], "t": float("nan")}]}, "keyframes[1].t", "finite"),
        ({"limits": {"tension_min_N": float("nan")}}, "limits.tension_min_N", "finite"),
        ({"limits": {"tension_min_N": -5}}, "limits.tension_min_N", "greater than 0"),
        ({"limits": {"cable_speed_max_m_s": float("inf")}}, "limits.cable_speed_max_m_s", "finite"),
        ({"planning": {"tension_reference_N": float("nan")}}, "planning.tension_reference_N", "finite"),
        ({"planning": {"tension_margin_N": float("inf")}}, "planning.tension_margin_N", "finite"),
        ({"planning": {"grid_points": 2000}}, "planning.grid_points", "less than or equal to 1000"),
        ({"safety": {"clearance_m": float("nan")}}, "safety.clearance_m", "finite"),
        ({"description": "x" * 10_001}, "description", "at most 10000"),
    ],
)
def test_bad_rides_name_the_field(over, loc, words):
    with pytest.raises(InputError) as ei:
        ride_from_document(ride_doc(**over))
    assert words in str(ei.value)
    assert str(ei.value).startswith(loc)


def test_schema_and_hash():
    s = ride_json_schema()
    assert s["additionalProperties"] is False and "keyframes" in s["required"]
    a = ride_from_document(ride_doc())
    b = ride_from_document(ride_doc())
    c = ride_from_document(ride_doc(name="other"))
    assert ride_sha256(a) == ride_sha256(b) != ride_sha256(c)


# ---------------------------------------------------------------- motion: samples (issue 19)
def _samples(**over):
    return {"motion": "samples", "rate_hz": 100, "poses": [[0] * 6, [0.001, 0, 0, 0, 0.01, 0], [0.002, 0, 0, 0, 0.02, 0]], **over}


@pytest.mark.parametrize(
    "item, loc, words",
    [
        (_samples(rate_hz=0), "keyframes[1].rate_hz", "greater than 0"),
        (_samples(rate_hz=5000), "keyframes[1].rate_hz", "less than or equal"),
        (_samples(poses=[[0] * 6]), "keyframes[1].poses", "at least 2"),
        (_samples(poses=[[0] * 6, [0, 0, float("nan"), 0, 0, 0]]), "keyframes[1].poses[1][2]", "finite"),
        (_samples(poses=[[0] * 6, [0, 0, 0.1]]), "keyframes[1].poses[1]", "at least 6"),
        (_samples(poses=[[0.1, 0, 0, 0, 0, 0], [0] * 6]), "keyframes[1]", "poses[0] must be zeros"),
        (_samples(poses=[[0] * 6, [0] * 6], rate_hz=1e-4), "keyframes[1]", "over 3600 s"),
        (_samples(speed=2), "keyframes[1].speed", "Extra inputs"),
        ({"motion": "spiral"}, "keyframes[1].motion", "'sine', 'samples'"),
        ({"motion": "sine", "duraton": 2, "amplitude": [0] * 6, "omega_rad_s": [0] * 6}, "keyframes[1].duration", "Field required"),
    ],
)
def test_bad_samples_name_the_field(item, loc, words):
    with pytest.raises(InputError) as ei:
        ride_from_document(ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, item]))
    assert words in str(ei.value)
    assert str(ei.value).startswith(loc), str(ei.value)


def test_samples_motion_is_one_item_with_its_duration():
    poses = [[0.0] * 6] + [[1e-4 * k, 0, 0, 0, 0, 0] for k in range(1, 6001)]
    r = ride_from_document(ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, _samples(poses=poses)]))
    m = r.keyframes[1]
    assert len(r.keyframes) == 2 and m.motion == "samples" and m.duration == pytest.approx(60.0)
    assert ride_json_schema()["$defs"]["SamplesMotion"]["properties"]["motion"]["const"] == "samples"


def _kf(t=None, **kw):
    return {"pose": [0, 0, 1.5, 0, 0, 0], **({} if t is None else {"t": t}), **kw}


def test_runs_are_the_spline_moves_between_stops():
    """The runs the segments plan or author: from a stop (or a canned motion) to the next stop;
    a PTP move and a motion are none."""
    sine = {"motion": "sine", "duration": 2, "amplitude": [0, 0, 0.05, 0, 0, 0], "omega_rad_s": [0, 0, 3, 0, 0, 0]}
    items = [_kf(), _kf(), _kf(hold=1), _kf(interpolation="ptp"), _kf(), sine, _kf(), _kf(stop=True), _kf()]
    ride = ride_from_document(ride_doc(keyframes=[dict(k, pose=[0.01 * i, 0, 1.5, 0, 0, 0]) if "pose" in k else k
                                                  for i, k in enumerate(items)]))
    assert runs_of(ride.keyframes) == [[0, 1, 2], [3, 4], [5, 6, 7], [7, 8]]


@pytest.mark.parametrize("times, ok", [
    ((None, None, None), True),  # planned
    ((1, 2, 3), True),  # authored
    ((None, None, 3), True),  # an arrival time on the closing stop alone
    ((1, None, 3), False),
    ((1, None, None), False),
    ((None, 2, None), False),
])
def test_a_run_is_timed_wholly_or_only_at_its_closing_stop(times, ok):
    kfs = [_kf()] + [_kf(t, pose=[0.05 * (j + 1), 0, 1.5, 0, 0, 0]) for j, t in enumerate(times)]
    if ok:
        ride_from_document(ride_doc(keyframes=kfs))
    else:
        with pytest.raises(InputError, match="have a time and .* do not, between the same stops"):
            ride_from_document(ride_doc(keyframes=kfs))


def test_a_stop_makes_a_timed_keyframe_and_untimed_ones_two_runs():
    kfs = [_kf()] + [_kf(t, pose=[0.05 * (j + 1), 0, 1.5, 0, 0, 0]) for j, t in enumerate((1, None, None))]
    kfs[1]["stop"] = True
    ride = ride_from_document(ride_doc(keyframes=kfs))
    assert runs_of(ride.keyframes) == [[0, 1], [1, 2, 3]]
