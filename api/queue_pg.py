"""Jobs through procrastinate (a PostgreSQL job engine) for studios with several worker hosts.

`VSS_JOB_BACKEND=procrastinate` (PostgreSQL only): the service records the job (our `jobs`
table stays the source of truth for state, progress and reports) and defers the procrastinate
task `vss.compile`; `vss worker` processes on any host run procrastinate workers that execute
it. Procrastinate's worker heartbeats find jobs whose worker died (kill -9); every worker
retries such stalled jobs, and the retried task takes the job over, up to `job_max_attempts`.
"""

from __future__ import annotations

import asyncio
import logging
import time
from dataclasses import asdict

from sqlalchemy import select, text

from .db import ACTIVE, JobRow, make_engine, sessions
from .jobs import STOP_GRACE_S, JobLimits, WorkerProcess, claim, settle_followers, stop_overdue, sweep_temp_files, worker_id
from .settings import Settings

log = logging.getLogger("vss.queue")
QUEUE = "compile"
TASK = "vss.compile"


def _conninfo(url: str) -> str:
    for prefix in ("postgresql+psycopg://", "postgres://"):
        if url.startswith(prefix):
            return "postgresql://" + url[len(prefix):]
    return url


def make_app(settings: Settings):
    import procrastinate

    app = procrastinate.App(connector=procrastinate.PsycopgConnector(conninfo=_conninfo(settings.db_url)))
    Session = None
    limits = JobLimits.from_settings(settings)

    @app.task(name=TASK, queue=QUEUE)
    def compile_task(job_id: str) -> None:
        nonlocal Session
        if Session is None:
            Session = sessions(make_engine(settings.db_url))
        owner = worker_id()
        worker = _worker()
        while not worker.check_ready(timeout=1.0):  # warm before the claim: a claimed job heartbeats from the start
            pass
        with Session() as s:
            job = s.get(JobRow, job_id)
            if job is None:
                return
            if job.state not in ACTIVE and job.run_token:  # cancelled, its computation handed to a follower
                job = s.scalar(select(JobRow).where(JobRow.run_token == job.run_token, JobRow.state.in_(ACTIVE)))
            if job is None or job.state not in ACTIVE or job.follows is not None:
                return
            retried = job.state == "running"
            if job.attempts >= settings.job_max_attempts:
                _give_up(s, job, "its worker went silent")
                s.commit()
                return
            token = claim(s, job.id, owner, states=ACTIVE, **({"note": "retried: its worker went silent"} if retried else {}))
            s.commit()
            if token is None:
                return
            job_id = job.id
        worker.submit(job_id, token, (settings.db_url, str(settings.artifact_dir), asdict(limits)))
        stopping = None
        while (state := worker.poll()) is None:
            with Session() as s:
                overdue = stop_overdue(s, token, worker.since, limits)
                s.commit()
            stopping = (stopping or time.monotonic()) if overdue else None
            if stopping is not None and time.monotonic() - stopping > 2 * STOP_GRACE_S:
                worker.kill()
                worker.start()
                return
            worker.conn.poll(0.5)
        if state == "died":
            with Session() as s:
                job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == "running"))
                if job is not None:
                    job.state, job.stage, job.run_token, job.worker = "queued", "queued", None, None
                    job.note = "retried: its worker process died"
                    if job.attempts >= settings.job_max_attempts:
                        _give_up(s, job, "its worker process died")
                    s.commit()
                    if job.state == "queued":
                        compile_task.defer(job_id=job.id)

    app.vss_compile = compile_task  # type: ignore[attr-defined]
    return app


_WORKER: WorkerProcess | None = None


def _worker() -> WorkerProcess:
    """This process's worker process (a procrastinate worker runs one task at a time here)."""
    global _WORKER
    if _WORKER is None:
        _WORKER = WorkerProcess()
    return _WORKER


def apply_schema(settings: Settings) -> None:
    """Create procrastinate's tables once (idempotent)."""
    engine = make_engine(settings.db_url)
    with engine.connect() as c:
        exists = c.execute(text("SELECT to_regclass('procrastinate_jobs')")).scalar()
    engine.dispose()
    if not exists:
        app = make_app(settings)
        with app.open():
            app.schema_manager.apply_schema()


async def run_worker(settings: Settings, concurrency: int = 1) -> None:
    """A procrastinate worker plus the stalled-job sweeper."""
    app = make_app(settings)
    async with app.open_async():

        async def sweep() -> None:
            while True:
                await asyncio.sleep(max(1.0, settings.job_lease_s / 3))
                try:
                    sweep_temp_files(settings.artifact_dir, settings.job_lease_s)
                    for job in await app.job_manager.get_stalled_jobs(seconds_since_heartbeat=settings.job_lease_s, queue=QUEUE):
                        log.warning("retrying stalled job %s", job.id)
                        await app.job_manager.retry_job(job)
                except Exception:
                    log.exception("stalled-job sweep")

        sweeper = asyncio.create_task(sweep())
        try:
            await app.run_worker_async(queues=[QUEUE], concurrency=concurrency, update_heartbeat_interval=1.0,
                                       stalled_worker_timeout=settings.job_lease_s, install_signal_handlers=True)
        finally:
            sweeper.cancel()


def _give_up(s, job, why: str) -> None:
    """Fail `job` after its last attempt, saying why, and settle the jobs that follow it."""
    job.state, job.stage = "failed", "failed"
    job.error = {"error": "WorkerLost", "message": f"gave up after {job.attempts} attempts: {why}"}
    s.flush()
    settle_followers(s, job)
