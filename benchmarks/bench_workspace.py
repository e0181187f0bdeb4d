"""Workspace map of the paper rig on a 50×50×50 grid (the issue's figure), static and with an
acceleration box, and the per-point cost against a per-point scipy linprog loop.

    python benchmarks/bench_workspace.py [--grid 50] [--loop 200]

Prints seconds per map (best of two), the per-stage split, the volumes, and how many times
faster the batched exact facet test is than one linprog per point (extrapolated from --loop).
"""

from __future__ import annotations  # noqa: I001  (the planner before numpy: its CPU dispatch pin)

import argparse
import time

import planner  # noqa: F401  (first: its CPU dispatch pin, before numpy is imported)
import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--grid", type=int, default=50)
    ap.add_argument("--loop", type=int, default=200, help="points of the linprog reference loop")
    args = ap.parse_args()

    from scipy.optimize import linprog

    from planner.physics.kinematics import structure_matrices_from_transforms
    from planner.physics.statics import required_wrenches
    from planner.physics.transforms import transforms_from_poses
    from planner.rigs.loading import load_rig
    from planner.tools.workspace import workspace_map

    rig = load_rig("williams2007")
    n = args.grid
    print(f"workspace of {rig.name} on a {n}×{n}×{n} grid ({n**3} points), 2 cores")
    rows = {}
    for label, kw in (("static", {}), ("|a| ≤ 1 m/s², |α| ≤ 1 rad/s²", {"accel_m_s2": 1.0, "angular_accel_rad_s2": 1.0}),
                      ("tilted 15° 10° 5°", {"orientation_deg": (15, 10, 5)})):
        best = None
        for _ in range(2):
            ws = workspace_map(rig, grid=n, **kw)
            best = ws if best is None or ws.seconds < best.seconds else best
        rows[label] = best
        s = best.summary()
        print(f"  {label:<30} {best.seconds:6.2f} s   volume {s['volume_m3']:.3f} m³ "
              f"(wrench-feasible {s['wrench_feasible_volume_m3']:.3f})   split {s['timings_s']}")
    # reference: one LP per point (feasibility only, static), extrapolated
    rng = np.random.default_rng(0)
    pts = rng.uniform([-1, -1, 0.5], [1, 1, 2.5], size=(args.loop, 3))
    T = transforms_from_poses(np.concatenate([pts, np.zeros((args.loop, 3))], axis=1))
    S = structure_matrices_from_transforms(rig, T)
    w = required_wrenches(rig, T)
    lim = rig.limits
    t0 = time.perf_counter()
    for k in range(args.loop):
        linprog(np.zeros(9), A_eq=S[k], b_eq=w[k], bounds=[(lim.tension_min_N, lim.tension_max_N)] * 9, method="highs")
    per = (time.perf_counter() - t0) / args.loop
    static = rows["static"]
    print(f"  linprog loop: {per * 1e3:.2f} ms/point → {per * n**3:.0f} s for the grid; "
          f"the map's facet stage is {per * n**3 / static.timings_s['facets']:.0f}× faster")


if __name__ == "__main__":
    main()
