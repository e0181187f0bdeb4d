"""Incremental recompiles (issue 17): edit one keyframe of the 180 s benchmark ride, recompile.

    python benchmarks/bench_incremental.py [--rate 1000] [--edits 3] [--no-service | --service-only]

In one process: the cold compile + export, the same ride again through a filled cache, and
`--edits` single-keyframe edits (each in another planned run: the segments after it keep their
times), each recompiled through the cache and checked byte for byte against a cold compile of
the edited ride. Then through the service: `vss serve` on a temporary SQLite data directory with
one worker process; the ride is stored and compiled once (the worker warms up), then each edit is
PUT and compiled, timed from the compile request to `succeeded` with the MCAP stored, as a long
poll of the job sees it (`GET /v1/jobs/{id}?wait_s=30`; target ≤ 1.0 s), with the job's own
seconds per stage (its report's `timings_s`: the export writes the store's staged file, the
store is from its last byte to its name, total the job in its worker; the rest of the wall
time is the service's: the request, the queue, the database), and a summary of the edits.
Prints per-stage seconds, what the cache served, and the ratios to cold.
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import os
import secrets
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _service import start_service  # noqa: E402
from bench_compile import make_ride  # noqa: E402



def planned_keyframes(doc: dict) -> list[int]:
    """Keyframes inside planned runs (no time, not a stop): editing one moves no later segment."""
    return [i for i, k in enumerate(doc["keyframes"]) if i and "t" not in k and not k.get("stop")]


def edited(doc: dict, i: int, n: int) -> dict:
    d = copy.deepcopy(doc)
    d["keyframes"][i]["pose"][0] += 0.02 * (1 + n)
    return d


def compile_bytes(doc: dict, cache) -> tuple[bytes, dict, float]:
    from planner.export import bundle_mcap_bytes
    from planner.model.ride import RideFile
    from planner.pipeline import compile_ride

    t0 = time.perf_counter()
    c = compile_ride(RideFile.model_validate(doc), cache=cache)
    t1 = time.perf_counter()
    data = bundle_mcap_bytes(c.bundle, cache=cache)
    timings = dict(c.timings_s, export=time.perf_counter() - t1)
    return data, timings, time.perf_counter() - t0


def in_process(doc: dict, edits: list[int]) -> None:
    from planner.base.cache import ContentCache

    cache = ContentCache(2 * 2**30)
    cold, tc, cold_s = compile_bytes(doc, None)
    print(f"cold compile + export       {cold_s:7.2f} s   " + "  ".join(f"{k} {v:.2f}" for k, v in tc.items() if k != "compile_total"))
    _, _, fill_s = compile_bytes(doc, cache)
    print(f"cold, filling the cache     {fill_s:7.2f} s   ({cache.stats()['entries']} entries, {cache.memory_bytes / 2**20:.0f} MB)")
    same, ts, same_s = compile_bytes(doc, cache)
    assert same == cold
    print(f"unchanged, from the cache   {same_s:7.2f} s   ({same_s / cold_s:.2f}× cold)")
    for n, i in enumerate(edits):
        d = edited(doc, i, n)
        before = cache.stats()
        warm, tw, warm_s = compile_bytes(d, cache)
        after = cache.stats()
        ref, _, ref_s = compile_bytes(d, None)
        same = "byte-identical to cold" if warm == ref else "DIFFERENT FROM COLD"
        print(f"edit keyframes[{i:>2}]         {warm_s:7.2f} s   ({warm_s / ref_s:.2f}× its cold {ref_s:.2f} s; "
              f"{after['hits'] - before['hits']} steps reused, {after['misses'] - before['misses']} computed; {same})   "
              + "  ".join(f"{k} {v:.2f}" for k, v in tw.items() if k != "compile_total"))
        assert warm == ref


def through_service(doc: dict, edits: list[int]) -> None:
    import httpx

    key = "bench_" + secrets.token_urlsafe(12)
    tmp = Path(tempfile.mkdtemp(prefix="vss-bench-incr-"))
    env = dict(os.environ, VSS_DATA_DIR=str(tmp), VSS_BOOTSTRAP_API_KEY=key, VSS_WORKERS="1", VSS_LOAD_SAMPLE_RIDES="false")
    proc, url = start_service(env, timeout_s=120)
    try:
        c = httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=120)

        def compile_and_wait(rid: str) -> tuple[float, dict]:
            t0 = time.perf_counter()
            loc = c.post(f"/v1/rides/{rid}/compile").headers["location"]
            while True:  # a long poll: the service answers when the job ends
                job = c.get(loc, params={"wait_s": 30}).json()
                if job["state"] in ("succeeded", "failed", "cancelled"):
                    return time.perf_counter() - t0, job

        r = c.post("/v1/rides", json=doc)
        rid, tag = r.json()["id"], r.headers["etag"]
        first_s, job = compile_and_wait(rid)
        assert job["state"] == "succeeded", job
        print(f"service: first compile      {first_s:7.2f} s   (warm worker, empty cache)")
        times = []
        for n, i in enumerate(edits):
            r = c.put(f"/v1/rides/{rid}", json=edited(doc, i, n), headers={"If-Match": tag})
            tag = r.headers["etag"]
            s, job = compile_and_wait(rid)
            assert job["state"] == "succeeded", job
            times.append(s)
            hit = job["report"].get("cache", {})
            stages = job["report"].get("timings_s") or {}
            print(f"service: edit keyframes[{i:>2}] {s:7.2f} s   submit → succeeded, MCAP stored ({hit.get('hits')} steps reused, "
                  f"{hit.get('misses')} computed); target 1.0 s: {'met' if s <= 1.0 else 'MISSED'}   "
                  + "  ".join(f"{k} {v:.2f}" for k, v in stages.items())
                  + (f"  service {s - stages['total']:.2f}" if "total" in stages else f"  service {s - sum(stages.values()):.2f}"))
        if times:
            print(f"service: {len(times)} edits        median {statistics.median(times):.2f} s, min {min(times):.2f}, max {max(times):.2f}; "
                  f"{sum(t <= 1.0 for t in times)} of {len(times)} within 1.0 s")
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rate", type=float, default=1000.0)
    ap.add_argument("--edits", type=int, default=3)
    which = ap.add_mutually_exclusive_group()
    which.add_argument("--no-service", action="store_true", help="only in one process")
    which.add_argument("--service-only", action="store_true", help="only through the service")
    args = ap.parse_args()
    doc = make_ride(args.rate)
    cand = planned_keyframes(doc)
    edits = [cand[(k * len(cand)) // max(1, args.edits) + len(cand) // (2 * max(1, args.edits))] for k in range(args.edits)]
    print(f"180 s benchmark ride at {args.rate:g} Hz; load average {os.getloadavg()[0]:.1f}; "
          f"ride sha256 {hashlib.sha256(repr(doc).encode()).hexdigest()[:12]}")
    if not args.service_only:
        in_process(doc, edits)
    if not args.no_service:
        through_service(doc, edits)


if __name__ == "__main__":
    main()
