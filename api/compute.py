"""CPU work of requests, off the event loop: a bounded pool of worker processes for the
snapshot analysis (threads would still hold the GIL). A request that finds every slot taken is
answered at once with 503 and Retry-After; the event loop only parses, forwards and answers."""

from __future__ import annotations

import asyncio
import json
import logging
import os
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from functools import lru_cache

from .problems import Problem

log = logging.getLogger("vss.compute")
#: Longest an analysis request may compute [s] before it is answered 503 (its worker is replaced).
ANALYSIS_TIMEOUT_S = 30.0


def _init(parent: int) -> None:
    import signal

    from .workers import _init_worker

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _init_worker(parent)
    import scipy.linalg  # noqa: F401  (scipy's own OpenBLAS too)
    from threadpoolctl import threadpool_limits

    from planner.rigs.loading import load_rig
    from planner.tools import analysis  # noqa: F401  (warm: the first request should not pay the imports)

    threadpool_limits(limits=1, user_api="blas")  # for the process's life: one request at a time per process
    load_rig("williams2007")


@lru_cache(maxsize=64)
def _rig(ref: str):
    from planner.rigs.loading import load_rig

    return load_rig(ref if not ref.startswith("{") else json.loads(ref))


def _run(op: str, rig: str, args: tuple) -> dict:
    """In a worker process: one analysis (`planner.tools.analysis.<op>`) → {"ok": result} or
    {"error": the VssError as a dict} (errors cross the process boundary as values)."""
    from planner.base.errors import VssError
    from planner.tools import analysis

    try:
        return {"ok": getattr(analysis, op)(_rig(rig), *args)}
    except VssError as exc:
        return {"error": exc.to_dict()}


class AnalysisPool:
    """`workers` processes, at most `max_pending` requests in them or waiting for them."""

    def __init__(self, workers: int, max_pending: int):
        self.workers, self.max_pending = workers, max_pending
        self.pending = 0
        self._pool: ProcessPoolExecutor | None = None

    def start(self) -> None:
        import multiprocessing as mp

        self._pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"), initializer=_init, initargs=(os.getpid(),))
        for _ in range(self.workers):  # start them now (in the background), not on the first request
            self._pool.submit(_noop)

    def stop(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)

    async def run(self, op: str, rig: str | dict, *args) -> dict:
        """The analysis result; a VssError becomes a 422 problem; no free slot, 503."""
        if self.pending >= self.max_pending or self._pool is None:
            raise Problem(503, "Busy", f"all {self.max_pending} analysis slots are taken; retry shortly", headers={"Retry-After": "1"})
        ref = rig if isinstance(rig, str) else json.dumps(rig, sort_keys=True)
        self.pending += 1
        try:
            fut = self._pool.submit(_run, op, ref, args)
            out = await asyncio.wait_for(asyncio.wrap_future(fut), ANALYSIS_TIMEOUT_S)
        except (BrokenProcessPool, asyncio.TimeoutError) as exc:
            log.error("analysis worker lost (%s): starting a new pool", type(exc).__name__)
            old, self._pool = self._pool, None
            if old is not None:
                old.shutdown(wait=False, cancel_futures=True)
                for p in list(getattr(old, "_processes", {}).values()):
                    p.kill()
            self.start()
            raise Problem(503, "Busy", "the analysis worker was lost; retry", headers={"Retry-After": "1"}) from None
        finally:
            self.pending -= 1
        if "error" in out:
            e = out["error"]
            raise Problem(422, "Invalid input", e.get("message", ""), errors=e.get("errors") or [{"loc": None, "msg": e.get("message", "")}],
                          **{k: v for k, v in e.items() if k not in ("error", "message", "errors")})
        return out["ok"]


def _noop() -> None:
    return None
