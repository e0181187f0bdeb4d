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

from sqlalchemy import text, update

from .db import JobRow, make_engine, now, sessions
from .jobs import run_job, sweep_temp_files, worker_id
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

    @app.task(name=TASK, queue=QUEUE)
    def compile_task(job_id: str) -> None:
        nonlocal Session
        if Session is None:
            Session = sessions(make_engine(settings.db_url))
        owner = worker_id()
        with Session() as s:
            job = s.get(JobRow, job_id)
            if job is None or job.state not in ("queued", "running"):
                return
            retried = job.state == "running"
            if job.attempts >= settings.job_max_attempts:
                job.state, job.stage = "failed", "failed"
                job.error = {"error": "WorkerLost", "message": f"gave up after {job.attempts} attempts: its worker went silent"}
                s.commit()
                return
            res = s.execute(
                update(JobRow).where(JobRow.id == job_id, JobRow.state.in_(("queued", "running")))
                .values(state="running", worker=owner, stage="starting", attempts=JobRow.attempts + 1, updated=now(),
                        **({"note": "retried: its worker went silent"} if retried else {}))
            )
            s.commit()
            if res.rowcount != 1:
                return
        run_job(job_id, settings.db_url, str(settings.artifact_dir), owner)

    app.vss_compile = compile_task  # type: ignore[attr-defined]
    return app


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
