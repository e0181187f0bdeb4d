"""The box of pose offsets about a neutral pose inside which a cue is planned.

Per pose coordinate k ([x, y, z] [m], [alpha, beta, gamma] [rad]) the largest symmetric extent
e_k such that the neutral pose moved by ±e_k along k alone is held at rest within the length
range and with the tension margin (bisection); then one factor λ ≤ 1 for the translations and
one for the rotations (bisection) such that every corner of the translation box (at the neutral
orientation) and of the rotation box (at the neutral position) is too. The cue is scaled into
`fraction` of that box; what the box cannot promise (combined translation and rotation,
dynamics, jerk, the rider) the pipeline checks, and `planner.cueing.cue` scales down until it
passes.
"""

from __future__ import annotations

import itertools

import numpy as np

from ..model.rig import Rig
from ..physics.feasibility import static_tension_margins
from ..physics.kinematics import lengths_from_transforms
from ..physics.transforms import transforms_from_poses

#: Largest extents searched: [m] for positions, [rad] for angles.
SEARCH_MAX = np.array([1.5, 1.5, 1.5, np.deg2rad(45), np.deg2rad(45), np.deg2rad(45)])
BISECTIONS = 24


def _feasible(rig: Rig, poses: np.ndarray, margin: float) -> np.ndarray:
    """(M,) True where the poses (M, 6) [m, rad] are held at rest within the length range and margin."""
    lim = rig.limits
    T = transforms_from_poses(poses)
    L = lengths_from_transforms(rig, T)
    in_range = np.all((L >= lim.length_min_m) & (L <= lim.length_max_m), axis=-1)
    m = static_tension_margins(rig, T, lim.tension_min_N, lim.tension_max_N, floor=margin)
    return in_range & (m >= margin)


def workspace_box(rig: Rig, neutral: np.ndarray, *, margin: float) -> np.ndarray:
    """(6,) half extents [m, m, m, rad, rad, rad] of the feasible box about `neutral` (6,) [m, rad]."""
    neutral = np.asarray(neutral, dtype=float)
    lo, hi = np.zeros(6), SEARCH_MAX.copy()
    eye = np.eye(6)
    for _ in range(BISECTIONS):  # all 12 directions at once
        mid = 0.5 * (lo + hi)
        poses = np.concatenate([neutral + eye * mid[:, None], neutral - eye * mid[:, None]])
        ok = _feasible(rig, poses, margin)
        ok = ok[:6] & ok[6:]
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    e = lo.copy()
    for group in (slice(0, 3), slice(3, 6)):  # the translations' corners, then the rotations'
        signs = np.zeros((8, 6))
        signs[:, group] = np.array(list(itertools.product((-1.0, 1.0), repeat=3)))
        if _feasible(rig, neutral + signs * e, margin).all():
            continue
        a, b = 0.0, 1.0
        for _ in range(BISECTIONS):
            mid = 0.5 * (a + b)
            scaled = e.copy()
            scaled[group] *= mid
            a, b = (mid, b) if _feasible(rig, neutral + signs * scaled, margin).all() else (a, mid)
        e[group] *= a
    return e
