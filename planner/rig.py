"""The rig: geometry, mass properties and limits of a cable robot of the VSS family.

Two layers (STYLE.md): `RigFile` is the file/wire format (pydantic v2, frozen, ``extra="forbid"``,
JSON Schema via ``vss schema rig``); `Rig` is the numeric model (frozen dataclass of numpy
arrays) built from it once by `rig_from_file`, after which the core trusts it.

Units: metres, kilograms, newtons, seconds; angles in the home pose in degrees (documented).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from .errors import InputError, format_pydantic_errors
from .safety import SafetyFile

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Pose6 = Annotated[list[float], Field(min_length=6, max_length=6)]

GRAVITY_M_S2 = 9.81
#: Two points closer than this are "the same point" in rig validation [m].
POINT_TOL_M = 1e-6


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class CableFile(_Frozen):
    """One cable. Cable order in the list is the cable number (1-based, as in the paper)."""

    anchor_m: Vec3 = Field(description="fixed anchor (winch exit) point in {B} [m]")
    attachment_m: Vec3 = Field(description="attachment point on the platform in {P} [m]")
    name: str | None = Field(default=None, description="optional label, default cable_<n>")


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


class RigFile(_Frozen):
    """A rig file (YAML or JSON), ``format: vss-rig/1``."""

    format: Literal["vss-rig/1"] = "vss-rig/1"
    name: str = Field(min_length=1, max_length=100)
    description: str = ""
    cables: list[CableFile] = Field(min_length=6, max_length=32)
    mass_kg: float = Field(gt=0, description="platform + cockpit + rider mass [kg]")
    cg_m: Vec3 = Field(description="centre of gravity in {P} [m]")
    inertia_kg_m2: Annotated[list[Vec3], Field(min_length=3, max_length=3)] = Field(
        description="inertia tensor about the CG, {P} axes [kg m²]"
    )
    gravity_m_s2: float = Field(default=GRAVITY_M_S2, gt=0)
    offload_force_N: float = Field(default=0.0, ge=0, description="constant upward gravity-offload force at the CG [N]")
    limits: LimitsFile
    home_pose: Pose6 = Field(description="[x, y, z, alpha, beta, gamma]: metres and degrees, Z-Y-X")
    safety: SafetyFile = Field(default_factory=SafetyFile, description="rider envelope, motion-sickness dose, interference")

    @model_validator(mode="after")
    def _geometry(self) -> RigFile:
        inertia = np.array(self.inertia_kg_m2, dtype=float)
        if not np.allclose(inertia, inertia.T, rtol=1e-9, atol=1e-9):
            raise ValueError("inertia_kg_m2 must be symmetric")
        eig = np.linalg.eigvalsh(inertia)
        if eig[0] <= 0:
            raise ValueError(f"inertia_kg_m2 must be positive definite (eigenvalues {np.round(eig, 6).tolist()})")
        if eig[2] > eig[0] + eig[1] + 1e-9:
            raise ValueError(f"inertia_kg_m2 violates the triangle inequality of principal moments {np.round(eig, 6).tolist()}")
        anchors = np.array([c.anchor_m for c in self.cables])
        attach = np.array([c.attachment_m for c in self.cables])
        for i in range(len(self.cables)):
            for j in range(i + 1, len(self.cables)):
                if np.linalg.norm(anchors[i] - anchors[j]) < POINT_TOL_M and np.linalg.norm(attach[i] - attach[j]) < POINT_TOL_M:
                    raise ValueError(f"cables {i + 1} and {j + 1} have coincident anchors and attachments (a duplicate cable)")
        centred = attach - attach.mean(axis=0)
        if np.linalg.matrix_rank(centred, tol=1e-6) < 2:
            raise ValueError("degenerate platform: the attachment points are collinear or coincident")
        return self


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


@dataclass(frozen=True, eq=False)
class Rig:
    """Numeric rig model. Arrays are read-only.

    anchors: (n, 3) fixed anchors in {B} [m]; attachments: (n, 3) in {P} [m];
    inertia: (3, 3) about the CG in {P} axes [kg m²]; cg: (3,) in {P} [m];
    home_pose: (6,) [m, rad].
    """

    name: str
    anchors: np.ndarray
    attachments: np.ndarray
    mass: float
    cg: np.ndarray
    inertia: np.ndarray
    gravity: float
    offload_force: float
    limits: Limits
    home_pose: np.ndarray
    cable_names: tuple[str, ...]
    file: RigFile = field(repr=False)

    @property
    def n_cables(self) -> int:
        return self.anchors.shape[0]

    @property
    def gravity_vector(self) -> np.ndarray:
        return np.array([0.0, 0.0, -self.gravity])

    def with_limits(self, limits: Limits) -> Rig:
        """Same rig, other limits (a ride's overrides)."""
        data = self.file.model_dump()
        data["limits"] = limits.to_dict()
        return rig_from_file(RigFile.model_validate(data))

    def with_safety(self, safety: SafetyFile) -> Rig:
        """Same rig, other (already validated) safety settings: a ride's tightening, see
        `planner.safety`. Nothing numeric depends on them, and the track is checked against
        them, not the rig's home pose."""
        return replace(self, file=self.file.model_copy(update={"safety": safety}))

    def to_json_dict(self) -> dict[str, Any]:
        """The rig as a rig-file document (the keys of the rig file)."""
        return self.file.model_dump(mode="json")


def _readonly(a: Any) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


def rig_from_file(rf: RigFile, *, home_interference: bool = True) -> Rig:
    """Build the numeric model from a validated rig file; checks that need kinematics live here
    (`home_interference`: also refuse cables that cross or cut the cockpit at the home pose)."""
    lim = Limits(**rf.limits.model_dump())
    home = np.array(rf.home_pose, dtype=float)
    home[3:] = np.deg2rad(home[3:])
    rig = Rig(
        name=rf.name,
        anchors=_readonly([c.anchor_m for c in rf.cables]),
        attachments=_readonly([c.attachment_m for c in rf.cables]),
        mass=float(rf.mass_kg),
        cg=_readonly(rf.cg_m),
        inertia=_readonly(rf.inertia_kg_m2),
        gravity=float(rf.gravity_m_s2),
        offload_force=float(rf.offload_force_N),
        limits=lim,
        home_pose=_readonly(home),
        cable_names=tuple(c.name or f"cable_{i + 1}" for i, c in enumerate(rf.cables)),
        file=rf,
    )
    _check_home(rig, interference=home_interference)
    return rig


def _check_home(rig: Rig, *, interference: bool = True) -> None:
    from .kinematics import lengths_from_transforms
    from .statics import structure_matrices_from_transforms
    from .transforms import transforms_from_poses

    T = transforms_from_poses(rig.home_pose)
    L = lengths_from_transforms(rig, T)
    lim = rig.limits
    for i, li in enumerate(L):
        if not lim.length_min_m <= li <= lim.length_max_m:
            raise InputError(
                f"cable {i + 1} is {li:.4f} m long at the home pose, outside [{lim.length_min_m}, {lim.length_max_m}] m",
                location="home_pose",
            )
    S = structure_matrices_from_transforms(rig, T)
    if np.linalg.matrix_rank(S, tol=1e-9) < 6:
        raise InputError("the structure matrix is rank-deficient at the home pose (degenerate geometry)", location="cables")
    from .feasibility import tension_margins_from_wrenches
    from .statics import static_wrenches

    margin = float(tension_margins_from_wrenches(S, static_wrenches(rig, T), lim.tension_min_N, lim.tension_max_N))
    if margin < 0:
        raise InputError(
            f"the home pose is not wrench-feasible: holding it still needs tensions outside "
            f"[{lim.tension_min_N}, {lim.tension_max_N}] N (tension margin {margin:.1f} N)",
            location="home_pose",
        )
    if not interference:
        return
    # interference at home: cables that cross or cut the cockpit there can never be verified
    from .safety import interference_distances

    sf = rig.file.safety
    gap = interference_distances(sf, rig.anchors, rig.attachments, T[None, :3, :3], T[None, :3, 3], body_threshold=sf.clearance_m)
    if gap["pairs"] and gap["cable_cable"].min() < sf.clearance_m:
        i, j = gap["pairs"][int(np.argmin(gap["cable_cable"][0]))]
        raise InputError(f"cables {i + 1} and {j + 1} are {gap['cable_cable'].min():.4f} m apart at the home pose "
                         f"(clearance {sf.clearance_m} m): they cross or touch", location="cables")
    if gap["cable_body"].min() < sf.clearance_m:
        c = int(np.argmin(gap["cable_body"][0]))
        raise InputError(f"cable {c + 1} passes {gap['cable_body'].min():.4f} m from the cockpit box at the home pose "
                         f"(clearance {sf.clearance_m} m)", location="safety.body_box")


def distinct_point_indices(points: np.ndarray, tol: float = POINT_TOL_M) -> list[int]:
    """Indices of the first occurrence of each distinct point (n, 3), in order: the cables that
    introduce P1, P2, ... when several cables share an attachment."""
    pts = np.asarray(points, dtype=float)
    out: list[int] = []
    for i, a in enumerate(pts):
        if all(np.linalg.norm(a - pts[j]) > tol for j in out):
            out.append(i)
    return out


BUILTIN_RIGS = ("williams2007",)


@cache
def _builtin(name: str) -> Rig:
    text = resources.files("planner.rigs").joinpath(f"{name}.yaml").read_text()
    return rig_from_document(text, source=f"built-in rig {name}")


def load_rig(spec: str | Path | dict | RigFile | Rig) -> Rig:
    """A rig from a built-in name, a YAML/JSON file path, a parsed document or a model."""
    if isinstance(spec, Rig):
        return spec
    if isinstance(spec, RigFile):
        return rig_from_file(spec)
    if isinstance(spec, dict):
        return rig_from_document(spec)
    s = str(spec)
    if s in BUILTIN_RIGS:
        return _builtin(s)
    path = Path(s)
    if not path.is_file():
        raise InputError(f"no built-in rig or rig file named {s!r} (built-ins: {', '.join(BUILTIN_RIGS)})", location="rig")
    return rig_from_document(path.read_text(), source=str(path))


def parse_document(text: str, *, source: str = "document") -> Any:
    """YAML or JSON text → Python object (JSON is YAML); a clear error on syntax errors."""
    import yaml

    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(f"{source} is not valid YAML/JSON: {exc}") from None


def rig_from_document(doc: str | dict, *, source: str = "rig", home_interference: bool = True) -> Rig:
    """A rig from a document (YAML/JSON text or a mapping). `home_interference=False` for the
    rig a track carries: it may hold a ride's tightened clearance, and the track is judged by
    its own samples."""
    data = parse_document(doc, source=source) if isinstance(doc, str) else doc
    if not isinstance(data, dict):
        raise InputError(f"{source} must be a mapping with the keys of a rig file")
    try:
        rf = RigFile.model_validate(data)
    except ValidationError as exc:
        raise format_pydantic_errors(exc) from None
    return rig_from_file(rf, home_interference=home_interference)


def rig_json_schema() -> dict[str, Any]:
    return RigFile.model_json_schema()


def rig_canonical_json(rig: Rig) -> str:
    """Deterministic JSON of the rig file (sorted keys): for hashing and MCAP metadata."""
    return json.dumps(rig.to_json_dict(), sort_keys=True, separators=(",", ":"))
