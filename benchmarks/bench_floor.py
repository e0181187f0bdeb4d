"""What no code of the planner's can take off a cold compile or an edit (issue 17's targets).

    python benchmarks/bench_floor.py [--rate 1000] [--runs 5]

Measures, on the machine it runs on and for the 180 s benchmark ride (`bench_compile.make_ride`),
the parts of a compile that are other people's compiled code or the machine's own work, and
that the planner's code can only call:

* **start and imports**: a new Python process that imports what a compile must load (numpy,
  scipy's splines, linear algebra and rotations, toppra without its plotting, highspy, pydantic,
  PyYAML, zstandard, mcap, blake3), and nothing of the planner's beyond its package: the median
  of `--runs` processes.
* **HiGHS**: the seconds inside `Highs.run` over the ride's jerk-limited LPs (one thread, so
  the sum is the work; two cores at best halve it).
* **toppra's solver**: the seconds inside the construction of toppra's compiled seidel solver
  wrapper (which takes the constraints' parameters over the grid), without the planner's
  constraint code that it calls back. Its solves run inside toppra's Python loop over the grid
  and are not counted: a lower bound.
* **zstd**: compressing the file's chunks again at the export's level (two cores at best halve it).
* **write and fsync**: the file's bytes written to a new file in the output's directory and
  fsynced by the export's own `staged_file` (what makes the file durable before it gets its name).

The cold floor is start and imports + (HiGHS + toppra's solver + zstd) / 2 + write and fsync:
a bound that a planner with every per-sample computation, record and check free of cost would
still pay on this machine. Then the same for an edit through the service (one planned move's
HiGHS and toppra time, the whole file written and fsynced, the track's digests that
content-addressed caching reads), beside its target.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_compile import make_ride  # noqa: E402

IMPORTS = ("from planner.trajectory.toppra_import import import_toppra; import_toppra(); "
           "import numpy, scipy.interpolate, scipy.linalg, scipy.spatial.transform, highspy, pydantic, yaml, zstandard, mcap, blake3")
COLD_TARGET_S, EDIT_TARGET_S = 2.0, 1.0


def imports_s(runs: int) -> list[float]:
    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", IMPORTS], check=True)
        out.append(time.perf_counter() - t0)
    return out


def solver_seconds(ride) -> tuple[tuple[float, int], tuple[float, int], object]:
    """One compile in one thread under cProfile: the seconds inside HiGHS's `run` and inside
    the construction of toppra's compiled seidel solver wrapper (charged by the profiler to the
    own time of `ReachabilityAlgorithm.__init__`, which does little else; the planner's
    callbacks from there are counted apart), with their calls."""
    import cProfile
    import pstats

    from planner.pipeline.compile import compile_ride

    prof = cProfile.Profile()
    prof.enable()
    compiled = compile_ride(ride, threads=1)
    prof.disable()
    highs, topp = [0.0, 0], [0.0, 0]
    for (file, _line, name), (_cc, nc, tt, _ct, _callers) in pstats.Stats(prof).stats.items():
        if "highspy" in name and name.rstrip(">}").endswith(".run"):
            highs[0] += tt
            highs[1] += nc
        elif name == "__init__" and file.endswith("reachability_algorithm.py"):
            topp[0] += tt
            topp[1] += nc
    return tuple(highs), tuple(topp), compiled


def zstd_seconds(path: Path) -> tuple[float, int, int]:
    """CPU seconds to compress the file's chunk records again (their uncompressed bytes), the
    records' bytes and their compressed bytes."""
    import inspect

    import zstandard
    from mcap.records import Chunk
    from mcap.stream_reader import StreamReader

    from planner.export.chunks import TrackChunks

    level = inspect.signature(TrackChunks).parameters["zstd_level"].default  # (the export's own level)
    bodies = []
    with open(path, "rb") as f:
        for rec in StreamReader(f, skip_magic=False, emit_chunks=True).records:
            if isinstance(rec, Chunk):
                bodies.append(zstandard.ZstdDecompressor().decompress(rec.data, max_output_size=rec.uncompressed_size))
    c0 = time.process_time()
    out = sum(len(zstandard.ZstdCompressor(level=level).compress(b)) for b in bodies)
    return time.process_time() - c0, sum(map(len, bodies)), out


def write_fsync_s(data: bytes, directory: Path, runs: int) -> list[float]:
    """Seconds to write `data` to a new file of `directory` and fsync it, as the export's own
    `staged_file` does before the file gets its name."""
    from planner.export.track_file import staged_file

    out = []
    for _ in range(runs):
        t0 = time.perf_counter()
        staged = staged_file(directory / "floor.mcap", data)
        out.append(time.perf_counter() - t0)
        staged.unlink()
    return out


def digests_s(track, runs: int) -> float:
    """Seconds to hash the arrays the verification's keys read, once (BLAKE3, as the cache's keys
    do): the median of `runs`."""
    import numpy as np

    from planner.base.cache import digest
    from planner.verification.memo import TRACK_ARRAYS

    arrays = [np.ascontiguousarray(getattr(track, f)) for f in TRACK_ARRAYS]
    seconds = []
    for _ in range(runs):
        t0 = time.perf_counter()
        for a in arrays:
            digest(memoryview(a).cast("B"))
        seconds.append(time.perf_counter() - t0)
    return statistics.median(seconds)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--out", default=None, help="the track file (default: a temporary directory)")
    args = ap.parse_args()

    imp = imports_s(args.runs)
    from planner.export import write_bundle
    from planner.model.ride import ride_from_document

    ride = ride_from_document(make_ride(args.rate))
    highs, topp, compiled = solver_seconds(ride)
    with tempfile.TemporaryDirectory(prefix="vss-floor-") as tmp:  # (removed after, unless --out names the file)
        out_dir = Path(args.out).parent if args.out else Path(tmp)
        path = write_bundle(compiled.bundle, args.out or out_dir / "bench_180s.mcap")
        z_s, raw, comp = zstd_seconds(path)
        data = path.read_bytes()
        wf = write_fsync_s(data, out_dir, args.runs)
    dig = digests_s(compiled.track, args.runs)
    planned = [s for s in compiled.segments if s.kind == "move" and not s.authored]
    lps = sum(s.stats["lp_solves"] for s in planned)

    load = os.getloadavg()[0]
    print(f"180 s benchmark ride at {args.rate:g} Hz, {compiled.track.n_samples} samples, {len(planned)} planned moves, "
          f"{lps} LPs; file {len(data) / 1e6:.1f} MB; load average {load:.1f}; {os.cpu_count()} cores")
    m_imp, m_wf = statistics.median(imp), statistics.median(wf)
    rows = [
        ("start and imports (median)", m_imp, f"{min(imp):.2f}-{max(imp):.2f} s over {len(imp)} processes"),
        ("HiGHS (Highs.run), / 2 cores", highs[0] / 2, f"{highs[0]:.2f} s in {highs[1]} runs"),
        ("toppra's seidel solver, / 2 cores", topp[0] / 2, f"{topp[0]:.2f} s in {topp[1]} calls, without the planner's callbacks"),
        ("zstd of the chunks, / 2 cores", z_s / 2, f"{z_s:.2f} CPU-s, {raw / 1e6:.0f} MB -> {comp / 1e6:.0f} MB"),
        ("write and fsync the file (median)", m_wf, f"{min(wf):.2f}-{max(wf):.2f} s"),
    ]
    cold = sum(r[1] for r in rows)
    print(f"{'cold compile, floor':40s} {'seconds':>8s}")
    for name, s, note in rows:
        print(f"  {name:38s} {s:8.3f}   ({note})")
    print(f"  {'floor (sum)':38s} {cold:8.3f}   target {COLD_TARGET_S:g} s: the floor leaves "
          f"{COLD_TARGET_S - cold:+.2f} s for every sample's planning, sampling, tensions, verification and records")
    per_move = (highs[0] + topp[0]) / max(1, len(planned))
    edit = per_move + m_wf + dig
    print(f"{'edit through the service, floor':40s}")
    print(f"  {'one planned move: HiGHS + toppra':38s} {per_move:8.3f}   (the ride's mean, one thread: its LPs are sequential)")
    print(f"  {'write and fsync the file':38s} {m_wf:8.3f}")
    print(f"  {'the track digested once (BLAKE3)':38s} {dig:8.3f}   (the cache's keys read every sample)")
    print(f"  {'floor (sum)':38s} {edit:8.3f}   target {EDIT_TARGET_S:g} s: leaves {EDIT_TARGET_S - edit:+.2f} s")


if __name__ == "__main__":
    main()
