"""The content-addressed cache of incremental recompiles (planner/base/cache.py)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner.base import cache as cache_mod
from planner.base.cache import MISS, ContentCache, Uncacheable, fingerprint, step_key


def test_fingerprint_sees_every_bit_of_the_inputs():
    a = np.arange(6.0)
    assert fingerprint(a) == fingerprint(a.copy())
    assert fingerprint(a) != fingerprint(a.reshape(2, 3))  # shape
    assert fingerprint(a) != fingerprint(a.astype(np.float32))  # dtype
    assert fingerprint(0.0) != fingerprint(-0.0)  # IEEE bits
    assert fingerprint(1) != fingerprint(1.0) != fingerprint("1") != fingerprint(True)
    assert fingerprint((1, 2)) != fingerprint((2, 1))
    assert fingerprint({"a": 1, "b": 2}) == fingerprint({"b": 2, "a": 1})
    assert fingerprint(np.asfortranarray(np.ones((3, 2)))) == fingerprint(np.ones((3, 2)))
    with pytest.raises(Uncacheable):
        fingerprint(object())
    with pytest.raises(Uncacheable):
        fingerprint(np.array([object()]))


@dataclasses.dataclass(frozen=True)
class _Point:
    x: float
    y: np.ndarray


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(allow_nan=False), min_size=1, max_size=8), st.integers(0, 7), st.floats(allow_nan=False))
def test_fingerprint_changes_with_any_element(xs, i, other):
    """Changing any one element (by its bits) changes the key, also inside dataclasses."""
    a = np.array(xs)
    b = a.copy()
    b[i % a.size] = other
    same = a.tobytes() == b.tobytes()
    assert (fingerprint(_Point(1.0, a)) == fingerprint(_Point(1.0, b))) == same


def test_keys_belong_to_the_code(monkeypatch):
    k = step_key("step", 1.0)
    monkeypatch.setattr(cache_mod, "code_fingerprint", lambda: "another version of the planner")
    assert step_key("step", 1.0) != k


def test_memory_tier_is_lru_bounded_and_hands_out_copies():
    c = ContentCache(max_bytes=3000)
    big = np.zeros(100)  # ~ 950 bytes pickled
    for k in "abc":
        c.put(k, big)
    assert c.get("a") is not MISS  # a is now the most recent
    c.put("d", big)
    assert c.get("b") is MISS and c.get("a") is not MISS and c.get("d") is not MISS
    assert c.memory_bytes <= 3000
    got = c.get("a")
    got[0] = 7.0  # a value handed out can not change the stored one
    assert c.get("a")[0] == 0.0
    c.put("huge", np.zeros(10_000))  # larger than the bound: not kept
    assert c.get("huge") is MISS
    small = ContentCache(max_bytes=10**6, memory_bytes=1500)  # a memory tier of its own bound
    small.put("a", big)
    small.put("b", big)
    assert small.get("a") is MISS and small.get("b") is not MISS and small.memory_bytes <= 1500


@dataclasses.dataclass(frozen=True)
class Frozen:
    data: bytes

    @property
    def nbytes(self):
        return len(self.data)


def test_a_shared_value_is_handed_out_itself(tmp_path):
    """`shared=True`: for values nothing can change (a track file's chunks), no copy per hit
    from the memory tier; the disk tier holds its pickle (with `disk`), for another process."""
    c = ContentCache(max_bytes=3000, directory=tmp_path)
    v = Frozen(b"x" * 1000)
    assert c.memo("step", (1,), lambda: v, shared=True, disk=False) is v
    assert c.memo("step", (1,), lambda: None, shared=True) is v and c.get(step_key("step", 1)) is v
    assert c.memory_bytes == 1000 and c.stats()["hits"] == 2 and not list(tmp_path.rglob("*.pkl"))
    for k in (2, 3):
        c.memo("step", (k,), lambda: Frozen(b"y" * 1000), shared=True)
    c.memo("step", (4,), lambda: Frozen(b"z" * 1000), shared=True)  # beyond the bound: the oldest out
    assert c.get(step_key("step", 1)) is MISS and c.memory_bytes <= 3000
    assert c.memo("step", (5,), lambda: (b"ab", 3), shared=True) == (b"ab", 3)  # sized by its pickle
    assert c.get(step_key("step", 5)) == (b"ab", 3)
    c.put("huge", Frozen(b"h" * 5000), shared=True)  # larger than the bound: not kept
    assert c.get("huge") is MISS
    w = Frozen(b"w" * 100)
    assert c.memo("step", (6,), lambda: w, shared=True) is w  # disk=True: its pickle on disk too
    other = ContentCache(max_bytes=3000, directory=tmp_path)
    assert other.get(step_key("step", 6)) == w


def test_memo_stores_results_not_errors_nor_uncacheable_inputs():
    c = ContentCache()
    calls = []

    def f(x):
        calls.append(x)
        if x < 0:
            raise ValueError("negative")
        return x * 2

    assert c.memo("f", (3,), lambda: f(3)) == 6
    assert c.memo("f", (3,), lambda: f(3)) == 6
    assert calls == [3]
    for _ in range(2):
        with pytest.raises(ValueError):
            c.memo("f", (-1,), lambda: f(-1))
    assert calls == [3, -1, -1]
    o = object()
    c.memo("f", (o,), lambda: f(5))
    c.memo("f", (o,), lambda: f(5))
    assert calls == [3, -1, -1, 5, 5]


def test_disk_tier_serves_another_process_and_stays_bounded(tmp_path):
    c = ContentCache(max_bytes=10_000, directory=tmp_path)
    c.put("k" * 64, {"plan": np.arange(10.0)})
    fresh = ContentCache(max_bytes=10_000, directory=tmp_path)  # as a new worker process would
    np.testing.assert_array_equal(fresh.get("k" * 64)["plan"], np.arange(10.0))
    c.put("m" * 64, np.zeros(10), disk=False)
    assert ContentCache(10_000, tmp_path).get("m" * 64) is MISS  # memory only
    for i in range(30):
        c.put(f"{i:02d}" + "x" * 62, np.zeros(100))
    files = list(tmp_path.glob("??/*.pkl"))
    assert sum(f.stat().st_size for f in files) <= 10_000 and len(files) < 30
    for f in files:  # an entry another process removed is a miss, not an error
        f.unlink()
    assert ContentCache(10_000, tmp_path).get("29" + "x" * 62) is MISS


def test_from_env_reads_the_bound(monkeypatch, tmp_path):
    from planner.base.errors import InputError

    monkeypatch.setenv("VSS_CACHE_BYTES", "1e6")
    assert ContentCache.from_env(tmp_path).max_bytes == 1_000_000
    monkeypatch.setenv("VSS_CACHE_BYTES", "lots")
    with pytest.raises(InputError, match="VSS_CACHE_BYTES"):
        ContentCache.from_env()


def test_a_damaged_disk_entry_is_a_miss_and_removed(tmp_path):
    c = ContentCache(directory=tmp_path)
    c.put("d" * 64, {"x": np.arange(100.0)})
    f = next(tmp_path.glob("??/*.pkl"))
    f.write_bytes(f.read_bytes()[:40])  # a truncated write
    fresh = ContentCache(directory=tmp_path)
    assert fresh.get("d" * 64) is MISS and not f.exists()
    assert fresh.memo("step", (1,), lambda: 5) == 5


def test_a_value_that_cannot_be_pickled_is_computed_not_stored():
    import threading

    c = ContentCache()
    assert c.memo("lock", (1,), threading.Lock) is not None
    assert c.get(step_key("lock", 1)) is MISS


def test_a_ptp_path_survives_the_cache_as_the_same_motion():
    """PTP moves (Ruckig's Trajectory cannot be pickled) are rebuilt from what they were built
    from: the same samples to the bit."""
    from planner.trajectory.ptp import PtpPath

    path = PtpPath([0, 0, 1.5], np.eye(3), [0.2, 0.1, 1.6], np.eye(3), v=(0.5, 0.5), a=(1.0, 1.0), j=(5.0, 5.0))
    c = ContentCache()
    c.put("k", path)
    back = c.get("k")
    s = np.linspace(0, path.s_end, 50)
    a, b = path.evaluate(s, third=True), back.evaluate(s, third=True)
    for f in ("p", "dp", "ddp", "R", "w", "dw", "dddp"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f))
    assert fingerprint(path) == fingerprint(back)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(0, 9000), cut=st.integers(0, 9000), tail=st.integers(0, 5000))
def test_sha256_prefixes_are_hashlibs(seed, n, cut, tail):
    """Any string, and one sharing a prefix with it: hashlib's digests, the shared whole
    pieces not hashed again."""
    import hashlib

    from planner.base.cache import Sha256Prefixes

    rng = np.random.default_rng(seed)
    a = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
    cut = min(cut, n)
    b = a[:cut] + rng.integers(0, 256, tail, dtype=np.uint8).tobytes()
    hp = Sha256Prefixes(piece=1000, entries=64)
    assert hp.hexdigest(a) == hashlib.sha256(a).hexdigest()
    assert hp.hashed_bytes == len(a)
    assert hp.hexdigest(b) == hashlib.sha256(b).hexdigest()
    reused = min(cut // 1000, len(b) // 1000, len(a) // 1000) * 1000
    if b[:reused] == a[:reused]:
        assert hp.hashed_bytes == len(b) - reused
    assert hp.hexdigest(a) == hashlib.sha256(a).hexdigest()


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(0, 9000), cut=st.integers(0, 9000), writes=st.lists(st.integers(1, 2500), min_size=1, max_size=12))
def test_a_sha256_stream_in_any_writes_is_hashlibs_and_resumes_a_known_prefix(seed, n, cut, writes):
    """Bytes hashed as they are written, in writes of any size: hashlib's digest; a second
    string sharing a prefix resumes after its whole known pieces, as `hexdigest` does."""
    import hashlib

    from planner.base.cache import Sha256Prefixes

    rng = np.random.default_rng(seed)
    a = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
    b = a[: min(cut, n)] + rng.integers(0, 256, 3000, dtype=np.uint8).tobytes()
    hp = Sha256Prefixes(piece=1000, entries=64)
    assert hp.hexdigest(a) == hashlib.sha256(a).hexdigest()
    s, pos, k = hp.stream(), 0, 0
    while pos < len(b):
        step = writes[k % len(writes)]
        s.update(b[pos : pos + step])
        pos, k = pos + step, k + 1
    assert s.hexdigest() == hashlib.sha256(b).hexdigest()
    same = 0
    while same + 1000 <= min(len(a), len(b)) and a[same : same + 1000] == b[same : same + 1000]:
        same += 1000
    assert hp.hashed_bytes == len(b) - same


def test_sha256_prefixes_forget_beyond_their_entries():
    import hashlib

    from planner.base.cache import Sha256Prefixes

    hp = Sha256Prefixes(piece=10, entries=3)
    a = bytes(range(100))
    hp.hexdigest(a)
    assert hp.hexdigest(a) == hashlib.sha256(a).hexdigest()
    assert hp.hashed_bytes == 0  # its last three prefixes are kept (80, 90, 100 bytes): resumed at the end
    b = a[:25] + b"x"
    assert hp.hexdigest(b) == hashlib.sha256(b).hexdigest()
    assert hp.hashed_bytes == len(b)  # its prefixes of 10 and 20 bytes were evicted


def test_an_immutable_objects_encoding_is_kept_and_a_mutable_ones_is_not():
    """A frozen dataclass is encoded once (its digest kept on it: it enters many keys); equal
    content, equal keys, whether kept or fresh. A mutable dataclass is encoded every time, so
    a change of it is a new key."""

    @dataclasses.dataclass(frozen=True)
    class Frozen:
        x: np.ndarray

    @dataclasses.dataclass
    class Mutable:
        x: float

    a = Frozen(np.arange(3.0))
    k = fingerprint(a)
    assert "_content_digest" in a.__dict__
    assert fingerprint(a) == k == fingerprint(Frozen(np.arange(3.0)))
    assert fingerprint(Frozen(np.arange(4.0))) != k
    m = Mutable(1.0)
    k = fingerprint(m)
    m.x = 2.0
    assert fingerprint(m) != k
    assert "_content_digest" not in m.__dict__
