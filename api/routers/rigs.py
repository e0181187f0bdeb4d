"""Rigs: the built-ins and the tenant's own (validated like rig files: nine cables)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from sqlalchemy import select
from sqlalchemy.exc import IntegrityError

from planner.base.errors import VssError
from planner.model.rig import RigFile
from planner.rigs.loading import BUILTIN_RIGS, load_rig

from ..db import RigRow
from ..deps import PrincipalDep, SessionDep
from ..models import RigOut, RigSummary
from ..openapi import errors, headers
from ..problems import Problem

router = APIRouter(prefix="/v1/rigs", tags=["rigs"])


@router.get("", response_model=list[RigSummary])
def list_rigs(session: SessionDep, who: PrincipalDep):
    """The built-in rigs and yours."""
    out = [RigSummary(id=n, name=n, builtin=True, cables=load_rig(n).n_cables) for n in BUILTIN_RIGS]
    for r in session.scalars(select(RigRow).where(RigRow.tenant_id == who.tenant_id).order_by(RigRow.created)):
        out.append(RigSummary(id=r.id, name=r.name, builtin=False, cables=len(r.doc["cables"])))
    return out


@router.post("", status_code=201, response_model=RigOut, responses={
    201: {"description": "the stored rig", "headers": headers(Location="the rig's URL")}, **errors(409, 422)})
def create_rig(body: Annotated[RigFile, Body()], session: SessionDep, who: PrincipalDep, response: Response):
    """Store a rig (a rig file's document, validated like one: nine cables, the home pose in
    range and wrench-feasible, no crossing cables there). Names are unique per tenant (409)."""
    try:
        rig = load_rig(body)  # the checks that need kinematics (home pose in range, feasible)
    except VssError as exc:
        raise Problem(422, "Invalid rig", str(exc), errors=getattr(exc, "errors", None)) from None
    if body.name in BUILTIN_RIGS:
        raise Problem(422, "Invalid rig", f"{body.name!r} is the name of a built-in rig", errors=[{"loc": "name", "msg": "reserved"}])
    taken = session.scalar(select(RigRow.id).where(RigRow.tenant_id == who.tenant_id, RigRow.name == body.name))
    if taken is not None:
        raise Problem(409, "Rig name in use", f"you already have a rig named {body.name!r} ({taken}); rides name rigs, so names are unique",
                      errors=[{"loc": "name", "msg": "in use"}], existing=taken)
    row = RigRow(tenant_id=who.tenant_id, name=body.name, doc=rig.to_json_dict())
    session.add(row)
    try:
        session.commit()
    except IntegrityError:
        session.rollback()
        raise Problem(409, "Rig name in use", f"you already have a rig named {body.name!r}", errors=[{"loc": "name", "msg": "in use"}]) from None
    response.headers["Location"] = f"/v1/rigs/{row.id}"
    return RigOut.model_validate({**row.doc, "id": row.id, "builtin": False})


@router.get("/{rig_id}", response_model=RigOut, responses=errors(404))
def get_rig(rig_id: str, session: SessionDep, who: PrincipalDep):
    """A rig by built-in name or id."""
    if rig_id in BUILTIN_RIGS:
        return RigOut.model_validate({**load_rig(rig_id).to_json_dict(), "id": rig_id, "builtin": True})
    row = None if "\x00" in rig_id else session.get(RigRow, rig_id)  # (PostgreSQL text holds no NUL)
    if row is None or row.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no rig {rig_id}")
    return _stored(row)


def _stored(row: RigRow):
    """A stored rig as served; one that today's validation refuses (non-finite numbers, a cable
    count other than nine) as stored, with its `problems`."""
    from fastapi.responses import JSONResponse
    from pydantic import ValidationError

    from planner.base.errors import format_pydantic_errors

    from ..problems import json_safe

    try:
        return RigOut.model_validate({**row.doc, "id": row.id, "builtin": False})
    except ValidationError as exc:
        return JSONResponse({**json_safe(row.doc), "id": row.id, "builtin": False, "problems": format_pydantic_errors(exc).errors})
