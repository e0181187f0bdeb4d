"""Wire models of the service (request and response bodies)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, RootModel, Tag

from planner.model.ride import RideFile
from planner.model.rig import RigFile
from planner.tools.workspace import WorkspaceSpec

#: Largest |coordinate| of an analysis pose or length [m], |angle| [deg], tension [N].
POSE_M, POSE_DEG, TENSION_N = 1000.0, 720.0, 1.0e7

Finite = Annotated[float, Field(allow_inf_nan=False)]
JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]


class _Out(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class _Open(BaseModel):
    """A report: the documented fields, and whatever else the planner adds."""

    model_config = ConfigDict(frozen=True, extra="allow")


class FieldError(_Open):
    loc: str | None = Field(default=None, description="the offending field, e.g. keyframes[3].pose")
    msg: str


class Problem(_Open):
    """RFC 9457 problem details: every error of the service, as `application/problem+json`."""

    type: str = Field(default="about:blank")
    title: str
    status: int = Field(ge=100, le=599)
    detail: str = ""
    instance: str | None = Field(default=None, description="the request path")
    errors: list[FieldError] | None = Field(default=None, description="each offending field (422)")


class RideOut(RideFile):
    """The ride document as stored, plus its identity. A stored ride that today's stricter
    validation refuses (non-finite numbers, limits looser than its rig's) is still served as
    stored, with `problems` saying why it cannot be compiled; a new revision fixes it."""

    id: str
    revision: int = Field(ge=1)
    created: datetime
    updated: datetime
    problems: list[FieldError] | None = Field(default=None, exclude_if=lambda v: v is None, description="why the stored document cannot be compiled (None: it can)")


class RidePage(_Out):
    items: list[RideOut]
    total: int
    limit: int
    offset: int
    next_offset: int | None = Field(description="offset of the next page (a page also ends before VSS_MAX_PAGE_BYTES)")


class RigOut(RigFile):
    id: str
    builtin: bool
    problems: list[FieldError] | None = Field(default=None, exclude_if=lambda v: v is None, description="why a stored rig cannot be used today (None: it can)")


class RigSummary(_Out):
    id: str
    name: str
    builtin: bool
    cables: int


class VerificationCheck(_Open):
    name: str
    ok: bool
    worst: float | None = None
    limit: float | None = None
    margin: float | None = None
    unit: str | None = None
    time_s: float | None = None
    cable: int | str | None = None
    message: str


class SafeStopSummary(_Open):
    """The longest safe stop of the track: its time, distance and where."""


class SafetySummary(_Open):
    """Rider and machine safety of the track: peak G per axis, MSDV per axis, least distances."""


class VerificationReport(_Open):
    """The independent verification of a track (also in its MCAP file)."""

    ok: bool
    samples: int
    duration_s: float
    checks: list[VerificationCheck]
    safe_stop: SafeStopSummary | None = None
    safety: SafetySummary | None = None


class InfeasibilityReport(_Open):
    """Where a ride breaks a limit: the segment, keyframe, constraint, cable, value, limit, time
    and, where it applies, the minimum feasible duration."""

    kind: str
    segment: int | None = None
    keyframe: int | None = None
    constraint: str | None = None
    cable: int | str | None = None
    value: Any = None
    limit: Any = None
    time_s: float | None = None
    min_feasible_duration_s: float | None = None


class SegmentSummary(_Open):
    segment: int
    kind: str
    keyframes: list[int]
    start_s: float
    duration_s: float
    timing: str
    optimal_duration_s: float | None = None
    ratio_to_optimal: float | None = None
    stretch_factor: float = 1.0


class CompileReport(_Open):
    """A succeeded compile: the track's duration, samples, segments and verification."""

    duration_s: float
    samples: int
    segments: list[SegmentSummary]
    verification: VerificationReport
    timings_s: dict[str, float] | None = Field(
        default=None, description="seconds each stage took: segments_and_timing, sampling_and_tensions, verification, export, store "
        "(hashing and writing the track); a reused job shows those of the job it reuses")


class WorkspaceReport(_Open):
    """A succeeded workspace map: `vss workspace --json`."""

    rig: str
    grid: list[int]
    volume_m3: float
    wrench_feasible_volume_m3: float
    feasible_points: int
    points: int
    failing_points: dict[str, int]


class JobError(_Open):
    """Why a job failed: `error` is InputError, InfeasibleError, VerificationError, BudgetExceeded,
    TimeLimit, MemoryLimit, QuotaExceeded, WorkerLost or InternalError."""

    error: str
    message: str
    errors: list[FieldError] | None = None
    report: VerificationReport | InfeasibilityReport | None = Field(default=None, description="VerificationError: the verification "
                                                                    "report; InfeasibleError: where the ride breaks a limit")


class CueRequest(BaseModel):
    """A motion-cueing job: vehicle telemetry (README "Motion cueing") → a ride stored as a new
    ride and its verified track."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: str = Field(min_length=1, max_length=200, description="the new ride's name")
    format: Literal["csv", "mcap"] = Field(description="csv: `telemetry` is the CSV text; mcap: `telemetry` is the file, base64")
    telemetry: str = Field(min_length=1, description="the telemetry (within the request body limit, VSS_MAX_BODY_BYTES)")
    topic: str | None = Field(default=None, max_length=300, description="the Imu topic of an MCAP (default: its only one)")
    method: Literal["washout", "mpc"] = Field(default="washout", description="cueing method")
    rig: str = Field(default="williams2007", max_length=200, description="built-in rig name or a custom rig id")
    output_rate_hz: float = Field(default=1000.0, gt=0, le=10_000, description="the track's output rate [Hz]")


class CueParams(BaseModel):
    """A cue job's request as served (without the telemetry)."""

    model_config = ConfigDict(frozen=True, extra="ignore")
    name: str
    format: Literal["csv", "mcap"]
    topic: str | None = None
    method: Literal["washout", "mpc"]
    rig: str
    output_rate_hz: float


class JobOut(_Out):
    id: str
    kind: Literal["compile", "workspace", "cue"] = Field(
        default="compile", description="compile: ride → track; workspace: rig → workspace map; cue: telemetry → a new ride and its track")
    ride_id: str | None = Field(default=None, description="the compiled ride (compile jobs), the ride made (cue jobs)")
    revision: int | None = Field(default=None, description="the compiled ride revision (compile jobs)")
    params: WorkspaceSpec | CueParams | None = Field(default=None, description="the workspace request (workspace jobs), the cue request "
                                                     "without its telemetry (cue jobs)")
    state: JobState
    progress: float = Field(ge=0, le=1)
    stage: str
    attempts: int
    created: datetime
    updated: datetime
    reused_from: str | None = None
    follows: str | None = Field(default=None, description="the job whose computation (same input) this one shares and takes the outcome of")
    note: str | None = None
    error: JobError | None = Field(default=None, description="infeasibility or failure report")
    report: CompileReport | WorkspaceReport | None = Field(default=None, description="compile: the track's report; workspace: the map's summary")
    track_url: str | None = None
    track_sha256: str | None = None
    track_bytes: int | None = None
    plot_url: str | None = Field(default=None, description="the workspace plot (PNG) of a succeeded workspace job")
    group_id: str | None = Field(default=None, description="the job group it was submitted in (POST /v1/job-groups)")


#: Most rides a job group may ever hold (the service's own limit, VSS_MAX_GROUP_RIDES, is lower).
GROUP_RIDES_MAX = 1000
RideId = Annotated[str, Field(min_length=1, max_length=64, pattern="^[0-9A-Za-z_-]+$", description="one of your rides (its current revision)")]


def _ride_ref_kind(value: Any) -> str | None:
    if isinstance(value, str):
        return "ride_id"
    return "ride" if isinstance(value, (dict, RideFile)) else None


#: An item of a job group: a stored ride by id, or a ride document compiled as it is.
RideRef = Annotated[Annotated[RideId, Tag("ride_id")] | Annotated[RideFile, Tag("ride")],
                    Discriminator(_ride_ref_kind, custom_error_type="ride_ref",
                                  custom_error_message="a ride id (string) or a ride document (object)")]


class JobGroupCreate(BaseModel):
    """A ride library to compile: one compile job per ride, validated and coalesced as single
    compiles are (`POST /v1/rides/{ride_id}/compile`), recorded all or none."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)
    name: str | None = Field(default=None, max_length=200, description="a label for the group")
    rides: list[RideRef] = Field(min_length=1, max_length=GROUP_RIDES_MAX, description="ride ids of yours (their current "
                                 "revision) and ride documents (compiled as they are, not stored as rides), in any mix; at most "
                                 "VSS_MAX_GROUP_RIDES")


class JobCounts(_Out):
    queued: int = 0
    running: int = 0
    succeeded: int = 0
    failed: int = 0
    cancelled: int = 0


class GroupJob(_Out):
    """A job of a group, as its group shows it (`url` has the whole job)."""

    index: int = Field(ge=0, description="its place in the submitted `rides`")
    id: str
    ride_id: str | None = Field(default=None, description="the stored ride (None: a ride document)")
    revision: int | None = None
    name: str = Field(description="the ride's name")
    state: JobState
    progress: float = Field(ge=0, le=1)
    stage: str
    reused_from: str | None = None
    follows: str | None = None
    error: JobError | None = None
    url: str = Field(description="the job (GET, DELETE)")
    track_url: str | None = Field(default=None, description="the verified track, once the job succeeded")
    track_sha256: str | None = None


class JobGroupSummary(_Out):
    """A job group's state: its jobs' counts per state and overall progress. `state` is queued
    while every job is queued, running while any is active, then succeeded (every job),
    failed (any failed) or cancelled."""

    id: str
    name: str | None = None
    state: JobState
    total: int = Field(ge=0, description="its jobs (fewer than submitted once jobs are deleted with their rides)")
    done: int = Field(ge=0, description="its jobs in a final state")
    progress: float = Field(ge=0, le=1, description="mean progress of its jobs (a finished one counts 1)")
    counts: JobCounts
    created: datetime
    finished: datetime | None = Field(default=None, description="when its last job finished (None while any is active)")
    elapsed_s: float | None = Field(default=None, description="created to finished [s]")
    jobs_url: str = Field(description="its jobs in full: GET /v1/jobs?group_id=")


class JobGroupOut(JobGroupSummary):
    jobs: list[GroupJob] = Field(description="in submission order")


class _Request(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


Pose = Annotated[list[Annotated[float, Field(ge=-POSE_DEG, le=POSE_DEG)]], Field(min_length=6, max_length=6)]


class PoseRequest(_Request):
    rig: str = Field(default="williams2007", max_length=200, description="built-in rig name or a custom rig id")
    pose: Pose = Field(description="[x, y, z, alpha, beta, gamma]: metres and degrees")


class FkRequest(_Request):
    rig: str = Field(default="williams2007", max_length=200)
    lengths: list[Annotated[float, Field(ge=0, le=POSE_M)]] = Field(min_length=1, max_length=64, description="cable lengths [m]")


class TensionsRequest(PoseRequest):
    method: Literal["particular", "nnls", "lower", "qp"] = "qp"
    lower: list[Annotated[float, Field(ge=0, le=TENSION_N)]] | None = Field(default=None, max_length=64, description="[N]")
    reference_N: float | None = Field(default=None, gt=0, le=TENSION_N, description="reference tension of the qp method [N]")


class FeasibilityRequest(PoseRequest):
    margin_N: float = Field(default=0.0, ge=0, le=TENSION_N)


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


class JsonSchema(RootModel[dict[str, Any]]):
    """A JSON Schema (draft 2020-12) document."""


class Health(_Out):
    status: str


class Readiness(_Out):
    status: str
    database: str
