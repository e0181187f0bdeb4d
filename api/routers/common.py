"""Helpers shared by the routers: rig resolution, ride validation against service limits and
against its rig, the problems of stored documents, conditional requests, jobs as served."""

from __future__ import annotations

from pydantic import ValidationError
from sqlalchemy import select
from sqlalchemy.orm import Session

from planner.base.errors import InputError, format_pydantic_errors
from planner.model.ride import MOTIONS, Keyframe, RideFile
from planner.model.rig import RigFile
from planner.rigs.loading import BUILTIN_RIGS, load_rig

from ..db import ACTIVE, JobRow, RideRevision, RideRow, RigRow
from ..http import match
from ..models import JobOut
from ..problems import Problem
from ..security import Principal
from ..settings import Settings


def get_ride_row(session: Session, who: Principal, ride_id: str) -> RideRow:
    row = None if "\x00" in ride_id else session.get(RideRow, ride_id)  # (PostgreSQL text holds no NUL)
    if row is None or row.deleted or row.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no ride {ride_id}")
    return row


def current_doc(session: Session, row: RideRow) -> dict:
    rev = session.scalar(select(RideRevision).where(RideRevision.ride_id == row.id, RideRevision.revision == row.revision))
    return rev.doc


def find_rig(session: Session, who: Principal, ref: str) -> RigRow | None:
    """One of the tenant's rigs by id, else by name (names are unique per tenant)."""
    row = session.get(RigRow, ref)
    if row is not None and row.tenant_id == who.tenant_id:
        return row
    return session.scalar(select(RigRow).where(RigRow.tenant_id == who.tenant_id, RigRow.name == ref))


def rig_doc_for(session: Session, who: Principal, ref: str) -> dict:
    """A built-in rig name, or the id or name of one of the tenant's rigs → rig document."""
    if ref in BUILTIN_RIGS:
        return load_rig(ref).to_json_dict()
    row = find_rig(session, who, ref)
    if row is None:
        raise Problem(422, "Unknown rig", f"rig {ref!r} is neither built-in ({', '.join(BUILTIN_RIGS)}) nor one of your rigs",
                      errors=[{"loc": "rig", "msg": "unknown rig"}])
    return row.doc


def check_ride_limits(ride: RideFile, settings: Settings) -> None:
    """Service limits on a ride that are known before planning (422): keyframe count, output
    rate, and the least duration (authored times, holds, canned motions) against the duration
    and sample limits. The planned duration is bounded again, exactly, before sampling."""
    errs = []
    if len(ride.keyframes) > settings.max_keyframes:
        errs.append({"loc": "keyframes", "msg": f"{len(ride.keyframes)} items exceed the service limit of {settings.max_keyframes}"})
    if ride.output_rate_hz > settings.max_output_rate_hz:
        errs.append({"loc": "output_rate_hz", "msg": f"{ride.output_rate_hz} Hz exceeds the service limit of {settings.max_output_rate_hz} Hz"})
    authored = 0.0
    extra = 0.0
    for it in ride.keyframes:
        if isinstance(it, Keyframe):
            extra += it.hold
            if it.t is not None:
                authored = max(authored, it.t)
        elif isinstance(it, tuple(MOTIONS.values())):
            extra += it.duration
    least = authored + extra
    if least > settings.max_ride_duration_s:
        errs.append({"loc": "keyframes", "msg": f"the ride lasts at least {least:.1f} s, over the service limit of {settings.max_ride_duration_s} s"})
    elif least * ride.output_rate_hz > settings.max_samples:
        errs.append({"loc": "output_rate_hz", "msg": f"the ride has at least {int(least * ride.output_rate_hz)} samples "
                                                     f"({least:.1f} s at {ride.output_rate_hz:g} Hz), over the service limit of {settings.max_samples}"})
    if errs:
        raise Problem(422, "Ride exceeds service limits", errs[0]["msg"], errors=errs)


def ride_rig_errors(ride: RideFile, rig_doc: dict) -> list[dict]:
    """What the ride asks of its rig that the rig does not allow (limits looser than the rig's,
    safety settings looser than its safety section): [{loc, msg}], empty when none."""
    from planner.model.limits import Limits
    from planner.model.safety import effective_safety

    try:
        rf = RigFile.model_validate(rig_doc)
    except ValidationError as exc:
        return format_pydantic_errors(exc, "rig").errors
    errors: list[dict] = []
    try:
        Limits(**rf.limits.model_dump()).for_ride(ride.limits, widest=rf.ride_limits_widest)
    except InputError as exc:
        errors += exc.errors
    try:
        effective_safety(rf.safety, ride.safety)
    except ValueError as exc:
        errors.append({"loc": "safety", "msg": str(exc)})
    return errors


def check_ride_against_rig(ride: RideFile, rig_doc: dict) -> None:
    errors = ride_rig_errors(ride, rig_doc)
    if errors:
        raise Problem(422, "Ride loosens its rig's limits", f"{errors[0]['loc']}: {errors[0]['msg']}", errors=errors)


def stored_problems(doc: dict, rig_doc: dict | None) -> list[dict] | None:
    """Why a stored ride document cannot be compiled today (stricter validation than when it was
    stored): None when it can."""
    try:
        ride = RideFile.model_validate(doc)
    except ValidationError as exc:
        return format_pydantic_errors(exc).errors
    if rig_doc is None:
        return [{"loc": "rig", "msg": f"rig {ride.rig!r} no longer exists"}]
    return ride_rig_errors(ride, rig_doc) or None


def require_match(if_match: str, etag: str, what: str, **extra) -> None:
    """If-Match (strong comparison): 412 unless it names the current ETag (or *)."""
    if not match(if_match, etag):
        raise Problem(412, "Precondition failed", f"{what} is at ETag {etag}, not {if_match}; reload and retry", **extra)


def shown_state(session: Session, job: JobRow) -> tuple[str, float, str]:
    """(state, progress, stage) as served: a job that follows another's computation shows that one's."""
    if job.follows and job.state in ACTIVE:
        lead = session.get(JobRow, job.follows)
        if lead is not None and lead.state in ACTIVE:
            return lead.state, lead.progress, f"{lead.stage} (shared with job {lead.id})"
    return job.state, job.progress, job.stage


def job_out(session: Session, job: JobRow) -> JobOut:
    """The job as served."""
    ok = job.state == "succeeded" and job.artifact_sha256
    track = ok and job.kind in ("compile", "cue")
    state, progress, stage = shown_state(session, job)
    return JobOut(
        id=job.id, kind=job.kind, ride_id=job.ride_id, revision=job.revision, params=job.params, state=state,
        progress=progress, stage=stage, attempts=job.attempts, created=job.created, updated=job.updated,
        reused_from=job.reused_from, follows=job.follows, note=job.note, error=job.error, report=job.report,
        track_url=f"/v1/jobs/{job.id}/track.mcap" if track else None, track_sha256=job.artifact_sha256 if track else None,
        track_bytes=job.artifact_size if track else None,
        plot_url=f"/v1/jobs/{job.id}/workspace.png" if ok and job.kind == "workspace" else None, group_id=job.group_id,
    )
