"""planner.base.parallel: the planner's own threads and forked processes, and BLAS kept to one
thread beside them."""

import numpy as np
import threadpoolctl

import os
import threading

import pytest

from planner.base.parallel import ChildFailed, blas_single_threaded, fork_available, fork_map, fork_pool, map_ahead


def _shared(n: int):
    """n floats in memory shared with forked processes."""
    import mmap

    return np.frombuffer(mmap.mmap(-1, 8 * n), dtype=float)


def _blas_threads() -> list[int]:
    return [i["num_threads"] for i in threadpoolctl.threadpool_info() if i["user_api"] == "blas"]


def test_blas_runs_in_one_thread_inside_and_is_restored():
    import scipy.linalg  # noqa: F401  (numpy's and scipy's BLAS both loaded)

    before = _blas_threads()
    assert before
    with blas_single_threaded():
        assert set(_blas_threads()) == {1}
    assert _blas_threads() == before


def test_nested_limits_restore_the_outer_setting():
    import scipy.linalg  # noqa: F401

    before = _blas_threads()
    with blas_single_threaded():
        with blas_single_threaded():
            assert set(_blas_threads()) == {1}
        assert set(_blas_threads()) == {1}
    assert _blas_threads() == before


def test_a_compile_runs_with_one_blas_thread(monkeypatch):
    import planner.pipeline.compile as pl
    from planner.model.ride import ride_from_document
    from tests.conftest import ride_doc

    seen = []
    sample = pl.sample_segments

    def spy(*a, **k):
        seen.append(_blas_threads())
        return sample(*a, **k)

    monkeypatch.setattr(pl, "sample_segments", spy)
    with threadpoolctl.threadpool_limits(limits=2, user_api="blas"):  # (also on a single core)
        pl.compile_ride(ride_from_document(ride_doc()), threads=2)
        assert set(_blas_threads()) == {2}
    assert seen and set(seen[0]) == {1}


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_map_ahead_keeps_order_bounds_the_work_ahead_and_raises_in_place(threads):
    started: list[int] = []
    lock = threading.Lock()

    def fn(x):
        with lock:
            started.append(x)
        if x == 7:
            raise ValueError(x)
        return x * x

    gen = map_ahead(fn, range(20), threads, ahead=2)
    got = [next(gen) for _ in range(5)]
    assert got == [0, 1, 4, 9, 16]
    assert len(started) <= 5 + 2  # at most `ahead` results beyond those taken
    with pytest.raises(ValueError):
        list(gen)
    assert list(map_ahead(fn, range(5), threads)) == [0, 1, 4, 9, 16]


class _Unpicklable(Exception):
    """An error that cannot travel back from a worker process (keyword-only arguments)."""

    def __init__(self, *, item):
        super().__init__(f"item {item}")
        self.item, self.pid = item, os.getpid()


def test_fork_map_runs_in_other_processes_in_order():
    out = _shared(12).reshape(6, 2)
    parent = os.getpid()

    def item(i):
        def run():
            out[i] = (i, os.getpid())  # (what the workers ran, seen here)
            return i * i, os.getpid()
        return run

    got = fork_map([item(i) for i in range(6)], 2)
    assert [g[0] for g in got] == [0, 1, 4, 9, 16, 25]
    pids = {g[1] for g in got}
    assert parent not in pids and 1 <= len(pids) <= 2
    assert out[:, 0].tolist() == list(range(6)) and set(out[:, 1].astype(int)) == pids


def test_fork_map_raises_the_earliest_failing_items_own_error_from_the_parent():
    """The errors of items 3 and 5 cannot be pickled: each is run again here, in order, so the
    error raised is item 3's own, raised in this process."""

    def item(i):
        def run():
            if i in (3, 5):
                raise _Unpicklable(item=i)
            return i
        return run

    with pytest.raises(_Unpicklable) as e:
        fork_map([item(i) for i in range(8)], 2)
    assert e.value.item == 3 and e.value.pid == os.getpid()
    assert fork_map([item(i) for i in (0, 1, 2)], 1) == [0, 1, 2]  # one worker: here, in order


def _square_or_fail(x):
    if x < 0:
        raise _Unpicklable(item=x)
    return x * x, os.getpid()


def test_a_fork_pools_steps_are_pickled_to_workers_and_failures_come_back_as_child_failed():
    pool = fork_pool(2)
    try:
        ok, bad = pool.submit(_square_or_fail, 7), pool.submit(_square_or_fail, -1)
        assert ok.result()[0] == 49 and ok.result()[1] != os.getpid()
        with pytest.raises(ChildFailed, match="_Unpicklable: item -1"):
            bad.result()
    finally:
        pool.shutdown(wait=True)


def test_an_error_stops_the_workers_at_once_not_after_their_running_items():
    """Item 0 fails (in its worker, then here); item 1 would run for a minute: its worker is
    stopped, not waited for (so Ctrl-C, which raises here too, stops a compile promptly)."""
    import time

    state = _shared(2)  # [pid of item 1's worker, 1 once it finished]

    def slow():
        state[0] = os.getpid()
        time.sleep(60)
        state[1] = 1

    def fail():
        while not state[0]:  # (item 1 is running)
            time.sleep(0.01)
        raise _Unpicklable(item=0)

    with pytest.raises(_Unpicklable):
        fork_map([fail, slow], 2)
    assert state[0] and not state[1]
    with pytest.raises(ProcessLookupError):
        os.kill(int(state[0]), 0)


def test_workers_are_forked_on_linux_only_and_run_in_place_elsewhere(monkeypatch):
    import sys

    assert fork_available() == sys.platform.startswith("linux")
    monkeypatch.setattr(sys, "platform", "darwin")  # (macOS: forking after Accelerate is not safe)
    assert not fork_available()
    assert fork_map([os.getpid, os.getpid], 2) == [os.getpid()] * 2
