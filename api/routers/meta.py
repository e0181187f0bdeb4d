"""Health, readiness, published schemas and the interactive docs (served locally: the service
works offline)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.openapi.docs import get_swagger_ui_html
from sqlalchemy import text
from starlette.concurrency import run_in_threadpool

from planner.model.ride import ride_json_schema
from planner.model.rig import rig_json_schema

from ..models import Health, JsonSchema, Readiness
from ..openapi import errors
from ..problems import Problem

router = APIRouter(tags=["meta"])
#: Where the Swagger UI files are served (`api.app` mounts them).
DOCS_STATIC = "/docs/static"


@router.get("/healthz", response_model=Health)
async def get_health():
    """Liveness: answered by the event loop itself (no database, no worker)."""
    return {"status": "ok"}


@router.get("/readyz", response_model=Readiness, responses=errors(503))
async def get_readiness(request: Request):
    """Readiness: the database answers."""

    def ping() -> None:
        with request.app.state.engine.connect() as c:
            c.execute(text("SELECT 1"))

    try:
        await run_in_threadpool(ping)
    except Exception as exc:
        raise Problem(503, "Not ready", f"database unavailable: {type(exc).__name__}", headers={"Retry-After": "5"}) from None
    return {"status": "ready", "database": request.app.state.engine.dialect.name}


@router.get("/v1/schemas/ride", response_model=JsonSchema)
def get_ride_schema():
    """JSON Schema of ride documents (`vss schema ride`)."""
    return ride_json_schema()


@router.get("/v1/schemas/rig", response_model=JsonSchema)
def get_rig_schema():
    """JSON Schema of rig documents (`vss schema rig`)."""
    return rig_json_schema()


@router.get("/docs", include_in_schema=False)
def docs(request: Request):
    return get_swagger_ui_html(openapi_url="/openapi.json", title=f"{request.app.title} - API",
                               swagger_js_url=f"{DOCS_STATIC}/swagger-ui-bundle.js", swagger_css_url=f"{DOCS_STATIC}/swagger-ui.css",
                               swagger_favicon_url=f"{DOCS_STATIC}/favicon-32x32.png")
