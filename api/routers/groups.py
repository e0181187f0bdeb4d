"""Job groups: a ride library compiled at once, one compile job per ride, by the same workers
as single jobs (the in-process runner, or `vss worker`s on any host through procrastinate)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Query, Request, Response
from sqlalchemy import select

from planner.model.ride import RideFile

from ..db import ACTIVE, JobGroupRow, JobRow, new_id
from ..deps import PrincipalDep, SessionDep, SettingsDep
from ..job_state import cancel_jobs, collect_artifacts, delete_jobs
from ..jobs import FINAL
from ..models import GroupJob, JobCounts, JobGroupCreate, JobGroupOut, JobGroupSummary
from ..openapi import errors, headers
from ..problems import Problem
from ..submit import JobSpec, defer_jobs, record_jobs
from .common import check_ride_against_rig, check_ride_limits, current_doc, get_ride_row, rig_doc_for, shown_state, stored_problems

router = APIRouter(prefix="/v1/job-groups", tags=["job groups"])


def _group(session, who, group_id: str) -> JobGroupRow:
    group = None if "\x00" in group_id else session.get(JobGroupRow, group_id)  # (PostgreSQL text holds no NUL)
    if group is None or group.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no job group {group_id}")
    return group


def _jobs(session, group: JobGroupRow) -> list[JobRow]:
    return list(session.scalars(select(JobRow).where(JobRow.group_id == group.id).order_by(JobRow.group_index, JobRow.id)))


def group_summary(session, group: JobGroupRow, jobs: list[JobRow], *, with_jobs: bool = False) -> JobGroupSummary:
    """The group's aggregate state from its jobs (shown as `GET /v1/jobs/{id}` shows them)."""
    counts = dict.fromkeys(("queued", "running", "succeeded", "failed", "cancelled"), 0)
    rows, progress = [], 0.0
    for job in jobs:
        state, p, stage = shown_state(session, job)
        counts[state] += 1
        progress += 1.0 if state in FINAL else p
        if with_jobs:
            track = state == "succeeded" and job.artifact_sha256
            rows.append(GroupJob(index=job.group_index or 0, id=job.id, ride_id=job.ride_id, revision=job.revision,
                                 name=(job.ride_doc or {}).get("name", ""), state=state, progress=p, stage=stage,
                                 reused_from=job.reused_from, follows=job.follows, error=job.error, url=f"/v1/jobs/{job.id}",
                                 track_url=f"/v1/jobs/{job.id}/track.mcap" if track else None,
                                 track_sha256=job.artifact_sha256 if track else None))
    total = len(jobs)
    done = sum(counts[s] for s in FINAL)
    if done < total:
        state = "queued" if counts["queued"] == total else "running"
    else:
        state = "failed" if counts["failed"] else "cancelled" if counts["cancelled"] else "succeeded"
    finished = max((j.updated for j in jobs), default=group.created) if done == total else None
    fields = dict(id=group.id, name=group.name, state=state, total=total, done=done, progress=progress / total if total else 1.0,
                  counts=JobCounts(**counts), created=group.created, finished=finished,
                  elapsed_s=max(0.0, (_aware(finished) - _aware(group.created)).total_seconds()) if finished else None,
                  jobs_url=f"/v1/jobs?group_id={group.id}")
    return JobGroupOut(**fields, jobs=rows) if with_jobs else JobGroupSummary(**fields)


def _aware(dt):
    from datetime import timezone

    return dt if dt.tzinfo else dt.replace(tzinfo=timezone.utc)


class _Rigs:
    """Rig documents by reference, looked up once per request."""

    def __init__(self, session, who):
        self.session, self.who, self.docs = session, who, {}

    def __call__(self, ref: str) -> dict:
        if ref not in self.docs:
            self.docs[ref] = rig_doc_for(self.session, self.who, ref)
        return self.docs[ref]


def _spec(session, who, settings, item: str | RideFile, rigs: _Rigs) -> JobSpec:
    """The compile of one item, checked as a single compile or ride upload checks it (a Problem
    whose `errors` locate within the item)."""
    if isinstance(item, str):
        try:
            row = get_ride_row(session, who, item)
        except Problem:
            raise Problem(422, "Invalid ride", "", errors=[{"loc": "", "msg": f"no ride {item}"}]) from None
        doc = current_doc(session, row)
        try:
            rig_doc = rigs(doc["rig"])
        except Problem:
            rig_doc = None
        problems = stored_problems(doc, rig_doc)
        if problems:
            raise Problem(422, "Invalid ride", "", errors=[{"loc": "", "msg": f"ride {item} cannot be compiled: {p['loc']}: {p['msg']} "
                                                            "(store a new revision to fix it)"} for p in problems])
        return JobSpec(kind="compile", rig_doc=rig_doc, doc=doc, fields=dict(ride_id=row.id, revision=row.revision, ride_doc=doc))
    check_ride_limits(item, settings)
    rig_doc = rigs(item.rig)
    check_ride_against_rig(item, rig_doc)
    doc = item.model_dump(mode="json")
    return JobSpec(kind="compile", rig_doc=rig_doc, doc=doc, fields=dict(ride_doc=doc))


def _item_errors(i: int, item, exc: Problem) -> list[dict]:
    where = f"rides[{i}].{'ride_id' if isinstance(item, str) else 'ride'}"
    return [{"loc": f"{where}.{e['loc']}" if e.get("loc") else where, "msg": e["msg"]}
            for e in (exc.errors or [{"loc": None, "msg": exc.detail}])]


@router.post("", status_code=202, response_model=JobGroupOut, responses={
    202: {"description": "the group and its jobs (each queued, shared with an equal one, or reused)",
          "headers": headers(Location="the group's URL (poll it)")}, **errors(409, 422, 429)})
def create_job_group(body: Annotated[JobGroupCreate, Body()], request: Request, session: SessionDep, who: PrincipalDep,
                     settings: SettingsDep, response: Response):
    """Queue a compile of each ride (a ride id of yours: its current revision; or a ride
    document), as one group. Every ride is checked first, as single compiles and uploads are:
    a 422 names each bad ride by its index (`rides[3]...`) and records nothing. Equal inputs
    share one computation or reuse an earlier artifact; the new computations must fit the
    quota of queued jobs (429) as a whole."""
    if len(body.rides) > settings.max_group_rides:
        msg = f"{len(body.rides)} rides exceed the service limit of {settings.max_group_rides} per group (VSS_MAX_GROUP_RIDES)"
        raise Problem(422, "Too many rides", msg, errors=[{"loc": "rides", "msg": msg}])
    rigs, specs, errs = _Rigs(session, who), [], []
    for i, item in enumerate(body.rides):
        try:
            specs.append(_spec(session, who, settings, item, rigs))
        except Problem as exc:
            errs += _item_errors(i, item, exc)
    if errs:
        more = f" (and {len(errs) - 1} more)" if len(errs) > 1 else ""
        raise Problem(422, "Invalid job group", f"{errs[0]['loc']}: {errs[0]['msg']}{more}", errors=errs)
    gid = new_id()
    jobs = record_jobs(session, who, settings, specs, group_id=gid,
                       before_commit=lambda s: s.add(JobGroupRow(id=gid, tenant_id=who.tenant_id, name=body.name)))
    defer_jobs(request.app.state, jobs)
    response.headers["Location"] = f"/v1/job-groups/{gid}"
    return group_summary(session, session.get(JobGroupRow, gid), jobs, with_jobs=True)


@router.get("", response_model=list[JobGroupSummary])
def list_job_groups(session: SessionDep, who: PrincipalDep, limit: Annotated[int, Query(ge=1, le=100)] = 50,
                    offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    """The tenant's job groups, oldest first, with their counts and progress."""
    groups = session.scalars(select(JobGroupRow).where(JobGroupRow.tenant_id == who.tenant_id)
                             .order_by(JobGroupRow.created, JobGroupRow.id).limit(limit).offset(offset)).all()
    return [group_summary(session, g, _jobs(session, g)) for g in groups]


@router.get("/{group_id}", response_model=JobGroupOut, responses=errors(404))
def get_job_group(group_id: str, session: SessionDep, who: PrincipalDep):
    """The group's state (counts per state, done of total, progress) and each job's state and links."""
    group = _group(session, who, group_id)
    return group_summary(session, group, _jobs(session, group), with_jobs=True)


@router.delete("/{group_id}", response_model=JobGroupOut, responses={
    200: {"description": "the group, its active jobs cancelled"}, 204: {"description": "the finished group was deleted"}, **errors(404)})
def delete_job_group(group_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep):
    """Cancel the group's queued and running jobs (200; their computations stop within seconds,
    unless a job outside the group waits for one: that one takes it over), or delete a group
    whose jobs have all finished, with its jobs (204; their artifacts are removed once no other
    job references them)."""
    group = _group(session, who, group_id)
    jobs = _jobs(session, group)
    if any(j.state in ACTIVE for j in jobs):
        heirs = cancel_jobs(session, jobs)
        session.commit()
        defer_jobs(request.app.state, heirs)
        for j in jobs:
            session.refresh(j)
        return group_summary(session, group, jobs, with_jobs=True)
    shas, _ = delete_jobs(session, jobs)
    session.delete(group)
    session.commit()
    collect_artifacts(session, settings.artifact_dir, shas)
    return Response(status_code=204)
