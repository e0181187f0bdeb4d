"""Hypothesis strategies and seeded samplers over the paper rig's workspace."""

import numpy as np
from hypothesis import strategies as st

from planner.physics.transforms import poses_from_poses_deg

#: A box inside the paper rig's wrench-feasible workspace (metres, degrees).
WORKSPACE = {
    "x": (-0.5, 0.5),
    "y": (-0.5, 0.5),
    "z": (0.8, 2.3),
    "alpha": (-30.0, 30.0),
    "beta": (-15.0, 15.0),
    "gamma": (-15.0, 15.0),
}


def _f(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


poses_deg = st.tuples(*[_f(*WORKSPACE[k]) for k in ("x", "y", "z", "alpha", "beta", "gamma")]).map(np.array)
poses = poses_deg.map(poses_from_poses_deg)


def sample_poses(rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, 6) uniform poses [m, rad] in WORKSPACE."""
    lo = np.array([v[0] for v in WORKSPACE.values()])
    hi = np.array([v[1] for v in WORKSPACE.values()])
    return poses_from_poses_deg(rng.uniform(lo, hi, size=(n, 6)))
