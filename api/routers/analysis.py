"""Snapshot analysis (synchronous, small): the CLI's ik, fk, tensions and feasibility over HTTP."""

from __future__ import annotations

from fastapi import APIRouter

from planner import analysis
from planner.rig import load_rig

from ..deps import PrincipalDep, SessionDep
from ..models import FeasibilityOut, FeasibilityRequest, FkOut, FkRequest, IkOut, PoseRequest, TensionsOut, TensionsRequest
from .common import rig_doc_for

router = APIRouter(prefix="/v1/analysis", tags=["analysis"])
_RIGS: dict[str, object] = {}


def _rig(session, who, ref: str):
    from planner.rig import BUILTIN_RIGS

    if ref in BUILTIN_RIGS:
        return load_rig(ref)  # cached
    return load_rig(rig_doc_for(session, who, ref))


@router.post("/ik", response_model=IkOut)
def ik(req: PoseRequest, session: SessionDep, who: PrincipalDep):
    return analysis.ik(_rig(session, who, req.rig), req.pose)


@router.post("/fk", response_model=FkOut)
def fk(req: FkRequest, session: SessionDep, who: PrincipalDep):
    return analysis.fk(_rig(session, who, req.rig), req.lengths)


@router.post("/tensions", response_model=TensionsOut)
def tensions(req: TensionsRequest, session: SessionDep, who: PrincipalDep):
    return analysis.tensions(_rig(session, who, req.rig), req.pose, req.method, req.lower, req.reference_N)


@router.post("/feasibility", response_model=FeasibilityOut)
def feasibility(req: FeasibilityRequest, session: SessionDep, who: PrincipalDep):
    return analysis.feasibility(_rig(session, who, req.rig), req.pose, req.margin_N)
