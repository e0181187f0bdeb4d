"""Jobs: ride compiles with verified track downloads, and rig workspace maps with their plots."""

from __future__ import annotations

import re
from typing import Annotated

from fastapi import APIRouter, Body, Query, Request, Response
from fastapi.responses import StreamingResponse
from sqlalchemy import select

from planner.tools.workspace import WorkspaceSpec

from ..db import JobRow
from ..deps import PrincipalDep, SessionDep, SettingsDep
from ..http import none_match
from ..job_work import read_telemetry
from ..jobs import FINAL, artifact_path, cancel, collect_artifacts, delete_jobs
from ..models import CueRequest, JobOut
from ..openapi import binary, errors, headers
from ..problems import Problem, problem_response
from ..submit import JobSpec, defer_jobs, record_jobs
from .common import current_doc, get_ride_row, job_out, rig_doc_for, stored_problems

router = APIRouter(tags=["jobs"])


def _job(session, who, job_id: str) -> JobRow:
    job = None if "\x00" in job_id else session.get(JobRow, job_id)  # (PostgreSQL text holds no NUL)
    if job is None or job.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no job {job_id}")
    return job


_SUBMITTED = {202: {"description": "the job (queued, shared with an equal one, or reused)",
                    "headers": headers(Location="the job's URL (poll it)")}, **errors(404, 409, 422, 429)}


@router.post("/v1/rides/{ride_id}/compile", status_code=202, response_model=JobOut, responses=_SUBMITTED)
def compile_ride(ride_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response):
    """Queue a compile of the ride's current revision. The same revision, rig and planner version
    reuse the earlier verified artifact, or share the computation already under way."""
    row = get_ride_row(session, who, ride_id)
    doc = current_doc(session, row)
    rig_doc = rig_doc_for(session, who, doc["rig"])
    problems = stored_problems(doc, rig_doc)
    if problems:
        raise Problem(422, "Ride cannot be compiled", f"{problems[0]['loc']}: {problems[0]['msg']} (store a new revision to fix it)",
                      errors=problems)
    return _submit(request, session, who, settings, response, kind="compile", rig_doc=rig_doc, doc=doc,
                   ride_id=row.id, revision=row.revision, ride_doc=doc)


@router.post("/v1/rigs/{rig_id}/workspace", status_code=202, response_model=JobOut, responses=_SUBMITTED)
def create_workspace_job(rig_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response,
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


@router.post("/v1/cue", status_code=202, response_model=JobOut, responses=_SUBMITTED)
def create_cue_job(body: Annotated[CueRequest, Body()], request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                   response: Response):
    """Queue a motion cue of vehicle telemetry (CSV text or a base64 MCAP with sensor_msgs/Imu,
    README "Motion cueing"): a worker makes the ride (one `motion: samples` item, verified, scaled
    down until it passes: never infeasible), stores it as a new ride (`ride_id`) and its track
    (`track_url`); the report carries the scorecard. The telemetry is read here: its errors are
    422 problems naming the line or message and the column."""
    from planner.base.errors import InputError

    try:
        tel = read_telemetry(body.model_dump())
    except InputError as exc:
        raise Problem(422, "Invalid telemetry", str(exc), errors=[{"loc": "telemetry", "msg": str(exc)}]) from None
    limit = settings.max_ride_duration_s
    if tel.duration > limit or tel.duration * body.output_rate_hz > settings.max_samples:
        msg = f"the telemetry lasts {tel.duration:.1f} s: at {body.output_rate_hz:g} Hz over the service limits " \
              f"({limit} s, {settings.max_samples} samples)"
        raise Problem(422, "Telemetry exceeds service limits", msg, errors=[{"loc": "telemetry", "msg": msg}])
    if body.output_rate_hz > settings.max_output_rate_hz:
        msg = f"{body.output_rate_hz} Hz exceeds the service limit of {settings.max_output_rate_hz} Hz"
        raise Problem(422, "Telemetry exceeds service limits", msg, errors=[{"loc": "output_rate_hz", "msg": msg}])
    rig_doc = rig_doc_for(session, who, body.rig)
    params = body.model_dump(mode="json")
    return _submit(request, session, who, settings, response, kind="cue", rig_doc=rig_doc, doc=params, params=params)


def _submit(request, session, who, settings, response, *, kind: str, rig_doc: dict, doc: dict, **fields) -> JobOut:
    """Record a job (`api.submit.record_jobs`: reused, shared or queued) and answer with it."""
    [job] = record_jobs(session, who, settings, [JobSpec(kind=kind, rig_doc=rig_doc, doc=doc, fields=fields)])
    defer_jobs(request.app.state, [job])
    response.headers["Location"] = f"/v1/jobs/{job.id}"
    return job_out(session, job)


@router.get("/v1/jobs", response_model=list[JobOut])
def list_jobs(session: SessionDep, who: PrincipalDep, ride_id: Annotated[str | None, Query(max_length=64, pattern="^[0-9A-Za-z_-]+$")] = None,
              kind: Annotated[str | None, Query(pattern="^(compile|workspace|cue)$")] = None,
              group_id: Annotated[str | None, Query(max_length=64, pattern="^[0-9A-Za-z_-]+$", description="the jobs of one job group")] = None,
              limit: Annotated[int, Query(ge=1, le=500)] = 100, offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    """The tenant's jobs, oldest first."""
    q = select(JobRow).where(JobRow.tenant_id == who.tenant_id)
    if ride_id:
        q = q.where(JobRow.ride_id == ride_id)
    if kind:
        q = q.where(JobRow.kind == kind)
    if group_id:
        q = q.where(JobRow.group_id == group_id)
    return [job_out(session, j) for j in session.scalars(q.order_by(JobRow.created, JobRow.id).limit(limit).offset(offset))]


#: The longest a request may wait for a job to finish [s], and how often it looks meanwhile:
#: every POLL_S for the first FAST_S (a recompile after an edit takes about a second), then
#: less often, up to SLOW_S between looks.
MAX_WAIT_S = 30.0
POLL_S, FAST_S, SLOW_S = 0.02, 3.0, 0.25


@router.get("/v1/jobs/{job_id}", response_model=JobOut, responses=errors(404, 422))
async def get_job(job_id: str, request: Request, who: PrincipalDep, wait_s: Annotated[float, Query(
        ge=0, le=MAX_WAIT_S, description="wait up to this many seconds for the job to finish (succeeded, failed or cancelled) "
        "before answering: the job as it is then (a long poll: a client learns of the end within tens of milliseconds, "
        "without polling itself)")] = 0.0):
    """State, progress and stage; the report of a succeeded job, the reason of a failed one.
    With `wait_s`, the answer comes when the job finishes or the seconds are over, whichever is
    first (or when the client goes away)."""
    import asyncio
    import time

    from starlette.concurrency import run_in_threadpool

    Session = request.app.state.Session

    def read() -> JobOut:
        with Session() as s:
            return job_out(s, _job(s, who, job_id))

    def ended() -> bool:  # a look at the job's own state alone (a follower ends with its lead)
        with Session() as s:
            return s.scalar(select(JobRow.state).where(JobRow.id == job_id)) in FINAL + (None,)

    out = await run_in_threadpool(read)
    start = time.monotonic()
    if out.state in FINAL or wait_s <= 0:
        return out
    while (left := start + wait_s - time.monotonic()) > 0:
        await asyncio.sleep(min(left, POLL_S if time.monotonic() - start < FAST_S else SLOW_S))
        if await request.is_disconnected() or await run_in_threadpool(ended):
            break
    return await run_in_threadpool(read)


@router.delete("/v1/jobs/{job_id}", response_model=JobOut, responses={
    200: {"description": "the job, cancelled"}, 204: {"description": "the finished job was deleted"}, **errors(404)})
def delete_job(job_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep):
    """Cancel a queued or running job (200; its computation stops within seconds, unless another
    job waits for it: that one takes it over), or delete a finished job (204; its artifact is
    removed once no other job references it)."""
    job = _job(session, who, job_id)
    if job.state in FINAL:
        shas, _ = delete_jobs(session, [job])
        session.commit()
        collect_artifacts(session, settings.artifact_dir, shas)
        return Response(status_code=204)
    heir = cancel(session, job)
    session.commit()
    if heir is not None:
        defer_jobs(request.app.state, [heir])
    session.refresh(job)
    return job_out(session, job)


_ARTIFACT_HEADERS = headers(ETag="the artifact's sha256, quoted", Content_Length="bytes of the body",
                            Accept_Ranges="bytes", Content_Disposition="attachment with a file name")


def _download(media_type: str, what: str) -> dict:
    return {200: {**binary(media_type, what), "headers": _ARTIFACT_HEADERS},
            206: {**binary(media_type, "the requested range (Range)"),
                  "headers": {**_ARTIFACT_HEADERS, **headers(Content_Range="bytes FIRST-LAST/SIZE")}},
            304: {"description": "not modified (If-None-Match)", "headers": headers(ETag="the artifact's sha256, quoted")},
            **errors(404, 409, 410, 416)}


@router.get("/v1/jobs/{job_id}/track.mcap", response_class=Response, responses=_download("application/octet-stream", "the verified MCAP track"))
def download_track(job_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep):
    """The verified MCAP: Content-Length, ETag = its sha256, Range (one range), If-None-Match,
    If-Range. Only verified tracks exist."""
    job = _succeeded(session, who, job_id, ("compile", "cue"), "track", "; only verified tracks are served")
    name = f"{(job.ride_doc or job.params or {}).get('name', 'track')}-r{job.revision or 1}.mcap"
    return _artifact(request, job, settings, "application/octet-stream", name)


@router.get("/v1/jobs/{job_id}/workspace.png", response_class=Response, responses=_download("image/png", "the workspace plot"))
def download_workspace_plot(job_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep):
    """The plot of a succeeded workspace job (ETag = its sha256)."""
    job = _succeeded(session, who, job_id, "workspace", "workspace plot")
    return _artifact(request, job, settings, "image/png", f"workspace-{job.id[:8]}.png")


def _succeeded(session, who, job_id: str, kind: str | tuple[str, ...], what: str, why: str = "") -> JobRow:
    """The job if it is of `kind` (else 404) and has its artifact (else 409)."""
    job = _job(session, who, job_id)
    if job.kind not in ((kind,) if isinstance(kind, str) else kind):
        raise Problem(404, "Not found", f"job {job_id} is a {job.kind} job; it has no {what}")
    if job.state != "succeeded" or not job.artifact_sha256:
        raise Problem(409, f"{what.capitalize()} not available", f"job {job_id} is {job.state}{why}", state=job.state)
    return job


def safe_filename(name: str) -> str:
    """A download name without path separators or anything a shell or header would misread."""
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "download"
    return name[:150]


#: Bytes per read of a download.
CHUNK = 256 * 1024


def _artifact(request: Request, job: JobRow, settings, media_type: str, filename: str):
    path = artifact_path(settings.artifact_dir, job.artifact_sha256, job.kind)
    try:
        size = path.stat().st_size
    except OSError:
        raise Problem(410, "Gone", f"the artifact of job {job.id} is no longer in the store") from None
    tag = f'"{job.artifact_sha256}"'
    base = {"ETag": tag, "Accept-Ranges": "bytes", "Content-Disposition": f'attachment; filename="{safe_filename(filename)}"',
            "Cache-Control": "private, max-age=86400"}
    if none_match(request.headers.get("if-none-match"), tag):
        return Response(status_code=304, headers={"ETag": tag, "Cache-Control": base["Cache-Control"]})
    first, last, status = 0, size - 1, 200
    spec = request.headers.get("range")
    if_range = request.headers.get("if-range")
    if spec and (if_range is None or if_range.strip() == tag):
        rng = _parse_range(spec, size)
        if rng == "unsatisfiable":
            return problem_response(416, "Range not satisfiable", f"the artifact has {size} bytes; {spec!r} selects none of them",
                                    request.url.path, headers={"Content-Range": f"bytes */{size}", "ETag": tag})
        if rng is not None:
            first, last, status = rng[0], rng[1], 206
            base["Content-Range"] = f"bytes {first}-{last}/{size}"
    length = max(0, last - first + 1)
    base["Content-Length"] = str(length)
    if request.scope.get("vss.head"):
        return Response(status_code=status, headers=base, media_type=media_type)

    def chunks():
        with open(path, "rb") as f:
            f.seek(first)
            left = length
            while left > 0:
                data = f.read(min(CHUNK, left))
                if not data:
                    return
                left -= len(data)
                yield data

    return StreamingResponse(chunks(), status_code=status, headers=base, media_type=media_type)


def _parse_range(spec: str, size: int):
    """One `bytes=` range → (first, last); None to ignore the header (another unit, several
    ranges, malformed: RFC 9110 §14.2 lets a server serve the whole representation);
    "unsatisfiable" when it selects no byte."""
    m = re.fullmatch(r"\s*bytes\s*=\s*(\d*)\s*-\s*(\d*)\s*", spec)
    if m is None or (not m.group(1) and not m.group(2)) or len(spec) > 200:
        return None
    a, b = m.group(1), m.group(2)
    if not a:  # suffix: the last b bytes
        n = int(b)
        if n == 0 or size == 0:
            return "unsatisfiable"
        return max(0, size - n), size - 1
    first = int(a)
    last = size - 1 if not b else min(int(b), size - 1)
    if b and int(b) < first:
        return None
    if first >= size:
        return "unsatisfiable"
    return first, last

