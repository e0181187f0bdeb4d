"""Jobs: state in the database, work in worker processes, artifacts content-addressed.

Three kinds: "compile" (a ride revision → verified MCAP track), "workspace" (a rig and a
`planner.tools.workspace.WorkspaceSpec` → the map's summary as the report, its plot as a PNG)
and "cue" (vehicle telemetry → a cued ride, stored as a new ride, and its verified track).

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

Here: `run_job` and the dispatcher; the work of each kind is `api.job_work`, the statements on
the jobs table are `api.job_state`, the worker processes and their guard `api.workers`.
"""

from __future__ import annotations

import json
import logging
import os
import re
import socket
import threading
import time
from dataclasses import asdict
from datetime import timedelta
from pathlib import Path

from sqlalchemy import func, select

from .db import JobRow, make_engine, now, sessions
from .job_state import (  # noqa: F401
    ARTIFACT_EXT,
    _session,
    artifact_path,
    cache_key,
    cancel,
    claim,
    collect_artifacts,
    delete_jobs,
    finish_run,
    hand_over,
    settle_followers,
    tenant_artifact_bytes,
    update_run,
)
from .job_work import _compile, _cue, _workspace
from .worker_cache import compile_cache, stage_artifact
from .workers import (  # noqa: F401
    _ACTIVE,
    STOP_GRACE_S,
    JobLimits,
    Stopped,
    WorkerProcess,
    _Guard,
    _init_worker,
    _uninterrupted,
    heartbeat_interval,
    stop_overdue,
)

log = logging.getLogger("vss.jobs")
STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL = ("succeeded", "failed", "cancelled")


def worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _store_ride(db_url: str, tenant: str, doc: dict) -> str:
    """Store a cued ride as a new ride of the tenant (revision 1); its id."""
    from planner.model.ride import RideFile, ride_sha256

    from .db import RideRevision, RideRow

    with _uninterrupted(), _session(db_url) as s:
        row = RideRow(tenant_id=tenant, revision=1)
        s.add(row)
        s.flush()
        s.add(RideRevision(ride_id=row.id, revision=1, doc=doc, sha256=ride_sha256(RideFile.model_validate(doc))))
        s.commit()
        return row.id


def run_job(job_id: str, token: str, db_url: str, artifact_dir: str, limits: dict | None = None) -> str:
    """Run, verify and store one job of either kind under claim `token`. Runs in a worker
    process; returns the final state."""
    from planner.base.errors import VssError
    from planner.pipeline import overall_progress
    from planner.pipeline.compile import Budget

    lim = JobLimits(**(limits or {}))
    t_job = time.perf_counter()
    _ACTIVE.clear()
    with _session(db_url) as s:  # by its claim: a job cancelled meanwhile may have handed it to a follower
        job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == "running"))
        if job is None:
            return "skipped"
        kind, ride_doc, rig_doc, params, tenant = job.kind, job.ride_doc, job.rig_doc, job.params, job.tenant_id
    overall = overall_progress if kind in ("compile", "cue") else (lambda stage, fraction: 0.95 * fraction if stage == "workspace" else 0.95)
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
        elif kind == "cue":
            data, report = _cue(params or {}, rig_doc, progress)
        else:
            budget = Budget(max_duration_s=lim.max_duration_s, max_samples=lim.max_samples, max_memory_mb=lim.max_memory_mb,
                            reserved_mb=lim.cache_bytes / 2**20)  # (its memory tier counts in the process's memory)
            data, report = _compile(ride_doc, rig_doc, progress, budget, compile_cache(artifact_dir, lim.cache_bytes))

        def stored(f) -> None:  # from the artifact's last byte on, the guard lets the store finish (its limits still fail the job)
            data(f) if callable(data) else f.write(data)
            _ACTIVE["storing"] = True

        sha, staged, size = stage_artifact(Path(artifact_dir), kind, stored)
        try:
            if lim.max_artifact_bytes is not None:
                with _uninterrupted(), _session(db_url) as s:
                    used = tenant_artifact_bytes(s, tenant)
                    known = s.scalar(select(func.count()).select_from(JobRow).where(JobRow.tenant_id == tenant, JobRow.artifact_sha256 == sha))
                if not known and used + size > lim.max_artifact_bytes:
                    return finish(state="failed", stage="failed", error={
                        "error": "QuotaExceeded", "message": f"the artifact of {size} bytes would take the tenant's stored "
                        f"artifacts to {used + size} bytes, over the quota of {lim.max_artifact_bytes} (VSS_MAX_ARTIFACT_BYTES): "
                        f"delete rides or jobs"})
            path = artifact_path(Path(artifact_dir), sha, kind)
            if not path.is_file():
                path.parent.mkdir(parents=True, exist_ok=True)
                os.replace(staged, path)  # atomic: the artifact appears whole or not at all
        finally:
            staged.unlink(missing_ok=True)  # (not renamed: over the quota, or the artifact was there)
        if "written_at" in report:  # the store: from the file's last byte to its name (fsync, the hash's end, the quota,
            # the rename); the job: from its claim
            report["timings_s"] |= {"store": round(time.perf_counter() - report.pop("written_at"), 4),
                                    "total": round(time.perf_counter() - t_job, 4)}
        extra = {}
        if kind == "cue":  # the cued ride becomes a ride of the tenant
            extra = {"ride_id": _store_ride(db_url, tenant, report["ride"]), "revision": 1}
        return finish(state="succeeded", progress=1.0, stage="done", artifact_sha256=sha, artifact_size=size,
                      report=json.loads(json.dumps(report, default=float)), **extra)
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
        self._wake = threading.Event()  # set by `wake` (and `stop`): the loop's wait ends early
        self._thread: threading.Thread | None = None

    # lifecycle
    def start(self) -> None:
        self.recover()
        self.sweep_temp_files()
        if self.workers > 0:
            self._thread = threading.Thread(target=self._loop, name="vss-job-runner", daemon=True)
            self._thread.start()

    def wake(self) -> None:
        """Look for queued jobs now (a submission in this process), not at the next poll."""
        self._wake.set()

    def stop(self) -> None:
        self._stop.set()
        self._wake.set()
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
                while self._claim_one([slot for slot in self._slots if not slot.busy and slot.check_ready()]):
                    pass
            except Exception:  # keep dispatching; the database may be briefly unavailable
                log.exception("job runner loop")
            self._wake.wait(self.poll_s)
            self._wake.clear()

    def _claim_one(self, free: list[WorkerProcess]) -> bool:
        """Claim the oldest queued job for one of the `free` slots: the one that last ran a job
        of the same ride if free (its process holds that ride's steps in its memory cache: an
        edit recompiles from there), else the first. False when there is none to claim."""
        if not free:
            return False
        with self.Session() as s:
            cand = s.execute(select(JobRow.id, JobRow.ride_id).where(JobRow.state == "queued", JobRow.follows.is_(None))
                             .order_by(JobRow.created).limit(5)).all()
            for job_id, ride_id in cand:
                token = claim(s, job_id, self.owner)
                s.commit()
                if token is not None:
                    slot = next((w for w in free if ride_id is not None and w.last_ride == ride_id), free[0])
                    slot.submit(job_id, token, (self.db_url, str(self.artifact_dir), asdict(self.limits)))
                    slot.last_ride = ride_id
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
