"""The `safety` section of a rig file and a ride's tightening of it (file model only; the checks
are `planner.verification.safety`)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

#: Physical ranges (every number is also finite): positions [m], G [g], durations [s].
POSITION_MAX_M = 100.0
G_MAX = 100.0
DURATION_MAX_S = 3600.0
SCALE_MAX = 100.0

Vec3 = Annotated[list[Annotated[float, Field(ge=-POSITION_MAX_M, le=POSITION_MAX_M)]], Field(min_length=3, max_length=3)]
Entry = Annotated[list[Annotated[float, Field(ge=-max(G_MAX, DURATION_MAX_S), le=max(G_MAX, DURATION_MAX_S))]], Field(min_length=2, max_length=2)]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


def _default_envelope() -> dict[str, dict[str, list[list[float]]]]:
    return {
        "x": {"max": [[0.0, 1.0], [0.2, 0.7], [2.0, 0.5]], "min": [[0.0, -1.0], [0.2, -0.7], [2.0, -0.5]]},
        "y": {"max": [[0.0, 0.8], [0.2, 0.6], [2.0, 0.4]], "min": [[0.0, -0.8], [0.2, -0.6], [2.0, -0.4]]},
        "z": {"max": [[0.0, 2.0], [0.2, 1.8], [2.0, 1.5]], "min": [[0.0, 0.0], [0.2, 0.2], [2.0, 0.5]]},
    }


class AxisEnvelope(_Frozen):
    """Allowed G on one rider axis versus duration: each [d, g] of `max` means G may exceed g
    for at most d seconds at a time (d = 0: never); `min` likewise for G below g."""

    max: Annotated[list[Entry], Field(max_length=100)]
    min: Annotated[list[Entry], Field(max_length=100)]

    @model_validator(mode="after")
    def _valid(self) -> AxisEnvelope:
        for side in (self.max, self.min):
            if not side or any(d < 0 for d, _ in side) or not any(d == 0 for d, _ in side):
                raise ValueError("each side needs entries [duration_s ≥ 0, g], one of them with duration 0 (never beyond)")
            if any(d > DURATION_MAX_S or abs(g) > G_MAX for d, g in side):
                raise ValueError(f"envelope entries are [duration_s ≤ {DURATION_MAX_S:g}, |g| ≤ {G_MAX:g}]")
        return self


class BoxFile(_Frozen):
    center_m: Vec3 = Field(default=[0.0, 0.0, 0.2], description="cockpit box centre in {P} [m]")
    half_extents_m: Vec3 = Field(default=[0.2, 0.2, 0.2], description="half sizes along the {P} axes [m]")


class SafetyFile(_Frozen):
    """Rider envelope, motion-sickness dose and interference settings of a rig (all have defaults)."""

    rider_point_m: Vec3 = Field(default=[0.0, 0.0, 0.35], description="rider reference point (head) in {P} [m]")
    envelope: dict[Literal["x", "y", "z"], AxisEnvelope] = Field(
        default_factory=lambda: {k: AxisEnvelope(**v) for k, v in _default_envelope().items()})
    onset_max_g_s: float = Field(default=8.0, gt=0, le=1e4, description="largest |dG/dt| on any rider axis [g/s]")
    msdv_max_m_s15: float = Field(default=30.0, gt=0, le=1e5, description="ISO 2631-1 motion-sickness dose value limit per axis [m/s^1.5]")
    body_box: BoxFile = Field(default_factory=BoxFile, description="the cockpit body in {P}, a box")
    clearance_m: float = Field(default=0.02, ge=0, le=10, description="least distance between cables, and cables and the body [m]")
    attachment_exclusion_m: float = Field(default=0.1, ge=0, le=POSITION_MAX_M,
                                          description="cable length next to its attachment not checked against the body [m]")
    floor_z_m: float | None = Field(default=None, ge=-POSITION_MAX_M, le=POSITION_MAX_M, description="floor height in {B} (default: the lowest anchor) [m]")
    ceiling_z_m: float | None = Field(default=None, ge=-POSITION_MAX_M, le=POSITION_MAX_M, description="ceiling height in {B} (default: the highest anchor) [m]")
    max_ride_envelope_scale: float = Field(default=1.0, gt=0, le=SCALE_MAX, description="rides may scale the envelope up to this (1: only tighten)")

    @model_validator(mode="after")
    def _three_axes(self) -> SafetyFile:
        if set(self.envelope) != {"x", "y", "z"}:
            raise ValueError(f"envelope: give the three rider axes x, y and z (got {sorted(self.envelope)})")
        return self


class SafetyOverride(_Frozen):
    """Per-ride safety settings: only tighter than the rig's (unless the rig allows more)."""

    rider_point_m: Vec3 | None = None
    envelope_scale: float | None = Field(default=None, gt=0, le=SCALE_MAX, description="scale of the G deviations from rest (0, 0, 1) allowed")
    onset_max_g_s: float | None = Field(default=None, gt=0, le=1e4)
    msdv_max_m_s15: float | None = Field(default=None, gt=0, le=1e5)
    clearance_m: float | None = Field(default=None, ge=0, le=10)


def effective_safety(rig: SafetyFile, ride: SafetyOverride | None) -> tuple[SafetyFile, float]:
    """The rig's settings with a ride's tightening applied, and the envelope scale. Raises
    ValueError naming the field that would loosen the rig's settings."""
    if ride is None:
        return rig, 1.0
    scale = 1.0 if ride.envelope_scale is None else ride.envelope_scale
    if scale > rig.max_ride_envelope_scale:
        raise ValueError(f"safety.envelope_scale: {scale} would loosen the rig's envelope (the rig allows up to {rig.max_ride_envelope_scale})")
    for name, looser in (("onset_max_g_s", lambda a, b: a > b), ("msdv_max_m_s15", lambda a, b: a > b), ("clearance_m", lambda a, b: a < b)):
        v = getattr(ride, name)
        if v is not None and looser(v, getattr(rig, name)):
            raise ValueError(f"safety.{name}: {v} would loosen the rig's {getattr(rig, name)}")
    data = rig.model_dump() | ride.model_dump(exclude_none=True, exclude={"envelope_scale"})
    env = {
        ax: {side: [[d, (1.0 if ax == "z" else 0.0) + scale * (g - (1.0 if ax == "z" else 0.0))] for d, g in getattr(e, side)]
             for side in ("max", "min")}
        for ax, e in rig.envelope.items()
    }
    data["envelope"] = env
    return SafetyFile.model_validate(data), scale
