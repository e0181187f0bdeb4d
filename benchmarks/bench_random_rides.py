"""Rides nobody tuned: compile seeded random rides of every kind (tests/random_rides.py: the
four kinds, and "any", a ride over every option of the format) and print the success rate,
why the others were refused, compile times, and the distribution of the planned moves'
durations relative to the TOPP-RA optimum of the same constraints. A refusal the planner calls
its own defect, a track that fails verification, or an error that is not the planner's own
(a crash) is printed with its seed and counted apart: there should be none.

    python benchmarks/bench_random_rides.py [--per-kind 16] [--seed 1000] [--rate 100] [--kinds spline ptp sine authored any]
                                            [--random-rigs]

With `--random-rigs`, each seed's rides are on `tests.random_rides.random_rig(seed)` (the paper
rig scaled, its anchors moved apart, other masses and limits) instead of the paper rig; a rig
that fails its own checks at home is counted and skipped.
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-kind", type=int, default=16)
    ap.add_argument("--seed", type=int, default=1000, help="first seed (the test suite's rides are 1000 on)")
    ap.add_argument("--rate", type=float, default=100.0, help="output rate [Hz]")
    ap.add_argument("--kinds", nargs="+", default=None, help="the kinds of ride (default: all, any included)")
    ap.add_argument("--random-rigs", action="store_true", help="each seed on its own random rig (tests.random_rides.random_rig)")
    args = ap.parse_args()
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    import planner  # noqa: F401, I001  (first: its CPU dispatch pin, before numpy is imported)
    import numpy as np

    from planner.base.errors import VerificationError, VssError
    from planner.model.ride import ride_from_document
    from planner.pipeline import compile_ride
    from planner.rigs import load_rig
    from tests.random_rides import KINDS, any_ride, authored_at_pace, load_random_rig, random_ride

    paper = load_rig("williams2007")
    kinds = args.kinds or [*KINDS, "any"]
    make = {"authored": lambda rig, seed: authored_at_pace(rig, seed, rate_hz=args.rate), "any": lambda rig, seed: any_ride(rig, seed, rate_hz=args.rate)}
    outcome: dict[str, collections.Counter] = {k: collections.Counter() for k in kinds}
    ratios: list[float] = []
    seconds: list[float] = []
    faults: list[str] = []
    rigs_refused = 0
    for kind in kinds:
        for seed in range(args.seed, args.seed + args.per_kind):
            rig = paper
            if args.random_rigs:
                try:
                    rig = load_random_rig(seed)
                except VssError:
                    rigs_refused += kind == kinds[0]
                    continue
            t0 = time.perf_counter()
            try:  # (an authored ride's pace is taken from its path's planned timing, which may refuse the path)
                doc = make[kind](rig, seed) if kind in make else random_ride(rig, seed, kind, rate_hz=args.rate)
                c = compile_ride(ride_from_document(doc), rig=rig, threads=1)
            except VssError as exc:
                outcome[kind][f"{type(exc).__name__}: {getattr(exc, 'report', {}).get('kind', '')}"] += 1
                if isinstance(exc, VerificationError) or "internal planner defect" in str(exc):
                    faults.append(f"{kind} {seed}: {exc}")
                continue
            except Exception as exc:  # noqa: BLE001  (not the planner's own error: a crash)
                outcome[kind][f"crash: {type(exc).__name__}"] += 1
                faults.append(f"{kind} {seed}: crash: {exc!r}")
                continue
            finally:
                seconds.append(time.perf_counter() - t0)
            outcome[kind]["verified"] += 1
            ratios += [s.duration / s.optimal_duration for s in c.segments if s.kind == "move" and not s.authored and s.optimal_duration]
    total = sum(sum(c.values()) for c in outcome.values())
    ok = sum(c["verified"] for c in outcome.values())
    on = f"on random rigs ({rigs_refused} of {args.per_kind} refused at home)" if args.random_rigs else "on the paper rig"
    print(f"random rides: {ok} of {total} verified ({100 * ok / total:.0f} %), at {args.rate:g} Hz, one thread, {on}")
    for kind, c in outcome.items():
        print(f"  {kind:9s} " + ", ".join(f"{k} {v}" for k, v in c.most_common()))
    print(f"planner faults (defects, failed verifications, crashes): {len(faults)}")
    for f in faults:
        print(f"  {f[:400]}")
    s = np.array(seconds)
    print(f"compile time per ride: median {np.median(s):.2f} s, p90 {np.quantile(s, 0.9):.2f} s, max {s.max():.2f} s")
    if ratios:
        r = np.array(ratios)
        q = np.quantile(r, [0.0, 0.1, 0.5, 0.9, 1.0])
        print(f"planned moves / TOPP-RA optimum of the same constraints ({r.size} moves): min {q[0]:.3f}, p10 {q[1]:.3f}, "
              f"median {q[2]:.3f}, p90 {q[3]:.3f}, max {q[4]:.3f}")


if __name__ == "__main__":
    main()
