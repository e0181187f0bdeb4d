"""Workspace maps: where the platform can be held at one orientation, on a grid of positions.

A grid point is in the workspace when, at the given orientation and at rest:

* **wrench-feasible** with a tension margin: every wrench the cables must supply there, for
  every linear acceleration in the box |a_j| ≤ A and angular acceleration |α_j| ≤ A_α (gravity,
  offload and the CG offset included), is reachable with tensions in [t_min + m, t_max − m].
  The required wrench is affine in (a, α) at rest, w = w₀ + M [a; α], so each of the 126 facets
  of the tension zonotope (computed once per pose, `planner.physics.feasibility`) is checked exactly
  over the whole box: its worst corner is |c·(t₀ − t_mid)| + Σ_j |c·S⁺M_j| A_j. A = 0 is the
  static workspace.
* **in length range**: every cable inside [length_min, length_max];
* **interference-free**: cables apart by the rig's clearance (pairs that do not share an end),
  each cable clear of the cockpit box, the box clear of the floor and the ceiling
  (`planner.verification.interference.interference_distances`).

The result is a value (`WorkspaceMap`): the per-point margins, the masks, the volume and a
summary; `plot_workspace` draws it. The grid is cell-centred: n points per axis, each the
centre of a cell of volume (extent/n)³, and the volume is the feasible cells' total.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Callable

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from ..base.errors import format_pydantic_errors
from ..base.parallel import blas_single_threaded
from ..model.rig import Rig
from ..physics.feasibility import tension_margins_from_particular
from ..physics.kinematics import lengths_from_transforms, structure_matrices_from_transforms
from ..physics.statics import nullspace_bases_from_structure_matrices, pseudo_inverses, required_wrenches
from ..physics.transforms import transforms_from_poses
from ..verification.interference import floor_and_ceiling, interference_distances

#: Grid points per block (bounds the facet temporaries to ~100 MB).
BLOCK = 4096
#: Largest grid per axis (201³ = 8.1 M poses, a few minutes).
GRID_MAX = 201
REASONS = ("tension", "length", "cable_cable", "cable_body", "floor", "ceiling")


Angle = Annotated[float, Field(ge=-180.0, le=180.0)]
Points = Annotated[int, Field(ge=1, le=GRID_MAX)]
#: A grid coordinate [m]: within the ride model's position range.
Coord = Annotated[float, Field(ge=-100.0, le=100.0)]


class WorkspaceSpec(BaseModel):
    """A workspace request (the service's job body; `vss workspace` takes the same as options)."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

    orientation_deg: tuple[Angle, Angle, Angle] = Field(default=(0.0, 0.0, 0.0), description="Z-Y-X Euler angles alpha beta gamma [deg]")
    accel_m_s2: float = Field(default=0.0, ge=0, le=100, description="every point supports every |a_x|, |a_y|, |a_z| ≤ this [m/s²]")
    angular_accel_rad_s2: float = Field(default=0.0, ge=0, le=100, description="… and every |α_i| ≤ this [rad/s²]")
    margin_N: float = Field(default=0.0, ge=0, le=1e5, description="required tension margin [N]")
    grid: Points | tuple[Points, Points, Points] = Field(default=50, description="points per axis (or per x, y, z axis)")
    bounds_m: tuple[tuple[Coord, Coord], tuple[Coord, Coord], tuple[Coord, Coord]] | None = Field(
        default=None, description="[[xmin, xmax], [ymin, ymax], [zmin, zmax]] [m] (default: the anchors' bounding box)")

    @field_validator("bounds_m")
    @classmethod
    def _ordered(cls, v):
        if v is not None and any(lo >= hi for lo, hi in v):
            raise ValueError("each axis is [min, max] with min < max")
        return v

    @property
    def shape(self) -> tuple[int, int, int]:
        return (self.grid,) * 3 if isinstance(self.grid, int) else tuple(self.grid)  # type: ignore[return-value]

    def compute(self, rig: Rig, progress: Callable[[str, float], None] | None = None) -> WorkspaceMap:
        """The map (see `workspace_map`)."""
        return _workspace_map(rig, self, progress)


@dataclass(frozen=True)
class WorkspaceMap:
    """A computed workspace. Arrays are (nx, ny, nz) over the cell centres `axes`."""

    rig_name: str
    orientation_deg: tuple[float, float, float]
    accel_m_s2: float
    angular_accel_rad_s2: float
    margin_N: float
    clearance_m: float
    axes: tuple[np.ndarray, np.ndarray, np.ndarray]
    #: (3, 2) the grid's box [m]: axis i has n_i cells of (hi − lo)/n_i
    bounds_m: np.ndarray
    #: worst tension margin over the acceleration box [N] (where the pose at rest already misses
    #: `margin_N`, its margin at rest: the box can only lower it)
    tension_margin_N: np.ndarray
    #: least (length − length_min, length_max − length) over the cables [m]
    length_slack_m: np.ndarray
    #: least clearance of each kind [m] (cable_cable, cable_body, floor, ceiling)
    clearances_m: dict[str, np.ndarray]
    seconds: float
    timings_s: dict[str, float] = field(default_factory=dict)
    #: where the plot's slices cross by default: the rig's home position [m]
    home_m: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def shape(self) -> tuple[int, int, int]:
        return self.tension_margin_N.shape  # type: ignore[return-value]

    @property
    def steps_m(self) -> np.ndarray:
        """(3,) cell sizes [m]."""
        return (self.bounds_m[:, 1] - self.bounds_m[:, 0]) / np.array(self.shape)

    @property
    def cell_m3(self) -> float:
        return float(np.prod(self.steps_m))

    def failing(self) -> dict[str, np.ndarray]:
        """Boolean (nx, ny, nz) per reason a point is out (a point may fail several)."""
        out = {"tension": ~(self.tension_margin_N >= self.margin_N), "length": self.length_slack_m < 0}
        for k, v in self.clearances_m.items():
            out[k] = v < self.clearance_m
        return out

    @property
    def feasible(self) -> np.ndarray:
        return ~np.logical_or.reduce(list(self.failing().values()))

    @property
    def wrench_feasible(self) -> np.ndarray:
        f = self.failing()
        return ~(f["tension"] | f["length"])

    @property
    def volume_m3(self) -> float:
        return float(self.feasible.sum()) * self.cell_m3

    def summary(self) -> dict:
        """JSON-able figures: volume, fractions, bounds of the feasible points, time."""
        feas = self.feasible
        n = feas.size
        idx = np.argwhere(feas)
        extent = None
        if len(idx):
            lo, hi = idx.min(axis=0), idx.max(axis=0)
            extent = [[float(self.axes[i][lo[i]]), float(self.axes[i][hi[i]])] for i in range(3)]
        fails = self.failing()
        return {
            "rig": self.rig_name,
            "orientation_deg": list(self.orientation_deg),
            "accel_m_s2": self.accel_m_s2,
            "angular_accel_rad_s2": self.angular_accel_rad_s2,
            "margin_N": self.margin_N,
            "clearance_m": self.clearance_m,
            "grid": list(self.shape),
            "bounds_m": self.bounds_m.tolist(),
            "cell_m3": self.cell_m3,
            "volume_m3": self.volume_m3,
            "wrench_feasible_volume_m3": float(self.wrench_feasible.sum()) * self.cell_m3,
            "feasible_points": int(feas.sum()),
            "points": int(n),
            "feasible_fraction": float(feas.sum()) / n,
            "feasible_extent_m": extent,
            "failing_points": {k: int(v.sum()) for k, v in fails.items()},
            "best_tension_margin_N": _finite_or_none(np.max(self.tension_margin_N)),
            "seconds": self.seconds,
            "timings_s": dict(self.timings_s),
        }

    def save_npz(self, path: str | Path) -> Path:
        """The arrays and the summary as a numpy .npz (deterministic content)."""
        import json

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        s = self.summary()
        s.pop("seconds"), s.pop("timings_s")
        np.savez_compressed(path, x=self.axes[0], y=self.axes[1], z=self.axes[2], feasible=self.feasible,
                            tension_margin_N=self.tension_margin_N, length_slack_m=self.length_slack_m,
                            **{f"clearance_{k}_m": v for k, v in self.clearances_m.items()}, summary=json.dumps(s, sort_keys=True))
        return path


def _finite_or_none(v) -> float | None:
    return float(v) if np.isfinite(v) else None


def default_bounds(rig: Rig) -> np.ndarray:
    """(3, 2): the anchors' bounding box (floor to ceiling in z) [m]."""
    lo, hi = rig.anchors.min(axis=0), rig.anchors.max(axis=0)
    lo[2], hi[2] = floor_and_ceiling(rig.file.safety, rig.anchors)
    return np.stack([lo, hi], axis=1)


def grid_axes(bounds: np.ndarray, shape: tuple[int, int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cell centres along x, y, z: shape[i] per axis over bounds[i] = [lo, hi]."""
    return tuple(lo + (np.arange(k) + 0.5) * (hi - lo) / k for (lo, hi), k in zip(bounds, shape))  # type: ignore[return-value]


def acceleration_jacobians(rig: Rig, T: np.ndarray) -> np.ndarray:
    """(..., 6, 6): ∂w/∂[a; α] of the required wrench at rest (linear in both there)."""
    e = np.eye(3)
    cols = [required_wrenches(rig, T, acc=e[j], gravity=False) for j in range(3)]
    cols += [required_wrenches(rig, T, alpha=e[j], gravity=False) for j in range(3)]
    return np.stack(cols, axis=-1)


def workspace_map(
    rig: Rig,
    *,
    orientation_deg=(0.0, 0.0, 0.0),
    accel_m_s2: float = 0.0,
    angular_accel_rad_s2: float = 0.0,
    margin_N: float = 0.0,
    grid: int | tuple[int, int, int] = 50,
    bounds=None,
    progress: Callable[[str, float], None] | None = None,
) -> WorkspaceMap:
    """The workspace of `rig` at one orientation (Z-Y-X Euler angles [deg]) on a grid.

    accel_m_s2, angular_accel_rad_s2: half-widths of the acceleration box every point must
    support at rest [m/s², rad/s²]; margin_N: required tension margin [N]; grid: points per
    axis, or a 3-tuple; bounds (3, 2) [m] (default `default_bounds`). Validated as a
    `WorkspaceSpec` (an `InputError` names the field). `progress(stage, fraction)` is called
    per block.
    """
    try:
        spec = WorkspaceSpec(orientation_deg=tuple(np.asarray(orientation_deg, dtype=float).tolist()), accel_m_s2=accel_m_s2,
                             angular_accel_rad_s2=angular_accel_rad_s2, margin_N=margin_N,
                             grid=grid if isinstance(grid, int) else tuple(int(g) for g in grid),
                             bounds_m=None if bounds is None else np.asarray(bounds, dtype=float).reshape(3, 2).tolist())
    except ValidationError as exc:
        raise format_pydantic_errors(exc) from None
    return _workspace_map(rig, spec, progress)


@blas_single_threaded()
def _workspace_map(rig: Rig, spec: WorkspaceSpec, progress) -> WorkspaceMap:
    ori = np.asarray(spec.orientation_deg, dtype=float)
    accel_m_s2, angular_accel_rad_s2, margin_N = spec.accel_m_s2, spec.angular_accel_rad_s2, spec.margin_N
    n = spec.shape
    b = default_bounds(rig) if spec.bounds_m is None else np.asarray(spec.bounds_m, dtype=float)
    axes = grid_axes(b, n)
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    lim, sf = rig.limits, rig.file.safety
    half = np.array([accel_m_s2] * 3 + [angular_accel_rad_s2] * 3)
    spread_on = bool(np.any(half > 0))
    K = pts.shape[0]
    margin = np.empty(K)
    slack = np.empty(K)
    gaps = {k: np.empty(K) for k in REASONS[2:]}  # the clearances
    timings = dict.fromkeys(("poses", "facets", "interference"), 0.0)
    # the wrench needed at rest, and its change with the acceleration, depend on the pose only
    # through its orientation, which the whole grid shares
    T0 = transforms_from_poses(np.concatenate([np.zeros(3), np.radians(ori)]))[None]
    W = required_wrenches(rig, T0)[0][:, None]  # (6, 1)
    if spread_on:
        W = np.concatenate([W, acceleration_jacobians(rig, T0)[0] * half], axis=1)  # (6, 7): and the box's half-axes
    t_start = time.perf_counter()
    for a in range(0, K, BLOCK):
        sl = slice(a, min(K, a + BLOCK))
        t0 = time.perf_counter()
        poses = np.concatenate([pts[sl], np.broadcast_to(np.radians(ori), (sl.stop - a, 3))], axis=1)
        T = transforms_from_poses(poses)
        S = structure_matrices_from_transforms(rig, T)
        L = lengths_from_transforms(rig, T)
        slack[sl] = np.minimum(L - lim.length_min_m, lim.length_max_m - L).min(axis=-1)
        t1 = time.perf_counter()
        with np.errstate(all="ignore"):
            N = nullspace_bases_from_structure_matrices(S)
            Y = pseudo_inverses(S) @ W  # S⁺ W: (b, n, 1 or 7)
            t_p = Y[..., 0]
            m = tension_margins_from_particular(N, t_p, lim.tension_min_N, lim.tension_max_N)
            live = np.flatnonzero(m >= margin_N)  # the box can only lower the margin: skip the rest
            if spread_on and live.size:
                spread = np.swapaxes(Y[live, :, 1:], -1, -2)  # (k, 6, n)
                m[live] = tension_margins_from_particular(N[live], t_p[live], lim.tension_min_N, lim.tension_max_N, spread)
        margin[sl] = np.where(np.isfinite(m), m, -np.inf)
        t2 = time.perf_counter()
        R = T[:, :3, :3]
        gap = interference_distances(sf, rig.anchors, rig.attachments, R, T[:, :3, 3], body_threshold=sf.clearance_m)
        gaps["cable_cable"][sl] = gap["cable_cable"].min(axis=-1) if gap["pairs"] else np.inf
        gaps["cable_body"][sl] = gap["cable_body"].min(axis=-1)
        gaps["floor"][sl] = gap["floor"]
        gaps["ceiling"][sl] = gap["ceiling"]
        t3 = time.perf_counter()
        timings["poses"] += t1 - t0
        timings["facets"] += t2 - t1
        timings["interference"] += t3 - t2
        if progress is not None:
            progress("workspace", sl.stop / K)
    seconds = time.perf_counter() - t_start
    return WorkspaceMap(
        rig_name=rig.name, orientation_deg=tuple(float(v) for v in ori), accel_m_s2=float(accel_m_s2),
        angular_accel_rad_s2=float(angular_accel_rad_s2), margin_N=float(margin_N), clearance_m=float(sf.clearance_m),
        axes=axes, bounds_m=b.copy(), tension_margin_N=margin.reshape(n), length_slack_m=slack.reshape(n),
        clearances_m={k: v.reshape(n) for k, v in gaps.items()}, seconds=seconds,
        timings_s={k: round(v, 4) for k, v in timings.items()}, home_m=tuple(float(v) for v in rig.home_pose[:3]),
    )


def plot_workspace(ws: WorkspaceMap, path: str | Path, *, through=None, title: str = "") -> Path:
    """Write `workspace_png` to a file."""
    from ..export.track_file import write_atomic

    return write_atomic(path, workspace_png(ws, through=through, title=title))


def workspace_png(ws: WorkspaceMap, *, through=None, title: str = "") -> bytes:
    """PNG: slices of the tension margin through `through` (default the rig's home position)
    in the x–y, x–z and y–z planes, the workspace boundary outlined and
    interference hatched, plus a top view of the feasible height per (x, y) column."""
    import matplotlib

    matplotlib.use("Agg")
    import io

    import matplotlib.pyplot as plt

    centre = np.asarray(ws.home_m if through is None else through, dtype=float)
    idx = [int(np.argmin(np.abs(a - c))) for a, c in zip(ws.axes, centre)]
    fails = ws.failing()
    interf = fails["cable_cable"] | fails["cable_body"] | fails["floor"] | fails["ceiling"] | fails["length"]
    feas = ws.feasible
    from matplotlib.colors import TwoSlopeNorm

    floor_N = -200.0
    m = np.clip(ws.tension_margin_N, floor_N, None)
    norm = TwoSlopeNorm(vmin=floor_N, vcenter=ws.margin_N, vmax=max(ws.margin_N + 1.0, float(np.nanmax(m))))
    fig, axs = plt.subplots(2, 2, figsize=(11, 10), dpi=100, layout="constrained")
    names = "xyz"
    planes = [((0, 1), 2), ((0, 2), 1), ((1, 2), 0)]
    im = None
    for ax, ((i, j), k) in zip(axs.flat, planes):
        sel = [slice(None)] * 3
        sel[k] = idx[k]
        sel = tuple(sel)
        ext = [*ws.bounds_m[i], *ws.bounds_m[j]]
        im = ax.imshow(m[sel].T, origin="lower", extent=ext, aspect="equal", cmap="RdYlGn", norm=norm, interpolation="nearest")
        if min(ws.shape[i], ws.shape[j]) >= 2:  # contours need a 2×2 slice at least
            if interf[sel].any():
                ax.contourf(ws.axes[i], ws.axes[j], interf[sel].T.astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
            if feas[sel].any() and not feas[sel].all():
                ax.contour(ws.axes[i], ws.axes[j], feas[sel].T.astype(float), levels=[0.5], colors="k", linewidths=1.2)
        ax.set_xlabel(f"{names[i]} [m]")
        ax.set_ylabel(f"{names[j]} [m]")
        ax.set_title(f"{names[k]} = {ws.axes[k][idx[k]]:.2f} m")
    ax = axs[1, 1]
    height = feas.sum(axis=2) * ws.steps_m[2]
    im2 = ax.imshow(height.T, origin="lower", extent=[*ws.bounds_m[0], *ws.bounds_m[1]],
                    aspect="equal", cmap="viridis", interpolation="nearest")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("feasible height per (x, y) column [m]")
    fig.colorbar(im2, ax=ax, shrink=0.8, label="height [m]")
    fig.colorbar(im, ax=axs[0, 1], shrink=0.8, label=f"worst tension margin [N] (clipped at {floor_N:g})")
    s = ws.summary()
    a, b, g = ws.orientation_deg
    fig.suptitle((title + "\n" if title else "") +
                 f"{ws.rig_name}: workspace {s['volume_m3']:.3f} m³ at α β γ = {a:g}° {b:g}° {g:g}°, |a| ≤ {ws.accel_m_s2:g} m/s², "
                 f"|α| ≤ {ws.angular_accel_rad_s2:g} rad/s²,\nmargin ≥ {ws.margin_N:g} N, grid {'×'.join(map(str, ws.shape))}; "
                 f"outline: the workspace, hatched: interference or cable length out of range")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})  # no version or time inside: same map, same bytes
    plt.close(fig)
    return buf.getvalue()
