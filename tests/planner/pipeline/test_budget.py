"""The compile's budget: the planned track is bounded before it is sampled (issue 16)."""

import pytest

from planner.model.ride import ride_from_document
from planner.pipeline.compile import Budget, BudgetError, compile_ride
from tests.conftest import ride_doc

#: Planned (not authored) stops with slow cables: the service's old sum of t, hold and sine
#: durations saw 0 s here, the planned track lasts far longer.
SLOW = ride_doc(output_rate_hz=500, limits={"cable_speed_max_m_s": 0.3},
                keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0.0, 1.5, 0, 0, 0], "stop": True},
                           {"pose": [0, 0, 1.5, 0, 0, 0]}])


def test_planned_duration_is_refused_before_sampling(monkeypatch):
    import planner.pipeline.compile as mod

    sampled = []
    monkeypatch.setattr(mod, "sample_segments", lambda *a, **k: sampled.append(1))
    with pytest.raises(BudgetError) as ei:
        compile_ride(ride_from_document(SLOW), budget=Budget(max_duration_s=1.0))
    e = ei.value
    assert not sampled, "refused before any sample was taken"
    assert e.duration_s > 1.5 and "the planned track lasts" in str(e) and "over the limit of 1 s" in str(e)
    assert e.to_dict()["error"] == "BudgetExceeded" and e.to_dict()["planned_duration_s"] == e.duration_s


@pytest.mark.parametrize("budget, words", [(Budget(max_samples=500), "samples"), (Budget(max_memory_mb=400.5), "MB")])
def test_samples_and_memory_are_bounded(budget, words):
    with pytest.raises(BudgetError) as ei:
        compile_ride(ride_from_document(SLOW), budget=budget)
    assert words in str(ei.value) and ei.value.errors[0]["loc"] == "output_rate_hz"


def test_within_budget_changes_nothing():
    doc = ride_from_document(ride_doc())
    a = compile_ride(doc)
    b = compile_ride(doc, budget=Budget(max_duration_s=60, max_samples=10**6, max_memory_mb=8192))
    assert (a.track.lengths == b.track.lengths).all()


def test_memory_estimate_grows_with_samples():
    assert Budget.memory_mb(10**6) > Budget.memory_mb(10**5) > Budget.memory_mb(0) > 0
