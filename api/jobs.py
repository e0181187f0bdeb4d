"""Jobs: state in the database, work in worker processes, artifacts content-addressed.

Two kinds: "compile" (a ride revision → verified MCAP track) and "workspace" (a rig and a
`planner.tools.workspace.WorkspaceSpec` → the map's summary as the report, its plot as a PNG).

The embedded default runs a `JobRunner` inside the service: a dispatcher thread claims queued
jobs (an atomic conditional UPDATE, safe for several runners on one database) and hands them to
a local process pool. `vss worker` runs the same runner without HTTP, on any host that shares
the database and the artifact directory. A running job reports progress (a heartbeat); one
whose runner died (kill -9) goes silent and is requeued after `job_lease_s`, up to
`job_max_attempts`, then failed with a reason. Artifacts are written atomically (temp file,
fsync, rename) under their sha256, so no partial file can ever be served.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import re
import socket
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor
from datetime import timedelta
from pathlib import Path

from sqlalchemy import select, update

from .db import JobRow, make_engine, now, sessions

log = logging.getLogger("vss.jobs")
STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL = ("succeeded", "failed", "cancelled")


#: File extension of each job kind's artifact.
ARTIFACT_EXT = {"compile": "mcap", "workspace": "png"}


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


class Cancelled(Exception):
    pass


# ------------------------------------------------------------------ inside a worker process

_ENGINES: dict[str, object] = {}


def _session(db_url: str):
    if db_url not in _ENGINES:
        _ENGINES[db_url] = sessions(make_engine(db_url))
    return _ENGINES[db_url]()


def _compile(ride_doc: dict, rig_doc: dict, progress) -> tuple[bytes, dict]:
    """A compile job's work: the verified MCAP and the report."""
    from planner.export import bundle_mcap_bytes
    from planner.model.ride import RideFile
    from planner.pipeline import compile_ride
    from planner.rigs import load_rig

    ride = RideFile.model_validate(ride_doc)
    compiled = compile_ride(ride, rig=load_rig(rig_doc), progress=progress)
    progress("export", 0.0)
    data = bundle_mcap_bytes(compiled.bundle)
    summary = compiled.summary()
    return data, {"duration_s": compiled.duration, "samples": compiled.track.n_samples, "segments": summary["segments"],
                  "verification": compiled.verification}


def _workspace(params: dict, rig_doc: dict, progress) -> tuple[bytes, dict]:
    """A workspace job's work: the plot and the map's summary."""
    from planner.rigs.loading import load_rig
    from planner.tools.workspace import WorkspaceSpec, workspace_png

    ws = WorkspaceSpec.model_validate(params).compute(load_rig(rig_doc), progress=progress)
    progress("plot", 0.0)
    return workspace_png(ws), {**ws.summary(), "feasible_mask": _packed_mask(ws.feasible)}


def _packed_mask(feasible) -> dict:
    """The map's feasible cells for the authoring tool's 3-D view: numpy.packbits (MSB first) of
    the (nx, ny, nz) boolean grid in C order, base64 (125 000 cells → 21 kB)."""
    import base64

    import numpy as np

    return {"encoding": "base64 packbits, C order (x, y, z), MSB first", "shape": list(feasible.shape),
            "data": base64.b64encode(np.packbits(np.asarray(feasible, dtype=bool).ravel())).decode("ascii")}


def run_job(job_id: str, db_url: str, artifact_dir: str, owner: str) -> str:
    """Run, verify and store one job of either kind. Runs in a worker process; returns the final state."""
    from planner.base.errors import VssError
    from planner.export.track_file import write_atomic
    from planner.pipeline import overall_progress

    with _session(db_url) as s:
        job = s.get(JobRow, job_id)
        if job is None or job.state != "running" or job.worker != owner:
            return "skipped"
        kind, ride_doc, rig_doc, params = job.kind, job.ride_doc, job.rig_doc, job.params
    overall = overall_progress if kind == "compile" else (lambda stage, fraction: 0.95 * fraction if stage == "workspace" else 0.95)
    last = [0.0]

    def progress(stage: str, fraction: float) -> None:
        t = time.monotonic()
        if t - last[0] < 0.25 and stage != "done":
            return
        last[0] = t
        p = min(0.99, overall(stage, fraction))  # 1.0 only once the artifact is stored
        with _session(db_url) as s:
            res = s.execute(
                update(JobRow).where(JobRow.id == job_id, JobRow.state == "running", JobRow.worker == owner)
                .values(progress=p, stage=stage, updated=now())
            )
            s.commit()
            if res.rowcount == 0:
                raise Cancelled()

    def finish(**values) -> None:
        with _session(db_url) as s:
            s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.state == "running", JobRow.worker == owner)
                      .values(updated=now(), **values))
            s.commit()

    try:
        if kind == "workspace":
            data, report = _workspace(params or {}, rig_doc, progress)
        else:
            data, report = _compile(ride_doc, rig_doc, progress)
        sha = hashlib.sha256(data).hexdigest()
        path = artifact_path(Path(artifact_dir), sha, kind)
        if not path.is_file():
            write_atomic(path, data)
        finish(state="succeeded", progress=1.0, stage="done", artifact_sha256=sha, artifact_size=len(data),
               report=json.loads(json.dumps(report, default=float)))
        return "succeeded"
    except Cancelled:
        return "cancelled"
    except VssError as exc:
        finish(state="failed", stage="failed", error=json.loads(json.dumps(exc.to_dict(), default=str)))
        return "failed"
    except Exception as exc:  # a bug, not bad input: fail the job with the reason, keep the worker
        log.exception("job %s crashed", job_id)
        finish(state="failed", stage="failed", error={"error": "InternalError", "message": f"{type(exc).__name__}: {exc}"})
        return "failed"


#: How often a worker process checks that its runner is still there [s].
PARENT_POLL_S = 1.0


def _init_worker() -> None:
    """In each worker process: ignore ^C (the runner stops the pool) and exit when the runner
    is gone (killed, or exited without reaping its pool): an orphan would hold its memory for
    ever, and its job is requeued by the next runner anyway."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(0)

    threading.Thread(target=watch, name="vss-parent-watch", daemon=True).start()


# -------------------------------------------------------------------------- the dispatcher


class JobRunner:
    """Claims queued jobs and runs them in a local process pool."""

    def __init__(self, db_url: str, artifact_dir: Path, *, workers: int, lease_s: float, max_attempts: int, poll_s: float = 0.2):
        self.db_url, self.artifact_dir = db_url, Path(artifact_dir)
        self.workers, self.lease_s, self.max_attempts, self.poll_s = workers, lease_s, max_attempts, poll_s
        self.Session = sessions(make_engine(db_url))
        self.owner = worker_id()
        self._pool: ProcessPoolExecutor | None = None
        self._inflight: dict[str, Future] = {}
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
        if self._pool:
            self._pool.shutdown(wait=False, cancel_futures=True)

    def _pool_get(self) -> ProcessPoolExecutor:
        if self._pool is None:
            import multiprocessing as mp

            self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=mp.get_context("spawn"), initializer=_init_worker)
        return self._pool

    # recovery
    def recover(self) -> int:
        """Requeue jobs whose runner is gone: this host's dead pids now, others after the lease."""
        host = socket.gethostname()
        n = 0
        with self.Session() as s:
            for job in s.scalars(select(JobRow).where(JobRow.state == "running")):
                h, _, pid = (job.worker or "").partition(":")
                dead_here = h == host and pid.isdigit() and not _alive(int(pid))
                stale = job.updated is not None and _aware(job.updated) < now() - timedelta(seconds=self.lease_s)
                if dead_here or stale:
                    n += self._requeue(s, job, "its worker stopped" if dead_here else "its worker went silent")
            s.commit()
        return n

    def sweep_temp_files(self) -> int:
        return sweep_temp_files(self.artifact_dir, self.lease_s)

    def _requeue(self, s, job: JobRow, why: str) -> int:
        if job.attempts >= self.max_attempts:
            job.state, job.stage = "failed", "failed"
            job.error = {"error": "WorkerLost", "message": f"gave up after {job.attempts} attempts: {why}"}
        else:
            job.state, job.stage, job.worker, job.progress = "queued", "queued", None, 0.0
            job.note = f"retried: {why}"
        job.updated = now()
        return 1

    # the loop
    def _loop(self) -> None:
        last_recover = 0.0
        while not self._stop.is_set():
            try:
                self._reap()
                if time.monotonic() - last_recover > max(1.0, self.lease_s / 4):
                    self.recover()
                    self.sweep_temp_files()
                    last_recover = time.monotonic()
                while len(self._inflight) < self.workers and self._claim_one():
                    pass
            except Exception:  # keep dispatching; the database may be briefly unavailable
                log.exception("job runner loop")
            self._stop.wait(self.poll_s)

    def _claim_one(self) -> bool:
        with self.Session() as s:
            cand = s.scalars(select(JobRow.id).where(JobRow.state == "queued").order_by(JobRow.created).limit(5)).all()
            for job_id in cand:
                res = s.execute(
                    update(JobRow).where(JobRow.id == job_id, JobRow.state == "queued")
                    .values(state="running", worker=self.owner, stage="starting", attempts=JobRow.attempts + 1, updated=now())
                )
                s.commit()
                if res.rowcount == 1:
                    fut = self._pool_get().submit(run_job, job_id, self.db_url, str(self.artifact_dir), self.owner)
                    self._inflight[job_id] = fut
                    return True
        return False

    def _reap(self) -> None:
        for job_id, fut in list(self._inflight.items()):
            if not fut.done():
                continue
            del self._inflight[job_id]
            exc = fut.exception()
            if exc is not None:  # the worker process died (BrokenProcessPool): requeue, new pool
                log.error("worker for job %s died: %s", job_id, exc)
                self._pool = None
                with self.Session() as s:
                    job = s.get(JobRow, job_id)
                    if job is not None and job.state == "running":
                        self._requeue(s, job, f"its worker process died ({type(exc).__name__})")
                    s.commit()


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
