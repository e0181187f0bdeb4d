"""Batch throughput: `vss compile RIDES... -o OUTDIR/` over the sample rides with 1 and with 2
worker processes (whole CLI processes, start-up included).

    python benchmarks/bench_batch.py [--copies 1] [--jobs 1 2]

The library is the sample rides (rides/*.yaml), `--copies` times each (copies under other
stems). Prints, per number of workers, the wall time, rides/s and samples/s, and checks that
every run wrote the same bytes.
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--copies", type=int, default=1)
    ap.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        lib = Path(tmp) / "rides"
        lib.mkdir()
        for p in sorted((ROOT / "rides").glob("*.yaml")):
            for c in range(args.copies):
                shutil.copy(p, lib / f"{p.stem}_{c}.yaml")
        rides = sorted(map(str, lib.glob("*.yaml")))
        hashes = {}
        for jobs in args.jobs:
            out = Path(tmp) / f"out{jobs}"
            t0 = time.perf_counter()
            proc = subprocess.run([sys.executable, "-m", "planner.cli", "compile", *rides, "-o", f"{out}/", "--jobs", str(jobs), "--quiet"],
                                  capture_output=True, text=True, cwd=ROOT)
            wall = time.perf_counter() - t0
            if proc.returncode:
                print(proc.stderr)
                raise SystemExit(proc.returncode)
            files = sorted(out.glob("*.mcap"))
            hashes[jobs] = {f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in files}
            print(f"{jobs} worker(s): {len(files)} rides in {wall:.1f} s, {len(files) / wall:.2f} rides/s  [{proc.stdout.strip()}]")
        same = len({tuple(sorted(h.items())) for h in hashes.values()}) == 1
        print(f"the same bytes with every number of workers: {same}")


if __name__ == "__main__":
    main()
