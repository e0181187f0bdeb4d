"""The rig: geometry, mass properties and limits of a cable robot of the VSS family.

Two layers (as ../shared/design/STYLE.md describes): `RigFile` is the file/wire format (pydantic v2, frozen, ``extra="forbid"``,
JSON Schema via ``vss schema rig``); `Rig` is the numeric model (frozen dataclass of numpy
arrays) built from it once by `rig_from_file`, after which the core trusts it.

Units: metres, kilograms, newtons, seconds; angles in the home pose in degrees (documented).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..base.units import GRAVITY_M_S2, POINT_TOL_M
from .limits import Limits, LimitsFile, LimitsOverride, check_widest
from .ride import ANGLE_MAX_DEG, POSITION_MAX_M, Pose6
from .safety import SafetyFile

#: Rounding allowed in the inertia tensor's symmetry and triangle-inequality checks [kg m²].
INERTIA_TOL_KG_M2 = 1e-9
#: The cable count planning supports: the VSS family's nine (six upper, three lower). The
#: redundancy-resolution and feasibility code assume three redundant cables; other counts are
#: refused where a rig is read (general n is a later step, for the whole pipeline at once).
N_CABLES = 9
#: Physical ranges of rig numbers (every number is also finite).
MASS_MAX_KG = 1.0e5
INERTIA_MAX_KG_M2 = 1.0e6
GRAVITY_MAX_M_S2 = 100.0
FORCE_MAX_N = 1.0e7

Vec3 = Annotated[list[Annotated[float, Field(ge=-POSITION_MAX_M, le=POSITION_MAX_M)]], Field(min_length=3, max_length=3)]
Row3 = Annotated[list[Annotated[float, Field(ge=-INERTIA_MAX_KG_M2, le=INERTIA_MAX_KG_M2)]], Field(min_length=3, max_length=3)]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


class CableFile(_Frozen):
    """One cable. Cable order in the list is the cable number (1-based, as in the paper)."""

    anchor_m: Vec3 = Field(description="fixed anchor (winch exit) point in {B} [m]")
    attachment_m: Vec3 = Field(description="attachment point on the platform in {P} [m]")
    name: str | None = Field(default=None, max_length=100, description="optional label, default cable_<n>")


class RigFile(_Frozen):
    """A rig file (YAML or JSON), ``format: vss-rig/1``."""

    format: Literal["vss-rig/1"] = "vss-rig/1"
    name: str = Field(min_length=1, max_length=100)
    description: str = Field(default="", max_length=10_000)
    cables: list[CableFile] = Field(
        min_length=1, max_length=64, json_schema_extra={"minItems": N_CABLES, "maxItems": N_CABLES},
        description=f"exactly {N_CABLES} cables (the VSS family: six upper, three lower); order = cable number",
    )
    mass_kg: float = Field(gt=0, le=MASS_MAX_KG, description="platform + cockpit + rider mass [kg]")
    cg_m: Vec3 = Field(description="centre of gravity in {P} [m]")
    inertia_kg_m2: Annotated[list[Row3], Field(min_length=3, max_length=3)] = Field(
        description="inertia tensor about the CG, {P} axes [kg m²]"
    )
    gravity_m_s2: float = Field(default=GRAVITY_M_S2, gt=0, le=GRAVITY_MAX_M_S2)
    offload_force_N: float = Field(default=0.0, ge=0, le=FORCE_MAX_N, description="constant upward gravity-offload force at the CG [N]")
    limits: LimitsFile
    ride_limits_widest: LimitsOverride | None = Field(
        default=None, exclude_if=lambda v: v is None,
        description="the loosest value a ride's `limits` may ask for, per key (default: the limits themselves: rides may "
        "only tighten them). Only for hardware that is rated beyond its everyday limits.",
    )
    home_pose: Pose6 = Field(description=f"[x, y, z, alpha, beta, gamma]: metres (±{POSITION_MAX_M:g}) and degrees (±{ANGLE_MAX_DEG:g}), Z-Y-X")
    safety: SafetyFile = Field(default_factory=SafetyFile, description="rider envelope, motion-sickness dose, interference")

    @field_validator("cables")
    @classmethod
    def _nine(cls, v: list[CableFile]) -> list[CableFile]:
        if len(v) != N_CABLES:
            raise ValueError(f"planning supports the VSS family's {N_CABLES} cables (six upper, three lower); "
                             f"this rig has {len(v)}")
        return v

    @model_validator(mode="after")
    def _geometry(self) -> RigFile:
        check_widest(self.limits, self.ride_limits_widest)
        inertia = np.array(self.inertia_kg_m2, dtype=float)
        if not np.allclose(inertia, inertia.T, rtol=INERTIA_TOL_KG_M2, atol=INERTIA_TOL_KG_M2):
            raise ValueError("inertia_kg_m2 must be symmetric")
        eig = np.linalg.eigvalsh(inertia)
        if eig[0] <= 0:
            raise ValueError(f"inertia_kg_m2 must be positive definite (eigenvalues {np.round(eig, 6).tolist()})")
        if eig[2] > eig[0] + eig[1] + INERTIA_TOL_KG_M2:
            raise ValueError(f"inertia_kg_m2 violates the triangle inequality of principal moments {np.round(eig, 6).tolist()}")
        anchors = np.array([c.anchor_m for c in self.cables])
        attach = np.array([c.attachment_m for c in self.cables])
        for i in range(len(self.cables)):
            for j in range(i + 1, len(self.cables)):
                if np.linalg.norm(anchors[i] - anchors[j]) < POINT_TOL_M and np.linalg.norm(attach[i] - attach[j]) < POINT_TOL_M:
                    raise ValueError(f"cables {i + 1} and {j + 1} have coincident anchors and attachments (a duplicate cable)")
        centred = attach - attach.mean(axis=0)
        if np.linalg.matrix_rank(centred, tol=POINT_TOL_M) < 2:
            raise ValueError("degenerate platform: the attachment points are collinear or coincident")
        return self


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
        """Same rig, other (already validated) limits: a ride's overrides. Nothing else is rebuilt
        or checked again."""
        return replace(self, limits=limits, file=self.file.model_copy(update={"limits": LimitsFile(**limits.to_dict())}))

    def with_safety(self, safety: SafetyFile) -> Rig:
        """Same rig, other (already validated) safety settings: a ride's tightening, see
        `planner.model.safety`. Nothing numeric depends on them, and the track is checked against
        them, not the rig's home pose."""
        return replace(self, file=self.file.model_copy(update={"safety": safety}))

    def content_key(self) -> str:
        """The rig by value (`planner.base.cache`): its arrays, limits and file (computed once)."""
        key = self.__dict__.get("_content_key")
        if key is None:
            import dataclasses

            from ..base.cache import fingerprint

            key = self.__dict__["_content_key"] = fingerprint(*(getattr(self, f.name) for f in dataclasses.fields(self)))
        return key

    def to_json_dict(self) -> dict[str, Any]:
        """The rig as a rig-file document (the keys of the rig file)."""
        return self.file.model_dump(mode="json")


def _readonly(a: Any) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


def rig_from_file(rf: RigFile) -> Rig:
    """The numeric model of a validated rig file (no physics here: the checks that need
    kinematics, statics and interference are `planner.rigs.validated_rig`)."""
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
    return rig


def distinct_point_indices(points: np.ndarray, tol: float = POINT_TOL_M) -> list[int]:
    """Indices of the first occurrence of each distinct point (n, 3), in order: the cables that
    introduce P1, P2, ... when several cables share an attachment."""
    pts = np.asarray(points, dtype=float)
    out: list[int] = []
    for i, a in enumerate(pts):
        if all(np.linalg.norm(a - pts[j]) > tol for j in out):
            out.append(i)
    return out


def rig_json_schema() -> dict[str, Any]:
    return RigFile.model_json_schema()
