"""Throughput of the batched rig computations vs a straightforward per-pose scipy loop.

    python benchmarks/bench_statics.py [--n N]

Prints poses/s for IK, FK, the structure matrix, the bounded tension distribution and the exact
feasibility test, and the ratio against per-pose loops (scipy Rotation + numpy for IK/S,
scipy least_squares for FK, scipy SLSQP for the bounded QP, scipy linprog for feasibility).
"""

from __future__ import annotations  # noqa: I001  (the planner before numpy: its CPU dispatch pin)

import argparse
import time

import planner  # noqa: F401  (first: its CPU dispatch pin, before numpy is imported)
import numpy as np


def best_of(fn, repeat=3):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=200_000, help="poses per batched run")
    ap.add_argument("--loop", type=int, default=200, help="poses per per-pose loop")
    args = ap.parse_args()

    from scipy.optimize import least_squares, linprog, minimize
    from scipy.spatial.transform import Rotation

    from planner.physics.distribution import tensions_bounded
    from planner.physics.feasibility import tension_margins_from_wrenches
    from planner.physics.kinematics import lengths_from_poses, lengths_from_transforms, structure_matrices_from_transforms, transforms_from_lengths
    from planner.physics.statics import static_wrenches
    from planner.physics.transforms import transforms_from_poses
    from planner.rigs.loading import load_rig

    rig = load_rig("williams2007")
    rng = np.random.default_rng(1)
    lo = np.array([-0.5, -0.5, 0.8, -0.5, -0.26, -0.26])
    hi = -lo
    hi[2] = 2.3
    q = rng.uniform(lo, hi, size=(args.n, 6))
    T = transforms_from_poses(q)
    L = lengths_from_transforms(rig, T)
    S = structure_matrices_from_transforms(rig, T)
    w = static_wrenches(rig, T)
    tmin, tmax = rig.limits.tension_min_N, rig.limits.tension_max_N
    n, m = args.n, args.loop
    B, A = rig.anchors, rig.attachments

    def ik_loop():
        for k in range(m):
            R = Rotation.from_euler("ZYX", q[k, 3:]).as_matrix()
            np.linalg.norm(B - (A @ R.T + q[k, :3]), axis=1)

    def s_loop():
        for k in range(m):
            R = Rotation.from_euler("ZYX", q[k, 3:]).as_matrix()
            r = A @ R.T
            d = B - (r + q[k, :3])
            u = d / np.linalg.norm(d, axis=1)[:, None]
            np.vstack([u.T, np.cross(r, u).T])

    def fk_loop():
        for k in range(m):
            def res(x):
                R = Rotation.from_euler("ZYX", x[3:]).as_matrix()
                return np.linalg.norm(B - (A @ R.T + x[:3]), axis=1) - L[k]
            least_squares(res, rig.home_pose, xtol=1e-14, ftol=1e-14)

    ref = 0.5 * (tmin + tmax)

    def qp_loop():
        for k in range(m):
            minimize(lambda t: 0.5e-6 * np.sum((t - ref) ** 2), np.full(9, ref), jac=lambda t: 1e-6 * (t - ref),
                     constraints=[{"type": "eq", "fun": lambda t, k=k: S[k] @ t - w[k], "jac": lambda t, k=k: S[k]}],
                     bounds=[(tmin, tmax)] * 9, method="SLSQP")

    def feas_loop():
        for k in range(m):
            linprog(np.zeros(9), A_eq=S[k], b_eq=w[k], bounds=[(tmin, tmax)] * 9, method="highs")

    nf = min(n, 50_000)
    rows = [
        ("IK (pose vectors → lengths)", lambda: lengths_from_poses(rig, q), n, ik_loop),
        ("IK (transforms → lengths)", lambda: lengths_from_transforms(rig, T), n, ik_loop),
        ("FK (closed form + check)", lambda: transforms_from_lengths(rig, L[:nf]), nf, fk_loop),
        ("structure matrix S", lambda: structure_matrices_from_transforms(rig, T), n, s_loop),
        ("bounded distribution (QP)", lambda: tensions_bounded(S[:nf], w[:nf], tmin, tmax, ref), nf, qp_loop),
        ("bounded distribution, t_ref=t_min", lambda: tensions_bounded(S[:nf], w[:nf], tmin, tmax, tmin), nf, qp_loop),
        ("feasibility (zonotope margin)", lambda: tension_margins_from_wrenches(S[:nf], w[:nf], tmin, tmax), nf, feas_loop),
    ]
    print(f"{'computation':38s} {'batched poses/s':>16s} {'loop poses/s':>13s} {'ratio':>8s}")
    for name, fn, count, loop in rows:
        tb = best_of(fn)
        tl = best_of(loop, repeat=1)
        rb, rl = count / tb, m / tl
        print(f"{name:38s} {rb:16,.0f} {rl:13,.0f} {rb / rl:7.0f}x")


if __name__ == "__main__":
    main()
