"""Incremental recompiles (issue 17): with a cache, a recompile after an edit reuses what the edit
does not reach, and its track file is byte-identical to a cold compile's."""

from __future__ import annotations

import copy
import hashlib

import pytest

from planner.base.cache import ContentCache
from planner.export import bundle_mcap_bytes
from planner.model.ride import RideFile
from planner.pipeline import compile_ride

#: Planned runs closed by timed stops between authored runs (the benchmark ride's pattern):
#: an edit of a planned run leaves every later segment at its time.
RIDE = {
    "format": "vss-ride/1", "name": "incremental", "rig": "williams2007", "output_rate_hz": 200.0,
    "keyframes": [
        {"pose": [0.0, 0.0, 1.5, 0.0, 0.0, 0.0]},
        {"pose": [0.1, 0.05, 1.55, 2.0, 1.0, 0.0], "t": 3.0},
        {"pose": [0.15, -0.05, 1.6, -2.0, 2.0, 1.0], "t": 6.0, "hold": 1.0},
        {"pose": [-0.1, 0.1, 1.45, 3.0, -2.0, 2.0]},
        {"pose": [0.05, 0.15, 1.65, 0.0, 3.0, -2.0], "t": 16.0, "stop": True},
        {"pose": [0.1, -0.1, 1.5, -3.0, 0.0, 1.0], "t": 19.0},
        {"pose": [-0.05, 0.0, 1.6, 2.0, -1.0, 0.0], "t": 22.0, "hold": 1.0},
        {"pose": [0.0, -0.15, 1.55, 1.0, 2.0, 3.0]},
        {"pose": [0.1, 0.0, 1.5, 0.0, 0.0, 0.0], "t": 33.0, "stop": True},
        {"pose": [0.0, 0.0, 1.5, 0.0, 0.0, 0.0], "t": 36.0},
    ],
}


@pytest.fixture
def small_ranges(monkeypatch):
    """Ranges and hashed blocks of a few hundred samples, so the 36 s test ride has several."""
    import planner.verification.memo as memo
    import planner.verification.verify as verify

    monkeypatch.setattr(verify, "RANGE_SAMPLES", 2048)
    monkeypatch.setattr(verify, "STOP_RANGE_SAMPLES", 1024)
    monkeypatch.setattr(memo, "DIGEST_BLOCK", 512)


def _mcap(ride: RideFile, cache: ContentCache | None) -> bytes:
    return bundle_mcap_bytes(compile_ride(ride, cache=cache).bundle, cache=cache)


def test_a_recompile_after_an_edit_reuses_the_rest_and_gives_the_cold_bytes(small_ranges, tmp_path):
    ride = RideFile.model_validate(RIDE)
    doc = copy.deepcopy(RIDE)
    doc["keyframes"][3]["pose"][0] += 0.03  # inside the first planned run
    edited = RideFile.model_validate(doc)
    cold, cold_edited = _mcap(ride, None), _mcap(edited, None)
    assert cold != cold_edited

    cache = ContentCache(directory=tmp_path / "cache")
    assert _mcap(ride, cache) == cold  # filling the cache changes nothing
    filled = cache.stats()
    assert filled["misses"] > 10 and filled["entries"] > 10

    again = _mcap(ride, cache)
    assert again == cold
    same = cache.stats()
    assert same["misses"] == filled["misses"]  # an unchanged ride: every step from the cache

    assert _mcap(edited, cache) == cold_edited
    edit = cache.stats()
    new_misses, new_hits = edit["misses"] - same["misses"], edit["hits"] - same["hits"]
    assert 0 < new_misses < new_hits  # the edit's reach is recomputed, the rest reused

    # the planned segments are on disk: a new process replans none of the unchanged ones
    fresh = ContentCache(directory=tmp_path / "cache")
    compiled = compile_ride(edited, cache=fresh)
    assert bundle_mcap_bytes(compiled.bundle) == cold_edited
    assert fresh.stats()["hits"] >= sum(s.kind in ("move", "ptp") for s in compiled.segments)


def test_a_cache_never_hides_a_failure(small_ranges):
    """An infeasible edit fails with a cache as it does without (errors are never stored)."""
    from planner.base.errors import InfeasibleError

    cache = ContentCache()
    compile_ride(RideFile.model_validate(RIDE), cache=cache)
    doc = copy.deepcopy(RIDE)
    doc["keyframes"][6]["t"] = 19.05  # an authored move far too fast
    bad = RideFile.model_validate(doc)
    with pytest.raises(InfeasibleError) as cold:
        compile_ride(bad)
    for _ in range(2):
        with pytest.raises(InfeasibleError) as warm:
            compile_ride(bad, cache=cache)
        assert warm.value.to_dict() == cold.value.to_dict()


def test_the_track_digest_is_the_same_with_any_cache_bound(small_ranges):
    """A cache too small to hold anything is a cold compile."""
    ride = RideFile.model_validate(RIDE)
    tiny = ContentCache(max_bytes=1000)
    a = hashlib.sha256(_mcap(ride, tiny)).hexdigest()
    assert a == hashlib.sha256(_mcap(ride, tiny)).hexdigest() == hashlib.sha256(_mcap(ride, None)).hexdigest()
