import json
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.base.errors import InfeasibleError, InputError
from planner.model.ride import ride_from_document
from planner.pipeline.compile import compile_ride
from tests.conftest import RIDES, ROOT, ride_doc

#: Stated bound on jerk-limited / TOPP-RA durations of the sample rides' planned moves (measured
#: at planner 0.5.0 with the rig's own limits: 1.06 chicane, 1.09 coaster, 1.15 aircraft).
JERK_RATIO_MAX = 1.8


@pytest.mark.slow
@pytest.mark.parametrize("name", [p.stem for p in RIDES])
def test_every_sample_ride_compiles_and_verifies(compiled_rides, name):
    c = compiled_rides[name]
    assert c.verification["ok"]
    enforced = [ch for ch in c.verification["checks"] if ch["enforced"]]
    assert all(ch["ok"] for ch in enforced) and len(enforced) >= 15
    tr = c.track
    assert tr.t[0] == 0 and np.allclose(np.diff(tr.t), 1 / tr.rate_hz)
    assert np.all(tr.tensions >= c.limits.tension_min_N) and np.all(tr.tensions <= c.limits.tension_max_N)
    assert np.abs(tr.v[[0, -1]]).max() == 0 and np.abs(tr.speeds[[0, -1]]).max() == 0


def test_paper_ride_symmetries_survive_the_pipeline(compiled_rides):
    tr = compiled_rides["paper_5_3_sine"].track
    for group in ((0, 2, 4), (1, 3, 5), (6, 7, 8)):
        np.testing.assert_allclose(tr.lengths[:, group], np.repeat(tr.lengths[:, group[:1]], 3, axis=1), atol=1e-9)
    assert tr.duration == pytest.approx(10.0)
    # between the ramps the motion is the paper's
    k = (tr.t > 1.0) & (tr.t < 9.0)
    np.testing.assert_allclose(tr.p[k, 2], 1.5 + np.sin(tr.t[k]), atol=1e-12)


def test_optimal_moves_report_their_optimum(compiled_rides):
    segs = compiled_rides["car_chicane"].segments
    moves = [s for s in segs if s.kind == "move"]
    # jerk-limited: never faster than TOPP-RA's optimum of the same path, within the stated factor
    assert moves and all(s.optimal_duration <= s.duration <= JERK_RATIO_MAX * s.optimal_duration for s in moves)
    assert [s.kind for s in segs] == ["hold", "move", "hold"]


def test_authored_times_are_met(compiled_rides):
    c = compiled_rides["car_braking"]
    r = c.ride
    for i, kf in enumerate(r.keyframes):
        if getattr(kf, "t", None) is not None:
            k = int(round(kf.t * c.track.rate_hz))
            np.testing.assert_allclose(c.track.p[k], np.array(kf.pose[:3]), atol=1e-9)


def test_keyframe_outside_workspace_is_named():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.5, 0, 70, 0]}])
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc))
    assert "keyframes[1]" in str(ei.value) and "wrench-feasible" in str(ei.value)
    rep = ei.value.report
    assert rep["keyframe"] == 1 and rep["constraint"] == "tension margin" and rep["value"] < rep["limit"]


def test_length_out_of_range_names_the_cable():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.5, 0, 0, 0], "hold": 1}], limits={"length_max_m": 2.0})
    with pytest.raises(InfeasibleError, match="keyframes\\[0\\]: cable 1 would be 2.5658 m long, beyond length_max_m = 2.0 m") as ei:
        # the first keyframe (here the home pose itself) breaks the ride's tightened range
        compile_ride(ride_from_document(doc))
    assert ei.value.report["cable"] == 1 and ei.value.report["keyframe"] == 0


def test_length_out_of_range_at_a_keyframe():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 0.7, 0, 0, 0]}], limits={"length_min_m": 0.8})
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc))
    rep = ei.value.report
    assert rep["cable"] in range(1, 10) and rep["constraint"] in ("length_min_m", "length_max_m") and rep["keyframe"] == 1


def test_requested_time_too_short_reports_the_minimum():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.4, 0.1, 1.7, 10, 5, 0], "t": 0.3}])
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride_from_document(doc))
    rep = ei.value.report
    assert rep["segment"] == 0 and rep["keyframe"] == 1 and rep["requested_duration_s"] == pytest.approx(0.3)
    assert rep["min_feasible_duration_s"] > 0.3 and rep["time_s"] is not None
    assert rep["constraint"] in ("cable_speed_max_m_s", "cable_accel_max_m_s2", "tension margin")
    assert "at least" in str(ei.value)
    # and the reported minimum is enough... with the authored spline shape it need not be
    # exactly feasible (a different time law), but a generous time is
    doc["keyframes"][1]["t"] = 4 * rep["min_feasible_duration_s"]
    assert compile_ride(ride_from_document(doc)).verification["ok"]


def test_mixed_times_between_stops_are_refused():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.1, 0, 1.5, 0, 0, 0], "t": 2}, {"pose": [0.2, 0, 1.5, 0, 0, 0]}])
    with pytest.raises(InputError, match="all or none"):
        compile_ride(ride_from_document(doc))


def test_hold_until_a_later_time_and_arrival_too_late():
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0, 1.5, 0, 0, 0], "t": 5.0, "stop": True}])
    c = compile_ride(ride_from_document(doc))
    assert c.track.duration == pytest.approx(5.0, abs=1e-2)
    doc = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0, 1.5, 0, 0, 0], "t": 0.05, "stop": True}])
    with pytest.raises(InfeasibleError):
        compile_ride(ride_from_document(doc))


def test_tighter_margin_is_slower_or_equal():
    base = ride_doc(keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0.2, 1.9, 10, 5, 5]}])
    a = compile_ride(ride_from_document(base | {"planning": {"tension_margin_N": 0.0}})).track.duration
    b = compile_ride(ride_from_document(base | {"planning": {"tension_margin_N": 40.0}})).track.duration
    assert a <= b + 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("key", ["cable_speed_max_m_s", "cable_accel_max_m_s2", "tension_max_N", "tension_min_N"])
def test_loosening_a_limit_never_lengthens_a_ride(compiled_rides, key):
    """Ride level: the chicane (time-optimal) with one limit loosened by 30 %."""
    from planner.model.safety import SafetyOverride, effective_safety

    c = compiled_rides["car_chicane"]
    value = getattr(c.limits, key)
    looser = value / 1.3 if key == "tension_min_N" else value * 1.3
    doc = c.ride.model_dump(mode="json")
    doc["limits"] = doc["limits"] | {key: looser}
    # a ride may loosen a limit only as far as the rig file allows (ride_limits_widest); the
    # faster ride may leave the default rider envelope: that is not what is tested here
    from planner.rigs.loading import load_rig

    from planner.model.limits import loosened

    base = load_rig(c.ride.rig).to_json_dict()
    if loosened(key, looser, base["limits"][key]):  # looser than the machine itself: the rig must allow it
        base["ride_limits_widest"] = {key: looser}
    base_rig = load_rig(base)
    wide = base_rig.file.safety.model_copy(update={"max_ride_envelope_scale": 3.0})
    rig = base_rig.with_safety(effective_safety(wide, SafetyOverride(envelope_scale=3.0))[0])
    loose = compile_ride(ride_from_document(doc), rig=rig)
    assert loose.track.duration <= c.track.duration
    assert loose.verification["ok"]


@pytest.mark.parametrize("name", [p.stem for p in RIDES])
def test_sample_rides_are_jerk_limited_within_the_stated_factor(compiled_rides, name):
    c = compiled_rides[name]
    jerk = next(x for x in c.verification["checks"] if x["name"] == "cable_jerk")
    assert jerk["enforced"] and jerk["ok"] and jerk["worst"] <= c.limits.cable_jerk_max_m_s3
    for s in c.segments:
        if s.kind == "move" and not s.authored:
            assert s.optimal_duration <= s.duration <= JERK_RATIO_MAX * s.optimal_duration
            assert s.describe()["timing"] == "jerk-limited"


FAST = [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0, 1.5, 0, 0, 0], "t": 0.6}, {"pose": [0.3, 0, 1.5, 0, 0, 0], "t": 2.0},
        {"pose": [0.0, 0, 1.5, 0, 0, 0], "t": 4.0}]


def test_authored_jerk_violation_names_the_jerk_and_the_minimum():
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(ride_doc(keyframes=FAST[:2])))
    rep = e.value.report
    assert rep["constraint"] == "cable_jerk_max_m_s3" and rep["value"] > rep["limit"] == 50.0 and rep["cable"]
    assert rep["segment"] == 0 and rep["keyframe"] == 1
    assert 0.6 < rep["min_feasible_duration_s"] < 2.0
    assert "cable_jerk_max_m_s3" in str(e.value) and "needs at least" in str(e.value)


def test_stretch_slows_only_the_infeasible_segment_and_reports_it():
    doc = ride_doc(keyframes=[FAST[0], FAST[1] | {"stop": True}, FAST[3] | {"stop": True}], planning={"stretch_infeasible": True})
    c = compile_ride(ride_from_document(doc))
    moves = [s for s in c.segments if s.kind == "move"]
    first, second = moves
    assert first.stretch > 1.0 and first.describe()["timing"] == "authored, stretched"
    assert first.duration == pytest.approx(0.6 * first.stretch)
    assert second.stretch == 1.0 and second.duration == pytest.approx(4.0 - 0.6)  # keeps its authored length
    assert c.duration == pytest.approx(4.0 + first.duration - 0.6, abs=1.0 / c.track.rate_hz)
    assert c.verification["ok"]
    # the smallest stretch: 1 % less breaks a limit
    from planner.pipeline.checks import timed_violations
    from planner.pipeline.context import Context, Place
    from planner.trajectory.scaling import TimeScaling

    assert timed_violations(Context(c.rig, c.limits, c.ride.planning), first.path,
                            TimeScaling.stretched(first.path.s_end, first.stretch / 1.01), Place(0, (0, 1)))


def _threaded_and_serial(doc, monkeypatch):
    """compile_ride of `doc` with one thread and with two (every per-sample step split too):
    the compiled rides, or the errors."""
    import planner.base.parallel

    monkeypatch.setattr(planner.base.parallel, "PARALLEL_MIN_SAMPLES", 0)
    out = []
    for n in (1, 2):
        try:
            out.append(compile_ride(ride_from_document(doc), threads=n))
        except (InfeasibleError, InputError) as exc:
            out.append(exc)
    return out


def test_threads_change_nothing(monkeypatch, tmp_path):
    """The planning threads run the costly steps ahead (guessing what a planned move or an
    authored check returns); the track must be byte for byte the serial one, also where the
    guesses are wrong: an untimed planned move, then an authored run (its start depends on the
    move's real duration), a stretched segment and a PTP move."""
    from planner.export import write_bundle

    doc = ride_doc(
        keyframes=[
            {"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0]}, {"pose": [0.1, -0.1, 1.5, 0, 2, 4], "stop": True},
            {"pose": [0.0, 0.1, 1.6, 0, 0, 0], "t": 4.0}, {"pose": [0.2, 0.0, 1.5, 3, 0, 0], "t": 6.0, "stop": True},
            FAST[0] | {"t": 7.0, "stop": True}, FAST[1] | {"t": 7.6, "stop": True},
            {"pose": [0.1, 0.1, 1.55, 0, 0, 5], "interpolation": "ptp"}, {"pose": [0.0, 0.0, 1.6, 0, 0, 0], "t": 12.0, "stop": True},
        ],
        planning={"stretch_infeasible": True},
    )
    one, two = _threaded_and_serial(doc, monkeypatch)
    assert [s.describe() for s in one.segments] == [s.describe() for s in two.segments]
    assert any(s.stretch > 1 for s in one.segments) and any(s.kind == "ptp" for s in one.segments)
    files = [write_bundle(c.bundle, tmp_path / f"{n}.mcap").read_bytes() for n, c in (("one", one), ("two", two))]
    assert files[0] == files[1]


@pytest.mark.parametrize("keyframes", [
    [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0, 1.5, 0, 0, 0], "stop": True}, {"pose": [0.4, 0.1, 1.7, 10, 5, 0], "t": 0.3}],
    [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0, 1.5, 0, 0, 0], "t": 0.05, "stop": True}],
    [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0, 1.5, 0, 0, 0], "stop": True}, FAST[0] | {"t": 5.0}, FAST[1] | {"t": 5.6}],
    # raised in the dry pass (a PTP move it waits for), then again in the real one
    [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0.1, 1.7, 10, 5, 0], "interpolation": "ptp", "t": 0.1}],
])
def test_threads_raise_the_serial_error(monkeypatch, keyframes):
    one, two = _threaded_and_serial(ride_doc(keyframes=keyframes), monkeypatch)
    assert isinstance(one, InfeasibleError) and type(two) is type(one)
    assert str(one) == str(two) and one.report == two.report


@pytest.fixture
def planners_ahead(monkeypatch):
    """The `_Ahead` of every threaded build in the test, to read its counts."""
    import planner.pipeline.segments as pl

    made = []

    class Counted(pl._Ahead):
        def __init__(self, pool):
            super().__init__(pool)
            made.append(self)

    monkeypatch.setattr(pl, "_Ahead", Counted)
    return made


def test_planning_ahead_takes_every_step_from_its_thread(planners_ahead):
    """Planned moves closed by an arrival time, then authored runs: the dry pass foresees every
    costly step, so the real pass computes none of them itself."""
    doc = ride_doc(keyframes=[
        {"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0]}, {"pose": [0.1, -0.1, 1.5, 0, 2, 4], "t": 3.0, "stop": True},
        {"pose": [0.0, 0.1, 1.6, 0, 0, 0], "t": 5.0}, {"pose": [0.2, 0.0, 1.5, 3, 0, 0], "t": 7.0, "stop": True},
        {"pose": [0.0, 0.0, 1.6, 0, 0, 0], "t": 10.0, "stop": True},
    ])
    c = compile_ride(ride_from_document(doc), threads=2)
    assert [(s.kind, s.authored) for s in c.segments] == [("move", False), ("hold", True), ("move", True), ("move", True)]
    (ahead,) = planners_ahead
    assert (ahead.taken, ahead.computed) == (3, 0)


@pytest.mark.parametrize("after", ["nothing", "ptp", "to_home"])
def test_untimed_chains_are_planned_ahead(planners_ahead, after):
    """Untimed stops one after the other: each start time depends on the moves before it, which
    the dry pass can only guess; the moves do not (times only name places in errors), so every
    one comes from its thread. A PTP move or the return home after them is computed in place."""
    pts = [[0.2, 0.1, 1.6, 5, 3, 0], [0.1, -0.1, 1.5, 0, 2, 4], [0.0, 0.1, 1.6, 0, 0, 0], [0.2, 0.0, 1.5, 3, 0, 0]]
    kfs = [{"pose": [0, 0, 1.5, 0, 0, 0]}] + [{"pose": p, "stop": True} for p in pts]
    if after == "ptp":
        kfs.append({"pose": [0.1, 0.1, 1.55, 0, 0, 5], "interpolation": "ptp"})
    doc = ride_doc(keyframes=kfs, **({"transitions": {"to_home": True}} if after == "to_home" else {}))
    c = compile_ride(ride_from_document(doc), threads=2, verify=False)
    assert sum(s.kind == "move" for s in c.segments) == len(pts)
    (ahead,) = planners_ahead
    assert (ahead.taken, ahead.computed) == (len(pts), 0 if after == "nothing" else 1)


def test_sampled_tensions_are_the_tracks_own_and_infeasibility_is_named(compiled_rides):
    """Tensions come with the samples, from the path's geometry: the same problem as posed from
    the track's own arrays (to rounding). Where no tensions exist, the error names the segment
    and the first such time."""
    from dataclasses import replace

    from planner.pipeline.sampling import distribute_tensions, sample_segments

    c = compiled_rides["car_chicane"]
    segs = list(c.segments)
    t_ref = c.planning["tension_reference_N"]
    margin = c.planning["tension_margin_N"]
    tr = sample_segments(c.rig, segs, c.track.rate_hz, limits=c.limits, margin=margin, t_ref=t_ref)
    np.testing.assert_array_equal(tr.tensions, c.track.tensions)  # what the compile exported
    again = distribute_tensions(c.rig, c.limits, tr.replace(tensions=np.zeros_like(tr.tensions)), segs, margin=margin, t_ref=t_ref)
    np.testing.assert_allclose(again.tensions, tr.tensions, rtol=0, atol=1e-8)
    # a tension ceiling below what holds the platform up: infeasible from the first sample on
    low = replace(c.limits, tension_max_N=150.0)
    with pytest.raises(InfeasibleError) as e:
        sample_segments(c.rig, segs, c.track.rate_hz, limits=low, margin=0.0, t_ref=t_ref)
    rep = e.value.report
    assert rep["constraint"] == "tension bounds" and rep["segment"] == 0 and rep["time_s"] == 0.0
    assert "no tensions within [20.0, 150.0] N" in str(e.value)


GOLDEN = json.loads((ROOT / "tests" / "data" / "golden_tracks.json").read_text())


@pytest.mark.slow
@pytest.mark.parametrize("name", [p.stem for p in RIDES])
def test_every_sample_ride_gives_its_golden_track(compiled_rides, name):
    """The sample rides' MCAP bytes are those recorded in tests/data/golden_tracks.json (update
    them in the commit that bumps the planner version, with the reason)."""
    import hashlib

    from planner import __version__

    data = mcap_bytes_of(compiled_rides[name])
    got = hashlib.sha256(data).hexdigest()
    assert GOLDEN["planner_version"] == __version__, "golden tracks recorded for another planner version: record them anew"
    assert got == GOLDEN["sha256"][name], (
        f"{name}: the MCAP bytes changed (recorded with {GOLDEN['recorded_with']}); a change of behaviour needs a planner "
        "version bump and new golden hashes")


_FORKS: list[int] = []
os.register_at_fork(after_in_parent=lambda: _FORKS.append(1))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["roller_coaster_crest", "ptp_tour"])
def test_a_compile_in_forked_processes_gives_the_golden_track_and_report(compiled_rides, name, monkeypatch):
    """`processes=True` (the CLI's default): the planned moves, the ride-spanning checks and
    the verification in forked workers (planned and authored moves, a PTP tour; every
    per-sample step split, as for a long ride). The same bytes as the golden track, the same
    report as in threads."""
    import hashlib

    import planner.base.parallel as parallel
    from planner.model.ride import load_ride

    monkeypatch.setattr(parallel, "PARALLEL_MIN_SAMPLES", 1000)
    forks = len(_FORKS)
    forked = compile_ride(load_ride(ROOT / "rides" / f"{name}.yaml"), threads=2, processes=True)
    assert len(_FORKS) - forks == 3 * 2  # two workers each: the timing, the ride-spanning checks, the verification
    assert hashlib.sha256(mcap_bytes_of(forked)).hexdigest() == GOLDEN["sha256"][name]
    assert forked.verification == compiled_rides[name].verification


def mcap_bytes_of(compiled) -> bytes:
    from planner.export import bundle_mcap_bytes

    return bundle_mcap_bytes(compiled.bundle)


LOOSENABLE = ("cable_speed_max_m_s", "cable_accel_max_m_s2", "cable_jerk_max_m_s3", "tension_max_N", "tension_min_N")
#: Planned durations are optimal to the jerk-limited stage's own convergence (its SLP stops
#: once an iteration gains less than this share): the looser ride may not be longer by more.
LOOSENING_TOL = 2e-3


@pytest.mark.slow
@settings(max_examples=10, deadline=None, derandomize=True)
@given(key=st.sampled_from(LOOSENABLE), factor=st.floats(1.02, 1.6), seed=st.integers(0, 3))
def test_loosening_any_limit_never_lengthens_a_planned_ride(rig, key, factor, seed):
    from tests.random_rides import random_ride

    doc = random_ride(rig, 500 + seed, "spline", rate_hz=50.0, n=(3, 4))
    doc["keyframes"] = [{"pose": k["pose"]} for k in doc["keyframes"]]  # one planned segment
    tight = compile_ride(ride_from_document(doc | {"limits": {key: getattr(rig.limits, key) / 1.6 if key != "tension_min_N" else 60.0}}), threads=1)
    value = getattr(tight.limits, key)
    looser = value / factor if key == "tension_min_N" else min(value * factor, getattr(rig.limits, key))
    loose = compile_ride(ride_from_document(doc | {"limits": {key: looser}}), threads=1)
    assert loose.duration <= tight.duration * (1 + LOOSENING_TOL) + 1.0 / tight.track.rate_hz


UNRESOLVED = json.loads((ROOT / "tests" / "data" / "unresolved_moves.json").read_text())


def _unresolved(name: str, **ride):
    from planner.rigs.loading import rig_from_document

    doc = UNRESOLVED[name]
    return compile_ride(ride_from_document(doc["ride"] | ride), rig=rig_from_document(doc["rig"]), threads=1)


def test_a_planned_move_the_output_rate_does_not_resolve_is_timed_again_from_a_later_rung():
    """A random rig's move at 50 Hz (tests/data/unresolved_moves.json): its jerk-limited timing's
    s̈ dips and recovers within two knots 0.021 s apart (0.04 → −1.07 → 0.28) where a limit is
    at its bound. Each limit holds, but the samples' accelerations miss the differences of their
    velocities (0.05 m/s² against 0.006 allowed), and 0.10.4 refused the ride as a planner
    defect. The compile now plans such a move again from a later rung of the retry ladder (the
    third, where 0.10.4's ladder would have gone through the first two) until its samples
    verify, and the track's planning says so."""
    c = _unresolved("planned")
    assert c.bundle.verified
    assert c.planning["replanned_moves"] == [{"segment": 0, "kind": "move", "retry_rung": 3}]
    assert {k["name"]: k["ok"] for k in c.verification["checks"]}["acceleration_consistency"]
    # the same ride at 200 Hz resolves the first timing: nothing is planned again
    c200 = _unresolved("planned", output_rate_hz=200.0)
    assert c200.bundle.verified and "replanned_moves" not in c200.planning and c200.segments[0].stats["rung"] == 0


def test_ptp_moves_whose_jerk_phases_the_output_rate_does_not_resolve_get_a_lower_jerk():
    """Another random rig's ride at 50 Hz: two rest-to-rest PTP moves meet at t = 10.2225 s with
    jerk phases of 12 ms (its jerk limit is high beside its acceleration limit), and the sample at
    10.22 s missed its velocities' differences by 0.2 m/s² (0.002 allowed). The PTP move is
    planned again with a lower jerk and verifies: on 0.10.8 from a quarter of the jerk (at half it
    still missed); from 0.11.0, whose PTP moves get their limits raised back as far as their checks
    pass, at a sixteenth (rung 4, its jerk phases at least 40 ms)."""
    c = _unresolved("ptp")
    assert c.bundle.verified
    assert c.planning["replanned_moves"] == [{"segment": 5, "kind": "ptp", "retry_rung": 4}]
    jerk = c.segments[5].path.key[7][0]  # (its own retries may lower all its limits further)
    assert c.segments[5].kind == "ptp" and jerk <= 0.0625 * c.limits.cable_jerk_max_m_s3 * c.ride.planning.limit_fraction * (1 + 1e-12)


def test_a_ride_shorter_than_two_sample_intervals_is_refused_naming_the_rate():
    doc = {"format": "vss-ride/1", "name": "blink", "rig": "williams2007", "output_rate_hz": 100,
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0], "hold": 0.0099}]}
    with pytest.raises(InputError) as ei:
        compile_ride(ride_from_document(doc), threads=1)
    assert ei.value.location == "output_rate_hz" and "2 samples" in str(ei.value) and "at least 3" in str(ei.value)
    doc["keyframes"][0]["hold"] = 0.0101
    c = compile_ride(ride_from_document(doc), threads=1)
    assert c.bundle.verified and c.track.t.size == 3


TINY_PTP = {"format": "vss-ride/1", "name": "random-any-20238", "rig": "williams2007", "output_rate_hz": 250.0,
            "planning": {"limit_fraction": 1.0, "jerk_fraction": 1.0},
            "keyframes": [{"pose": [-0.1549, 0.1412, 1.0823, 0.3549, 7.5133, -7.2218], "t": 0.0},
                          {"pose": [-0.1514, -0.3088, 1.0672, -0.5995, 11.9673, -0.3478], "t": 5.526},
                          {"pose": [-0.3984, -0.1431, 1.4475, 9.4738, 6.7983, 11.5717], "interpolation": "ptp", "t": 10.129},
                          {"pose": [-0.3985, -0.1430, 1.447499, 9.4737, 6.798301, 11.571701], "interpolation": "ptp"},
                          {"pose": [0.3011, 0.1711, 1.8893, 4.5414, 3.498, 11.0636], "hold": 1.468, "t": 15.199},
                          {"pose": [0.2727, -0.3842, 1.5305, -9.3386, -5.9414, 8.3026], "t": 19.985}]}


def test_a_tiny_ptp_move_is_planned_again_until_the_output_rate_resolves_it():
    """A random ride's PTP move of 0.1 mm and 1e-4° (edge-case hunt, 0.10.5): jerk phases and
    little else, 4 ms at full jerk, so its samples at 250 Hz missed their angular velocities'
    differences by 0.007 rad/s² (0.002 allowed) even at 1/16 of the jerk, 0.10.5's last PTP
    rung, and the ride was refused as a planner defect. A move planned again now also keeps its
    jerk phases at least `moves.MIN_PHASE_S` long (doubling per pass): it verifies at once."""
    from planner.pipeline.moves import MIN_PHASE_S

    c = compile_ride(ride_from_document(TINY_PTP), threads=1)
    assert c.bundle.verified
    assert c.planning["replanned_moves"] == [{"segment": 2, "kind": "ptp", "retry_rung": 2}]
    traj = c.segments[2].path.traj  # the coordinate that sets the duration has phases of at least MIN_PHASE_S
    longest = max(range(4), key=lambda i: abs(traj.profiles[0][i].p[-1] - traj.profiles[0][i].p[0]) / (1.0 if i < 3 else 0.6))
    phases = np.asarray(traj.profiles[0][longest].t)
    assert phases[phases > 1e-9].min() >= MIN_PHASE_S * (1 - 1e-9)  # (Ruckig leaves phases of 1e-14 s between some)


def test_an_authored_motion_the_output_rate_does_not_resolve_is_refused_naming_it():
    """An edge-case hunt's ride on a random rig (tests/data/unresolved_moves.json "sine"): a
    0.2 s sine at 60 rad/s, stretched to 0.34 s, sampled at 20 Hz after a hold of 40 ms. Its
    samples' accelerations miss their velocities' differences, and 0.10.5 called that a planner
    defect; it is the motion as authored, refused naming the motion and what to change (as a
    sampled motion's quantisation is). Whether 20 Hz resolves it depends on where the samples
    fall on the sine (after a hold of 0.01–0.03 s it verifies): the hold fixes that phase (0.10.8's
    ride reached the sine through three moves, and 0.11.0's faster PTP move among them moved it)."""
    with pytest.raises(InfeasibleError) as ei:
        _unresolved("sine")
    r = ei.value.report
    assert r["kind"] == "samples unresolved at the output rate" and r["segment"] == 1 and r["keyframe"] == 1
    assert r["constraint"] in ("acceleration_consistency", "angular_acceleration_consistency") and r["value"] > r["limit"]
    assert str(ei.value).startswith("segment 1 (the motion, keyframes[1]): its sines vary faster than 20 Hz resolves")
    assert "lower its omega_rad_s, or raise output_rate_hz" in str(ei.value)
    assert _unresolved("sine", output_rate_hz=200.0).bundle.verified  # (at 200 Hz the same motion verifies)


def test_a_stretch_at_limit_fraction_one_keeps_a_hair_below_the_limits():
    """An edge-case hunt's ride on a random rig (tests/data/unresolved_moves.json "stretched"):
    `limit_fraction: 1.0` and a sine stretched to meet a tightened cable speed limit of 0.341
    m/s. The stretch's closed form took the peak at its checked instants, and between them the
    speed reached 0.341001 m/s at 999.9 Hz: 0.10.7 called the verifier's refusal a planner
    defect. A stretch now plans to at most `checks.STRETCH_FRACTION_MAX` of a limit."""
    from planner.pipeline.checks import STRETCH_FRACTION_MAX

    c = _unresolved("stretched")
    assert c.bundle.verified and c.ride.planning.limit_fraction == 1.0
    motion = c.segments[3]
    assert motion.kind == "motion" and motion.stretch > 1.0
    speed = {k["name"]: k for k in c.verification["checks"]}["cable_speed"]
    assert speed["ok"] and speed["worst"] <= STRETCH_FRACTION_MAX * 0.341 * (1 + 1e-4)
