"""Machine limits: the file model (`LimitsFile`, a ride's `LimitsOverride`) and the numeric `Limits`."""

from __future__ import annotations

from dataclasses import dataclass

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from ..base.errors import format_pydantic_errors


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class LimitsFile(_Frozen):
    """Machine limits. Every key can be overridden per ride (a ride may only use these names)."""

    length_min_m: float = Field(gt=0, description="shortest allowed cable length [m]")
    length_max_m: float = Field(gt=0, description="longest allowed cable length [m]")
    cable_speed_max_m_s: float = Field(gt=0, description="|dL/dt| limit, every cable [m/s]")
    cable_accel_max_m_s2: float = Field(gt=0, description="|d²L/dt²| limit [m/s²]")
    cable_jerk_max_m_s3: float = Field(gt=0, description="|d³L/dt³| limit [m/s³]")
    tension_min_N: float = Field(description="lowest tension, must be > 0: cables only pull [N]")
    tension_max_N: float = Field(gt=0, description="highest tension [N]")
    tension_rate_max_N_s: float | None = Field(default=None, gt=0, description="optional |dt/dt| limit [N/s]")

    @field_validator("tension_min_N")
    @classmethod
    def _tmin_positive(cls, v: float) -> float:
        if not v > 0:
            raise ValueError(f"tension_min_N must be > 0 (cables can only pull), got {v}")
        return v

    @model_validator(mode="after")
    def _ordered(self) -> LimitsFile:
        if self.length_min_m >= self.length_max_m:
            raise ValueError(f"length_min_m ({self.length_min_m}) must be below length_max_m ({self.length_max_m})")
        if self.tension_min_N >= self.tension_max_N:
            raise ValueError(f"tension_min_N ({self.tension_min_N}) must be below tension_max_N ({self.tension_max_N})")
        return self


class LimitsOverride(_Frozen):
    """Per-ride overrides: the same keys as `LimitsFile`, all optional."""

    length_min_m: float | None = Field(default=None, gt=0)
    length_max_m: float | None = Field(default=None, gt=0)
    cable_speed_max_m_s: float | None = Field(default=None, gt=0)
    cable_accel_max_m_s2: float | None = Field(default=None, gt=0)
    cable_jerk_max_m_s3: float | None = Field(default=None, gt=0)
    tension_min_N: float | None = None
    tension_max_N: float | None = Field(default=None, gt=0)
    tension_rate_max_N_s: float | None = Field(default=None, gt=0)


@dataclass(frozen=True, eq=False)
class Limits:
    """Numeric limits (SI). See `LimitsFile` for meanings."""

    length_min_m: float
    length_max_m: float
    cable_speed_max_m_s: float
    cable_accel_max_m_s2: float
    cable_jerk_max_m_s3: float
    tension_min_N: float
    tension_max_N: float
    tension_rate_max_N_s: float | None = None

    def to_dict(self) -> dict[str, float | None]:
        return {k: getattr(self, k) for k in LimitsFile.model_fields}

    def with_overrides(self, override: LimitsOverride | dict | None) -> Limits:
        """New limits with the non-null keys of `override`; validated like a rig file."""
        if override is None:
            return self
        data = override.model_dump(exclude_none=True) if isinstance(override, BaseModel) else dict(override)
        merged = self.to_dict() | data
        try:
            LimitsFile.model_validate(merged)
        except ValidationError as exc:
            raise format_pydantic_errors(exc, "limits") from None
        return Limits(**merged)
