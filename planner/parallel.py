"""Threads for the compile's large batched steps.

numpy releases the GIL in its array loops and CasADi in its solvers, so two threads do nearly
two cores' work on the steps that dominate a long ride. Every split here is over independent
items (segments, samples, checks), so results do not depend on the number of threads.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, Iterable, TypeVar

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
            raise ValueError(f"VSS_THREADS must be a whole number, not {env!r}") from None
    return min(2, len(os.sched_getaffinity(0)))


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
