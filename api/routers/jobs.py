"""Compile jobs and verified track downloads."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Header, Query, Request, Response
from fastapi.responses import FileResponse
from sqlalchemy import select, update

from ..db import JobRow, now
from ..deps import PrincipalDep, SessionDep, SettingsDep
from ..jobs import FINAL, artifact_path, cache_key
from ..models import JobOut
from ..problems import Problem
from .common import rig_doc_for
from .rides import current_doc, get_ride_row

router = APIRouter(tags=["jobs"])


def job_out(job: JobRow) -> JobOut:
    ok = job.state == "succeeded" and job.artifact_sha256
    return JobOut(
        id=job.id, ride_id=job.ride_id, revision=job.revision, state=job.state, progress=job.progress, stage=job.stage,
        attempts=job.attempts, created=job.created, updated=job.updated, reused_from=job.reused_from, note=job.note,
        error=job.error, report=job.report, track_url=f"/v1/jobs/{job.id}/track.mcap" if ok else None,
        track_sha256=job.artifact_sha256 if ok else None, track_bytes=job.artifact_size if ok else None,
    )


def _job(session, who, job_id: str) -> JobRow:
    job = session.get(JobRow, job_id)
    if job is None or job.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no job {job_id}")
    return job


@router.post("/v1/rides/{ride_id}/compile", status_code=202, response_model=JobOut)
def compile_ride_job(ride_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response):
    """Queue a compile of the ride's current revision. The same revision, rig and planner version
    reuse the earlier verified artifact instead of recompiling."""
    row = get_ride_row(session, who, ride_id)
    doc = current_doc(session, row)
    rig_doc = rig_doc_for(session, who, doc["rig"])
    key = cache_key(doc, rig_doc)
    prev = session.scalar(
        select(JobRow).where(JobRow.tenant_id == who.tenant_id, JobRow.cache_key == key, JobRow.state == "succeeded")
        .order_by(JobRow.created)
    )
    if prev is not None and prev.artifact_sha256 and artifact_path(settings.artifact_dir, prev.artifact_sha256).is_file():
        job = JobRow(tenant_id=who.tenant_id, ride_id=row.id, revision=row.revision, cache_key=key, ride_doc=doc, rig_doc=rig_doc,
                     state="succeeded", progress=1.0, stage="done", artifact_sha256=prev.artifact_sha256,
                     artifact_size=prev.artifact_size, report=prev.report, reused_from=prev.reused_from or prev.id)
    else:
        job = JobRow(tenant_id=who.tenant_id, ride_id=row.id, revision=row.revision, cache_key=key, ride_doc=doc, rig_doc=rig_doc)
    session.add(job)
    session.commit()
    queue = getattr(request.app.state, "queue", None)
    if queue is not None and job.state == "queued":
        queue.vss_compile.defer(job_id=job.id)
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return job_out(job)


@router.get("/v1/jobs", response_model=list[JobOut])
def list_jobs(session: SessionDep, who: PrincipalDep, ride_id: str | None = None,
              limit: Annotated[int, Query(ge=1, le=500)] = 100, offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    q = select(JobRow).where(JobRow.tenant_id == who.tenant_id)
    if ride_id:
        q = q.where(JobRow.ride_id == ride_id)
    return [job_out(j) for j in session.scalars(q.order_by(JobRow.created, JobRow.id).limit(limit).offset(offset))]


@router.get("/v1/jobs/{job_id}", response_model=JobOut)
def get_job(job_id: str, session: SessionDep, who: PrincipalDep):
    return job_out(_job(session, who, job_id))


@router.delete("/v1/jobs/{job_id}", response_model=JobOut)
def cancel_job(job_id: str, session: SessionDep, who: PrincipalDep):
    """Cancel a queued or running job (a running compile stops at its next progress report)."""
    job = _job(session, who, job_id)
    if job.state in FINAL:
        raise Problem(409, "Conflict", f"job {job_id} is already {job.state}")
    session.execute(update(JobRow).where(JobRow.id == job.id, JobRow.state.in_(("queued", "running")))
                    .values(state="cancelled", stage="cancelled", updated=now()))
    session.commit()
    session.refresh(job)
    return job_out(job)


@router.get("/v1/jobs/{job_id}/track.mcap", response_class=FileResponse,
            responses={200: {"content": {"application/octet-stream": {}}}, 206: {"description": "partial content (Range)"}})
def download_track(job_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                   if_none_match: Annotated[str | None, Header()] = None):
    """The verified MCAP: Content-Length, ETag = its sha256, Range requests. Only verified tracks exist."""
    job = _job(session, who, job_id)
    if job.state != "succeeded" or not job.artifact_sha256:
        raise Problem(409, "Track not available", f"job {job_id} is {job.state}; only verified tracks are served", state=job.state)
    path = artifact_path(settings.artifact_dir, job.artifact_sha256)
    if not path.is_file():
        raise Problem(410, "Gone", f"the artifact of job {job_id} is no longer in the store")
    tag = f'"{job.artifact_sha256}"'
    if if_none_match and tag in [t.strip() for t in if_none_match.split(",")]:
        return Response(status_code=304, headers={"ETag": tag})
    name = f"{(job.ride_doc or {}).get('name', 'track')}-r{job.revision}.mcap"
    return FileResponse(path, media_type="application/octet-stream", filename=name, headers={"ETag": tag})
