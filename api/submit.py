"""Recording jobs: one or a group, each reusing an earlier artifact of its input, following the
active computation of its input, or queued as a new computation within the tenant's quotas.
The routers of jobs and job groups call `record_jobs`, then `defer_jobs` for an external queue."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.exc import DBAPIError, IntegrityError

from .db import ACTIVE, JobRow
from .job_state import artifact_path, cache_key, tenant_artifact_bytes
from .problems import Problem

#: Times a submission is tried again when a concurrent one queued the same computation first.
RECORD_ATTEMPTS = 3
#: PostgreSQL's deadlock_detected and serialization_failure: the transaction is safe to run again.
RETRY_SQLSTATES = ("40P01", "40001")


@dataclass(frozen=True)
class JobSpec:
    """One job to record: its kind, rig, the input document its cache key is made of, and the
    columns that say what it computes (`ride_id`, `revision`, `ride_doc`, `params`)."""

    kind: str
    rig_doc: dict
    doc: dict
    fields: dict[str, Any] = field(default_factory=dict)


def record_jobs(session, who, settings, specs: list[JobSpec], *, group_id: str | None = None, before_commit=None) -> list[JobRow]:
    """Record the jobs of `specs` in one transaction (all or none), in order: each reuses the
    artifact of an earlier job of the tenant with the same input, rig and planner version, else
    follows the active job with that input (an earlier spec of the same call included), else is
    queued as a new computation. The new computations must fit the tenant's quotas (429 for
    the queue, 409 for stored artifacts); reusing and following are always accepted.
    `before_commit(session)` adds rows that belong to the same transaction (a group)."""
    for _ in range(RECORD_ATTEMPTS):
        try:
            jobs = [_record_one(session, who, settings, spec, group_id=group_id, index=i if group_id else None)
                    for i, spec in enumerate(specs)]
            new = sum(j.state == "queued" and j.follows is None for j in jobs)
            if new:
                check_quotas(session, who, settings, adding=new)
            if before_commit is not None:
                before_commit(session)
            session.commit()
            return jobs
        except IntegrityError:  # another request queued one of these computations meanwhile: follow it
            session.rollback()
        except DBAPIError as exc:  # PostgreSQL broke a deadlock (this group's leads, a cancel's) by failing this side
            session.rollback()
            if getattr(exc.orig, "sqlstate", None) not in RETRY_SQLSTATES:
                raise
        except Problem:
            session.rollback()
            raise
    raise Problem(503, "Busy", "the jobs could not be recorded; retry", headers={"Retry-After": "1"})


def _record_one(session, who, settings, spec: JobSpec, *, group_id: str | None, index: int | None) -> JobRow:
    key = cache_key(spec.doc, spec.rig_doc, spec.kind)
    base = dict(tenant_id=who.tenant_id, kind=spec.kind, cache_key=key, rig_doc=spec.rig_doc, group_id=group_id, group_index=index,
                **spec.fields)
    for _ in range(RECORD_ATTEMPTS):
        # (looked for again after the lead: one that ended between the two looks left its artifact)
        job = _reuse(session, settings, base) or _follow(session, base) or _reuse(session, settings, base) or JobRow(**base)
        session.add(job)
        session.flush()  # a later spec with the same input follows this one
        if job.follows is None or session.scalar(select(JobRow.state).where(JobRow.id == job.follows)) in ACTIVE:
            return job
        # SQLite: the lead ended between the look-up and the INSERT (which took the write lock
        # only then), and its followers were settled without this one: look again, now alone
        session.delete(job)
        session.flush()
    raise Problem(503, "Busy", "the job could not be recorded; retry", headers={"Retry-After": "1"})


def _reuse(session, settings, base: dict) -> JobRow | None:
    """A job that takes the artifact of the tenant's earliest succeeded job with this input, if its file is there."""
    prev = session.scalar(
        select(JobRow).where(JobRow.tenant_id == base["tenant_id"], JobRow.cache_key == base["cache_key"], JobRow.state == "succeeded")
        .order_by(JobRow.created).limit(1))
    if prev is None or not prev.artifact_sha256 or not artifact_path(settings.artifact_dir, prev.artifact_sha256, base["kind"]).is_file():
        return None
    return JobRow(**base, state="succeeded", progress=1.0, stage="done", artifact_sha256=prev.artifact_sha256,
                  artifact_size=prev.artifact_size, report=prev.report, reused_from=prev.reused_from or prev.id)


def _follow(session, base: dict) -> JobRow | None:
    """A job that follows the active computation of this input, if there is one. The lead is read
    FOR SHARE (PostgreSQL): it cannot end, nor be handed over, until this transaction commits,
    so the statement that settles its followers sees this one."""
    lead = session.scalar(select(JobRow).where(JobRow.tenant_id == base["tenant_id"], JobRow.cache_key == base["cache_key"],
                                               JobRow.follows.is_(None), JobRow.state.in_(ACTIVE)).limit(1).with_for_update(read=True))
    return JobRow(**base, follows=lead.id, stage="queued") if lead is not None else None


def check_quotas(session, who, settings, *, adding: int = 1) -> None:
    """The tenant's quotas, with `adding` new computations recorded (flushed) but not committed:
    at most VSS_MAX_QUEUED_JOBS computations queued or running (429), and stored artifacts
    under VSS_MAX_ARTIFACT_BYTES (409)."""
    active = session.scalar(select(func.count()).select_from(JobRow).where(
        JobRow.tenant_id == who.tenant_id, JobRow.follows.is_(None), JobRow.state.in_(ACTIVE)))
    if active > settings.max_queued_jobs:
        before = active - adding
        more = f"; these jobs would add {adding}" if adding > 1 else ""
        raise Problem(429, "Too many queued jobs", f"{before} of your computations are queued or running, the most the service "
                      f"accepts per tenant is {settings.max_queued_jobs}{more}; wait for some to finish", headers={"Retry-After": "10"},
                      quota=settings.max_queued_jobs)
    used = tenant_artifact_bytes(session, who.tenant_id)
    if used >= settings.max_artifact_bytes:
        raise Problem(409, "Storage quota exceeded", f"your stored tracks and plots take {used} bytes, the quota is "
                      f"{settings.max_artifact_bytes}; delete rides or jobs to free space", quota=settings.max_artifact_bytes, used=used)


def defer_jobs(app_state, jobs: list[JobRow]) -> None:
    """Hand the queued computations among `jobs` to the external queue (procrastinate), if any;
    the in-process runner finds them in the database (woken now rather than at its next poll)."""
    new = [job for job in jobs if job.state == "queued" and job.follows is None]
    if not new:
        return
    queue = getattr(app_state, "queue", None)
    if queue is None:
        runner = getattr(app_state, "runner", None)
        if runner is not None:
            runner.wake()
        return
    for job in new:
        queue.vss_compile.defer(job_id=job.id)
