"""Deliberately broken tracks must fail verification, each with the right check named."""

import numpy as np
import pytest

from planner.verification.verify import verify_track


@pytest.fixture(scope="module")
def good(request):
    from planner.model.ride import load_ride
    from planner.pipeline.compile import compile_ride
    from tests.conftest import ROOT

    c = compile_ride(load_ride(ROOT / "rides" / "car_chicane.yaml"))
    return c.track, c.rig.to_json_dict(), c.limits.to_dict()


def _failed(track, rig_doc, limits):
    rep = verify_track(track, rig_doc, limits)
    return rep, {c["name"] for c in rep["checks"] if not c["ok"]}


def test_good_track_passes(good):
    rep, bad = _failed(*good)
    assert rep["ok"] and not bad


def _tamper(track, field, fn):
    a = getattr(track, field).copy()
    fn(a)
    return track.replace(**{field: a})


@pytest.mark.parametrize(
    "field, fn, expect",
    [
        ("tensions", lambda a: a.__setitem__((500, 3), 5.0), {"tension_min", "equilibrium"}),
        ("tensions", lambda a: a.__setitem__((500, 3), 9000.0), {"tension_max", "equilibrium"}),
        ("tensions", lambda a: a.__imul__(1.001), {"equilibrium"}),
        ("lengths", lambda a: a.__setitem__((700, 0), a[700, 0] + 1e-5), {"ik_lengths", "fk_pose", "cable_accel"}),
        ("p", lambda a: a.__setitem__((300, 2), a[300, 2] + 1e-4), {"ik_lengths", "fk_pose", "velocity_consistency"}),
        ("speeds", lambda a: a.__setitem__((400, 5), a[400, 5] + 0.5), {"speed_consistency"}),
        ("v", lambda a: a.__setitem__((-1, 0), 0.1), {"rest_at_ends"}),
        ("v", lambda a: a.__setitem__((600, 0), a[600, 0] + 0.1), {"velocity_consistency"}),
        ("a", lambda a: a.__imul__(1.05), {"acceleration_consistency", "equilibrium"}),
        ("alpha", lambda a: a.__iadd__(0.5), {"angular_acceleration_consistency", "equilibrium"}),
        ("t", lambda a: a.__setitem__(10, a[10] + 1e-4), {"time_base"}),
        ("tensions", lambda a: a.__setitem__((10, 0), np.nan), {"finite"}),
    ],
)
def test_broken_tracks_fail(good, field, fn, expect):
    track, rig_doc, limits = good
    rep, bad = _failed(_tamper(track, field, fn), rig_doc, limits)
    assert not rep["ok"]
    assert expect <= bad, bad


def test_limits_are_checked_against_the_samples(good):
    track, rig_doc, limits = good
    worst_speed = next(c for c in verify_track(track, rig_doc, limits)["checks"] if c["name"] == "cable_speed")["worst"]
    rep, bad = _failed(track, rig_doc, limits | {"cable_speed_max_m_s": 0.9 * worst_speed})
    assert bad == {"cable_speed", "safe_stop"}  # a stop starts at the sample's (too high) speed
    failed = next(c for c in rep["checks"] if c["name"] == "cable_speed")
    assert failed["cable"] in range(1, 10) and failed["time_s"] is not None and failed["margin"] < 0
    assert "FAILED" in failed["message"] and "cable" in failed["message"]
    rep, bad = _failed(track, rig_doc, limits | {"length_max_m": 2.0})
    assert "length_max" in bad


def test_threaded_verification_gives_the_same_report(good, monkeypatch):
    """FK and the safety checks run in threads on long tracks: the report must not change,
    check order included, whether they pass or fail."""
    import json

    import planner.base.parallel

    monkeypatch.setattr(planner.base.parallel, "PARALLEL_MIN_SAMPLES", 0)
    track, rig_doc, limits = good
    broken = _tamper(track, "lengths", lambda a: a.__setitem__((700, 0), a[700, 0] + 1e-5))
    for tr in (track, broken):
        reports = [json.dumps(verify_track(tr, rig_doc, limits, threads=n), sort_keys=True) for n in (1, 2)]
        assert reports[0] == reports[1]
    # the order of the serial verifier before the threads came (a car_chicane track has no
    # tension-rate limit)
    assert [c["name"] for c in json.loads(reports[0])["checks"]] == [
        "finite", "time_base", "ik_lengths", "fk_pose", "length_min", "length_max", "cable_speed", "cable_accel", "cable_jerk",
        "speed_consistency", "velocity_consistency", "angular_velocity_consistency", "acceleration_consistency",
        "angular_acceleration_consistency", "rest_at_ends", "tension_min", "tension_max", "equilibrium", "rider_gx", "rider_gy",
        "rider_gz", "rider_onset", "msdv_x", "msdv_y", "msdv_z", "cable_cable_clearance", "cable_body_clearance",
        "floor_clearance", "ceiling_clearance", "safe_stop"]


@pytest.mark.parametrize("threads", [1, 2])
def test_verification_by_ranges_gives_the_same_report(good, monkeypatch, threads):
    """FK, equilibrium and interference run over ranges of samples, safe stops over ranges of
    moving samples, and the facet checks of the stops in blocks (bounded memory on long
    tracks): the report is the same, to the bit, for any ranges, passing or failing."""
    import json

    import planner.verification.safestop as safestop
    import planner.verification.verify as verify

    track, rig_doc, limits = good
    broken = _tamper(track, "tensions", lambda a: a.__setitem__((900, 2), 5.0))
    tracks = (track, broken, track.replace(tensions=track.tensions * (1 + 1e-3)))
    whole = [json.dumps(verify_track(tr, rig_doc, limits, threads=threads), sort_keys=True) for tr in tracks]
    assert track.n_samples > 2000
    monkeypatch.setattr(verify, "RANGE_SAMPLES", 997)  # not a multiple of COHERENCE_STRIDE
    monkeypatch.setattr(verify, "STOP_RANGE_SAMPLES", 613)
    monkeypatch.setattr(safestop, "TENSION_BLOCK", 37)
    assert len(verify.sample_ranges(track.n_samples)) > 2
    ranged = [json.dumps(verify_track(tr, rig_doc, limits, threads=threads), sort_keys=True) for tr in tracks]
    assert ranged == whole
    assert not json.loads(ranged[1])["ok"] and not json.loads(ranged[2])["ok"]


def test_repeated_samples_computed_once_give_the_same_report(good, monkeypatch):
    """Samples that repeat the one before bit for bit (holds) are computed once for FK,
    equilibrium, interference and the stops' statics: the report is the same, to the bit, as
    with every sample computed, for a track with holds, a tampered one inside a hold, and one
    whose hold differs from the sample before by the sign of a zero only."""
    import json

    from planner.verification import stop_statics, verify

    track, rig_doc, limits = good
    same = verify._repeats([np.asarray(getattr(track, k), dtype=float) for k in ("p", "q", "v", "tensions")], track.n_samples)
    assert same.sum() > 100  # the ride has holds
    k = int(np.flatnonzero(same)[len(np.flatnonzero(same)) // 2])
    v = np.array(track.v, dtype=float)
    v[k:, :][v[k:, :] == 0.0] = -0.0
    tracks = (track, _tamper(track, "tensions", lambda a: a.__setitem__((k, 4), 5.0)), track.replace(v=v))
    once = [json.dumps(verify_track(tr, rig_doc, limits), sort_keys=True) for tr in tracks]
    monkeypatch.setattr(verify, "_repeats", lambda arrays, K: np.zeros(K, dtype=bool))
    real = stop_statics.stop_statics
    monkeypatch.setattr(stop_statics, "stop_statics", lambda rig, *a: stop_statics.distinct_stop_statics(rig, *a))
    every = [json.dumps(verify_track(tr, rig_doc, limits), sort_keys=True) for tr in tracks]
    assert real is not stop_statics.stop_statics
    assert once == every
    assert not json.loads(once[1])["ok"]


def test_threaded_verification_raises_in_the_serial_order_and_leaves_no_thread(good, monkeypatch):
    """A malformed limits document breaks a plain check and the safe stops; the error is the
    same with one thread and with two, and no verification thread outlives the call."""
    import threading

    import planner.base.parallel

    monkeypatch.setattr(planner.base.parallel, "PARALLEL_MIN_SAMPLES", 0)
    track, rig_doc, limits = good
    bad = {k: v for k, v in limits.items() if k != "cable_speed_max_m_s"}
    errors = []
    for n in (1, 2):
        with pytest.raises(KeyError) as e:
            verify_track(track, rig_doc, bad, threads=n)
        errors.append(e.value.args)
    assert errors[0] == errors[1] == ("cable_speed_max_m_s",)
    assert not [th for th in threading.enumerate() if th.name.startswith("vss")]


def test_orientation_differences_match_scipy():
    """The verifier's quaternion algebra for q1 ⊗ q0⁻¹ against scipy's Rotation: random pairs,
    neighbours 1e-4 rad apart, and the same rotation given with the opposite sign."""
    from scipy.spatial.transform import Rotation

    from planner.verification.verify import _relative_rotvecs

    rng = np.random.default_rng(5)
    q0 = Rotation.random(2000, random_state=3).as_quat()
    near = (Rotation.from_rotvec(rng.normal(size=(2000, 3)) * 1e-4) * Rotation.from_quat(q0)).as_quat()
    for q1 in (Rotation.random(2000, random_state=4).as_quat(), near, -near, -q0):
        want = (Rotation.from_quat(q1) * Rotation.from_quat(q0).inv()).as_rotvec()
        np.testing.assert_allclose(_relative_rotvecs(q1, q0), want, rtol=0, atol=1e-12)
