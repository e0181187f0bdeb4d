"""Rides nobody tuned (tests/random_rides.py): every reachable ride compiles, or is refused for
a reason that names its place and that no timing can change. The planner never returns a track
its own verifier rejects, and never lets one reach verification with a defect it could have
found ("the sampled track failed verification" is an internal defect)."""

from __future__ import annotations

import pytest

from planner.base.errors import InfeasibleError, InputError, VerificationError
from planner.model.ride import ride_from_document
from planner.pipeline import compile_ride
from tests.random_rides import any_ride, authored_at_pace, load_random_rig, random_ride

#: Rides per kind (four kinds: at least 60 in all).
PER_KIND = 16
#: Output rate of the random rides [Hz] (the planning does not depend on it; the checks do).
RATE_HZ = 100.0
#: Reasons a reachable ride may still be refused: what no timing can fix (the path leaves the
#: feasible workspace, a keyframe outside it), and for authored and canned timing, the timing
#: itself (with the minimum duration that would meet it).
PATH_REASONS = {"path outside the feasible workspace", "keyframe not wrench-feasible", "length out of range"}
AUTHORED_REASONS = PATH_REASONS | {"authored timing infeasible"}
#: ... and of a ride over every option: a keyframe time the ride reaches only later, a PTP move
#: asked to be shorter than it can be, a held pose beyond the rider envelope for too long, sampled
#: poses whose spline the output rate does not resolve.
ANY_REASONS = AUTHORED_REASONS | {"requested time too short", "ptp infeasible", "held pose outside the rider envelope",
                                   "samples unresolved at the output rate"}
#: Seeds of rides over every option of the ride format (`any_ride`): a run of them, and three that
#: earlier planners failed on (0.10.0: a crash of its coarse-grid timing, a move out of a tilt
#: beyond the rider's sustained Gy refused as a planner defect; 0.10.2: a knot time that cancelled).
ANY_SEEDS = (*range(2000, 2032), 2231, 2298, 7157)


#: Random rigs (`random_rig`) whose rides are compiled, each with a ride of every kind; and
#: (seed, kind) pairs that planner 0.10.3 failed on: PTP moves between cables that came closer
#: than the clearance (their paths were not checked for interference), and a move near the edge
#: of the static workspace whose stops needed a slower timing than its retries went down to.
RIG_SEEDS = (100, 102, 103, 104, 105)
RIG_KINDS = ("spline", "ptp", "sine", "authored", "any")
RIG_FAILED = ((127, "authored"), (128, "ptp"), (150, "ptp"), (170, "ptp"))


def _compile(doc, rig=None):
    return compile_ride(ride_from_document(doc), rig=rig, threads=1)


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["spline", "ptp", "sine", "authored"])
@pytest.mark.parametrize("seed", range(PER_KIND))
def test_random_ride_compiles_or_names_what_no_timing_can_fix(rig, kind, seed):
    doc = authored_at_pace(rig, 1000 + seed, rate_hz=RATE_HZ) if kind == "authored" else random_ride(rig, 1000 + seed, kind, rate_hz=RATE_HZ)
    try:
        c = _compile(doc)
    except VerificationError as exc:  # a planner defect: never acceptable
        pytest.fail(f"{kind} {seed}: {exc}")
    except InfeasibleError as exc:
        rep = exc.report
        allowed = PATH_REASONS if kind in ("spline", "ptp") else AUTHORED_REASONS
        assert rep["kind"] in allowed, f"{kind} {seed}: {exc}"
        assert "internal planner defect" not in str(exc)
        if rep["kind"] == "path outside the feasible workspace":
            assert rep["timing_can_help"] is False and len(rep["pose"]) == 6 and rep["keyframes"]
        if rep["kind"] == "authored timing infeasible":
            assert rep["min_feasible_duration_s"] is None or rep["min_feasible_duration_s"] > rep["requested_duration_s"]
        return
    assert c.bundle.verified
    for s in c.segments:
        if s.kind == "move" and not s.authored:
            assert s.optimal_duration <= s.duration * (1 + 1e-9)


@pytest.mark.slow
@pytest.mark.parametrize("seed", ANY_SEEDS)
def test_a_ride_over_every_option_verifies_or_is_refused_naming_its_place(rig, seed):
    """Stretched authored segments, coarse grids, limit fractions of 1, motions, transitions,
    early keyframe times, poses anywhere. What such rides found is in test_plan_verified and
    test_segments; of these seeds 2027, 2231 and 2298 found three of them on planner 0.10.0
    ("asked -9.196 s", a planner defect, a crash), 7157 one on 0.10.2 (a knot time)."""
    try:
        c = _compile(any_ride(rig, seed, rate_hz=RATE_HZ))
    except VerificationError as exc:
        pytest.fail(f"any {seed}: {exc}")
    except InfeasibleError as exc:
        assert exc.report["kind"] in ANY_REASONS and "internal planner defect" not in str(exc), f"any {seed}: {exc}"
        assert "segment" in exc.report or "keyframe" in exc.report
        assert (exc.report.get("requested_duration_s") or 1.0) > 0, f"any {seed}: {exc}"  # (a time the ride had passed already)
        return
    except InputError as exc:  # e.g. times on some keyframes of a run and not on others
        assert exc.location.startswith("keyframes["), f"any {seed}: {exc}"
        return
    assert c.bundle.verified


@pytest.mark.slow
@pytest.mark.parametrize(("seed", "kind"), [(s, k) for s in RIG_SEEDS for k in RIG_KINDS] + list(RIG_FAILED))
def test_a_random_rig_plans_its_rides_or_names_why(seed, kind):
    """Rigs nobody tuned (other sizes, anchors apart, masses, limits): their rides verify or are
    refused for a reason that names its place, as on the paper rig."""
    rig = load_random_rig(seed)
    j = RIG_KINDS.index(kind)
    doc = any_ride(rig, seed * 10 + j, rate_hz=RATE_HZ) if kind == "any" else random_ride(rig, seed * 10 + j, kind, rate_hz=RATE_HZ)
    try:
        c = _compile(doc, rig)
    except VerificationError as exc:
        pytest.fail(f"rig {seed} {kind}: {exc}")
    except InfeasibleError as exc:
        assert exc.report["kind"] in ANY_REASONS and "internal planner defect" not in str(exc), f"rig {seed} {kind}: {exc}"
        assert "segment" in exc.report or "keyframe" in exc.report
        return
    except InputError as exc:
        assert exc.location.startswith("keyframes["), f"rig {seed} {kind}: {exc}"
        return
    assert c.bundle.verified
