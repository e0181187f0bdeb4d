"""Rides: documents with immutable revisions; ETag / If-Match against lost updates."""

from __future__ import annotations

import json
from datetime import datetime
from typing import Annotated

from fastapi import APIRouter, Body, Header, Path, Query, Request, Response
from fastapi.responses import JSONResponse
from pydantic import TypeAdapter
from sqlalchemy import func, select, update

from planner.model.ride import RideFile, ride_sha256

from ..db import JobRow, RideRevision, RideRow, now
from ..deps import PrincipalDep, SessionDep, SettingsDep
from ..http import none_match
from ..jobs import collect_artifacts, delete_jobs
from ..models import RideOut, RidePage
from ..openapi import errors, headers
from ..problems import Problem, json_safe
from ..submit import defer_jobs
from .common import (check_ride_against_rig, check_ride_limits, current_doc, get_ride_row, require_match, rig_doc_for,
                     stored_problems)

router = APIRouter(prefix="/v1/rides", tags=["rides"])
_TIME = TypeAdapter(datetime)


def etag(ride: RideRow) -> str:
    return f'"{ride.id}.{ride.revision}"'


class _Rigs:
    """Rig documents by reference, looked up once per request (None: no such rig)."""

    def __init__(self, session, who):
        self.session, self.who, self.docs = session, who, {}

    def __call__(self, ref) -> dict | None:
        if not isinstance(ref, str):
            return None
        if ref not in self.docs:
            try:
                self.docs[ref] = rig_doc_for(self.session, self.who, ref)
            except Problem:
                self.docs[ref] = None
        return self.docs[ref]


def ride_body(row: RideRow, doc: dict, revision: int, created, updated, rigs: _Rigs) -> dict:
    """A stored revision as served: normalised when today's validation accepts it, else as
    stored (non-finite numbers as null) with its `problems`."""
    problems = stored_problems(doc, rigs(doc.get("rig", "williams2007")))
    ident = {"id": row.id, "revision": revision, "created": _TIME.dump_python(created, mode="json"),
             "updated": _TIME.dump_python(updated, mode="json")}
    if problems is None:
        return RideOut.model_validate({**doc, **ident}).model_dump(mode="json")
    return {**json_safe(doc), **ident, "problems": problems}


def _prepare(session, who, settings, ride: RideFile) -> tuple[RideFile, dict]:
    """The ride FastAPI validated from the body, checked against the service's limits and its
    rig, and the document to store (validated once: the body model is the ride)."""
    check_ride_limits(ride, settings)
    check_ride_against_rig(ride, rig_doc_for(session, who, ride.rig))
    return ride, ride.model_dump(mode="json")


_RIDE_HEADERS = headers(ETag="the ride's entity tag (its id and revision): send it as If-Match to change or delete the ride")


@router.post("", status_code=201, response_model=RideOut, responses={
    201: {"description": "the stored ride", "headers": {**_RIDE_HEADERS, **headers(Location="the ride's URL")}}, **errors(422)})
def create_ride(body: Annotated[RideFile, Body()], session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response):
    """Store a new ride (revision 1). The ride must validate, stay within the service limits and
    only tighten its rig's limits."""
    ride, doc = _prepare(session, who, settings, body)
    row = RideRow(tenant_id=who.tenant_id, revision=1)
    session.add(row)
    session.flush()
    session.add(RideRevision(ride_id=row.id, revision=1, doc=doc, sha256=ride_sha256(ride)))
    session.commit()
    response.headers["ETag"] = etag(row)
    response.headers["Location"] = f"/v1/rides/{row.id}"
    return RideOut.model_validate({**doc, "id": row.id, "revision": row.revision, "created": row.created, "updated": row.updated})


@router.get("", response_model=RidePage)
def list_rides(session: SessionDep, who: PrincipalDep, settings: SettingsDep,
               limit: Annotated[int, Query(ge=1, le=100)] = 50, offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    """The tenant's rides, oldest first. A page holds at most `limit` rides and ends before
    VSS_MAX_PAGE_BYTES (`next_offset` continues). Stored rides that cannot be compiled today
    carry `problems`."""
    q = select(RideRow).where(RideRow.tenant_id == who.tenant_id, RideRow.deleted.is_(False))
    total = session.scalar(select(func.count()).select_from(q.subquery()))
    rows = session.scalars(q.order_by(RideRow.created, RideRow.id).limit(limit).offset(offset)).all()
    rigs = _Rigs(session, who)
    items, size = [], 0
    for r in rows:
        item = ride_body(r, current_doc(session, r), r.revision, r.created, r.updated, rigs)
        size += len(json.dumps(item))
        if items and size > settings.max_page_bytes:
            break
        items.append(item)
    nxt = offset + len(items) if offset + len(items) < total else None
    return JSONResponse({"items": items, "total": total, "limit": limit, "offset": offset, "next_offset": nxt})


@router.get("/{ride_id}", response_model=RideOut, responses={200: {"headers": _RIDE_HEADERS},
                                                             304: {"description": "not modified (If-None-Match)", "headers": _RIDE_HEADERS},
                                                             **errors(404)})
def get_ride(ride_id: str, session: SessionDep, who: PrincipalDep, if_none_match: Annotated[str | None, Header()] = None):
    """The ride's current revision (`problems` when it cannot be compiled today)."""
    row = get_ride_row(session, who, ride_id)
    tag = etag(row)
    if none_match(if_none_match, tag):
        return Response(status_code=304, headers={"ETag": tag})
    return JSONResponse(ride_body(row, current_doc(session, row), row.revision, row.created, row.updated, _Rigs(session, who)),
                        headers={"ETag": tag})


@router.get("/{ride_id}/revisions/{revision}", response_model=RideOut, responses=errors(404))
def get_ride_revision(ride_id: str, revision: Annotated[int, Path(ge=1, le=2**31 - 1)], session: SessionDep, who: PrincipalDep):
    """An earlier (immutable) revision of the ride."""
    row = get_ride_row(session, who, ride_id)
    rev = session.scalar(select(RideRevision).where(RideRevision.ride_id == row.id, RideRevision.revision == revision))
    if rev is None:
        raise Problem(404, "Not found", f"ride {ride_id} has no revision {revision}")
    return JSONResponse(ride_body(row, rev.doc, rev.revision, row.created, rev.created, _Rigs(session, who)))


_IF_MATCH = "the ride's current ETag (strong comparison; `*` matches any revision): required, 428 without it"


@router.put("/{ride_id}", response_model=RideOut, responses={200: {"headers": _RIDE_HEADERS}, **errors(404, 412, 422, 428)})
def update_ride(ride_id: str, body: Annotated[RideFile, Body()], session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                response: Response, if_match: Annotated[str, Header(description=_IF_MATCH)]):
    """A new immutable revision of the ride, if `If-Match` names its current ETag (412 otherwise)."""
    row = get_ride_row(session, who, ride_id)
    require_match(if_match, etag(row), f"ride {ride_id}", current_revision=row.revision)
    ride, doc = _prepare(session, who, settings, body)
    old = row.revision
    # compare-and-set on the revision: a concurrent writer makes this update touch no row
    res = session.execute(update(RideRow).where(RideRow.id == row.id, RideRow.revision == old).values(revision=old + 1, updated=now()))
    if res.rowcount != 1:
        session.rollback()
        raise Problem(412, "Precondition failed", "the ride changed meanwhile; reload and retry")
    session.add(RideRevision(ride_id=row.id, revision=old + 1, doc=doc, sha256=ride_sha256(ride)))
    session.commit()
    session.refresh(row)
    response.headers["ETag"] = etag(row)
    return RideOut.model_validate({**doc, "id": row.id, "revision": row.revision, "created": row.created, "updated": row.updated})


@router.delete("/{ride_id}", status_code=204, responses=errors(404, 412, 428))
def delete_ride(ride_id: str, request: Request, session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                if_match: Annotated[str, Header(description=_IF_MATCH)]):
    """Delete the ride with its jobs (running ones are cancelled); their tracks are removed
    from the store once no other job references them."""
    row = get_ride_row(session, who, ride_id)
    require_match(if_match, etag(row), f"ride {ride_id}", current_revision=row.revision)
    res = session.execute(update(RideRow).where(RideRow.id == row.id, RideRow.revision == row.revision, RideRow.deleted.is_(False))
                          .values(deleted=True, updated=now()))
    if res.rowcount != 1:
        session.rollback()
        raise Problem(412, "Precondition failed", "the ride changed meanwhile; reload and retry")
    shas, heirs = delete_jobs(session, list(session.scalars(select(JobRow).where(JobRow.ride_id == row.id))))
    session.commit()
    defer_jobs(request.app.state, heirs)
    collect_artifacts(session, settings.artifact_dir, shas)
    return Response(status_code=204)
