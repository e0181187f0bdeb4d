"""A long ride through the CLI: `vss compile` of the benchmark ride pattern of bench_compile.py
stretched to `--duration` seconds (default 3600 s at 1 kHz: 3.6 million samples).

    python benchmarks/bench_long.py [--duration 3600] [--rate 1000] [--threads N] [--out /tmp/bench_long.mcap]

Runs `python -m planner.cli compile RIDE -o OUT --json --quiet` as its own process and prints
its wall time, CPU time, peak RSS (the child's maximum resident set, from the OS), the file
size, the planner's stage times and whether it verified. Nothing is compiled in this process.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=3600.0, help="ride length [s] (9 s rounds)")
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--out", default=os.path.join(tempfile.gettempdir(), "bench_long.mcap"))
    args = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from bench_compile import make_ride

    with tempfile.TemporaryDirectory() as tmp:
        ride = Path(tmp) / "ride.json"
        ride.write_text(json.dumps(make_ride(args.rate, duration_s=args.duration)))
        cmd = [sys.executable, "-m", "planner.cli", "compile", str(ride), "-o", args.out, "--json", "--quiet"]
        if args.threads:
            cmd += ["--threads", str(args.threads)]
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=HERE.parent)
        wall = time.perf_counter() - t0
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"ride: {args.duration:g} s at {args.rate:g} Hz; exit {proc.returncode}")
    print(f"wall {wall:.1f} s, cpu {ru.ru_utime + ru.ru_stime:.1f} s (user {ru.ru_utime:.1f}, sys {ru.ru_stime:.1f}), "
          f"peak RSS {ru.ru_maxrss / 1024:.0f} MB")
    if proc.returncode != 0:
        print(proc.stderr[-2000:])
        raise SystemExit(proc.returncode)
    doc = json.loads(proc.stdout)
    print(f"file {doc['bytes'] / 1e6:.1f} MB ({doc['output']}), {doc['samples']} samples, verified {doc['verification']['ok']}")
    print("stages: " + ", ".join(f"{k} {v:.1f} s" for k, v in doc["timings_s"].items()))
    print(f"per sample: {ru.ru_maxrss * 1024 / doc['samples']:.0f} B of peak RSS, {1e6 * wall / doc['samples']:.1f} µs of wall time")


if __name__ == "__main__":
    main()
