"""Rides nobody tuned (tests/random_rides.py): every reachable ride compiles, or is refused for
a reason that names its place and that no timing can change. The planner never returns a track
its own verifier rejects, and never lets one reach verification with a defect it could have
found ("the sampled track failed verification" is an internal defect)."""

from __future__ import annotations

import pytest

from planner.base.errors import InfeasibleError, VerificationError
from planner.model.ride import ride_from_document
from planner.pipeline import compile_ride
from tests.random_rides import authored_at_pace, random_ride

#: Rides per kind (four kinds: at least 60 in all).
PER_KIND = 16
#: Output rate of the random rides [Hz] (the planning does not depend on it; the checks do).
RATE_HZ = 100.0
#: Reasons a reachable ride may still be refused: what no timing can fix (the path leaves the
#: feasible workspace, a keyframe outside it), and for authored and canned timing, the timing
#: itself (with the minimum duration that would meet it).
PATH_REASONS = {"path outside the feasible workspace", "keyframe not wrench-feasible", "length out of range"}
AUTHORED_REASONS = PATH_REASONS | {"authored timing infeasible"}


def _compile(doc):
    return compile_ride(ride_from_document(doc), threads=1)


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
