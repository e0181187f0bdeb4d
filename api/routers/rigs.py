"""Rigs: the built-ins and the tenant's own (validated like rig files)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Response
from sqlalchemy import select

from planner.base.errors import VssError
from planner.model.rig import RigFile
from planner.rigs.loading import BUILTIN_RIGS, load_rig

from ..db import RigRow
from ..deps import PrincipalDep, SessionDep
from ..models import RigOut, RigSummary
from ..problems import Problem

router = APIRouter(prefix="/v1/rigs", tags=["rigs"])


@router.get("", response_model=list[RigSummary])
def list_rigs(session: SessionDep, who: PrincipalDep):
    out = [RigSummary(id=n, name=n, builtin=True, cables=load_rig(n).n_cables) for n in BUILTIN_RIGS]
    for r in session.scalars(select(RigRow).where(RigRow.tenant_id == who.tenant_id).order_by(RigRow.created)):
        out.append(RigSummary(id=r.id, name=r.name, builtin=False, cables=len(r.doc["cables"])))
    return out


@router.post("", status_code=201, response_model=RigOut)
def create_rig(body: Annotated[RigFile, Body()], session: SessionDep, who: PrincipalDep, response: Response):
    try:
        rig = load_rig(body)  # the checks that need kinematics (home pose in range, feasible)
    except VssError as exc:
        raise Problem(422, "Invalid rig", str(exc), errors=getattr(exc, "errors", None)) from None
    if body.name in BUILTIN_RIGS:
        raise Problem(422, "Invalid rig", f"{body.name!r} is the name of a built-in rig", errors=[{"loc": "name", "msg": "reserved"}])
    row = RigRow(tenant_id=who.tenant_id, name=body.name, doc=rig.to_json_dict())
    session.add(row)
    session.commit()
    response.headers["Location"] = f"/v1/rigs/{row.id}"
    return RigOut.model_validate({**row.doc, "id": row.id, "builtin": False})


@router.get("/{rig_id}", response_model=RigOut)
def get_rig(rig_id: str, session: SessionDep, who: PrincipalDep):
    if rig_id in BUILTIN_RIGS:
        return RigOut.model_validate({**load_rig(rig_id).to_json_dict(), "id": rig_id, "builtin": True})
    row = session.get(RigRow, rig_id)
    if row is None or row.tenant_id != who.tenant_id:
        raise Problem(404, "Not found", f"no rig {rig_id}")
    return RigOut.model_validate({**row.doc, "id": row.id, "builtin": False})
