"""planner.base.parallel: the planner's own threads, and BLAS kept to one thread beside them."""

import threadpoolctl

import threading

import pytest

from planner.base.parallel import blas_single_threaded, map_ahead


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
