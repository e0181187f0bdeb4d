"""Threads for the compile's large batched steps.

numpy releases the GIL in its array loops and CasADi in its solvers, so two threads do nearly
two cores' work on the steps that dominate a long ride. Every split here is over independent
items (segments, samples, checks), so results do not depend on the number of threads.
(Worker threads do not inherit a caller's `np.errstate`; nothing here relies on one.)
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, Generic, Iterable, TypeVar

import numpy as np

T = TypeVar("T")
R = TypeVar("R")

#: Samples from which the per-sample steps (sampling, tensions, verification) are split.
PARALLEL_MIN_SAMPLES = 20000


def default_threads() -> int:
    """Threads a compile uses: $VSS_THREADS when set, else two (one on a single core)."""
    env = os.environ.get("VSS_THREADS", "").strip()
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            from .errors import InputError

            raise InputError(f"must be a whole number of threads, not {env!r}", location="VSS_THREADS") from None
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return min(2, cores)


def resolve(threads: int | None) -> int:
    return default_threads() if threads is None else max(1, int(threads))


def thread_map(fn: Callable[[T], R], items: Iterable[T], threads: int) -> list[R]:
    """[fn(x) for x in items], in `threads` threads (in order; the first exception is raised)."""
    items = list(items)
    if threads <= 1 or len(items) < 2:
        return [fn(x) for x in items]
    with ThreadPoolExecutor(min(threads, len(items)), thread_name_prefix="vss") as pool:
        return list(pool.map(fn, items))


def sample_chunks(K: int, threads: int) -> list[slice]:
    """Contiguous slices covering range(K): one, or `threads` from PARALLEL_MIN_SAMPLES samples."""
    n = threads if K >= PARALLEL_MIN_SAMPLES else 1
    edges = np.linspace(0, K, max(1, n) + 1).round().astype(int)
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]


class Beside:
    """Work beside the caller's own: `run` submits to a pool of `threads` threads; with one
    thread it runs at once, or with `lazy=True` when its result is first asked for (so errors
    come in the caller's order). Leaving the block drops what has not started and waits for
    what has (also on an error)."""

    def __init__(self, threads: int):
        self.pool = ThreadPoolExecutor(threads, thread_name_prefix="vss-beside") if threads > 1 else None

    def __enter__(self) -> Beside:
        return self

    def __exit__(self, *exc) -> None:
        if self.pool is not None:
            self.pool.shutdown(wait=True, cancel_futures=True)

    def run(self, fn: Callable[..., R], *args, lazy: bool = False, **kw) -> _Result[R]:
        if self.pool is not None:
            return _Result(future=self.pool.submit(fn, *args, **kw))
        call = lambda: fn(*args, **kw)  # noqa: E731
        return _Result(call=call) if lazy else _Result(value=call())


class _Result(Generic[R]):
    def __init__(self, *, future=None, call=None, value=None):
        self._future, self._call, self._value = future, call, value

    def result(self) -> R:
        if self._future is not None:
            return self._future.result()
        if self._call is not None:
            self._value, self._call = self._call(), None
        return self._value
