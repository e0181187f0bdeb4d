"""Snapshot analysis (synchronous, small): the CLI's ik, fk, tensions and feasibility over HTTP."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.concurrency import run_in_threadpool

from planner.rigs.loading import load_rig
from planner.tools import analysis

from ..deps import PrincipalDep
from ..models import FeasibilityOut, FeasibilityRequest, FkOut, FkRequest, IkOut, PoseRequest, TensionsOut, TensionsRequest
from .common import rig_doc_for

router = APIRouter(prefix="/v1/analysis", tags=["analysis"])


async def _rig(request: Request, who, ref: str):
    """Built-in rigs come from the in-process cache; a custom rig is read in the threadpool."""
    from planner.rigs.loading import BUILTIN_RIGS

    if ref in BUILTIN_RIGS:
        return load_rig(ref)

    def custom():
        with request.app.state.Session() as s:
            return load_rig(rig_doc_for(s, who, ref))

    return await run_in_threadpool(custom)


@router.post("/ik", response_model=IkOut)
async def ik(req: PoseRequest, request: Request, who: PrincipalDep):
    return analysis.ik(await _rig(request, who, req.rig), req.pose)


@router.post("/fk", response_model=FkOut)
async def fk(req: FkRequest, request: Request, who: PrincipalDep):
    return analysis.fk(await _rig(request, who, req.rig), req.lengths)


@router.post("/tensions", response_model=TensionsOut)
async def tensions(req: TensionsRequest, request: Request, who: PrincipalDep):
    return analysis.tensions(await _rig(request, who, req.rig), req.pose, req.method, req.lower, req.reference_N)


@router.post("/feasibility", response_model=FeasibilityOut)
async def feasibility(req: FeasibilityRequest, request: Request, who: PrincipalDep):
    return analysis.feasibility(await _rig(request, who, req.rig), req.pose, req.margin_N)
