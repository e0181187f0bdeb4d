"""The planner plans what the verifier enforces: rider envelope, onset, safe stops, dose; an
authored segment that breaks a check fails before sampling with its minimum duration; each
planning check is at least as strict as the verifier's check it serves."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from planner.base.errors import InfeasibleError
from planner.model.ride import ride_from_document
from planner.pipeline import compile_ride
from tests.random_rides import random_ride


def test_an_untimed_spline_ride_stays_in_the_rider_envelope(rig):
    """Random spline ride 1 broke the rider envelope (Gy below −0.8 g) when the timing planned
    the cables only; planned within the envelope's sustained levels it verifies."""
    c = compile_ride(ride_from_document(random_ride(rig, 1, "spline", rate_hz=200.0)), threads=1)
    assert c.bundle.verified
    peak = c.verification["safety"]["peak_g"]
    assert max(abs(v) for v in peak["y"]) <= 0.4 + 0.02 and max(abs(v) for v in peak["x"]) <= 0.5 + 0.02


@pytest.mark.parametrize("i", [6, 11, 14])
def test_short_moves_at_a_coarse_output_rate_verify(i):
    """Tiny planned moves at 50 Hz failed 'acceleration matches the velocities': the jerk-limited
    LP's s̈ chattered at the grid's own frequency (its node equations leave an alternating s̈
    free); the total variation in its objective removes that."""
    doc = {"format": "vss-ride/1", "name": f"tiny-{i}", "rig": "williams2007", "output_rate_hz": 50,
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.05 + 0.001 * i, 0.0, 1.5, 0, 0, 0]}]}
    assert compile_ride(ride_from_document(doc), threads=1).bundle.verified


FAST_AUTHORED = {"format": "vss-ride/1", "name": "fast", "output_rate_hz": 100,
                 "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.25, 0, 1.5, 0, 0, 0], "t": 0.62}]}


def test_an_authored_segment_without_a_safe_stop_fails_early_with_its_minimum_duration():
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(FAST_AUTHORED))
    rep = e.value.report
    assert rep["kind"] == "authored timing infeasible" and rep["segment"] == 0 and rep["keyframe"] == 1
    assert "safe stop" in {v["constraint"] for v in rep["violations"]}
    assert 0.62 < rep["min_feasible_duration_s"] < 0.7 and rep["stretch_factor"] == pytest.approx(rep["min_feasible_duration_s"] / 0.62)
    assert "failed verification" not in str(e.value) and "needs at least" in str(e.value)
    # the minimum is one: the keyframe at that time verifies; played stretched, it verifies too
    doc = FAST_AUTHORED | {"keyframes": [FAST_AUTHORED["keyframes"][0], FAST_AUTHORED["keyframes"][1] | {"t": rep["min_feasible_duration_s"]}]}
    assert compile_ride(ride_from_document(doc)).bundle.verified
    stretched = compile_ride(ride_from_document(FAST_AUTHORED | {"planning": {"stretch_infeasible": True}}))
    assert stretched.bundle.verified and stretched.segments[0].stretch == pytest.approx(rep["stretch_factor"])


#: Found by random rides over every option of the ride format (not the suite's generator):
#: an authored segment played stretched, its stretch at the very speed limit (the samples passed
#: it by 1.5e-6 m/s and lost 3 safe stops); a planned move on a coarse grid.
STRETCHED = {"format": "vss-ride/1", "name": "fuzz-1011", "output_rate_hz": 100.0,
             "limits": {"cable_speed_max_m_s": 0.282, "cable_accel_max_m_s2": 1.967},
             "planning": {"limit_fraction": 0.7957101680264299, "grid_points": 180, "stretch_infeasible": True},
             "keyframes": [{"pose": [-0.3907, 0.1854, 1.1668, 2.7132, -2.9239, 3.508], "t": 0.0},
                           {"pose": [-0.1294, -0.1961, 1.4265, -9.4641, -4.9261, 7.6422], "t": 4.553},
                           {"pose": [-0.393, 0.2841, 1.0732, -1.391, -2.4953, 6.216], "stop": True, "t": 8.389},
                           {"pose": [-0.2779, -0.2738, 1.5821, 11.5904, -0.36, 3.7478]}]}
COARSE = {"format": "vss-ride/1", "name": "fuzz-1077", "output_rate_hz": 333.3,
          "keyframes": [{"pose": [0.0289, 0.1038, 1.6293, -6.9969, -3.6379, -3.3531]},
                        {"pose": [-0.2604, -0.1622, 1.2219, -9.3372, 5.4991, 11.4947]},
                        {"pose": [-0.3153, 0.2328, 1.6132, -5.3067, 8.0148, 0.5877]},
                        {"pose": [0.0064, 0.0384, 1.2231, -10.2642, 0.8861, -3.8136], "hold": 0.301}]}


TILTED = {"format": "vss-ride/1", "name": "fuzz-3056", "output_rate_hz": 100.0,
          "limits": {"cable_speed_max_m_s": 0.753, "cable_jerk_max_m_s3": 18.34, "tension_rate_max_N_s": 25059.521},
          "planning": {"limit_fraction": 1.0, "jerk_fraction": 1.0},
          "keyframes": [{"pose": [0.2963, 0.0425, 1.7931, 2.2123, 8.3854, -8.1568]},
                        {"pose": [-0.2669, 0.3785, 1.8658, -6.5916, -0.0838, -0.544]},
                        {"pose": [0.4515, 0.9409, 1.2213, -13.2397, 10.3292, 27.2876], "stop": True},
                        {"pose": [0.1243, -0.2007, 1.7543, -6.7055, -3.6455, 2.6513]},
                        {"pose": [-0.0335, 0.171, 1.5199, -6.8914, 5.3217, -11.3453]},
                        {"pose": [-0.2162, -0.0793, 1.4187, 9.9866, -7.089, 9.6024]},
                        {"pose": [-0.2262, 0.3359, 1.1387, -3.4394, -3.0417, -8.5615]},
                        {"pose": [0.0893, 0.3609, 1.4308, -7.1764, 3.2117, 6.2985], "hold": 1.06}]}


def test_a_move_out_of_a_tilt_beyond_a_sustained_rider_level_hurries_through_it():
    """Keyframes[2] is rolled 27°: the rider's static Gy there is beyond the envelope's
    sustained 0.4 g (allowed 2.0 s). Planned within the sustained levels (moved to the static G
    where that is beyond them) the move out of it dwelt above 0.4 g for 3.2 s, and every slower
    retry longer (to 4.1 s): refused as a planner defect (0.10.0). Planned again with G there up
    to just below the next level (0.6 g, allowed 0.2 s) it passes sooner, and verifies."""
    c = compile_ride(ride_from_document(TILTED), threads=1)
    assert c.bundle.verified
    assert [s.stats.get("hurried") for s in c.segments if s.kind == "move"] == [False, True]
    assert [s.describe()["timing"] for s in c.segments if s.kind == "move"] == ["jerk-limited", "jerk-limited, hurried"]
    worst = {k["name"]: k for k in c.verification["checks"]}
    assert worst["rider_gy"]["ok"]


def test_a_stretched_segment_keeps_the_margin_of_a_planned_one():
    c = compile_ride(ride_from_document(STRETCHED), threads=1)
    assert c.bundle.verified
    seg = c.segments[0]
    assert seg.stretch > 1.0 and c.segments[1].stretch == 1.0
    worst = {k["name"]: k["worst"] for k in c.verification["checks"]}
    assert worst["cable_speed"] <= 0.7957101680264299 * 0.282 * (1 + 1e-4)


@pytest.mark.parametrize("grid_points", [20, 40])
def test_a_coarse_grid_times_a_move_about_as_the_default_one(grid_points):
    """On 20 to 60 intervals TOPP-RA's profile dipped to rest inside this move (ṡ² 0 to 3e-7),
    and the jerk-limited stage followed it: no timing at 20 and 29 (a crash: its 1e300 s
    overflowed), 9061 s at 40, 7.6 s at 60, for the 2.35 s of the default grid. TOPP-RA's grid
    is now never coarser than its default."""
    default = compile_ride(ride_from_document(COARSE), threads=1).segments[0].duration
    c = compile_ride(ride_from_document(COARSE | {"planning": {"grid_points": grid_points}}), threads=1)
    assert c.bundle.verified and default <= c.segments[0].duration < 1.25 * default


def test_a_path_that_leaves_the_static_workspace_is_named_not_mistimed(rig):
    """Random sine ride 25 starts and ends at feasible poses, but its motion passes where the
    platform cannot be held: named before any timing, with the pose, the margin and the
    keyframe, and no minimum duration (none exists)."""
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(random_ride(rig, 25, "sine", rate_hz=100.0)), threads=1)
    rep = e.value.report
    assert rep["kind"] == "path outside the feasible workspace" and rep["constraint"] == "static tension margin"
    assert rep["timing_can_help"] is False and len(rep["pose"]) == 6 and rep["keyframes"] == [1, 1] and rep["value"] < rep["limit"]
    assert "needs at least" not in str(e.value) and "no timing can help" in str(e.value)


def _on_random_rig(seed: int, kind: str, j: int):
    from tests.random_rides import load_random_rig

    rig = load_random_rig(seed)
    return rig, ride_from_document(random_ride(rig, seed * 10 + j, kind, rate_hz=100.0))


def test_a_ptp_move_between_cables_closer_than_the_clearance_is_named():
    """Random rig 128 moved the anchors of cables 1 and 2 apart: its random PTP ride starts
    where they are 19 mm apart (clearance 20 mm). A PTP path was checked only as timed, never
    for interference, so the track reached the verifier, which refused it as a planner defect
    (0.10.3). The path checks of every other segment now run on it too."""
    rig, ride = _on_random_rig(128, "ptp", 1)
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride, rig=rig, threads=1)
    rep = e.value.report
    assert rep["kind"] == "path outside the feasible workspace" and rep["constraint"] == "cable_cable_clearance"
    assert rep["keyframes"] == [0, 1] and rep["value"] < rep["limit"] == 0.02 and rep["timing_can_help"] is False
    assert "PTP move into keyframes[1]" in str(e.value) and "cables 1 and 2 come closer than the clearance" in str(e.value)


def test_a_move_whose_stops_need_a_third_of_the_limits_is_planned_there():
    """Random rig 127's 12-keyframe move passes poses with 13 N of static tension margin: a stop
    from there needs the velocity's inertial wrench small beside it, and every retry down to
    50 % of the speed limit failed its stop check (a planner defect, 0.10.3). The retries now go
    on down to 15 %; this one passes at 35 % and verifies, and from 0.12.0 (refined between that
    rung and the one before) at a fraction between 35 % and 50 %."""
    from planner.pipeline.moves import RETRY_FRACTIONS

    rig, ride = _on_random_rig(127, "authored", 3)
    c = compile_ride(ride, rig=rig, threads=1)
    assert c.bundle.verified
    (seg,) = c.segments
    assert RETRY_FRACTIONS[seg.stats["rung"]][0] == 0.35 and seg.stats["refine_tries"] > 0
    assert 0.99 * 0.35 < seg.stats["limit_fraction"] < 0.99 * 0.5
    assert {k["name"]: k for k in c.verification["checks"]}["safe_stop"]["ok"]


@pytest.mark.parametrize("reach, found", [(1.0, True), (0.0, False)])
def test_an_envelope_level_is_checked_short_of_itself_by_what_g_can_move_between_instants(rig, monkeypatch, reach, found):
    """G with a corner (a jerk-limited acceleration's) peaking at 0.8007 g halfway between two
    instants 1 ms apart, which see 0.7983 g: beyond the instant level of 0.8 g of the envelope
    on y, which samples between the instants read. Checked short of the level by its reach
    (RIDER_REACH × spacing × |dG/dt|: 4.8 g/s × 1 ms), the instants find it; at the level itself
    (reach 0, as before) they did not."""
    import planner.pipeline.checks as checks
    from planner.pipeline.context import Context, Place
    from planner.model.ride import Planning

    monkeypatch.setattr(checks, "RIDER_REACH", reach)
    t = np.linspace(0.0, 0.2, 201)
    peak, slope = 0.1005, 4.8  # [s], [g/s]
    G = np.zeros((t.size, 3))
    G[:, 1] = 0.8007 - slope * np.abs(t - peak)
    G[:, 2] = 1.0
    dG = np.zeros_like(G)
    dG[:, 1] = -slope * np.sign(t - peak)
    assert G[:, 1].max() < 0.8 < 0.8007  # (the instants alone see no level broken)
    got = checks._rider_violations(Context(rig, rig.limits, Planning()), t, G, dG, Place(0, (0, 1)))
    assert any(v.constraint == "rider Gy above 0.8 g for [s]" for v in got) is found


def test_a_ptp_move_raised_to_its_checks_edge_keeps_the_rider_envelope_between_its_instants():
    """Random rig 40021's PTP ride at 500 Hz (a hunt of 0.12.0): its sixth move, its limits
    raised until its check passed (`trajectory.ptp._raised`), saw at most 0.7996 g on y at its
    instants, peaked at 0.8007 g between them, and a sample read 0.80003 g: beyond the envelope's
    instant level of 0.8 g, so the verifier refused the track as a planner defect. Checked short
    of each level by what G can move between instants, the move stays within it everywhere
    (on a grid 200 times finer) and the track verifies."""
    from planner.pipeline.checks import check_instants
    from planner.trajectory.constraints import cable_rates_at_times
    from planner.trajectory.rider import RiderLimits, rider_from_sample
    from tests.random_rides import load_random_rig

    rig = load_random_rig(40021)
    c = compile_ride(ride_from_document(random_ride(rig, 40021, "ptp", rate_hz=500.0)), rig=rig, threads=1)
    assert c.bundle.verified
    seg = c.segments[5]
    assert seg.kind == "ptp" and seg.items == (5, 6)
    rider = RiderLimits.from_safety(rig.file.safety, rig.gravity)
    t = np.linspace(0.0, seg.timing.duration, 200 * check_instants(seg.path, seg.timing).size)
    _, _, _, _, ps, sd, sdd = cable_rates_at_times(rig, seg.path, seg.timing, t, with_sample=True)
    G, _ = rider_from_sample(ps, sd, sdd, seg.timing.jerk_at(t), rider)
    assert 0.79 < G[:, 1].max() <= 0.8


@pytest.mark.parametrize("period, found", [(0.0, False), (0.001, False), (0.02, True)])
def test_a_run_beyond_a_level_lasts_as_the_output_samples_count_it(rig, period, found):
    """Instants 1 ms apart see G above the 0.6 g level on y (allowed 0.2 s) for 190 of them: the
    motion there lasts at most 0.189 s, which the instants measure as 0.191 s. At 1 kHz the
    verifier counts at most 0.190 s; at 50 Hz (a sample each 20 ms) up to 0.209 s, one period
    more than the motion: the check counts that too, and finds the run too long."""
    from planner.model.ride import Planning
    from planner.pipeline.checks import _rider_violations
    from planner.pipeline.context import Context, Place

    t = np.arange(400) * 0.001
    G = np.zeros((t.size, 3))
    G[:, 2] = 1.0
    G[100:290, 1] = 0.65  # (flat: no reach, the run as it is)
    ctx = Context(rig, rig.limits, Planning(), sample_period_s=period)
    got = [v for v in _rider_violations(ctx, t, G, np.zeros_like(G), Place(0, (0, 1))) if v.constraint == "rider Gy above 0.6 g for [s]"]
    assert bool(got) is found
    if found:
        assert got[0].value == pytest.approx(0.189 + 0.02) and got[0].limit == 0.2


def test_a_run_within_one_ptp_move_is_its_own_checks_not_the_ride_checks():
    """Random rig 50024's PTP ride at 250 Hz (a hunt of 0.12.1): its sixth move, raised to its
    check's edge, is beyond the 0.6 g level on y for just under the 0.2 s allowed, by its own
    check at 1 ms instants. The ride-wide check at 100 Hz measured that run as 0.21 s and refused
    the ride as the poses' static G ('tilt them less'), which no pose there is near. A run within
    one timed segment is now left to that segment's check; the track verifies."""
    from tests.random_rides import load_random_rig

    rig = load_random_rig(50024)
    c = compile_ride(ride_from_document(random_ride(rig, 50024, "ptp", rate_hz=250.0)), rig=rig, threads=1)
    assert c.bundle.verified
    gy = {k["name"]: k for k in c.verification["checks"]}["rider_gy"]
    assert gy["ok"] and 0.0 <= gy["margin"] < 0.02  # (at the edge of a level's time: 4 ms from it)


# ------------------------------------------------------------ planning checks ⇒ the verifier


def _sampled(ctx, seg, rate):
    from planner.pipeline.sampling import sample_segments

    return sample_segments(ctx.rig, [seg], rate, limits=ctx.limits, margin=ctx.opts.tension_margin_N, t_ref=ctx.tension_reference)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000), duration=st.floats(0.45, 2.5))
def test_the_planners_checks_are_at_least_as_strict_as_the_verifiers(rig, seed, duration):
    """Random authored moves, from gentle to too fast: wherever the planner's own check of a
    timed segment (rider envelope, onset, safe stop) finds nothing, the verifier's check of the
    sampled segment passes too."""
    from planner.physics.transforms import poses_from_poses_deg, rotations_from_euler_zyx
    from planner.pipeline.checks import timed_violations
    from planner.pipeline.context import Context, Place
    from planner.pipeline.segments import Segment
    from planner.trajectory.path import SplinePath
    from planner.trajectory.scaling import TimeScaling
    from planner.verification.verify import verify_track
    from tests.random_rides import feasible_pose

    rng = np.random.default_rng(seed)
    a, b = (poses_from_poses_deg(np.array(feasible_pose(rig, rng))) for _ in range(2))
    P = np.array([a[:3], b[:3]])
    R = rotations_from_euler_zyx(np.array([a[3:], b[3:]]))
    path = SplinePath(np.array([0.0, duration]), P, R, ends="rest")
    from planner.model.ride import Planning

    ctx = Context(rig, rig.limits, Planning())
    found = {v.constraint.split()[0] + (" " + v.constraint.split()[1] if v.constraint.startswith("rider") else "") for v in
             timed_violations(ctx, path, TimeScaling.identity(duration), Place(0, (0, 1)))}
    seg = Segment(0, "move", (0, 1), path, TimeScaling.identity(duration), 0.0, True)
    track = _sampled(ctx, seg, 200.0)
    rep = verify_track(track, rig.to_json_dict(), rig.limits.to_dict())
    failed = {c["name"] for c in rep["checks"] if not c["ok"]}
    if not any(f.startswith("rider G") for f in found):
        assert not failed & {"rider_gx", "rider_gy", "rider_gz"}, (found, failed)
    if not any(f.startswith("rider onset") for f in found):
        assert "rider_onset" not in failed, (found, failed)
    if "safe" not in found:
        assert "safe_stop" not in failed, (found, failed)


def test_a_held_pose_outside_the_rider_envelope_is_named_before_timing():
    """Rolled 30°, the rider feels 0.5 g sideways at rest: above 0.4 g for at most 2 s."""
    doc = {"format": "vss-ride/1", "name": "tilt", "output_rate_hz": 100,
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0, 0, 1.5, 0, 0, 30], "hold": 3.0}, {"pose": [0, 0, 1.5, 0, 0, 0]}]}
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(doc))
    rep = e.value.report
    assert rep["kind"] == "held pose outside the rider envelope" and rep["keyframe"] == 1 and rep["constraint"] == "rider Gy"
    assert rep["allowed_s"] == 2.0 and rep["requested_duration_s"] == 3.0 and rep["timing_can_help"] is False
    # Held shorter, the run beyond 0.4 g (the hold plus the way in and out beyond 23.6°) is
    # still 3.55 s: named across the segments, as no timing can shorten it.
    doc["keyframes"][1]["hold"] = 1.5
    with pytest.raises(InfeasibleError) as e:
        compile_ride(ride_from_document(doc))
    rep = e.value.report
    assert rep["kind"] == "rider envelope across segments" and rep["keyframes"] == [0, 1, 2] and rep["value"] > 2.0
    doc["keyframes"][1]["pose"][5] = 25.0  # 0.42 g: the way in and out beyond 0.4 g is short
    doc["keyframes"][1]["hold"] = 0.5
    assert compile_ride(ride_from_document(doc)).bundle.verified


@pytest.mark.parametrize("end, solver", [
    ([1e-5, 0, 1.5, 0, 0, 0], "ruckig along the path"),
    ([0.001, 0, 1.5, 0, 0, 0], "ruckig along the path"),
    ([0, 0, 1.5015, 0, 0, 0], "ruckig along the path"),
    ([0, 0, 1.5, 0, 0, 0.1], "ruckig along the path"),
    ([0.05, 0, 1.5, 0, 0, 0], "highs"),
])
def test_a_short_planned_move_is_timed(end, solver):
    """Every move of two keyframes under about 2 mm (or 0.2°) apart failed "could not be timed":
    the jerk-limited LPs' ṡ² is of order 1e-5 there, beside the fixed weight of their total
    variation, and their optimum was to stay at rest. Such a move is timed along its path by a
    rest-to-rest jerk-limited profile; longer moves are timed by the LPs as before."""
    doc = {"format": "vss-ride/1", "name": "short", "rig": "williams2007", "output_rate_hz": 100,
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": end}]}
    c = compile_ride(ride_from_document(doc), threads=1)
    assert c.bundle.verified
    move = c.segments[0]
    assert move.kind == "move" and move.stats["solver"] == solver and move.duration < 0.45
    if solver != "highs":
        assert move.optimal_duration is not None and move.duration > move.optimal_duration


def test_a_short_run_through_several_keyframes_is_timed_along_its_spline():
    doc = {"format": "vss-ride/1", "name": "short", "rig": "williams2007", "output_rate_hz": 250,
           "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.00015, 0, 1.5, 0, 0, 0.006]}, {"pose": [0.0003, 0.00015, 1.5, 0, 0, 0]}]}
    c = compile_ride(ride_from_document(doc), threads=1)
    move = c.segments[0]
    assert c.bundle.verified and move.stats["solver"] == "ruckig along the path" and "replanned_moves" not in c.planning
    # the spline through the middle keyframe (not a straight line), in about a tenth of a second: of the path speeds tried,
    # the fastest profile (its bend's L‴ ~ 2e7 /m² takes most of the jerk at the highest one; 1.9 s there)
    mid = move.path.evaluate(np.array([move.path.s_end / 2]))
    assert np.linalg.norm(np.cross(mid.p[0] - [0, 0, 1.5], [0.0003, 0.00015, 0])) > 1e-9 and move.duration < 0.2


def _rig_with(**changes):
    """random_rig(100) with some of its document changed, and a ride of one 0.1 m move from home."""
    from planner.rigs.loading import rig_from_document
    from tests.random_rides import random_rig

    doc = random_rig(100)
    for key, value in changes.items():
        if key in doc["limits"]:
            doc["limits"][key] = value
        else:
            doc[key] = value
    rig = rig_from_document(doc)
    home = [float(x) for x in np.r_[rig.home_pose[:3], np.rad2deg(rig.home_pose[3:])]]
    ride = {"format": "vss-ride/1", "name": "r", "rig": "x", "output_rate_hz": 100.0,
            "keyframes": [{"pose": home}, {"pose": [home[0] + 0.1, home[1], home[2] + 0.05, 3, 0, 0]}]}
    return rig, ride_from_document(ride)


def test_a_stop_where_gravity_alone_breaks_the_envelope_is_named_before_timing():
    """A rig of 30 m/s² gravity (a degenerate-rig hunt): at rest the rider feels 3.06 g, above
    the 2 g the envelope never allows, and 0.10.5 timed every rung before calling it a planner
    defect. Every stop is now checked like a hold of no duration."""
    rig, ride = _rig_with(gravity_m_s2=30.0)
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride, rig=rig, threads=1)
    r = ei.value.report
    assert r["kind"] == "held pose outside the rider envelope" and r["keyframe"] == 0 and r["constraint"] == "rider Gz"
    assert r["value"] == pytest.approx(30.0 / 9.80665, rel=1e-3) and str(ei.value).startswith("keyframes[0] is a stop")


def test_a_move_whose_own_g_stays_beyond_a_level_is_named_not_called_a_defect():
    """At 1.62 m/s² the rider feels 0.17 g all along, below the 0.2 g the envelope allows for
    0.2 s: no timing can help, and the error says so (0.10.5: "internal planner defect")."""
    rig, ride = _rig_with(gravity_m_s2=1.62)
    with pytest.raises(InfeasibleError) as ei:
        compile_ride(ride, rig=rig, threads=1)
    r = ei.value.report
    assert r["kind"] == "rider envelope along the path" and r["timing_can_help"] is False and r["segment"] == 0
    assert "defect" not in str(ei.value) and "the rider feels Gz below 0.2 g for" in str(ei.value)


def test_a_move_whose_stops_need_a_twentieth_of_the_limits_is_planned_there():
    """A cable acceleration limit of 0.001 m/s²: a stop within the longest stop time needs the
    move slower than the retries' 15 % (0.10.5: a planner defect); it verifies at 8 %."""
    rig, ride = _rig_with(cable_accel_max_m_s2=0.001)
    c = compile_ride(ride, rig=rig, threads=1)
    assert c.bundle.verified and c.segments[0].stats["rung"] >= 9
