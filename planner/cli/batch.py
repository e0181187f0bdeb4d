"""`vss compile RIDE... -o OUTDIR/`: a ride library compiled as a batch, in parallel processes.

A batch is several rides, or `-o` ending in a separator. Each ride becomes
OUTDIR/<ride file stem>.mcap (and with `--report DIR`, DIR/<stem>.json),
written exactly as a single `vss compile` writes it (the same bytes). The rides are shared
among `--jobs` worker processes (default: one per core, at most one per ride), each compiling
with `--threads` threads (default: the cores shared among the workers). Every ride gets a
line (`verified NAME ...` or `vss: error: RIDE: ...`), then a summary line; the exit code is
0 when every ride verified, else the largest of the failed rides' codes (2 bad input, 3
infeasible or failed verification, 1 a defect).
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Any

from .common import _bad, _print_json, output_dir


def is_batch(args) -> bool:
    """A batch: several rides, or an output that ends in a path separator (`-o out/`; a single
    ride with `-o DIR` is still refused as a directory where a file is wanted)."""
    return len(args.ride) > 1 or str(args.output).endswith(("/", os.sep))


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def plan_batch(rides: list[str], output: str, report: str | None) -> list[tuple[str, Path, Path | None]]:
    """(ride, track path, report path) per ride, checked before any work: the output (and
    report) directories are usable, and no two rides share a stem (they would write one file)."""
    out_dir = output_dir(output, "-o")
    rep_dir = output_dir(report, "--report") if report else None
    seen: dict[str, str] = {}
    for r in rides:
        stem = Path(r).stem
        if stem in seen:
            raise _bad("-o", output, f"rides {seen[stem]} and {r} would both write {out_dir / (stem + '.mcap')}; rename one")
        seen[stem] = r
    return [(r, out_dir / f"{Path(r).stem}.mcap", rep_dir / f"{Path(r).stem}.json" if rep_dir else None) for r in rides]


def compile_one(ride: str, output: str, report: str | None, start_ns: int, threads: int | None,
                cache_dir: str | None = None) -> dict[str, Any]:
    """Compile one ride to its file, as `vss compile` does (with `cache_dir`, `--cache`); never
    raises: the outcome as a dict (`ok`, `exit_code`, and `summary` or `error`)."""
    import json
    import traceback

    from ..base.errors import VssError
    from ..export import write_atomic, write_bundle
    from ..model.ride import load_ride
    from ..pipeline import compile_ride

    t0 = time.perf_counter()
    out: dict[str, Any] = {"ride": ride, "output": output, "report": report}
    try:
        try:
            r = load_ride(ride)
            cache = None
            if cache_dir:
                from ..base.cache import ContentCache

                from .common import CLI_MEMORY_BYTES

                cache = ContentCache.from_env(cache_dir, memory_bytes=CLI_MEMORY_BYTES)
            compiled = compile_ride(r, threads=threads, cache=cache)
            path = write_bundle(compiled.bundle, output, start_time_ns=start_ns, threads=threads, cache=cache)
        except VssError as exc:
            if report:
                write_atomic(Path(report), json.dumps(exc.to_dict(), indent=2, default=str).encode())
            raise
        summary = compiled.summary() | {"output": str(path), "bytes": path.stat().st_size, "timings_s": compiled.timings_s}
        if report:
            write_atomic(Path(report), json.dumps(summary | {"verification": compiled.verification}, indent=2, default=str).encode())
        out |= {"ok": True, "exit_code": 0, "summary": summary}
    except VssError as exc:
        out |= {"ok": False, "exit_code": exc.exit_code, "error": exc.to_dict(), "message": _message(exc)}
    except OSError as exc:
        from .common import os_error_text

        out |= {"ok": False, "exit_code": 2, "error": {"error": type(exc).__name__, "message": os_error_text(exc)},
                "message": os_error_text(exc)}
    except Exception as exc:  # a defect: say so with the traceback, and go on with the other rides
        out |= {"ok": False, "exit_code": 1, "error": {"error": type(exc).__name__, "message": str(exc)},
                "message": f"internal error ({type(exc).__name__}: {exc})\n{traceback.format_exc()}"}
    out["seconds"] = time.perf_counter() - t0
    return out


def _message(exc) -> str:
    from ..base.errors import InputError, error_line

    errors = getattr(exc, "errors", None) if isinstance(exc, InputError) else None
    if errors and len(errors) > 1:
        return f"{len(errors)} errors:\n" + "\n".join(f"  {error_line(e)}" for e in errors)
    return str(exc)


def _worker_init() -> None:
    # the parent prints; a worker's own output would interleave with it
    import signal

    from ..base.memory import keep_freed_memory

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C: the parent stops the batch
    keep_freed_memory()  # (a spawned interpreter: the CLI's setting is not inherited)


def run_batch(args, start_ns: int) -> int:
    """Compile every ride of `args.ride` into the directory `args.output`; print a line per
    ride and a summary; the exit code (see the module docstring)."""
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from multiprocessing import get_context

    plan = plan_batch(list(args.ride), args.output, args.report)
    cores = _cores()
    jobs = max(1, min(args.jobs or cores, len(plan)))
    threads = args.threads or max(1, cores // jobs)
    t0 = time.perf_counter()
    results: list[dict[str, Any] | None] = [None] * len(plan)
    quiet, as_json = args.quiet, args.json

    def report(i: int, res: dict[str, Any]) -> None:
        results[i] = res
        if res["ok"]:
            if not quiet and not as_json:
                s = res["summary"]
                print(f"verified {s['ride']}: {s['duration_s']:.3f} s, {s['samples']} samples → {res['output']} ({res['seconds']:.1f} s)",
                      flush=True)
        else:
            sys.stderr.write(f"vss: error: {res['ride']}: {res['message']}\n")
            sys.stderr.flush()

    items = [(ride, str(out), str(rep) if rep else None, start_ns, threads, args.cache) for ride, out, rep in plan]
    if jobs == 1:
        for i, item in enumerate(items):
            report(i, compile_one(*item))
    else:
        # fresh interpreters (spawn): no state or threads inherited from this process
        with ProcessPoolExecutor(jobs, mp_context=get_context("spawn"), initializer=_worker_init) as pool:
            futures = {pool.submit(compile_one, *item): i for i, item in enumerate(items)}
            for f in as_completed(futures):
                report(futures[f], f.result())
    wall = time.perf_counter() - t0
    done = [r for r in results if r is not None]
    failed = [r for r in done if not r["ok"]]
    samples = sum(r["summary"]["samples"] for r in done if r["ok"])
    line = (f"compiled {len(done) - len(failed)} of {len(plan)} rides in {wall:.1f} s ({len(plan) / wall:.2f} rides/s, "
            f"{samples / wall / 1e3:.0f} k samples/s; {jobs} processes × {threads} threads)"
            + (f"; {len(failed)} failed: {', '.join(Path(r['ride']).name for r in failed)}" if failed else ""))
    if as_json:
        _print_json({"ok": not failed, "rides": done, "seconds": wall, "jobs": jobs, "threads": threads})
    else:
        (sys.stderr if failed else sys.stdout).write(line + "\n")
    return max((r["exit_code"] for r in failed), default=0)
