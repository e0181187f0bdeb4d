"""The verifier's own exact wrench feasibility against the planner's and against linprog."""

import numpy as np
from scipy.optimize import linprog

from planner.physics.feasibility import tension_margins_from_wrenches
from planner.physics.kinematics import structure_matrices_from_transforms
from planner.physics.statics import required_wrenches, tensions_particular
from planner.physics.transforms import transforms_from_poses
from planner.verification import zonotope as vz


def _poses(rng, n):
    return transforms_from_poses(np.column_stack([rng.uniform(-0.6, 0.6, n), rng.uniform(-0.6, 0.6, n), rng.uniform(0.8, 2.4, n),
                                                  np.deg2rad(rng.uniform(-25, 25, (n, 3)))]))


def test_margins_match_the_planners_facets(rig, rng):
    T = _poses(rng, 300)
    S = structure_matrices_from_transforms(rig, T)
    w = required_wrenches(rig, T, acc=rng.normal(0, 4.0, (300, 3)), alpha=rng.normal(0, 3.0, (300, 3)))
    lo, hi = rig.limits.tension_min_N, rig.limits.tension_max_N
    mine = vz.margins(S, tensions_particular(S, w), lo, hi)
    np.testing.assert_allclose(mine, tension_margins_from_wrenches(S, w, lo, hi), atol=1e-7)
    assert (mine < 0).any() and (mine > 0).any()
    # several particular tensions per pose share its facets; any particular solution gives the same margin
    t_p = tensions_particular(S, w)
    N = np.linalg.svd(S)[2][:, 6:, :]  # null-space rows
    other = t_p + np.einsum("kjn,kj->kn", N, rng.normal(0, 50.0, (300, 3)))
    both = vz.margins(S, np.stack([t_p, other], axis=1), lo, hi)
    np.testing.assert_allclose(both[:, 0], both[:, 1], atol=1e-7)


def test_margins_decide_like_linprog(rig, rng):
    """The sign of the margin is the verdict of an LP: some t in [t_min, t_max] with S t = w."""
    T = _poses(rng, 80)
    S = structure_matrices_from_transforms(rig, T)
    w = required_wrenches(rig, T, acc=rng.normal(0, 6.0, (80, 3)))
    lo, hi = rig.limits.tension_min_N, rig.limits.tension_max_N
    m = vz.margins(S, tensions_particular(S, w), lo, hi)
    for k in np.flatnonzero(np.abs(m) > 1e-3):
        res = linprog(np.zeros(9), A_eq=S[k], b_eq=w[k], bounds=[(lo, hi)] * 9, method="highs")
        assert (res.status == 0) == (m[k] > 0), (k, m[k], res.status)
