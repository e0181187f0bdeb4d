"""The ride file (`format: vss-ride/1`, YAML or JSON): what a ride author writes.

A ride is a list of *items*: pose keyframes and canned motions. See the README ("Ride files")
for the timing semantics. File/wire model only (pydantic v2, frozen, ``extra="forbid"``); the
planner turns it into segments in `planner.pipeline.segments`.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import AfterValidator, BaseModel, ConfigDict, Discriminator, Field, Tag, ValidationError, model_validator

from ..base.documents import parse_document, read_text
from ..base.errors import InputError, format_pydantic_errors
from .limits import LimitsOverride
from .safety import SafetyOverride

MAX_ITEMS = 2000
MAX_RATE_HZ = 10_000.0
MAX_DURATION_S = 3600.0
MAX_DESCRIPTION_CHARS = 10_000
#: A sampled motion (`motion: samples`): at most this many poses (an hour at 50 Hz; the service's
#: body limit, 2 MB by default, holds about 40 000 poses written to 0.1 mm and 0.001°) and this rate.
MAX_POSE_SAMPLES = 180_000
MAX_SAMPLES_RATE_HZ = 1000.0
#: Physical ranges of ride numbers (every number is also finite): positions [m], angles [deg],
#: angular frequencies [rad/s], tensions [N]; far beyond any VSS rig, short of overflow.
POSITION_MAX_M = 100.0
ANGLE_MAX_DEG = 360.0
OMEGA_MAX_RAD_S = 1000.0
TENSION_MAX_N = 1.0e7
#: Largest `planning.grid_points`. The jerk-limited stage solves sequential LPs on this grid
#: (3 variables per point, a constraint row per point and cable): its cost grows faster than
#: linearly: about 2 s per segment at 300 points, 5.5 s at 600 and 11 s at 1000 on one core
#: (planner 0.10.0's warm LPs; 3, 13 and 42 s before) (README "Cost model").
GRID_POINTS_MAX = 1000


def _positions_in_range(v: list[float]) -> list[float]:
    """x, y, z of a pose-like list are metres: within ±POSITION_MAX_M (angles are bounded by the type)."""
    for i, x in enumerate(v[:3]):
        if abs(x) > POSITION_MAX_M:
            raise ValueError(f"[{i}] = {x} m is outside ±{POSITION_MAX_M:g} m")
    return v


_Coord = Annotated[float, Field(ge=-ANGLE_MAX_DEG, le=ANGLE_MAX_DEG)]
Pose6 = Annotated[list[_Coord], Field(min_length=6, max_length=6), AfterValidator(_positions_in_range)]
Vec6 = Annotated[list[_Coord], Field(min_length=6, max_length=6), AfterValidator(_positions_in_range)]
Omega6 = Annotated[list[Annotated[float, Field(ge=-OMEGA_MAX_RAD_S, le=OMEGA_MAX_RAD_S)]], Field(min_length=6, max_length=6)]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


class Keyframe(_Frozen):
    """A pose the platform passes through (or stops at)."""

    pose: Pose6 = Field(description="[x, y, z, alpha, beta, gamma]: metres and degrees, Z-Y-X")
    t: float | None = Field(default=None, ge=0, le=MAX_DURATION_S, description="absolute ride time wanted here [s]")
    hold: float = Field(default=0.0, ge=0, le=MAX_DURATION_S, description="seconds at rest here [s]")
    stop: bool = Field(default=False, description="come to rest here even without a hold")
    interpolation: Literal["spline", "ptp"] = Field(
        default="spline",
        description="spline: pass smoothly through (C⁴ path between stops); ptp: a jerk-limited rest-to-rest move "
        "(Ruckig) from the previous keyframe to this one",
    )
    label: str | None = Field(default=None, max_length=200)


class SineMotion(_Frozen):
    """Canned motion: sines on the six pose coordinates about the pose where it starts.

    pose(τ) = start + e(τ) · amplitude ∘ sin(omega τ + phase) − e(τ) · amplitude ∘ sin(phase),
    τ ∈ [0, duration], e a C³ envelope rising over `ramp` and falling over the last `ramp`
    seconds, so the motion starts and ends at rest at the start pose.
    """

    motion: Literal["sine"]
    duration: float = Field(gt=0, le=MAX_DURATION_S, description="[s]")
    amplitude: Vec6 = Field(description="[x, y, z, alpha, beta, gamma]: metres and degrees")
    omega_rad_s: Omega6 = Field(description="angular frequency per coordinate [rad/s]")
    phase_deg: Annotated[list[_Coord], Field(min_length=6, max_length=6)] = Field(
        default_factory=lambda: [0.0] * 6, description="phase per coordinate [deg]")
    ramp: float = Field(default=1.0, gt=0, le=MAX_DURATION_S / 2, description="fade-in and fade-out time [s]")
    label: str | None = Field(default=None, max_length=200)

    @model_validator(mode="after")
    def _ramp_fits(self) -> SineMotion:
        if 2 * self.ramp > self.duration:
            raise ValueError(f"ramp ({self.ramp} s) must be at most half the duration ({self.duration} s)")
        return self


class SamplesMotion(_Frozen):
    """Canned motion: a sampled pose track about the pose where it starts (e.g. a motion cue).

    pose(k / rate_hz) = start + poses[k] on the six pose coordinates, k = 0 … n − 1; poses[0] is
    zero (the motion starts where the ride is) and the motion lasts (n − 1) / rate_hz seconds,
    authored timing. The planner passes a quintic spline (C⁴, orientation on SO(3)) through the
    samples, at rest at both ends: a track that starts or ends moving is brought to rest there
    within one sample interval (a cue fades in and out). The ride continues from the last pose.
    """

    motion: Literal["samples"]
    rate_hz: float = Field(gt=0, le=MAX_SAMPLES_RATE_HZ, description="samples per second [Hz]")
    poses: Annotated[list[Vec6], Field(min_length=2, max_length=MAX_POSE_SAMPLES)] = Field(
        description="[x, y, z, alpha, beta, gamma] offsets from the start pose, one per sample: metres and degrees")
    label: str | None = Field(default=None, max_length=200)

    @property
    def duration(self) -> float:
        """(n − 1) / rate_hz [s]."""
        return (len(self.poses) - 1) / self.rate_hz

    @model_validator(mode="after")
    def _starts_here(self) -> SamplesMotion:
        if any(v != 0 for v in self.poses[0]):
            raise ValueError(f"poses[0] must be zeros: the motion starts at the pose where it starts (got {self.poses[0]})")
        if self.duration > MAX_DURATION_S:
            raise ValueError(f"{len(self.poses)} poses at {self.rate_hz:g} Hz last {self.duration:g} s, over {MAX_DURATION_S:g} s")
        return self


#: The canned motions, by their `motion` tag.
MOTIONS = {"sine": SineMotion, "samples": SamplesMotion}
Motion = Annotated[Union[SineMotion, SamplesMotion], Field(discriminator="motion")]


def _item_kind(v: Any) -> str:
    if isinstance(v, dict):
        return "motion" if "motion" in v else "keyframe"
    return "motion" if isinstance(v, tuple(MOTIONS.values())) else "keyframe"


Item = Annotated[Union[Annotated[Keyframe, Tag("keyframe")], Annotated[Motion, Tag("motion")]], Discriminator(_item_kind)]


class Planning(_Frozen):
    """Planner options (all optional)."""

    tension_margin_N: float = Field(default=5.0, ge=0, le=TENSION_MAX_N, description="safety margin kept from t_min and t_max [N]")
    tension_reference_N: float | None = Field(
        default=None, gt=0, le=TENSION_MAX_N,
        description="reference tension of the bounded distribution [N], within the rig's tension range; default t_min + 10 % of the range",
    )
    limit_fraction: float = Field(
        default=0.99, gt=0.5, le=1.0, description="plan speeds and accelerations to this fraction of the limits"
    )
    grid_points: int | None = Field(
        default=None, ge=20, le=GRID_POINTS_MAX,
        description=f"timing grid points per segment (default from the path length: 150-1500 for the time-optimal stage, "
        f"100-600 for the jerk-limited one; the time-optimal stage never uses fewer than its default); at most {GRID_POINTS_MAX}: "
        "the jerk-limited stage's cost grows faster than linearly with it (README, cost model)",
    )
    jerk_fraction: float = Field(
        default=0.97, gt=0.5, le=1.0, description="plan cable jerk to this fraction of its limit"
    )
    stretch_infeasible: bool = Field(
        default=False,
        description="play an authored segment that breaks a limit uniformly slower, by the smallest factor that meets every limit "
        "(reported per segment), instead of failing",
    )


class Transitions(_Frozen):
    """Optional moves between the rig's home pose and the ride (jerk-limited PTP, verified)."""

    from_home: bool = Field(default=False, description="start at the home pose and move to the first keyframe")
    to_home: bool = Field(default=False, description="after the last keyframe, move back to the home pose")


class RideFile(_Frozen):
    format: Literal["vss-ride/1"] = "vss-ride/1"
    name: str = Field(min_length=1, max_length=200)
    description: str = Field(default="", max_length=MAX_DESCRIPTION_CHARS)
    rig: str = Field(default="williams2007", max_length=1000, description="built-in rig name or rig file path")
    output_rate_hz: float = Field(default=1000.0, gt=0, le=MAX_RATE_HZ)
    limits: LimitsOverride = Field(default_factory=LimitsOverride)
    safety: SafetyOverride = Field(default_factory=SafetyOverride, description="tighter rider/interference settings than the rig's")
    planning: Planning = Field(default_factory=Planning)
    transitions: Transitions = Field(default_factory=Transitions)
    keyframes: list[Item] = Field(min_length=1, max_length=MAX_ITEMS)

    @model_validator(mode="after")
    def _shape(self) -> RideFile:
        if not isinstance(self.keyframes[0], Keyframe):
            raise ValueError("keyframes[0]: a ride starts with a pose keyframe (the start pose)")
        last_t = 0.0
        if self.keyframes[0].interpolation == "ptp":
            raise ValueError("keyframes[0].interpolation: the first keyframe is the start pose; ptp applies to the move into a keyframe")
        for i, it in enumerate(self.keyframes):
            if isinstance(it, Keyframe) and it.t is not None:
                if i == 0 and it.t != 0:
                    raise ValueError("keyframes[0].t: the first keyframe is at t = 0")
                if it.t < last_t:
                    raise ValueError(f"keyframes[{i}].t: times must not decrease ({it.t} < {last_t})")
                last_t = it.t
        if len(self.keyframes) == 1 and self.keyframes[0].hold == 0:
            raise ValueError("keyframes: one keyframe without a hold is an empty ride")
        for run in runs_of(self.keyframes):
            timed = [self.keyframes[k].t is not None for k in run[1:]]
            if not all(timed) and any(timed[:-1]):
                with_t = [run[1 + j] for j, x in enumerate(timed) if x]
                without = [run[1 + j] for j, x in enumerate(timed) if not x]
                raise ValueError(
                    f"keyframes[{without[0]}].t: keyframes {with_t} have a time and {without} do not, between the same stops; give t "
                    f"to all or none of them (a time on the closing stop alone is an arrival time), or add stop: true"
                )
        return self


def is_stop(items: list, i: int) -> bool:
    """Whether the platform comes to rest at keyframe i of a ride's `items`: the last one, a
    hold, `stop: true`, a PTP move into it, or a PTP move or canned motion after it."""
    it = items[i]
    last = i == len(items) - 1
    nxt = None if last else items[i + 1]
    nxt_rest = isinstance(nxt, tuple(MOTIONS.values())) or (isinstance(nxt, Keyframe) and nxt.interpolation == "ptp")
    return last or it.hold > 0 or it.stop or nxt_rest or it.interpolation == "ptp"


def runs_of(items: list) -> list[list[int]]:
    """The runs of a ride's spline moves, as `planner.pipeline.segments` plans or authors them:
    the indices of the stop or canned motion each starts from and of its keyframes up to the
    stop that ends it (a PTP move and a canned motion are not runs)."""
    runs, run = [], [0]
    for i in range(1, len(items)):
        if not isinstance(items[i], Keyframe):
            run = [i]
            continue
        run.append(i)
        if is_stop(items, i):
            if items[i].interpolation != "ptp":
                runs.append(run)
            run = [i]
    return runs


def ride_json_schema() -> dict[str, Any]:
    return RideFile.model_json_schema()


def ride_from_document(doc: str | dict, *, source: str = "ride") -> RideFile:
    """A validated ride from YAML/JSON text or a mapping; every error is listed, with its line
    in the text (when given text) and a "did you mean" for a misspelt key."""
    text = doc if isinstance(doc, str) else None
    data = parse_document(doc, source=source) if text is not None else doc
    if not isinstance(data, dict):
        raise InputError(f"{source} must be a mapping with the keys of a ride file")
    try:
        return RideFile.model_validate(data)
    except ValidationError as exc:
        raise format_pydantic_errors(exc, model=RideFile, text=text, source=source if text is not None else None) from None


def load_ride(path: str | Path) -> RideFile:
    return ride_from_document(read_text(path, what="ride file"), source=str(path))


def ride_canonical_json(ride: RideFile) -> str:
    """Deterministic JSON (sorted keys, defaults filled in): hashed as `ride_sha256`."""
    return json.dumps(ride.model_dump(mode="json"), sort_keys=True, separators=(",", ":"))


def ride_sha256(ride: RideFile) -> str:
    return hashlib.sha256(ride_canonical_json(ride).encode()).hexdigest()
