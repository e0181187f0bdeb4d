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
    max_body_bytes: int = Field(default=2 * 1024 * 1024, ge=1024)
    max_keyframes: int = Field(default=2000, ge=1)
    max_ride_duration_s: float = Field(default=1800.0, gt=0)
    max_output_rate_hz: float = Field(default=2000.0, gt=0)
    max_workspace_grid: int = Field(default=100, ge=1, le=GRID_MAX, description="largest workspace grid per axis a job may ask for")
    job_lease_s: float = Field(default=120.0, gt=1, description="a running job silent this long is retried")
    job_max_attempts: int = Field(default=3, ge=1)
    load_sample_rides: bool = Field(default=True, description="create the sample rides for the bootstrap tenant")

    @property
    def db_url(self) -> str:
        return self.database_url or f"sqlite:///{(self.data_dir / 'vss.db').resolve()}"

    @property
    def artifact_dir(self) -> Path:
        return self.data_dir / "artifacts"
