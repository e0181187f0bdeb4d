"""Threads, or forked processes, for the compile's large batched steps.

numpy releases the GIL in its array loops and CasADi in its solvers, so threads share the
cores on the steps whose work is in large arrays (sampling, tensions). Where much of a step is
Python (the planned moves' timing, the verification's blocks and safe stops), threads wait on
the GIL and processes forked from this one (`fork_pool`, `fork_map`) do the work of two cores
instead (measured: README "Tests and benchmarks"). Every split here is over independent items
(segments, samples, checks), so results do not depend on the number of threads or processes.
(Workers do not inherit a caller's `np.errstate`; nothing here relies on one.)
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
from concurrent.futures import BrokenExecutor, ProcessPoolExecutor, ThreadPoolExecutor
from typing import Callable, Iterable, Iterator, Sequence, TypeVar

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


class ChildFailed(Exception):
    """A step raised in a forked worker process. Its own error is not sent back (it need not
    pickle): the caller runs the step again in place, where it raises that error itself."""


def _in_child(fn, *args):
    try:
        return fn(*args)
    except Exception as exc:  # noqa: BLE001  (any error: the step is run again in the parent)
        raise ChildFailed(f"{type(exc).__name__}: {exc}") from None


def fork_available() -> bool:
    """Whether workers are forked from this process: on Linux only. (macOS can fork, but a
    process that has used its system frameworks, Accelerate under numpy among them, is not
    safe to fork: Python spawns there by default since 3.8; elsewhere the steps run in threads.)"""
    import sys

    return sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()


_INHERITED: Sequence[Callable[[], object]] = ()


def _child_init(fns: Sequence[Callable[[], object]] = ()) -> None:
    """A forked worker's start: `fns` kept; its own stdout and stderr (to nothing: a worker
    reports only by its results), so that it never takes a stream lock another thread of the
    parent (a progress bar's) may have held at the fork, not even to flush at its exit; and
    Ctrl-C left to the parent, which stops the workers (`terminate_workers`): a worker that
    Ctrl-C killed first would have its items run again in the parent."""
    import signal
    import sys

    global _INHERITED
    _INHERITED = fns
    sys.stdout = sys.stderr = open(os.devnull, "w")  # noqa: SIM115  (the worker's until it exits)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class _ForkPool(ProcessPoolExecutor):
    def submit(self, fn, /, *args, **kwargs):
        return super().submit(_in_child, fn, *args, **kwargs)


def fork_pool(workers: int, inherit: Sequence[Callable[[], object]] = ()) -> ProcessPoolExecutor:
    """An executor of `workers` processes forked from this one at its first submit (nothing is
    imported again). `submit(fn, *args)` pickles fn and args to a worker and its result back;
    a step that raised there fails with `ChildFailed`. For steps whose inputs are small beside
    their work (a planned move's path); shut it down like any executor. The workers inherit
    `inherit` (by the fork, not pickled: what `fork_map` runs)."""
    return _ForkPool(workers, mp_context=multiprocessing.get_context("fork"), initializer=_child_init, initargs=(tuple(inherit),))


def terminate_workers(pool) -> None:
    """Stop a process pool's workers now, running items and all (on Ctrl-C or an error, rather
    than waiting for what they run); nothing for a thread pool. Shut the pool down after."""
    if not isinstance(pool, ProcessPoolExecutor):
        return
    if hasattr(pool, "terminate_workers"):  # Python 3.14
        pool.terminate_workers()
        return
    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        proc.terminate()


def _run_inherited(i: int):
    return _INHERITED[i]()


def fork_map(fns: Sequence[Callable[[], R]], workers: int) -> list[R]:
    """[f() for f in fns] in `workers` processes forked from this one, which inherit `fns` and
    all they reach (closures over a whole track are not copied: only the results travel back,
    pickled). Results in order. An item that failed in its process (or whose process died) is
    run again here, in order, so the error raised is the earliest item's own, as in one thread;
    on an error (or Ctrl-C) here the workers are stopped at once. No process outlives the call.
    Without fork (or for one worker or item) the items run here, in order."""
    fns = list(fns)
    if workers <= 1 or len(fns) < 2 or not fork_available():
        return [f() for f in fns]
    pool = fork_pool(min(workers, len(fns)), inherit=fns)
    try:
        futures = [pool.submit(_run_inherited, i) for i in range(len(fns))]
        out: list[R] = []
        for fn, fut in zip(fns, futures):
            try:
                out.append(fut.result())
            except (ChildFailed, BrokenExecutor):
                out.append(fn())
        return out
    except BaseException:
        terminate_workers(pool)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def call_all(fns: Sequence[Callable[[], R]], workers: int, *, processes: bool = False) -> list[R]:
    """[f() for f in fns] in `workers` processes forked from this one (`fork_map`), or threads
    (`thread_map`): results in order, the earliest item's error raised, either way."""
    if processes:
        return fork_map(fns, workers)
    return thread_map(lambda f: f(), fns, workers)


def sample_chunks(K: int, threads: int) -> list[slice]:
    """Contiguous slices covering range(K): one, or `threads` from PARALLEL_MIN_SAMPLES samples."""
    n = threads_for(K, threads)
    edges = np.linspace(0, K, max(1, n) + 1).round().astype(int)
    return [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:])]
