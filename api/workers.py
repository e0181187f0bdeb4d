"""The processes that run jobs: `WorkerProcess` (one spawned process, one job at a time,
replaced alone when it dies), and inside it the `_Guard` thread beside the computation:
heartbeats, and the stop (a signal to the main thread, then the process's exit) when the job
is no longer its own or exceeds its wall-time or memory limit."""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
from dataclasses import dataclass

from sqlalchemy import select

from .db import JobRow, now
from .job_state import _session, finish_run, update_run

log = logging.getLogger("vss.jobs")
#: After the guard asks a computation to stop, how long it may take before its process exits [s].
STOP_GRACE_S = 3.0


@dataclass(frozen=True)
class JobLimits:
    """What one job may cost (from the settings; passed to the worker processes)."""

    max_duration_s: float | None = None
    max_samples: int | None = None
    max_memory_mb: float | None = None
    max_seconds: float | None = None
    max_artifact_bytes: int | None = None
    heartbeat_s: float = 2.0
    cache_bytes: int = 0  # of each tier of a worker's compile cache (0: none)

    @classmethod
    def from_settings(cls, settings) -> JobLimits:
        return cls(max_duration_s=settings.max_ride_duration_s, max_samples=settings.max_samples,
                   max_memory_mb=settings.max_compile_memory_mb, max_seconds=settings.job_max_seconds,
                   max_artifact_bytes=settings.max_artifact_bytes, heartbeat_s=heartbeat_interval(settings.job_lease_s),
                   cache_bytes=settings.cache_bytes)


def heartbeat_interval(lease_s: float) -> float:
    """Heartbeats come five times per lease (at most every 2 s): a live worker is never silent."""
    return max(0.2, min(2.0, lease_s / 5))


class Stopped(BaseException):
    """Raised in a computation that must stop (a BaseException: no `except Exception` in the
    planner may swallow it). `state` is what the job became."""

    def __init__(self, state: str = "cancelled"):
        super().__init__(state)
        self.state = state


def _rss_mb() -> float:
    """Resident memory of this process [MB] (Linux /proc; 0 where unknown)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        return 0.0


#: The job the worker's main thread computes: "stop" (why it must stop), "storing" (its result
#: is being stored: let it finish), "db" (in a database call: an exception there could leave a
#: transaction open, holding the job's row; the call's end raises instead).
_ACTIVE: dict[str, object] = {}


def _on_stop_signal(signum, frame) -> None:
    if _ACTIVE.get("running") and _ACTIVE.get("stop") and not _ACTIVE.get("storing") and not _ACTIVE.get("db"):
        raise Stopped(str(_ACTIVE["stop"]))


class _uninterrupted:
    """A database call of the worker's main thread: the stop signal waits for its end."""

    def __enter__(self):
        _ACTIVE["db"] = int(_ACTIVE.get("db", 0)) + 1

    def __exit__(self, *exc):
        _ACTIVE["db"] = int(_ACTIVE.get("db", 1)) - 1
        return False


class _Guard(threading.Thread):
    """In the worker process, beside the computation: heartbeats, and stops the computation
    when the job is no longer its own or exceeds its wall-time or memory limit."""

    def __init__(self, token: str, db_url: str, limits: JobLimits):
        super().__init__(name="vss-job-guard", daemon=True)
        self.token, self.db_url, self.limits = token, db_url, limits
        self.started = time.monotonic()
        self.done = threading.Event()
        self.main = threading.main_thread().ident if threading.current_thread() is threading.main_thread() else None

    def run(self) -> None:
        while not self.done.wait(self.limits.heartbeat_s):
            try:
                why = self._check()
            except Exception:  # the database may be briefly unavailable: the lease covers it
                log.exception("job guard")
                continue
            if why is not None:
                self._halt(why)
                return

    def _check(self) -> str | None:
        lim = self.limits
        elapsed = time.monotonic() - self.started
        if lim.max_seconds is not None and elapsed > lim.max_seconds:
            self._fail("TimeLimit", f"stopped after {elapsed:.0f} s: the wall-time limit of a job is {lim.max_seconds:g} s (VSS_JOB_MAX_SECONDS)")
            return "failed"
        rss = _rss_mb()
        if lim.max_memory_mb is not None and rss > lim.max_memory_mb:
            self._fail("MemoryLimit", f"stopped at {rss:.0f} MB: the memory limit of a compile is {lim.max_memory_mb:g} MB (VSS_MAX_COMPILE_MEMORY_MB)")
            return "failed"
        with _session(self.db_url) as s:
            n = update_run(s, self.token, heartbeat=now())
            s.commit()
        return "cancelled" if n == 0 else None

    def _fail(self, error: str, message: str) -> None:
        with _session(self.db_url) as s:
            finish_run(s, self.token, state="failed", stage="failed", error={"error": error, "message": message})
            s.commit()

    def _halt(self, why: str) -> None:
        _ACTIVE["stop"] = why
        if self.main is not None:
            signal.pthread_kill(self.main, signal.SIGUSR1)
            _raise_in_helper_threads(self.main)
        if not self.done.wait(STOP_GRACE_S) and not _ACTIVE.get("storing"):
            log.error("job computation did not stop within %.0f s (%s): exiting its worker process", STOP_GRACE_S, why)
            os._exit(3)


def _raise_in_helper_threads(main: int) -> None:
    """Stopped in the computation's helper threads (the planner's thread pools), at their next
    bytecode: a main thread waiting for them then stops too. The guard, the parent watch and
    the main thread (signalled) are left alone."""
    import ctypes

    mine = {main, threading.get_ident()}
    for t in threading.enumerate():
        if t.ident is None or t.ident in mine or t.name in ("vss-parent-watch", "vss-job-guard"):
            continue
        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(t.ident), ctypes.py_object(Stopped))


#: How often a worker process checks that its runner is still there [s].
PARENT_POLL_S = 1.0


def _init_worker(parent: int) -> None:
    """In each worker process: ignore ^C (the runner stops its workers), stop signals from the
    job guard, and exit when the runner is gone (killed, or exited without reaping its
    workers): an orphan would hold its memory for ever, and its job is requeued anyway.
    `parent` is the pid of the process that started this one, as it told it: a runner killed
    while this process was still starting is gone already (`os.getppid()` read here would be
    the pid that adopted the orphan, which never goes)."""
    from planner.base.memory import keep_freed_memory

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGUSR1, _on_stop_signal)
    keep_freed_memory()  # (a spawned interpreter: freed arrays' memory kept for the next job's)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(0)

    threading.Thread(target=watch, name="vss-parent-watch", daemon=True).start()


def _worker_main(conn, parent: int) -> None:
    """A worker process: run the jobs the runner sends, one at a time, until told to exit."""
    _init_worker(parent)
    try:  # warm: a job (and a process started anew after a stop) should not wait for the imports
        import planner.export.track_file  # noqa: F401
        import planner.pipeline.compile  # noqa: F401
        import planner.tools.workspace  # noqa: F401
        from planner.rigs.loading import load_rig

        load_rig("williams2007")
    except Exception:  # noqa: BLE001  (the job will meet the same error and report it)
        pass
    conn.send("ready")
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        except Stopped:  # a late stop signal of the last job
            continue
        if msg is None:
            return
        from .jobs import run_job

        try:
            state = run_job(*msg)
        except Stopped as exc:  # a stop signal that arrived as the job ended
            state = exc.state
        try:
            conn.send(state)
        except (BrokenPipeError, OSError):
            return


class WorkerProcess:
    """One spawned process that runs jobs one at a time; it can be replaced alone (a pool
    would break, and kill its siblings' jobs, when one process dies)."""

    def __init__(self) -> None:
        import multiprocessing as mp

        self._ctx = mp.get_context("spawn")
        self.proc = None
        self.conn = None
        self.job: tuple[str, str] | None = None  # (job id, claim token)
        self.since = 0.0
        self.start()

    def start(self) -> None:
        self.conn, child = self._ctx.Pipe()
        self.proc = self._ctx.Process(target=_worker_main, args=(child, os.getpid()), name="vss-worker", daemon=True)
        self.proc.start()
        child.close()
        self.job = None
        self.ready = False
        self.last_ride: str | None = None  # the ride of the last job handed to it (cache affinity); none yet: a new process

    @property
    def busy(self) -> bool:
        return self.job is not None

    def check_ready(self, timeout: float = 0.0) -> bool:
        """Whether the process has started and imported what jobs need (a job handed to it
        before would wait without a heartbeat). A process that died is started anew."""
        if self.ready:
            return True
        try:
            if self.conn.poll(timeout) and self.conn.recv() == "ready":
                self.ready = True
        except (EOFError, OSError):
            self.kill()
            self.start()
        return self.ready

    def submit(self, job_id: str, token: str, args: tuple) -> None:
        self.conn.send((job_id, token, *args))
        self.job, self.since = (job_id, token), time.monotonic()

    def poll(self) -> str | None:
        """None while the job runs; its final state; or "died" (the process is gone: it is
        started anew, and the job is the caller's to settle)."""
        if self.job is None:
            return None
        try:
            if self.conn.poll():
                state = self.conn.recv()
                self.job = None
                return state
        except (EOFError, OSError):
            pass
        else:
            if self.proc.is_alive():
                return None
        self.kill()
        self.start()
        return "died"

    def kill(self) -> None:
        if self.proc is not None and self.proc.is_alive():
            self.proc.kill()
        if self.proc is not None:
            self.proc.join(timeout=5)
        self.conn.close()

    def close(self) -> None:
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        if self.proc is not None:
            self.proc.join(timeout=0.5 if self.busy else 2)
        self.kill()


def stop_overdue(s, token: str, since: float, limits: JobLimits) -> bool:
    """Whether the computation of claim `token`, running since `since` (monotonic), must be
    killed from outside: its job is no longer running under the claim, or it is past its wall
    time by more than the grace the guard has to stop it (the job is then failed here)."""
    job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == "running"))
    if job is None:
        return True
    elapsed = time.monotonic() - since
    if limits.max_seconds is not None and elapsed > limits.max_seconds + 3 * STOP_GRACE_S:
        finish_run(s, token, state="failed", stage="failed", error={
            "error": "TimeLimit", "message": f"stopped after {elapsed:.0f} s: the wall-time limit of a job is {limits.max_seconds:g} s "
            "(VSS_JOB_MAX_SECONDS)"})
        return True
    return False
