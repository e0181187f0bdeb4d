"""Snapshot analysis (small, synchronous): the CLI's ik, fk, tensions and feasibility over HTTP,
computed in the analysis worker processes (`api.compute`), never on the event loop."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.concurrency import run_in_threadpool

from planner.rigs.loading import BUILTIN_RIGS

from ..deps import PrincipalDep
from ..models import FeasibilityOut, FeasibilityRequest, FkOut, FkRequest, IkOut, PoseRequest, TensionsOut, TensionsRequest
from ..openapi import errors
from .common import rig_doc_for

router = APIRouter(prefix="/v1/analysis", tags=["analysis"])
_ERRORS = errors(422, 503)


async def _run(request: Request, who, ref: str, op: str, *args):
    """Built-in rigs go by name; a custom rig's document is read (in the threadpool) and sent."""
    rig = ref
    if ref not in BUILTIN_RIGS:
        def custom():
            with request.app.state.Session() as s:
                return rig_doc_for(s, who, ref)

        rig = await run_in_threadpool(custom)
    return await request.app.state.analysis.run(op, rig, *args)


@router.post("/ik", response_model=IkOut, responses=_ERRORS)
async def compute_ik(req: PoseRequest, request: Request, who: PrincipalDep):
    """Cable lengths and platform points of a pose."""
    return await _run(request, who, req.rig, "ik", req.pose)


@router.post("/fk", response_model=FkOut, responses=_ERRORS)
async def compute_fk(req: FkRequest, request: Request, who: PrincipalDep):
    """The pose of nine cable lengths (least squares; 422 when none fits within 1 mm)."""
    return await _run(request, who, req.rig, "fk", req.lengths)


@router.post("/tensions", response_model=TensionsOut, responses=_ERRORS)
async def compute_tensions(req: TensionsRequest, request: Request, who: PrincipalDep):
    """Static tensions at a pose (the paper's methods, or the bounded QP)."""
    return await _run(request, who, req.rig, "tensions", req.pose, req.method, req.lower, req.reference_N)


@router.post("/feasibility", response_model=FeasibilityOut, responses=_ERRORS)
async def compute_feasibility(req: FeasibilityRequest, request: Request, who: PrincipalDep):
    """Exact static wrench feasibility of a pose with a tension margin."""
    return await _run(request, who, req.rig, "feasibility", req.pose, req.margin_N)
