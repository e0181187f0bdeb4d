"""End-to-end compile of a generated 180 s ride with 60 keyframes at 1 kHz.

    python benchmarks/bench_compile.py [--rate 1000] [--out /tmp/bench_180s.mcap] [--threads N] [--serial]
                                       [--parallel processes|threads]

Prints per-stage and end-to-end times, peak memory (max RSS) and the MCAP size, and for the
planned runs the jerk-limited durations relative to TOPP-RA's optimum. The ride alternates
authored runs (keyframe times given) and planned runs (TOPP-RA, then jerk-limited) closed by a
timed stop, so both timing paths are exercised; seeded, so every run plans the same ride.
Target: the jerk-limited compile of this ride in at most 5 s (issue 4). `--serial` also
compiles it in one thread and prints the speed-up and whether the two tracks are identical.
"""

from __future__ import annotations

import argparse
import resource
import time


def make_ride(rate_hz: float = 1000.0, seed: int = 7, duration_s: float = 180.0) -> dict:
    """The benchmark ride: rounds of 9 s (default 20: 180 s), alternately authored and planned."""
    import numpy as np

    rng = np.random.default_rng(seed)

    def pose():
        # moderate poses: planned moves between them stay inside the default rider G envelope
        return [float(rng.uniform(-0.2, 0.2)), float(rng.uniform(-0.2, 0.2)), float(rng.uniform(1.3, 1.8)),
                float(rng.uniform(-6, 6)), float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5))]

    kfs: list[dict] = [{"pose": [0.0, 0.0, 1.5, 0.0, 0.0, 0.0]}]
    period = 9.0
    rounds = max(2, int(round(duration_s / period)))
    for r in range(rounds):
        start = r * period
        n = 3 if r < rounds - 1 else 2
        authored = r % 2 == 0
        for j in range(1, n + 1):
            kf = {"pose": pose()}
            if authored:
                kf["t"] = round(start + j * (period - 1.5) / n, 6)
            if j == n:
                if authored:
                    kf["hold"] = 1.5
                else:
                    kf["t"] = start + period  # arrival time: wait here until then
                    kf["stop"] = True
            kfs.append(kf)
    return {"format": "vss-ride/1", "name": f"bench_{rounds * period:g}s", "rig": "williams2007", "output_rate_hz": rate_hz,
            "limits": {"cable_accel_max_m_s2": 4.0}, "keyframes": kfs}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--out", default="/tmp/bench_180s.mcap")
    ap.add_argument("--threads", type=int, default=None, help="compile threads (default: the planner's, 2)")
    ap.add_argument("--serial", action="store_true", help="also compile in one thread and compare")
    ap.add_argument("--parallel", choices=("processes", "threads"), default="processes",
                    help="the compile's workers, as `vss compile --parallel` (default processes, as the CLI)")
    args = ap.parse_args()

    t_import = time.perf_counter()
    from planner.trajectory.toppra_import import import_toppra

    import_toppra()  # (counted as import time, not compile time; without matplotlib, as the planner does)
    from planner.export import write_bundle
    from planner.model.ride import ride_from_document
    from planner.pipeline.compile import compile_ride

    t0 = time.perf_counter()
    ride = ride_from_document(make_ride(args.rate))
    t1 = time.perf_counter()
    compiled = compile_ride(ride, threads=args.threads, processes=args.parallel == "processes")
    t2 = time.perf_counter()
    path = write_bundle(compiled.bundle, args.out)
    t3 = time.perf_counter()
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    kf = len(ride.keyframes)
    segs = compiled.segments
    print(f"ride: {kf} keyframes, {len(segs)} segments ({sum(s.kind == 'move' and not s.authored for s in segs)} jerk-limited, "
          f"{sum(s.kind == 'move' and s.authored for s in segs)} authored, {sum(s.kind == 'hold' for s in segs)} holds), "
          f"{compiled.duration:.3f} s, {compiled.track.n_samples} samples at {args.rate:g} Hz")
    from planner.base.parallel import resolve

    print(f"{'stage':28s} {'seconds':>9s}   ({resolve(args.threads)} {args.parallel})")
    print(f"{'imports':28s} {t0 - t_import:9.3f}")
    print(f"{'parse':28s} {t1 - t0:9.3f}")
    for k, v in compiled.timings_s.items():
        if k != "compile_total":
            print(f"{k:28s} {v:9.3f}")
    print(f"{'compile (total)':28s} {t2 - t1:9.3f}")
    print(f"{'export MCAP':28s} {t3 - t2:9.3f}")
    print(f"{'end to end (parse→file)':28s} {t3 - t0:9.3f}")
    print(f"peak memory (max RSS): {rss_mb:.0f} MB; file: {path.stat().st_size / 1e6:.1f} MB ({path})")
    print(f"verification ok: {compiled.verification['ok']}")
    planned = [s for s in segs if s.kind == "move" and not s.authored]
    if planned:
        import numpy as np

        ratio = np.array([s.duration / s.optimal_duration for s in planned])
        lps = sum(s.stats["lp_solves"] for s in planned)
        print(f"jerk-limited / TOPP-RA duration: min {ratio.min():.3f}, median {np.median(ratio):.3f}, max {ratio.max():.3f} "
              f"over {ratio.size} runs ({lps} LPs)")
    jerk = next(c for c in compiled.verification["checks"] if c["name"] == "cable_jerk")
    print(f"max cable jerk {jerk['worst']:.2f} m/s³ (limit {jerk['limit']:g}); safe stops: {compiled.verification['safe_stop']}")
    total = t2 - t1
    if args.serial:
        import numpy as np

        s0 = time.perf_counter()
        serial = compile_ride(ride, threads=1)
        s1 = time.perf_counter()
        same = all(np.array_equal(getattr(serial.track, f), getattr(compiled.track, f))
                   for f in ("p", "q", "v", "omega", "a", "alpha", "lengths", "speeds", "accels", "tensions"))
        print(f"one thread: compile {s1 - s0:.3f} s ({', '.join(f'{k} {v:.2f}' for k, v in serial.timings_s.items() if k != 'compile_total')}); "
              f"speed-up {(s1 - s0) / total:.2f}×; identical track: {same}")
    print(f"compile {total:.2f} s vs target 5 s: {'met' if total <= 5.0 else 'MISSED'} ({total / 5.0:.2f}× the target)")


if __name__ == "__main__":
    main()
