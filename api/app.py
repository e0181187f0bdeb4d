"""The service: `create_app(settings)` (no objects at import time), one router per resource."""

from __future__ import annotations

import logging
from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import FastAPI

from planner import __version__

from . import http, openapi, problems
from .db import make_engine, migrate, sessions
from .jobs import JobLimits, JobRunner
from .settings import Settings

log = logging.getLogger("vss.api")


def bootstrap(settings: Settings, Session) -> str | None:
    """First start: tenant 'default' with a key (printed once, or VSS_BOOTSTRAP_API_KEY) and the
    sample rides. Returns the new key when one was generated."""
    from sqlalchemy import func, select

    from .db import ApiKey
    from .security import create_key, hash_key

    with Session() as s:
        if settings.bootstrap_api_key:
            if s.scalar(select(ApiKey).where(ApiKey.key_hash == hash_key(settings.bootstrap_api_key))) is None:
                create_key(s, "default", settings.bootstrap_api_key)
                _load_samples(s, settings)
            return None
        if s.scalar(select(func.count()).select_from(ApiKey)) == 0:
            key = create_key(s, "default")
            _load_samples(s, settings)
            return key
    return None


def _load_samples(session, settings: Settings) -> None:
    if not settings.load_sample_rides:
        return
    from sqlalchemy import select

    from planner.model.ride import load_ride, ride_sha256

    from .db import RideRevision, RideRow, Tenant

    rides_dir = Path(__file__).resolve().parents[1] / "rides"
    tenant = session.scalar(select(Tenant).where(Tenant.name == "default"))
    for p in sorted(rides_dir.glob("*.yaml")):
        ride = load_ride(p)
        row = RideRow(tenant_id=tenant.id, revision=1)
        session.add(row)
        session.flush()
        session.add(RideRevision(ride_id=row.id, revision=1, doc=ride.model_dump(mode="json"), sha256=ride_sha256(ride)))
    session.commit()


def create_app(settings: Settings | None = None, *, run_jobs: bool = True) -> FastAPI:
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        settings.artifact_dir.mkdir(parents=True, exist_ok=True)
        migrate(settings.db_url)
        engine = make_engine(settings.db_url)
        app.state.engine = engine
        app.state.Session = sessions(engine)
        app.state.queue = None
        if settings.job_backend == "procrastinate":
            from .queue_pg import apply_schema, make_app

            apply_schema(settings)
            app.state.queue = make_app(settings)
            app.state.queue.open()
        key = bootstrap(settings, app.state.Session)
        if key:
            print(f"vss: created API key for tenant 'default' (shown once): {key}", flush=True)
        runner = None
        if run_jobs and settings.job_backend == "local":
            runner = JobRunner(settings.db_url, settings.artifact_dir, workers=settings.workers,
                               lease_s=settings.job_lease_s, max_attempts=settings.job_max_attempts,
                               limits=JobLimits.from_settings(settings))
            runner.start()
        app.state.runner = runner
        from .compute import AnalysisPool

        app.state.analysis = AnalysisPool(settings.analysis_workers, settings.analysis_queue)
        app.state.analysis.start()
        yield
        app.state.analysis.stop()
        if runner:
            runner.stop()
        if app.state.queue is not None:
            app.state.queue.close()
        engine.dispose()

    app = FastAPI(
        title="VSS ride planner",
        version=__version__,
        summary="Rides, compile jobs and verified MCAP tracks for the nine-cable Vehicle Simulation System.",
        lifespan=lifespan,
        license_info={"name": "Proprietary", "identifier": "LicenseRef-Proprietary"},
        docs_url=None,
        redoc_url=None,
        generate_unique_id_function=openapi.operation_id,
        redirect_slashes=False,
    )
    app.state.settings = settings
    app.state.key_cache = {}
    problems.install(app)
    openapi.install(app)
    from .routers import analysis, groups, jobs, meta, rides, rigs

    for r in (meta.router, rigs.router, rides.router, jobs.router, groups.router, analysis.router):
        app.include_router(r)
    _mount_docs(app)
    from .routers import web  # the authoring tool (web app) at /
    app.include_router(web.router)
    # innermost first: the body limit sees the request last, the response headers wrap everything
    app.add_middleware(http.BodyLimit, limit=settings.max_body_bytes)
    if settings.cors_origins:
        app.add_middleware(http.ProblemCORS, allow_origins=settings.cors_origins, allow_methods=["*"], allow_headers=["*"],
                           expose_headers=["ETag", "Location", "Content-Length", "Content-Range", "Retry-After"])
    app.add_middleware(http.Head)
    app.add_middleware(http.HeaderLimit, limit=settings.max_header_bytes)
    app.add_middleware(http.ResponseHeaders)
    return app


def _mount_docs(app: FastAPI) -> None:
    """Swagger UI's files from the installed package (no CDN: the service works offline)."""
    from starlette.staticfiles import StaticFiles

    from .routers.meta import DOCS_STATIC

    try:
        import swagger_ui_bundle
    except ImportError:  # the docs page then lacks its scripts; the API is unaffected
        log.warning("swagger-ui-bundle is not installed: /docs has no scripts")
        return
    app.mount(DOCS_STATIC, StaticFiles(directory=swagger_ui_bundle.swagger_ui_path), name="docs-static")
