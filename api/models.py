"""Wire models of the service (request and response bodies)."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from planner.model.ride import RideFile
from planner.model.rig import RigFile


class _Out(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class RideOut(RideFile):
    """The ride document as stored, plus its identity."""

    id: str
    revision: int = Field(ge=1)
    created: datetime
    updated: datetime


class RidePage(_Out):
    items: list[RideOut]
    total: int
    limit: int
    offset: int
    next_offset: int | None


class RigOut(RigFile):
    id: str
    builtin: bool


class RigSummary(_Out):
    id: str
    name: str
    builtin: bool
    cables: int


class JobOut(_Out):
    id: str
    kind: Literal["compile", "workspace"] = Field(default="compile", description="compile: ride → track; workspace: rig → workspace map")
    ride_id: str | None = Field(default=None, description="the compiled ride (compile jobs)")
    revision: int | None = Field(default=None, description="the compiled ride revision (compile jobs)")
    params: dict[str, Any] | None = Field(default=None, description="the workspace request (workspace jobs)")
    state: Literal["queued", "running", "succeeded", "failed", "cancelled"]
    progress: float = Field(ge=0, le=1)
    stage: str
    attempts: int
    created: datetime
    updated: datetime
    reused_from: str | None = None
    note: str | None = None
    error: dict[str, Any] | None = Field(default=None, description="infeasibility or failure report")
    report: dict[str, Any] | None = Field(default=None, description="verification report of the track, or the workspace summary")
    track_url: str | None = None
    track_sha256: str | None = None
    track_bytes: int | None = None
    plot_url: str | None = Field(default=None, description="the workspace plot (PNG) of a succeeded workspace job")


class PoseRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    rig: str = Field(default="williams2007", description="built-in rig name or a custom rig id")
    pose: list[float] = Field(min_length=6, max_length=6, description="[x, y, z, alpha, beta, gamma]: metres and degrees")


class FkRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    rig: str = "williams2007"
    lengths: list[float] = Field(min_length=1, max_length=64)


class TensionsRequest(PoseRequest):
    method: Literal["particular", "nnls", "lower", "qp"] = "qp"
    lower: list[float] | None = Field(default=None, max_length=64)
    reference_N: float | None = None


class FeasibilityRequest(PoseRequest):
    margin_N: float = Field(default=0.0, ge=0)


class IkOut(_Out):
    lengths_m: list[float]
    platform_points_m: dict[str, list[float]]


class FkOut(_Out):
    pose: dict[str, float]
    T: list[list[float]]
    residual_m: float


class TensionsOut(BaseModel):
    model_config = ConfigDict(frozen=True, extra="allow")
    tensions_N: list[float]
    feasible: bool
    method: str


class FeasibilityOut(BaseModel):
    model_config = ConfigDict(frozen=True, extra="allow")
    feasible: bool
    tension_margin_N: float
