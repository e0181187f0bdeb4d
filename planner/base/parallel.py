"""Threads for the compile's large batched steps.

numpy releases the GIL in its array loops and CasADi in its solvers, so two threads do nearly
two cores' work on the steps that dominate a long ride. Every split here is over independent
items (segments, samples, checks), so results do not depend on the number of threads.
(Worker threads do not inherit a caller's `np.errstate`; nothing here relies on one.)
"""

from __future__ import annotations

import contextlib
import os
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, Iterable, Iterator, TypeVar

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


def threads_for(K: int, threads: int) -> int:
    """Threads for a per-sample step over K samples: `threads` from PARALLEL_MIN_SAMPLES, else one."""
    return threads if K >= PARALLEL_MIN_SAMPLES else 1


@contextlib.contextmanager
def blas_single_threaded() -> Iterator[None]:
    """BLAS (OpenBLAS under numpy and scipy) in one thread inside: the planner's own threads
    already use the cores, and OpenBLAS's threads, which wake for larger matrix products and
    then spin, took them away (measured: the benchmark compile's timing stage 2.4 → 3.7 s of
    CPU from one batched product). Nests. The setting is process-wide and threadpoolctl lets
    one thread at a time control OpenBLAS's shared pool, so of calls overlapping from several
    threads only the first one's limit holds, while it runs (speed only: results are the same)."""
    import scipy.linalg  # noqa: F401  (scipy's own OpenBLAS, else first loaded inside, unlimited)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield


def thread_map(fn: Callable[[T], R], items: Iterable[T], threads: int) -> list[R]:
    """[fn(x) for x in items], in `threads` threads: results in order, and of several errors
    the one of the earliest item is raised (as without threads); items not started by then
    are dropped, and no thread outlives the call."""
    items = list(items)
    if threads <= 1 or len(items) < 2:
        return [fn(x) for x in items]
    pool = ThreadPoolExecutor(min(threads, len(items)), thread_name_prefix="vss")
    try:
        return list(pool.map(fn, items))
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def map_ahead(fn: Callable[[T], R], items: Iterable[T], threads: int, ahead: int | None = None) -> Iterator[R]:
    """fn(x) for x in items, in order, lazily: in `threads` threads with at most `ahead`
    (default 2 × threads) results computed before they are taken (bounded memory for large
    results). An error is raised where its item's result is taken; when the consumer stops,
    items not started are dropped and no thread outlives the generator."""
    if threads <= 1:
        yield from map(fn, items)
        return
    from collections import deque

    ahead = max(1, ahead or 2 * threads)
    it = iter(items)
    pool = ThreadPoolExecutor(threads, thread_name_prefix="vss")
    try:
        pending = deque(pool.submit(fn, x) for _, x in zip(range(ahead), it))
        while pending:
            result = pending.popleft().result()
            for x in it:
                pending.append(pool.submit(fn, x))
                break
            yield result
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def sample_chunks(K: int, threads: int) -> list[slice]:
    """Contiguous slices covering range(K): one, or `threads` from PARALLEL_MIN_SAMPLES samples."""
    n = threads_for(K, threads)
    edges = np.linspace(0, K, max(1, n) + 1).round().astype(int)
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]
