"""Motion cueing of the sample telemetry (rides/telemetry/) with both methods.

    python benchmarks/bench_cueing.py [--threads 1]

Prints, per run and method: seconds of telemetry cued per second of compute (the method alone,
and the whole `cue_ride`: the method, the planner's checks, compile and verification at 1 kHz,
the scorecard), the scale that passed and the tries, the MPC's per-step solve time (median, p99,
max, against its step period), and the scorecards side by side (specific-force and angular
velocity RMSE and correlation per axis, false-cue seconds, delay, rider MSDV).
"""

from __future__ import annotations  # noqa: I001  (the planner before numpy: its CPU dispatch pin)

import argparse
import os
import time
from pathlib import Path

import planner  # noqa: F401  (first: its CPU dispatch pin, before numpy is imported)
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args()

    from planner.cueing import CueOptions, cue_ride, telemetry_from_csv, telemetry_from_mcap
    from planner.cueing.cue import offsets_for
    from planner.cueing.workspace_box import workspace_box
    from planner.physics.transforms import poses_deg_from_poses
    from planner.rigs.loading import load_rig

    tel = ROOT / "rides" / "telemetry"
    runs = {"car_lap": telemetry_from_csv(tel / "car_lap.csv"), "aircraft": telemetry_from_mcap(tel / "aircraft.mcap")}
    rig = load_rig("williams2007")
    neutral = poses_deg_from_poses(rig.home_pose)
    box = workspace_box(rig, np.concatenate([neutral[:3], np.deg2rad(neutral[3:])]), margin=5.0)
    print(f"cueing on {rig.name}, load average {os.getloadavg()[0]:.1f}, {args.threads} thread(s)")
    cards = {}
    for name, t in runs.items():
        for method in ("washout", "mpc"):
            opts = CueOptions(method=method)
            u = t.resampled(opts.rate_hz)
            t0 = time.perf_counter()
            _, stats = offsets_for(u, opts, rig, box)
            t_method = time.perf_counter() - t0
            t0 = time.perf_counter()
            res = cue_ride(t, name=name, options=opts, threads=args.threads)
            t_all = time.perf_counter() - t0
            cards[(name, method)] = res.scorecard
            line = (f"{name:<9} {method:<8} {t.duration:5.1f} s: method {t.duration / t_method:7.1f} s/s ({t_method:5.2f} s), "
                    f"cue_ride {t.duration / t_all:5.2f} s/s ({t_all:5.1f} s), scale {res.scale:.3f} in {len(res.tries)} tr"
                    f"{'y' if len(res.tries) == 1 else 'ies'}")
            if stats:
                line += (f"; MPC {stats['steps']} steps of {stats['step_s'] * 1e3:.0f} ms: solve median {stats['solve_s_median'] * 1e3:.1f} ms, "
                         f"p99 {stats['solve_s_p99'] * 1e3:.1f} ms, max {stats['solve_s_max'] * 1e3:.1f} ms "
                         f"({'real-time' if stats['realtime'] else 'NOT real-time'}), {stats['failures']} fallbacks")
            print(line, flush=True)
    print()
    print(f"{'run':<9} {'method':<8} " + " ".join(f"{'f' + ax + ' rmse/r':>13}" for ax in "xyz") + " "
          + " ".join(f"{'w' + ax + ' rmse/r':>13}" for ax in "xyz") + f" {'false f s':>10} {'delay x,y':>10} {'MSDV x,y,z':>15}")
    for (name, method), c in cards.items():
        sf, av = c["specific_force"], c["angular_velocity"]

        def cell(s):
            r = "—" if s["correlation"] is None else f"{s['correlation']:.2f}"
            return f"{s['rmse']:7.3f}/{r:>5}"

        fc = sum(sf[ax]["false_cues"]["seconds"] for ax in "xyz")
        print(f"{name:<9} {method:<8} " + " ".join(f"{cell(sf[ax]):>13}" for ax in "xyz") + " "
              + " ".join(f"{cell(av[ax]):>13}" for ax in "xyz")
              + f" {fc:10.2f} {sf['x']['delay_s']:4.2f},{sf['y']['delay_s']:4.2f} "
              + ",".join(f"{sf[ax]['msdv_m_s15']['rider']:.2f}" for ax in "xyz"))


if __name__ == "__main__":
    main()
