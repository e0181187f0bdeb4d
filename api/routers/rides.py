"""Rides: documents with immutable revisions; ETag / If-Match against lost updates."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Header, Path, Query, Response
from sqlalchemy import func, select

from planner.model.ride import RideFile, ride_sha256

from ..db import RideRevision, RideRow, now
from ..deps import PrincipalDep, SessionDep, SettingsDep
from ..models import RideOut, RidePage
from ..problems import Problem
from .common import check_ride_limits, rig_doc_for, validate_ride

router = APIRouter(prefix="/v1/rides", tags=["rides"])


def etag(ride: RideRow) -> str:
    return f'"{ride.id}.{ride.revision}"'


def _out(row: RideRow, doc: dict) -> RideOut:
    return RideOut.model_validate({**doc, "id": row.id, "revision": row.revision, "created": row.created, "updated": row.updated})


def get_ride_row(session, who, ride_id: str) -> RideRow:
    row = session.get(RideRow, ride_id)
    if row is None or row.deleted or row.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no ride {ride_id}")
    return row


def current_doc(session, row: RideRow) -> dict:
    rev = session.scalar(select(RideRevision).where(RideRevision.ride_id == row.id, RideRevision.revision == row.revision))
    return rev.doc


def _check_if_match(row: RideRow, if_match: str | None) -> None:
    if if_match is None:
        return
    tags = [t.strip().removeprefix("W/") for t in if_match.split(",")]
    if "*" not in tags and etag(row) not in tags:
        raise Problem(412, "Precondition failed", f"the ride is at revision {row.revision} (ETag {etag(row)}); reload and retry",
                      current_revision=row.revision)


def _prepare(session, who, settings, body: dict) -> tuple[RideFile, dict]:
    ride = validate_ride(body)
    check_ride_limits(ride, settings)
    rig_doc_for(session, who, ride.rig)
    return ride, ride.model_dump(mode="json")


@router.post("", status_code=201, response_model=RideOut, responses={201: {"headers": {"ETag": {"schema": {"type": "string"}}}}})
def create_ride(body: Annotated[RideFile, Body()], session: SessionDep, who: PrincipalDep, settings: SettingsDep, response: Response):
    ride, doc = _prepare(session, who, settings, body.model_dump(mode="json"))
    row = RideRow(tenant_id=who.tenant_id, revision=1)
    session.add(row)
    session.flush()
    session.add(RideRevision(ride_id=row.id, revision=1, doc=doc, sha256=ride_sha256(ride)))
    session.commit()
    response.headers["ETag"] = etag(row)
    response.headers["Location"] = f"/v1/rides/{row.id}"
    return _out(row, doc)


@router.get("", response_model=RidePage)
def list_rides(session: SessionDep, who: PrincipalDep, limit: Annotated[int, Query(ge=1, le=200)] = 50, offset: Annotated[int, Query(ge=0, le=2**31 - 1)] = 0):
    q = select(RideRow).where(RideRow.tenant_id == who.tenant_id, RideRow.deleted.is_(False))
    total = session.scalar(select(func.count()).select_from(q.subquery()))
    rows = session.scalars(q.order_by(RideRow.created, RideRow.id).limit(limit).offset(offset)).all()
    items = [_out(r, current_doc(session, r)) for r in rows]
    nxt = offset + len(rows) if offset + len(rows) < total else None
    return RidePage(items=items, total=total, limit=limit, offset=offset, next_offset=nxt)


@router.get("/{ride_id}", response_model=RideOut)
def get_ride(ride_id: str, session: SessionDep, who: PrincipalDep, response: Response):
    row = get_ride_row(session, who, ride_id)
    response.headers["ETag"] = etag(row)
    return _out(row, current_doc(session, row))


@router.get("/{ride_id}/revisions/{revision}", response_model=RideOut)
def get_revision(ride_id: str, revision: Annotated[int, Path(ge=1, le=2**31 - 1)], session: SessionDep, who: PrincipalDep):
    row = get_ride_row(session, who, ride_id)
    rev = session.scalar(select(RideRevision).where(RideRevision.ride_id == row.id, RideRevision.revision == revision))
    if rev is None:
        raise Problem(404, "Not found", f"ride {ride_id} has no revision {revision}")
    return RideOut.model_validate({**rev.doc, "id": row.id, "revision": rev.revision, "created": row.created, "updated": rev.created})


@router.put("/{ride_id}", response_model=RideOut)
def update_ride(ride_id: str, body: Annotated[RideFile, Body()], session: SessionDep, who: PrincipalDep, settings: SettingsDep,
                response: Response, if_match: Annotated[str | None, Header()] = None):
    row = get_ride_row(session, who, ride_id)
    _check_if_match(row, if_match)
    ride, doc = _prepare(session, who, settings, body.model_dump(mode="json"))
    old = row.revision
    # compare-and-set on the revision: a concurrent writer makes this update touch no row
    from sqlalchemy import update

    res = session.execute(update(RideRow).where(RideRow.id == row.id, RideRow.revision == old).values(revision=old + 1, updated=now()))
    if res.rowcount != 1:
        session.rollback()
        raise Problem(412, "Precondition failed", "the ride changed meanwhile; reload and retry")
    session.add(RideRevision(ride_id=row.id, revision=old + 1, doc=doc, sha256=ride_sha256(ride)))
    session.commit()
    session.refresh(row)
    response.headers["ETag"] = etag(row)
    return _out(row, doc)


@router.delete("/{ride_id}", status_code=204)
def delete_ride(ride_id: str, session: SessionDep, who: PrincipalDep, if_match: Annotated[str | None, Header()] = None):
    row = get_ride_row(session, who, ride_id)
    _check_if_match(row, if_match)
    row.deleted = True
    row.updated = now()
    session.commit()
    return Response(status_code=204)
