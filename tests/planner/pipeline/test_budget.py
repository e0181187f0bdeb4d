"""The compile's budget: the planned track is bounded before it is sampled (issue 16)."""

import pytest

from planner.model.ride import ride_from_document
from planner.pipeline.compile import BASE_BYTES, Budget, BudgetError, compile_ride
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


@pytest.mark.parametrize("budget, words", [(Budget(max_samples=500), "samples"), (Budget(max_memory_mb=BASE_BYTES / 2**20 + 0.5), "MB"),
                                           (Budget(max_memory_mb=8192, reserved_mb=8000), "the 8000 MB the worker's cache may hold")])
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


MEMORY_PROBE = """
import json, resource, sys, tempfile
from planner.export import write_bundle
from planner.model.ride import ride_from_document
from planner.pipeline import compile_ride
doc = {"format": "vss-ride/1", "name": "mem", "output_rate_hz": 1000, "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]},
       {"motion": "sine", "duration": float(sys.argv[1]), "amplitude": [0.05, 0, 0.05, 2, 0, 0], "omega_rad_s": [0.5, 0, 0.7, 0.6, 0, 0]}]}
c = compile_ride(ride_from_document(doc))
with tempfile.TemporaryFile() as f:
    write_bundle(c.bundle, f)
print(json.dumps({"samples": c.track.n_samples, "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def test_the_memory_estimate_bounds_a_compiles_peak_memory():
    """The cost model is an upper bound: a compile and export of a 120 s track at 1 kHz, in a
    process of its own, peaks below `Budget.memory_mb` of its samples (README "Cost model";
    benchmarks/bench_service.py --memory-only measures the model)."""
    import json
    import subprocess
    import sys

    from tests.conftest import ROOT

    out = subprocess.run([sys.executable, "-c", MEMORY_PROBE, "120"], capture_output=True, text=True, cwd=ROOT, check=True)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert got["samples"] == 120_001
    assert got["rss_mb"] < Budget.memory_mb(got["samples"]), got
