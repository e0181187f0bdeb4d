"""Health, readiness and published schemas."""

from __future__ import annotations

from fastapi import APIRouter, Request
from sqlalchemy import text

from planner.model.ride import ride_json_schema
from planner.model.rig import rig_json_schema

from ..problems import Problem

router = APIRouter(tags=["meta"])


@router.get("/healthz")
def healthz():
    return {"status": "ok"}


@router.get("/readyz")
def readyz(request: Request):
    try:
        with request.app.state.engine.connect() as c:
            c.execute(text("SELECT 1"))
    except Exception as exc:
        raise Problem(503, "Not ready", f"database unavailable: {type(exc).__name__}") from None
    return {"status": "ready", "database": request.app.state.engine.dialect.name}


@router.get("/v1/schemas/ride")
def ride_schema():
    return ride_json_schema()


@router.get("/v1/schemas/rig")
def rig_schema():
    return rig_json_schema()
