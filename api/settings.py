"""Service settings from the environment (prefix VSS_), validated once at startup."""

from __future__ import annotations

from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

from planner.tools.workspace import GRID_MAX


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="VSS_", extra="ignore", frozen=True)

    data_dir: Path = Field(default=Path("data"), description="artifact store and the embedded SQLite database")
    database_url: str | None = Field(default=None, description="SQLAlchemy URL; default sqlite:///<data_dir>/vss.db")
    job_backend: str = Field(default="local", pattern="^(local|procrastinate)$",
                             description="local: a process pool in this service; procrastinate: PostgreSQL job engine, `vss worker`s run jobs")
    workers: int = Field(default=1, ge=0, le=64, description="local compile worker processes (0: only external `vss worker`s)")
    bootstrap_api_key: str | None = Field(default=None, description="API key created for tenant 'default' on first start")
    cors_origins: list[str] = Field(default_factory=list, description="allowed origins of the authoring tool")
    max_body_bytes: int = Field(default=2 * 1024 * 1024, ge=1024, description="largest request body (413 beyond)")
    max_header_bytes: int = Field(default=32 * 1024, ge=1024, le=1024 * 1024, description="largest request header block (431 beyond)")
    max_page_bytes: int = Field(default=4 * 1024 * 1024, ge=64 * 1024, description="a page of a listing stops before this many bytes")
    max_keyframes: int = Field(default=2000, ge=1)
    max_ride_duration_s: float = Field(default=1800.0, gt=0, description="longest planned track [s] (refused before sampling)")
    max_output_rate_hz: float = Field(default=2000.0, gt=0)
    max_samples: int = Field(default=1_000_000, ge=1000, description="most samples (duration × rate) of a track")
    max_compile_memory_mb: float = Field(default=8192.0, ge=512, description="memory a compile may need (estimated before "
                                         "sampling; a worker over it fails its job)")
    max_workspace_grid: int = Field(default=100, ge=1, le=GRID_MAX, description="largest workspace grid per axis a job may ask for")
    max_queued_jobs: int = Field(default=20, ge=1, description="per tenant: computations queued or running at once (429 beyond)")
    max_group_rides: int = Field(default=100, ge=1, le=1000, description="most rides of one job group (422 beyond)")
    max_artifact_bytes: int = Field(default=20 * 2**30, ge=2**20, description="per tenant: bytes of stored tracks and plots")
    job_lease_s: float = Field(default=120.0, gt=1, description="a running job whose worker sent no heartbeat this long is retried")
    job_max_attempts: int = Field(default=3, ge=1)
    job_max_seconds: float = Field(default=1800.0, ge=1, description="wall-time limit of one job attempt [s]: it fails with the reason")
    analysis_workers: int = Field(default=1, ge=1, le=16, description="processes for the synchronous analysis endpoints")
    analysis_queue: int = Field(default=16, ge=1, le=1024, description="analysis requests in flight at once (503 + Retry-After beyond)")
    forwarded_allow_ips: str | None = Field(default=None, description="proxies whose X-Forwarded-* headers are trusted "
                                            "(uvicorn's list; default: none)")
    cache_bytes: int = Field(default=512 * 2**20, ge=0, description="per worker process: bytes of its compile cache in memory, "
                             "and of the planned segments on disk in <data_dir>/cache (LRU; 0: no cache)")
    load_sample_rides: bool = Field(default=True, description="create the sample rides for the bootstrap tenant")

    @property
    def db_url(self) -> str:
        return self.database_url or f"sqlite:///{(self.data_dir / 'vss.db').resolve()}"

    @property
    def artifact_dir(self) -> Path:
        return self.data_dir / "artifacts"
