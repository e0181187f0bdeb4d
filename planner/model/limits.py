"""Machine limits: the file model (`LimitsFile`, a ride's `LimitsOverride`) and the numeric `Limits`.

The rig's limits are the hardware's: a ride may only tighten them (`Limits.for_ride`), unless
the rig file names a wider value a ride may ask for (`ride_limits_widest`, a `LimitsOverride`).
Every number is finite and within a physical range (`RANGES`), checked at the file boundary.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from ..base.errors import InputError, format_pydantic_errors


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


#: Physical range of each limit (exclusive lower bound 0, inclusive upper bound): far beyond any
#: cable robot of the VSS family, short of numbers that overflow the planner's arithmetic.
RANGES: dict[str, float] = {
    "length_min_m": 1000.0,
    "length_max_m": 1000.0,
    "cable_speed_max_m_s": 100.0,
    "cable_accel_max_m_s2": 1.0e4,
    "cable_jerk_max_m_s3": 1.0e6,
    "tension_min_N": 1.0e7,
    "tension_max_N": 1.0e7,
    "tension_rate_max_N_s": 1.0e9,
}
#: Limits that are lower bounds (a larger value is tighter); all others are upper bounds.
LOWER_BOUNDS = frozenset({"length_min_m", "tension_min_N"})


class LimitsFile(_Frozen):
    """Machine limits. Every key can be overridden per ride (a ride may only use these names)."""

    length_min_m: float = Field(gt=0, le=RANGES["length_min_m"], description="shortest allowed cable length [m]")
    length_max_m: float = Field(gt=0, le=RANGES["length_max_m"], description="longest allowed cable length [m]")
    cable_speed_max_m_s: float = Field(gt=0, le=RANGES["cable_speed_max_m_s"], description="|dL/dt| limit, every cable [m/s]")
    cable_accel_max_m_s2: float = Field(gt=0, le=RANGES["cable_accel_max_m_s2"], description="|d²L/dt²| limit [m/s²]")
    cable_jerk_max_m_s3: float = Field(gt=0, le=RANGES["cable_jerk_max_m_s3"], description="|d³L/dt³| limit [m/s³]")
    tension_min_N: float = Field(le=RANGES["tension_min_N"], description="lowest tension, must be > 0: cables only pull [N]")
    tension_max_N: float = Field(gt=0, le=RANGES["tension_max_N"], description="highest tension [N]")
    tension_rate_max_N_s: float | None = Field(default=None, gt=0, le=RANGES["tension_rate_max_N_s"], description="optional |dt/dt| limit [N/s]")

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
    """Per-ride overrides (the same keys as `LimitsFile`, all optional): a ride may only tighten
    the rig's limits, up to the rig file's `ride_limits_widest`."""

    length_min_m: float | None = Field(default=None, gt=0, le=RANGES["length_min_m"])
    length_max_m: float | None = Field(default=None, gt=0, le=RANGES["length_max_m"])
    cable_speed_max_m_s: float | None = Field(default=None, gt=0, le=RANGES["cable_speed_max_m_s"])
    cable_accel_max_m_s2: float | None = Field(default=None, gt=0, le=RANGES["cable_accel_max_m_s2"])
    cable_jerk_max_m_s3: float | None = Field(default=None, gt=0, le=RANGES["cable_jerk_max_m_s3"])
    tension_min_N: float | None = Field(default=None, gt=0, le=RANGES["tension_min_N"], description="must be > 0: cables only pull [N]")
    tension_max_N: float | None = Field(default=None, gt=0, le=RANGES["tension_max_N"])
    tension_rate_max_N_s: float | None = Field(default=None, gt=0, le=RANGES["tension_rate_max_N_s"])


def loosened(key: str, value: float, than: float | None) -> bool:
    """Whether `value` of limit `key` is looser than `than` (None: unlimited, nothing is looser)."""
    if than is None:
        return False
    return value < than if key in LOWER_BOUNDS else value > than


def check_widest(limits: LimitsFile, widest: LimitsOverride | None) -> None:
    """A rig file's `ride_limits_widest` must not be tighter than its own limits. Raises
    ValueError naming the key."""
    if widest is None:
        return
    for key, w in widest.model_dump(exclude_none=True).items():
        own = getattr(limits, key)
        if own is not None and loosened(key, own, w):
            raise ValueError(f"ride_limits_widest.{key}: {w} is tighter than the rig's own limit {own} "
                             f"(it is the loosest value a ride may ask for)")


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

    def for_ride(self, override: LimitsOverride | dict | None, *, widest: LimitsOverride | None = None) -> Limits:
        """The limits a ride runs with: the rig's (`self`) tightened by the ride's `override`.
        A ride may not loosen a limit beyond the rig's own value, or beyond the rig file's
        `widest` where it names one (InputError naming the key, the value and the limit)."""
        if override is None:
            return self
        data = override.model_dump(exclude_none=True) if isinstance(override, BaseModel) else {k: v for k, v in dict(override).items() if v is not None}
        wide = widest.model_dump(exclude_none=True) if widest is not None else {}
        errors = []
        for key, v in data.items():
            if key not in LimitsFile.model_fields:
                continue  # with_overrides names unknown keys
            own = getattr(self, key)
            bound = wide.get(key, own)
            if own is not None and bound is not None and loosened(key, own, bound):
                bound = own  # a widest tighter than the limit itself allows nothing looser
            if loosened(key, v, bound):
                how = "below" if key in LOWER_BOUNDS else "above"
                allowed = "the rig allows rides only to tighten it" if bound == own else f"the rig allows rides up to {bound}"
                errors.append({"loc": f"limits.{key}", "msg": f"{v} is {how} the rig's limit {own}: {allowed} (ride_limits_widest in the rig file)"})
        if errors:
            raise InputError(errors[0]["msg"] + (f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""),
                             location=errors[0]["loc"], errors=errors)
        return self.with_overrides(data)
