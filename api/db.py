"""Persistence: SQLAlchemy 2 models, engine factory (SQLite WAL or PostgreSQL), migrations."""

from __future__ import annotations

import uuid
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from sqlalchemy import JSON, DateTime, Float, ForeignKey, Index, Integer, String, Text, UniqueConstraint, create_engine, event, text
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, sessionmaker


def new_id() -> str:
    return uuid.uuid4().hex


def now() -> datetime:
    return datetime.now(timezone.utc)


class Base(DeclarativeBase):
    type_annotation_map = {dict[str, Any]: JSON, datetime: DateTime(timezone=True)}


class Tenant(Base):
    __tablename__ = "tenants"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    created: Mapped[datetime] = mapped_column(default=now)


class ApiKey(Base):
    __tablename__ = "api_keys"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    prefix: Mapped[str] = mapped_column(String(16), index=True)
    key_hash: Mapped[str] = mapped_column(String(64), unique=True)
    created: Mapped[datetime] = mapped_column(default=now)


class RigRow(Base):
    __tablename__ = "rigs"
    __table_args__ = (UniqueConstraint("tenant_id", "name", name="uq_rigs_tenant_name"),)
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    name: Mapped[str] = mapped_column(String(200))
    doc: Mapped[dict[str, Any]] = mapped_column(JSON)
    created: Mapped[datetime] = mapped_column(default=now)


class RideRow(Base):
    __tablename__ = "rides"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    revision: Mapped[int] = mapped_column(Integer, default=1)
    created: Mapped[datetime] = mapped_column(default=now)
    updated: Mapped[datetime] = mapped_column(default=now)
    deleted: Mapped[bool] = mapped_column(default=False)


class RideRevision(Base):
    __tablename__ = "ride_revisions"
    __table_args__ = (UniqueConstraint("ride_id", "revision"),)
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    ride_id: Mapped[str] = mapped_column(ForeignKey("rides.id"), index=True)
    revision: Mapped[int] = mapped_column(Integer)
    doc: Mapped[dict[str, Any]] = mapped_column(JSON)
    sha256: Mapped[str] = mapped_column(String(64))
    created: Mapped[datetime] = mapped_column(default=now)


#: A job in these states still has its computation ahead or under way.
ACTIVE = ("queued", "running")
_ONE_LEADER = "follows IS NULL AND state IN ('queued', 'running')"


class JobRow(Base):
    __tablename__ = "jobs"
    #: one computation per input: at most one active job that follows no other per tenant and key
    __table_args__ = (Index("uq_jobs_one_leader", "tenant_id", "cache_key", unique=True,
                            sqlite_where=text(_ONE_LEADER), postgresql_where=text(_ONE_LEADER)),)
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    #: "compile" (a ride revision → verified MCAP) or "workspace" (a rig → workspace map and plot)
    kind: Mapped[str] = mapped_column(String(16), default="compile", server_default="compile")
    ride_id: Mapped[str | None] = mapped_column(ForeignKey("rides.id"), index=True, nullable=True)
    revision: Mapped[int | None] = mapped_column(Integer, nullable=True)
    cache_key: Mapped[str] = mapped_column(String(64), index=True)
    ride_doc: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    #: the request of a workspace job (`api.models.WorkspaceRequest`)
    params: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    rig_doc: Mapped[dict[str, Any]] = mapped_column(JSON)
    state: Mapped[str] = mapped_column(String(16), index=True, default="queued")
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    stage: Mapped[str] = mapped_column(String(32), default="queued")
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    worker: Mapped[str | None] = mapped_column(String(100), nullable=True)
    error: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    report: Mapped[dict[str, Any] | None] = mapped_column(JSON, nullable=True)
    artifact_sha256: Mapped[str | None] = mapped_column(String(64), nullable=True)
    artifact_size: Mapped[int | None] = mapped_column(Integer, nullable=True)
    reused_from: Mapped[str | None] = mapped_column(String(32), nullable=True)
    created: Mapped[datetime] = mapped_column(default=now)
    updated: Mapped[datetime] = mapped_column(default=now)
    note: Mapped[str | None] = mapped_column(Text, nullable=True)
    #: the job whose computation this one shares (same tenant and input): it takes that job's outcome
    follows: Mapped[str | None] = mapped_column(String(32), index=True, nullable=True)
    #: the claim of the running computation: worker updates match it, so a stale worker changes nothing
    run_token: Mapped[str | None] = mapped_column(String(32), index=True, nullable=True)
    #: last sign of life of the running computation (a thread in its worker process)
    heartbeat: Mapped[datetime | None] = mapped_column(nullable=True)
    #: the job group it was submitted in (`JobGroupRow`), and its place there (0-based)
    group_id: Mapped[str | None] = mapped_column(String(32), index=True, nullable=True)
    group_index: Mapped[int | None] = mapped_column(Integer, nullable=True)


class JobGroupRow(Base):
    """A ride library submitted at once: one compile job per ride (`JobRow.group_id`); its
    state is its jobs' (nothing here is updated while they run)."""

    __tablename__ = "job_groups"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    tenant_id: Mapped[str] = mapped_column(ForeignKey("tenants.id"), index=True)
    name: Mapped[str | None] = mapped_column(String(200), nullable=True)
    created: Mapped[datetime] = mapped_column(default=now)


def make_engine(url: str) -> Engine:
    if url.startswith("sqlite"):
        path = url.split("///", 1)[-1]
        if path and path != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        engine = create_engine(url, connect_args={"check_same_thread": False, "timeout": 30})

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_conn, _):  # WAL: readers never block the writer
            cur = dbapi_conn.cursor()
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute("PRAGMA synchronous=NORMAL")
            cur.execute("PRAGMA foreign_keys=ON")
            cur.execute("PRAGMA busy_timeout=30000")
            cur.close()

        return engine
    if url.startswith("postgresql://"):
        url = "postgresql+psycopg://" + url[len("postgresql://") :]
    return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=20)


def sessions(engine: Engine) -> sessionmaker:
    return sessionmaker(engine, expire_on_commit=False)


def migrate(url: str) -> None:
    """Alembic upgrade to head (idempotent)."""
    from alembic import command
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(Path(__file__).parent / "migrations"))
    cfg.set_main_option("sqlalchemy.url", url)
    cfg.attributes["configure_logger"] = False
    command.upgrade(cfg, "head")
