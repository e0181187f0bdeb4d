"""Jobs: ride compiles with verified track downloads, and rig workspace maps with their plots."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Header, Query, Request, Response
from fastapi.responses import FileResponse
from sqlalchemy import select, update

from planner.tools.workspace import WorkspaceSpec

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
    track = ok and job.kind == "compile"
    return JobOut(
        id=job.id, kind=job.kind, ride_id=job.ride_id, revision=job.revision, params=job.params, state=job.state,
        progress=job.progress, stage=job.stage, attempts=job.attempts, created=job.created, updated=job.updated,
        reused_from=job.reused_from, note=job.note, error=job.error, report=job.report,
        track_url=f"/v1/jobs/{job.id}/track.mcap" if track else None, track_sha256=job.artifact_sha256 if track else None,
        track_bytes=job.artifact_size if track else None,
        plot_url=f"/v1/jobs/{job.id}/workspace.png" if ok and job.kind == "workspace" else None,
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
    return _submit(request, session, who, settings, response, kind="compile", rig_doc=rig_doc, doc=doc,
                   ride_id=row.id, revision=row.revision, ride_doc=doc)


@router.post("/v1/rigs/{rig_id}/workspace", status_code=202, response_model=JobOut)
def workspace_job(rig_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response,
                  body: Annotated[WorkspaceSpec | None, Body()] = None):
    """Queue a workspace map of a rig (built-in name, or one of your rigs by id or name): the
    wrench-feasible, interference-free positions at one orientation on a grid. The job's
    report is the map's summary (volume, fractions, reasons), its plot a PNG at `plot_url`."""
    body = body or WorkspaceSpec()  # no body: the defaults (static, level, 50³)
    if max(body.shape) > settings.max_workspace_grid:
        raise Problem(422, "Workspace exceeds service limits", f"grid {body.grid} exceeds the service limit of {settings.max_workspace_grid} per axis",
                      errors=[{"loc": "grid", "msg": f"at most {settings.max_workspace_grid}"}])
    try:
        rig_doc = rig_doc_for(session, who, rig_id)
    except Problem as exc:
        raise Problem(404, "Not found", f"no rig {rig_id}") from exc
    params = body.model_dump(mode="json")
    return _submit(request, session, who, settings, response, kind="workspace", rig_doc=rig_doc, doc=params, params=params)


def _submit(request, session, who, settings, response, *, kind: str, rig_doc: dict, doc: dict, **fields) -> JobOut:
    """Record a job (or reuse the artifact of an earlier one with the same input, rig and
    planner version) and queue it."""
    key = cache_key(doc, rig_doc, kind)
    prev = session.scalar(
        select(JobRow).where(JobRow.tenant_id == who.tenant_id, JobRow.cache_key == key, JobRow.state == "succeeded")
        .order_by(JobRow.created)
    )
    base = dict(tenant_id=who.tenant_id, kind=kind, cache_key=key, rig_doc=rig_doc, **fields)
    if prev is not None and prev.artifact_sha256 and artifact_path(settings.artifact_dir, prev.artifact_sha256, kind).is_file():
        job = JobRow(**base, state="succeeded", progress=1.0, stage="done", artifact_sha256=prev.artifact_sha256,
                     artifact_size=prev.artifact_size, report=prev.report, reused_from=prev.reused_from or prev.id)
    else:
        job = JobRow(**base)
    session.add(job)
    session.commit()
    queue = getattr(request.app.state, "queue", None)
    if queue is not None and job.state == "queued":
        queue.vss_compile.defer(job_id=job.id)
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return job_out(job)


@router.get("/v1/jobs", response_model=list[JobOut])
def list_jobs(session: SessionDep, who: PrincipalDep, ride_id: str | None = None,
              kind: Annotated[str | None, Query(pattern="^(compile|workspace)$")] = None,
              limit: Annotated[int, Query(ge=1, le=500)] = 100, offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    q = select(JobRow).where(JobRow.tenant_id == who.tenant_id)
    if ride_id:
        q = q.where(JobRow.ride_id == ride_id)
    if kind:
        q = q.where(JobRow.kind == kind)
    return [job_out(j) for j in session.scalars(q.order_by(JobRow.created, JobRow.id).limit(limit).offset(offset))]


@router.get("/v1/jobs/{job_id}", response_model=JobOut)
def get_job(job_id: str, session: SessionDep, who: PrincipalDep):
    return job_out(_job(session, who, job_id))


@router.delete("/v1/jobs/{job_id}", response_model=JobOut)
def cancel_job(job_id: str, session: SessionDep, who: PrincipalDep):
    """Cancel a queued or running job (a running job stops at its next progress report)."""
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
    job = _succeeded(session, who, job_id, "compile", "track", "; only verified tracks are served")
    name = f"{(job.ride_doc or {}).get('name', 'track')}-r{job.revision}.mcap"
    return _artifact(job, settings, if_none_match, "application/octet-stream", name)


@router.get("/v1/jobs/{job_id}/workspace.png", response_class=FileResponse,
            responses={200: {"content": {"image/png": {}}}, 206: {"description": "partial content (Range)"}})
def download_workspace_plot(job_id: str, session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                            if_none_match: Annotated[str | None, Header()] = None):
    """The plot of a succeeded workspace job (ETag = its sha256)."""
    job = _succeeded(session, who, job_id, "workspace", "workspace plot")
    return _artifact(job, settings, if_none_match, "image/png", f"workspace-{job.id[:8]}.png")


def _succeeded(session, who, job_id: str, kind: str, what: str, why: str = "") -> JobRow:
    """The job if it is of `kind` (else 404) and has its artifact (else 409)."""
    job = _job(session, who, job_id)
    if job.kind != kind:
        raise Problem(404, "Not found", f"job {job_id} is a {job.kind} job; it has no {what}")
    if job.state != "succeeded" or not job.artifact_sha256:
        raise Problem(409, f"{what.capitalize()} not available", f"job {job_id} is {job.state}{why}", state=job.state)
    return job


def _artifact(job: JobRow, settings, if_none_match: str | None, media_type: str, filename: str):
    path = artifact_path(settings.artifact_dir, job.artifact_sha256, job.kind)
    if not path.is_file():
        raise Problem(410, "Gone", f"the artifact of job {job.id} is no longer in the store")
    tag = f'"{job.artifact_sha256}"'
    if if_none_match and tag in [t.strip() for t in if_none_match.split(",")]:
        return Response(status_code=304, headers={"ETag": tag})
    return FileResponse(path, media_type=media_type, filename=filename, headers={"ETag": tag})
