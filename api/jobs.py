"""Jobs: state in the database, work in worker processes, artifacts content-addressed.

Two kinds: "compile" (a ride revision → verified MCAP track) and "workspace" (a rig and a
`planner.workspace.WorkspaceSpec` → the map's summary as the report, its plot as a PNG).

The embedded default runs a `JobRunner` inside the service: a dispatcher thread claims queued
jobs (an atomic conditional UPDATE, safe for several runners on one database) and hands each to
one of its `WorkerProcess`es. `vss worker` runs the same runner without HTTP, on any host that
shares the database and the artifact directory.

A claim gives the job a fresh `run_token`; every write of the computation matches it, so a
worker whose job was cancelled, failed or retried elsewhere changes nothing and stops. While a
job runs, a thread in its worker process (`_Guard`) heartbeats every `heartbeat_s` whatever
the computation does, and stops the computation (a signal to the worker's main thread, then
the process's exit after `STOP_GRACE_S`) when the job is no longer its own (cancelled,
deleted), when it exceeds the wall-time limit or when the process exceeds the memory limit;
those fail the job with the reason. A job whose heartbeat is older than `job_lease_s` (its
runner or host died: kill -9) is requeued, up to `job_max_attempts`, then failed with a reason.
A limit may fail a job; it never changes a result.

One computation per input: a job submitted while another active job of the same tenant has
the same input (ride revision or workspace request, rig, planner version) *follows* it and
takes its outcome; cancelling the computing job hands the computation to its oldest follower.
Artifacts are written atomically (temp file, fsync, rename) under their sha256, so no partial
file can ever be served, and removed once no job references them.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
import signal
import socket
import threading
import time
import uuid
from dataclasses import asdict, dataclass
from datetime import timedelta
from pathlib import Path

from sqlalchemy import delete, func, select, update

from .db import ACTIVE, JobRow, make_engine, now, sessions

log = logging.getLogger("vss.jobs")
STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL = ("succeeded", "failed", "cancelled")

#: File extension of each job kind's artifact.
ARTIFACT_EXT = {"compile": "mcap", "workspace": "png"}
#: After the guard asks a computation to stop, how long it may take before its process exits [s].
STOP_GRACE_S = 3.0


def artifact_path(artifact_dir: Path, sha: str, kind: str = "compile") -> Path:
    return Path(artifact_dir) / sha[:2] / f"{sha}.{ARTIFACT_EXT[kind]}"


def cache_key(doc: dict, rig_doc: dict, kind: str = "compile") -> str:
    """Same input document (ride, or workspace request), rig and planner version → same key."""
    from planner import __version__

    blob = json.dumps({"ride" if kind == "compile" else kind: doc, "rig": rig_doc, "planner": __version__},
                      sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()


def worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def new_token() -> str:
    return uuid.uuid4().hex


@dataclass(frozen=True)
class JobLimits:
    """What one job may cost (from the settings; passed to the worker processes)."""

    max_duration_s: float | None = None
    max_samples: int | None = None
    max_memory_mb: float | None = None
    max_seconds: float | None = None
    max_artifact_bytes: int | None = None
    heartbeat_s: float = 2.0

    @classmethod
    def from_settings(cls, settings) -> JobLimits:
        return cls(max_duration_s=settings.max_ride_duration_s, max_samples=settings.max_samples,
                   max_memory_mb=settings.max_compile_memory_mb, max_seconds=settings.job_max_seconds,
                   max_artifact_bytes=settings.max_artifact_bytes, heartbeat_s=heartbeat_interval(settings.job_lease_s))


def heartbeat_interval(lease_s: float) -> float:
    """Heartbeats come five times per lease (at most every 2 s): a live worker is never silent."""
    return max(0.2, min(2.0, lease_s / 5))


class Stopped(BaseException):
    """Raised in a computation that must stop (a BaseException: no `except Exception` in the
    planner may swallow it). `state` is what the job became."""

    def __init__(self, state: str = "cancelled"):
        super().__init__(state)
        self.state = state


# ------------------------------------------------------------------ the fate of a job's followers


def settle_followers(s, leader: JobRow) -> None:
    """A computing job reached its final state: its followers take the outcome. A cancelled
    computing job hands the computation to its oldest follower instead (`hand_over`)."""
    if leader.state == "succeeded":
        s.execute(update(JobRow).where(JobRow.follows == leader.id, JobRow.state == "queued").values(
            state="succeeded", progress=1.0, stage="done", artifact_sha256=leader.artifact_sha256, artifact_size=leader.artifact_size,
            report=leader.report, reused_from=leader.reused_from or leader.id, updated=now()))
    elif leader.state == "failed":
        s.execute(update(JobRow).where(JobRow.follows == leader.id, JobRow.state == "queued").values(
            state="failed", stage="failed", error=leader.error, note=f"failed with job {leader.id}, whose computation it shared",
            updated=now()))


def hand_over(s, job: JobRow) -> JobRow | None:
    """Cancel `job` (queued or running). If other jobs follow it, the oldest takes over its
    computation (the same claim: a running computation goes on) and the others follow that
    one. Returns the new computing job, if any. The caller commits."""
    old = {k: getattr(job, k) for k in ("state", "worker", "run_token", "attempts", "progress", "stage", "heartbeat")}
    res = s.execute(update(JobRow).where(JobRow.id == job.id, JobRow.state.in_(ACTIVE))
                    .values(state="cancelled", stage="cancelled", updated=now()))
    if res.rowcount == 0:
        return None
    s.flush()
    if job.follows is not None:
        return None
    heir = s.scalar(select(JobRow).where(JobRow.follows == job.id, JobRow.state == "queued").order_by(JobRow.created, JobRow.id).limit(1))
    if heir is None:
        return None
    s.execute(update(JobRow).where(JobRow.id == heir.id, JobRow.state == "queued").values(
        follows=None, note=f"took over the computation of cancelled job {job.id}", updated=now(), **old))
    s.execute(update(JobRow).where(JobRow.follows == job.id, JobRow.state == "queued", JobRow.id != heir.id).values(follows=heir.id))
    s.flush()
    s.refresh(heir)
    return heir


def cancel(s, job: JobRow) -> JobRow | None:
    """Cancel a queued or running job (see `hand_over`). Returns a computing job that took over
    while still queued (the caller defers it with an external queue). The caller commits."""
    heir = hand_over(s, job)
    return heir if heir is not None and heir.state == "queued" else None


def tenant_artifact_bytes(s, tenant_id: str) -> int:
    """Bytes of the distinct artifacts the tenant's jobs reference."""
    sub = (select(JobRow.artifact_sha256, func.max(JobRow.artifact_size).label("size"))
           .where(JobRow.tenant_id == tenant_id, JobRow.artifact_sha256.is_not(None)).group_by(JobRow.artifact_sha256).subquery())
    return int(s.scalar(select(func.coalesce(func.sum(sub.c.size), 0))) or 0)


def collect_artifacts(s, artifact_dir: Path, shas=None, *, older_than_s: float = 0.0) -> int:
    """Remove artifacts that no job references (any tenant's): those of `shas`, or (None) every
    file of the store last changed more than `older_than_s` ago. Returns how many."""
    artifact_dir = Path(artifact_dir)
    if shas is None:
        cutoff = time.time() - older_than_s
        files = [p for p in artifact_dir.glob("*/*") if not p.name.startswith(".") and _mtime(p) < cutoff]
    else:
        files = [p for sha in shas if sha for p in artifact_dir.glob(f"{sha[:2]}/{sha}.*")]
    n = 0
    for p in files:
        sha = p.name.split(".", 1)[0]
        if s.scalar(select(func.count()).select_from(JobRow).where(JobRow.artifact_sha256 == sha)) == 0:
            try:
                p.unlink()
                n += 1
            except OSError:
                pass
    return n


def _mtime(p: Path) -> float:
    try:
        return p.stat().st_mtime
    except OSError:
        return float("inf")


def delete_jobs(s, jobs: list[JobRow]) -> tuple[set[str], list[JobRow]]:
    """Delete jobs (an active one is cancelled first, handing its computation over to a follower
    that is not deleted with it). Returns the artifacts they referenced (for
    `collect_artifacts`) and the queued jobs that took over a computation. The caller commits."""
    ids = {j.id for j in jobs}
    for j in jobs:  # followers first: they must not inherit a computation that is deleted too
        if j.state in ACTIVE and j.follows is not None:
            hand_over(s, j)
    heirs = []
    for j in jobs:
        if j.state in ACTIVE and j.follows is None:
            heir = hand_over(s, j)
            if heir is not None and heir.state == "queued":
                heirs.append(heir)
    shas = {j.artifact_sha256 for j in jobs if j.artifact_sha256}
    s.execute(delete(JobRow).where(JobRow.id.in_(ids)))
    return shas, heirs


# ------------------------------------------------------------------ inside a worker process

_ENGINES: dict[str, object] = {}


def _session(db_url: str):
    if db_url not in _ENGINES:
        _ENGINES[db_url] = sessions(make_engine(db_url))
    return _ENGINES[db_url]()


def _compile(ride_doc: dict, rig_doc: dict, progress, budget=None) -> tuple[bytes, dict]:
    """A compile job's work: the verified MCAP and the report."""
    from planner.export.track_file import track_mcap_bytes
    from planner.model.ride import RideFile, ride_sha256
    from planner.pipeline.compile import compile_ride
    from planner.rigs.loading import load_rig

    ride = RideFile.model_validate(ride_doc)
    compiled = compile_ride(ride, rig=load_rig(rig_doc), progress=progress, budget=budget)
    progress("export", 0.0)
    data = track_mcap_bytes(
        compiled.track, rig_doc=compiled.rig.to_json_dict(), limits=compiled.limits.to_dict(),
        ride_doc=compiled.ride.model_dump(mode="json"), ride_sha256=ride_sha256(compiled.ride),
        verification=compiled.verification, cable_names=compiled.rig.cable_names, planning=compiled.planning,
    )
    summary = compiled.summary()
    return data, {"duration_s": compiled.duration, "samples": compiled.track.n_samples, "segments": summary["segments"],
                  "verification": compiled.verification}


def _workspace(params: dict, rig_doc: dict, progress) -> tuple[bytes, dict]:
    """A workspace job's work: the plot and the map's summary."""
    from planner.rigs.loading import load_rig
    from planner.tools.workspace import WorkspaceSpec, workspace_png

    ws = WorkspaceSpec.model_validate(params).compute(load_rig(rig_doc), progress=progress)
    progress("plot", 0.0)
    return workspace_png(ws), ws.summary()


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


def update_run(s, token: str, **values) -> int:
    """UPDATE the running job of claim `token` (rows touched: 0 when the claim no longer runs).
    A computation handed over to a follower at this moment is missed by a statement that
    began before the hand-over committed (PostgreSQL re-checks only the rows it saw), so no
    match is tried once more, in a new transaction, before it counts."""
    for attempt in range(2):
        res = s.execute(update(JobRow).where(JobRow.run_token == token, JobRow.state == "running").values(**values))
        if res.rowcount or attempt:
            return res.rowcount
        s.commit()
    return 0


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


def finish_run(s, token: str, **values) -> JobRow | None:
    """Give the running job of claim `token` its final values and its followers the outcome.
    Returns the job, or None when the claim is no longer running (cancelled, failed, retried)."""
    if update_run(s, token, updated=now(), **values) == 0:
        return None
    job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == values.get("state", "running")))
    if job is not None:
        settle_followers(s, job)
    return job


def run_job(job_id: str, token: str, db_url: str, artifact_dir: str, limits: dict | None = None) -> str:
    """Run, verify and store one job of either kind under claim `token`. Runs in a worker
    process; returns the final state."""
    from planner.base.errors import VssError
    from planner.export.track_file import write_atomic
    from planner.pipeline import overall_progress
    from planner.pipeline.compile import Budget

    lim = JobLimits(**(limits or {}))
    _ACTIVE.clear()
    with _session(db_url) as s:  # by its claim: a job cancelled meanwhile may have handed it to a follower
        job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == "running"))
        if job is None:
            return "skipped"
        kind, ride_doc, rig_doc, params, tenant = job.kind, job.ride_doc, job.rig_doc, job.params, job.tenant_id
    overall = overall_progress if kind == "compile" else (lambda stage, fraction: 0.95 * fraction if stage == "workspace" else 0.95)
    last = [0.0]

    def progress(stage: str, fraction: float) -> None:
        t = time.monotonic()
        if t - last[0] < 0.25 and stage != "done":
            return
        last[0] = t
        p = min(0.99, overall(stage, fraction))  # 1.0 only once the artifact is stored
        with _uninterrupted(), _session(db_url) as s:
            n = update_run(s, token, progress=p, stage=stage, updated=now(), heartbeat=now())
            s.commit()
        if n == 0 or _ACTIVE.get("stop"):
            raise Stopped(str(_ACTIVE.get("stop") or "cancelled"))

    def finish(**values) -> str:
        with _uninterrupted(), _session(db_url) as s:
            job = finish_run(s, token, **values)
            s.commit()
        return values["state"] if job is not None else "cancelled"

    guard = _Guard(token, db_url, lim)
    _ACTIVE["running"] = True
    guard.start()
    try:
        if kind == "workspace":
            data, report = _workspace(params or {}, rig_doc, progress)
        else:
            budget = Budget(max_duration_s=lim.max_duration_s, max_samples=lim.max_samples, max_memory_mb=lim.max_memory_mb)
            data, report = _compile(ride_doc, rig_doc, progress, budget)
        _ACTIVE["storing"] = True  # from here on the guard lets the store finish (its limits still fail the job)
        sha = hashlib.sha256(data).hexdigest()
        if lim.max_artifact_bytes is not None:
            with _uninterrupted(), _session(db_url) as s:
                used = tenant_artifact_bytes(s, tenant)
                known = s.scalar(select(func.count()).select_from(JobRow).where(JobRow.tenant_id == tenant, JobRow.artifact_sha256 == sha))
            if not known and used + len(data) > lim.max_artifact_bytes:
                return finish(state="failed", stage="failed", error={
                    "error": "QuotaExceeded", "message": f"the artifact of {len(data)} bytes would take the tenant's stored artifacts to "
                    f"{used + len(data)} bytes, over the quota of {lim.max_artifact_bytes} (VSS_MAX_ARTIFACT_BYTES): delete rides or jobs"})
        path = artifact_path(Path(artifact_dir), sha, kind)
        if not path.is_file():
            write_atomic(path, data)
        return finish(state="succeeded", progress=1.0, stage="done", artifact_sha256=sha, artifact_size=len(data),
                      report=json.loads(json.dumps(report, default=float)))
    except Stopped as exc:
        return exc.state
    except VssError as exc:
        return finish(state="failed", stage="failed", error=json.loads(json.dumps(exc.to_dict(), default=str)))
    except Exception as exc:  # a bug, not bad input: fail the job with the reason, keep the worker
        log.exception("job %s crashed", job_id)
        return finish(state="failed", stage="failed", error={"error": "InternalError", "message": f"{type(exc).__name__}: {exc}"})
    finally:
        guard.done.set()
        guard.join(timeout=STOP_GRACE_S + 1)  # no stop signal may arrive once the job is over
        _ACTIVE.clear()


#: How often a worker process checks that its runner is still there [s].
PARENT_POLL_S = 1.0


def _init_worker() -> None:
    """In each worker process: ignore ^C (the runner stops its workers), stop signals from the
    job guard, and exit when the runner is gone (killed, or exited without reaping its
    workers): an orphan would hold its memory for ever, and its job is requeued anyway."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGUSR1, _on_stop_signal)
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(0)

    threading.Thread(target=watch, name="vss-parent-watch", daemon=True).start()


def _worker_main(conn) -> None:
    """A worker process: run the jobs the runner sends, one at a time, until told to exit."""
    _init_worker()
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
        self.proc = self._ctx.Process(target=_worker_main, args=(child,), name="vss-worker", daemon=True)
        self.proc.start()
        child.close()
        self.job = None
        self.ready = False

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


def claim(s, job_id: str, owner: str, *, states=("queued",), **extra) -> str | None:
    """Claim a job for a run: a fresh token (conditional UPDATE: one claimant wins). The caller commits."""
    token = new_token()
    res = s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.state.in_(states), JobRow.follows.is_(None)).values(
        state="running", worker=owner, run_token=token, stage="starting", attempts=JobRow.attempts + 1, updated=now(),
        heartbeat=now(), **extra))
    return token if res.rowcount == 1 else None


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


# -------------------------------------------------------------------------- the dispatcher


class JobRunner:
    """Claims queued jobs and runs them in its worker processes."""

    def __init__(self, db_url: str, artifact_dir: Path, *, workers: int, lease_s: float, max_attempts: int, poll_s: float = 0.2,
                 limits: JobLimits | None = None):
        self.db_url, self.artifact_dir = db_url, Path(artifact_dir)
        self.workers, self.lease_s, self.max_attempts, self.poll_s = workers, lease_s, max_attempts, poll_s
        self.limits = limits or JobLimits(heartbeat_s=heartbeat_interval(lease_s))
        self.Session = sessions(make_engine(db_url))
        self.owner = worker_id()
        self._slots: list[WorkerProcess] = []
        self._stopping: dict[str, float] = {}  # claim token → when its computation was seen to be no longer wanted
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    # lifecycle
    def start(self) -> None:
        self.recover()
        self.sweep_temp_files()
        if self.workers > 0:
            self._thread = threading.Thread(target=self._loop, name="vss-job-runner", daemon=True)
            self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread:
            self._thread.join(timeout=5)
        for w in self._slots:
            w.close()

    # recovery
    def recover(self) -> int:
        """Requeue jobs whose runner is gone: this host's dead pids now, others after the lease
        without a heartbeat."""
        host = socket.gethostname()
        n = 0
        with self.Session() as s:
            for job in s.scalars(select(JobRow).where(JobRow.state == "running")):
                h, _, pid = (job.worker or "").partition(":")
                dead_here = h == host and pid.isdigit() and not _alive(int(pid))
                seen = job.heartbeat or job.updated
                stale = seen is not None and _aware(seen) < now() - timedelta(seconds=self.lease_s)
                if dead_here or stale:
                    n += self._requeue(s, job, "its worker stopped" if dead_here else f"its worker sent no heartbeat for {self.lease_s:g} s")
            s.commit()
        return n

    def sweep_temp_files(self) -> int:
        return sweep_temp_files(self.artifact_dir, self.lease_s)

    def _requeue(self, s, job: JobRow, why: str) -> int:
        if job.attempts >= self.max_attempts:
            job.state, job.stage = "failed", "failed"
            job.error = {"error": "WorkerLost", "message": f"gave up after {job.attempts} attempts: {why}"}
            job.updated = now()
            s.flush()
            settle_followers(s, job)
        else:
            job.state, job.stage, job.worker, job.progress, job.run_token = "queued", "queued", None, 0.0, None
            job.note = f"retried: {why}"
            job.updated = now()
        return 1

    # the loop
    def _loop(self) -> None:
        last_recover = 0.0
        while not self._stop.is_set():
            try:
                if not self._slots:
                    self._slots = [WorkerProcess() for _ in range(self.workers)]
                self._reap()
                if time.monotonic() - last_recover > max(1.0, self.lease_s / 4):
                    self.recover()
                    self.sweep_temp_files()
                    with self.Session() as s:
                        collect_artifacts(s, self.artifact_dir, older_than_s=self.lease_s)
                    last_recover = time.monotonic()
                for slot in self._slots:
                    if not slot.busy and slot.check_ready() and not self._claim_one(slot):
                        break
            except Exception:  # keep dispatching; the database may be briefly unavailable
                log.exception("job runner loop")
            self._stop.wait(self.poll_s)

    def _claim_one(self, slot: WorkerProcess) -> bool:
        with self.Session() as s:
            cand = s.scalars(select(JobRow.id).where(JobRow.state == "queued", JobRow.follows.is_(None))
                             .order_by(JobRow.created).limit(5)).all()
            for job_id in cand:
                token = claim(s, job_id, self.owner)
                s.commit()
                if token is not None:
                    slot.submit(job_id, token, (self.db_url, str(self.artifact_dir), asdict(self.limits)))
                    return True
        return False

    def _reap(self) -> None:
        for slot in self._slots:
            if not slot.busy:
                continue
            job_id, token = slot.job
            state = slot.poll()
            if state is None:
                self._watch(slot, token)
                continue
            self._stopping.pop(token, None)
            if state == "died":  # the process died (killed, out of memory, or it exited a computation that would not stop)
                log.error("worker process for job %s died", job_id)
                with self.Session() as s:
                    job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == "running"))
                    if job is not None:
                        self._requeue(s, job, "its worker process died")
                    s.commit()

    def _watch(self, slot: WorkerProcess, token: str) -> None:
        """A computation its guard could not stop (or whose process no longer answers) is killed."""
        with self.Session() as s:
            overdue = stop_overdue(s, token, slot.since, self.limits)
            s.commit()
        if not overdue:
            self._stopping.pop(token, None)
            return
        first = self._stopping.setdefault(token, time.monotonic())
        if time.monotonic() - first > 2 * STOP_GRACE_S:
            log.error("killing the worker process of claim %s: its computation did not stop", token)
            slot.kill()
            slot.start()
            self._stopping.pop(token, None)


def sweep_temp_files(artifact_dir: Path, lease_s: float) -> int:
    """Remove temp files of artifact writes that a killed process left behind: at once when
    the writer (host-pid in the name) is a dead process on this host, else after the lease.
    They were never visible as artifacts: those appear only by an atomic rename."""
    host = socket.gethostname()
    cutoff = time.time() - lease_s
    n = 0
    for p in Path(artifact_dir).glob("*/.*"):
        try:
            if not p.is_file():
                continue
            m = re.search(rf"\.(?:{'|'.join(ARTIFACT_EXT.values())})\.(.+)-(\d+)\.[^.]+$", p.name)
            dead_here = m is not None and m.group(1) == host and not _alive(int(m.group(2)))
            if dead_here or p.stat().st_mtime < cutoff:
                p.unlink()
                n += 1
        except OSError:
            pass
    return n


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _aware(dt):
    from datetime import timezone

    return dt if dt.tzinfo else dt.replace(tzinfo=timezone.utc)
