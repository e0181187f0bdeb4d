"""Snapshot analysis of one pose: the computations behind `vss ik|fk|tensions|feasibility` and the
service's analysis endpoints. Pure functions returning JSON-able dicts."""

from __future__ import annotations

from typing import Literal

import numpy as np

from ..base.errors import InputError
from ..model.rig import Rig
from ..physics.distribution import tensions_bounded
from ..physics.feasibility import static_tension_margins
from ..physics.kinematics import lengths_from_transforms, platform_points_from_transforms, pose_from_lengths, structure_matrices_from_transforms
from ..physics.statics import static_wrenches, tensions_lower_specified, tensions_nnls, tensions_particular
from ..physics.transforms import poses_deg_from_poses, poses_from_poses_deg, transforms_from_poses

TensionMethod = Literal["particular", "nnls", "lower", "qp"]
TENSION_METHODS: tuple[str, ...] = ("particular", "nnls", "lower", "qp")
#: Equilibrium tolerance of a snapshot distribution, relative to the wrench norm.
#: Tensions this far beyond a bound still count as within it [N] (rounding of the solvers).
BOUND_SLACK_N = 1e-9
EQUILIBRIUM_REL_TOL = 1e-6


#: Largest |coordinate| a pose may have [m, deg]: far beyond any rig, short of float overflow.
POSE_BOUND = (1000.0, 720.0)


def _transform(pose_deg) -> np.ndarray:
    q = np.asarray(pose_deg, dtype=float)
    if q.shape != (6,) or not np.all(np.isfinite(q)):
        raise InputError("a pose is six finite numbers x y z [m] alpha beta gamma [deg]", location="pose")
    if np.any(np.abs(q[:3]) > POSE_BOUND[0]) or np.any(np.abs(q[3:]) > POSE_BOUND[1]):
        raise InputError(f"pose coordinates must be within ±{POSE_BOUND[0]:g} m and ±{POSE_BOUND[1]:g}°", location="pose")
    return transforms_from_poses(poses_from_poses_deg(q))


def _singular(fn):
    """A pose where the structure matrix is singular is bad input, not a crash."""
    import functools

    @functools.wraps(fn)
    def wrapper(*a, **k):
        try:
            return fn(*a, **k)
        except np.linalg.LinAlgError:
            raise InputError("the structure matrix is singular at this pose (no wrench can be resolved)", location="pose") from None

    return wrapper


def _points(rig: Rig, T: np.ndarray) -> dict[str, list[float]]:
    """Distinct attachment points P1, P2, ... in order of first use by a cable."""
    from ..model.rig import distinct_point_indices

    pts = platform_points_from_transforms(rig, T)
    return {f"P{k + 1}": pts[i].tolist() for k, i in enumerate(distinct_point_indices(rig.attachments))}


def ik(rig: Rig, pose_deg) -> dict:
    T = _transform(pose_deg)
    return {"lengths_m": lengths_from_transforms(rig, T).tolist(), "platform_points_m": _points(rig, T)}


@_singular
def fk(rig: Rig, lengths, tol_m: float | None = None) -> dict:
    L = np.asarray(lengths, dtype=float)
    if L.shape != (rig.n_cables,) or not np.all(np.isfinite(L)) or np.any(np.abs(L) > POSE_BOUND[0]):
        raise InputError(f"give {rig.n_cables} finite cable lengths [m]", location="lengths")
    q, T, res = pose_from_lengths(rig, L) if tol_m is None else pose_from_lengths(rig, L, tol_m=tol_m)
    qd = poses_deg_from_poses(q)
    keys = ("x", "y", "z", "alpha_deg", "beta_deg", "gamma_deg")
    return {"pose": dict(zip(keys, qd.tolist())), "T": T.tolist(), "residual_m": res}


@_singular
def tensions(rig: Rig, pose_deg, method: str = "qp", lower=None, reference_N: float | None = None) -> dict:
    """Static tensions with zero external wrench (the paper's case)."""
    if method not in TENSION_METHODS:
        raise InputError(f"unknown method {method!r}; choose one of {', '.join(TENSION_METHODS)}", location="method")
    T = _transform(pose_deg)
    S = structure_matrices_from_transforms(rig, T)
    w = static_wrenches(rig, T)
    lim = rig.limits
    extra: dict = {}
    if method == "particular":
        t = tensions_particular(S, w)
    elif method == "nnls":
        t, res = tensions_nnls(S, w)
        extra["residual_N"] = float(res)
    elif method == "lower":
        n_spec = rig.n_cables - 6
        vals = [lim.tension_min_N] * n_spec if lower is None else list(lower)
        if len(vals) != n_spec:
            raise InputError(f"give {n_spec} lower tensions", location="lower")
        t = tensions_lower_specified(S, w, vals, tuple(range(6, rig.n_cables)))
        extra["specified_N"] = vals
    else:
        t, _ = tensions_bounded(S, w, lim.tension_min_N, lim.tension_max_N, reference_N)
    t = np.asarray(t)
    eq = float(np.linalg.norm(S @ t - w) / max(np.linalg.norm(w), 1.0))
    in_bounds = bool(np.all(t >= lim.tension_min_N - BOUND_SLACK_N) and np.all(t <= lim.tension_max_N + BOUND_SLACK_N))
    return {
        "tensions_N": t.tolist(),
        "feasible": bool(in_bounds and eq <= EQUILIBRIUM_REL_TOL),
        "method": method,
        "equilibrium_rel_error": eq,
        "limits_N": [lim.tension_min_N, lim.tension_max_N],
        **extra,
    }


@_singular
def feasibility(rig: Rig, pose_deg, margin_N: float = 0.0) -> dict:
    """Exact static wrench feasibility of a pose with the tension margin."""
    T = _transform(pose_deg)
    lim = rig.limits
    m = float(static_tension_margins(rig, T, lim.tension_min_N, lim.tension_max_N))
    w = static_wrenches(rig, T)
    L = lengths_from_transforms(rig, T)
    in_range = bool(np.all((L >= lim.length_min_m) & (L <= lim.length_max_m)))
    return {
        "feasible": bool(m >= margin_N and in_range),
        "tension_margin_N": m,
        "required_margin_N": margin_N,
        "lengths_in_range": in_range,
        "wrench": w.tolist(),
    }
