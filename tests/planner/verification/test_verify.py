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


# -- the verification by blocks (issue 17) -------------------------------------------------------

#: sha256 of json.dumps(report, sort_keys=True) of car_chicane's track and three tampered ones,
#: recorded with the whole-track verifier of planner 0.8.0 (before the blocks), and again for
#: 0.9.1 (the CPU dispatch pinned at x86-64-v3, `planner.base.dispatch`), 0.10.0 (the track
#: of warm highspy's timing) and 0.10.3 (knot times without cancellation): the blocks give the
#: same reports to the bit. (When the golden
#: tracks are recorded anew, so are these: from `_one_block`, which is that whole-track
#: computation.)
WHOLE_TRACK_REPORTS = {
    "good": "4067ee65a469fd60bd0dddd697e358ef2121ecb5782c7e88b083f07e09519057",
    "tension": "25965381ee2dbcb15facd0224c1f31dddf90e30cf336bef2543505389db36690",
    "scaled": "e8a2e84dd027b06db557786a26550607fd4b1bc73c56f2a3b70bc01598d225db",
    "lengths": "71292e2043f4af1db378442556e1a09c6431f70b34bbdd6d1aa1e98732e95ff3",
}


def _report(track, rig_doc, limits, **kw) -> str:
    import json

    return json.dumps(verify_track(track, rig_doc, limits, **kw), sort_keys=True)


def _one_block(monkeypatch, track, rig_doc, limits) -> str:
    """The report with one block and one range of stops over the whole track: the whole-track
    computation (every window is the track, its ends the track's ends)."""
    import planner.verification.verify as verify

    with monkeypatch.context() as m:
        m.setattr(verify, "RANGE_SAMPLES", 10**9)
        m.setattr(verify, "STOP_RANGE_SAMPLES", 10**9)
        return _report(track, rig_doc, limits, threads=1)


def _set(track, field, k, col, fn):
    a = np.array(getattr(track, field), dtype=float)
    a[k, col] = fn(a[k, col])
    return track.replace(**{field: a})


def test_the_blocks_give_the_whole_track_reports(good, monkeypatch):
    import hashlib

    import planner.verification.verify as verify

    track, rig_doc, limits = good
    tracks = {"good": track, "tension": _set(track, "tensions", 900, 2, lambda x: 5.0),
              "scaled": track.replace(tensions=track.tensions * (1 + 1e-3)), "lengths": _set(track, "lengths", 700, 0, lambda x: x + 1e-5)}
    monkeypatch.setattr(verify, "RANGE_SAMPLES", 1024)  # several blocks on the 3.9 s track
    monkeypatch.setattr(verify, "STOP_RANGE_SAMPLES", 1024)
    for name, tr in tracks.items():
        rep = _report(tr, rig_doc, limits)
        assert hashlib.sha256(rep.encode()).hexdigest() == WHOLE_TRACK_REPORTS[name], name
        assert rep == _one_block(monkeypatch, tr, rig_doc, limits)


@pytest.fixture(scope="module")
def long_track(good):
    """car_chicane's track after a hold of 6192 samples at its first pose: 10107 samples, moving
    across the first block boundary (8192) of the default blocks."""
    track, rig_doc, limits = good
    n = 8192 - 2000
    arrays = {k: np.concatenate([np.repeat(np.asarray(getattr(track, k))[:1], n, axis=0), np.asarray(getattr(track, k))])
              for k in ("p", "q", "v", "omega", "a", "alpha", "lengths", "speeds", "accels", "jerks", "tensions")}
    K = track.n_samples + n
    long = track.replace(t=np.arange(K) / track.rate_hz, segment=np.zeros(0, dtype=int), **arrays)
    assert K > 8192 + 1000 and np.abs(np.asarray(long.speeds)[8185:8200]).max() > 1e-3
    return long, rig_doc, limits


def test_a_cache_threads_and_an_edit_keep_the_report(long_track, monkeypatch):
    """The same report to the bit with one thread or two, with and without a cache, cold and
    warm, and, after an edit of a block in the middle (of the small blocks), from the cache's
    other blocks as from none; the warm runs compute nothing."""
    import planner.base.parallel
    import planner.verification.verify as verify
    from planner.base.cache import ContentCache

    monkeypatch.setattr(planner.base.parallel, "PARALLEL_MIN_SAMPLES", 0)
    track, rig_doc, limits = long_track
    cold = _report(track, rig_doc, limits, threads=1)
    assert _report(track, rig_doc, limits, threads=2) == cold
    cache = ContentCache()
    assert _report(track, rig_doc, limits, cache=cache, threads=2) == cold
    filled = cache.stats()["misses"]
    assert _report(track, rig_doc, limits, cache=cache, threads=1) == cold
    assert cache.stats()["misses"] == filled
    for size in (2048, 8192):  # blocks of 2048 and 8192 (the default): an edit inside one of them
        monkeypatch.setattr(verify, "RANGE_SAMPLES", size)
        monkeypatch.setattr(verify, "STOP_RANGE_SAMPLES", size)
        cache = ContentCache()
        _report(track, rig_doc, limits, cache=cache)
        for edit in (lambda x: x * (1 + 1e-7), lambda x: 5.0):  # passing, failing
            k = 6200 if size < 8192 else 8192 + 300  # inside the block [6144, 8192) of 2048, [8192, K) of 8192
            edited = _set(track, "tensions", slice(k, k + 200), 4, edit)
            before = cache.stats()["misses"]
            assert _report(edited, rig_doc, limits, cache=cache) == _report(edited, rig_doc, limits)
            # that block (its checks and its finiteness) and the ranges of stops that reach it
            assert 0 < cache.stats()["misses"] - before <= 2 + 3


@pytest.mark.parametrize("k", [8191, 8192])
@pytest.mark.parametrize(
    "field, col, fn, expect",
    [
        ("lengths", 0, lambda x: x + 1e-5, {"ik_lengths": (0,), "fk_pose": (0,)}),
        ("lengths", 2, lambda x: x + 1e-3, {"cable_accel": (0,), "cable_jerk": (0, 1)}),
        ("speeds", 4, lambda x: x + 0.5, {"speed_consistency": (0,)}),
        ("p", 2, lambda x: x + 1e-4, {"velocity_consistency": (-1, 1), "ik_lengths": (0,)}),
        ("p", 2, lambda x: x - 10.0, {"floor_clearance": (0,)}),
        ("q", 0, lambda x: x + 1e-3, {"angular_velocity_consistency": (-1, 1)}),
        ("v", 0, lambda x: x + 0.1, {"velocity_consistency": (0,)}),
        ("omega", 1, lambda x: x + 0.1, {"angular_velocity_consistency": (0,)}),
        ("a", 0, lambda x: x + 50.0, {"acceleration_consistency": (0,), "equilibrium": (0,), "rider_onset": (-1, 1)}),
        ("alpha", 2, lambda x: x + 50.0, {"angular_acceleration_consistency": (0,), "equilibrium": (0,)}),
        ("tensions", 3, lambda x: 5.0, {"tension_min": (0,), "equilibrium": (0,), "tension_rate": (0, 1)}),
        ("tensions", 3, lambda x: 9000.0, {"tension_max": (0,)}),
        ("speeds", 0, lambda x: 50.0, {"safe_stop": None, "speed_consistency": (0,)}),
    ],
)
def test_a_sample_corrupted_at_a_block_boundary_is_caught_where_it_is(long_track, monkeypatch, k, field, col, fn, expect):
    """A corrupted sample at the last of the first block (8191) or the first of the second
    (8192) fails each per-sample check that reads it, at that sample (or the neighbours whose
    differences it enters), and the report is that of the whole track, to the bit."""
    import json

    track, rig_doc, limits = long_track
    limits = limits | {"tension_rate_max_N_s": 1e5}
    broken = _set(track, field, k, col, fn)
    rep = _report(broken, rig_doc, limits, threads=2)
    assert rep == _one_block(monkeypatch, broken, rig_doc, limits)
    checks = {c["name"]: c for c in json.loads(rep)["checks"]}
    for name, offsets in expect.items():
        c = checks[name]
        if name != "tension_rate":
            assert not c["ok"], c
        if offsets is not None:
            assert round(c["time_s"] * track.rate_hz) - k in offsets, (name, c)
            if field in ("lengths", "speeds", "tensions") and name in ("ik_lengths", "speed_consistency", "tension_min", "tension_max"):
                assert c["cable"] == col + 1


def test_a_rider_envelope_run_across_block_boundaries_is_measured_whole(long_track, monkeypatch):
    """Runs of G beyond a (tightened) envelope that cross the boundaries of blocks: the same
    longest run and start as over the whole track, for blocks of several sizes."""
    import json

    from planner.model.safety import SafetyFile
    from planner.verification import verify

    track, rig_doc, limits = long_track
    env = SafetyFile().model_dump(mode="json")["envelope"]
    env = env | {"z": {"max": [[0.0, 1.0005], [0.5, 1.0002]], "min": [[0.0, 0.9995]]}, "x": {"max": [[0.0, 0.01]], "min": [[0.0, -0.01]]}}
    rig_doc = rig_doc | {"safety": rig_doc["safety"] | {"envelope": env}}
    whole = _one_block(monkeypatch, track, rig_doc, limits)
    assert {"rider_gx", "rider_gz"} <= {c["name"] for c in json.loads(whole)["checks"] if not c["ok"]}
    for size in (8192, 997, 100, 19):
        monkeypatch.setattr(verify, "RANGE_SAMPLES", size)
        assert _report(track, rig_doc, limits) == whole, size


@pytest.mark.parametrize("tight", [None, "jerk"])
def test_blocks_and_ranges_of_stops_inside_a_long_track_give_its_report(long_track, monkeypatch, tight):
    """Blocks and ranges of stops of 1024 samples on the 10107-sample track: windows of stops
    (the range and the stops' reach each side) that end inside the track on both sides, with
    stops that pass, get long or fail (a tightened jerk limit): the whole track's report."""
    import json

    from planner.verification import verify

    track, rig_doc, limits = long_track
    if tight == "jerk":
        jerk = np.abs(np.gradient(np.gradient(np.asarray(track.speeds), 1e-3, axis=0), 1e-3, axis=0)).max()
        limits = limits | {"cable_jerk_max_m_s3": float(jerk) * 0.8}
    whole = _one_block(monkeypatch, track, rig_doc, limits)
    monkeypatch.setattr(verify, "RANGE_SAMPLES", 1024)
    monkeypatch.setattr(verify, "STOP_RANGE_SAMPLES", 1024)
    assert _report(track, rig_doc, limits) == whole
    stops = json.loads(whole)["safe_stop"]
    assert (stops["failed_samples"] > 0) == (tight == "jerk") and stops["max_stop_time_s"] > 0.05


@pytest.mark.parametrize("K", [8193, 8194, 8196, 8212])
def test_a_last_block_of_a_few_samples_gives_the_whole_track_report(long_track, monkeypatch, K):
    """A track cut so that its last block has 1, 2, 4 or 20 samples (its window reaches back
    into the block before; the dose's last group ends in it or not): the whole track's report."""
    track, rig_doc, limits = long_track
    cut = track.replace(**{k: np.asarray(getattr(track, k))[:K] for k in ("t", "p", "q", "v", "omega", "a", "alpha", "lengths", "speeds",
                                                                          "accels", "jerks", "tensions")})
    assert _report(cut, rig_doc, limits) == _one_block(monkeypatch, cut, rig_doc, limits)


@pytest.mark.parametrize("K", [1, 2])
def test_a_track_of_fewer_than_three_samples_fails_naming_its_samples(good, K):
    """The derivative checks take differences over three samples: a shorter track (one read
    from a file, say) is refused by name, not by a numpy error."""
    track, rig_doc, limits = good
    short = track.replace(**{f: np.asarray(getattr(track, f))[:K] for f in ("t", "p", "q", "v", "omega", "a", "alpha", "lengths", "speeds",
                                                                          "accels", "jerks", "tensions")})
    rep, bad = _failed(short, rig_doc, limits)
    assert not rep["ok"] and bad == {"samples"} and rep["samples"] == K
    check = next(c for c in rep["checks"] if c["name"] == "samples")
    assert check["worst"] == K and check["limit"] == 3
