"""Job-group throughput through the service: the sample rides (rides/*.yaml) submitted as one
group (`POST /v1/job-groups`) to a real `vss serve` on PostgreSQL with the procrastinate
backend, computed by 1 and then 2 `vss worker` processes.

    python benchmarks/bench_groups.py [--workers 1 2] [--copies 1] [--postgres URL]

`--postgres` is an admin URL of a PostgreSQL server (default $VSS_TEST_POSTGRES_URL, else
postgresql://vss:vss@127.0.0.1:5432/postgres); each run gets a database and a data directory of
its own (nothing is reused between runs) and drops them after. Each worker compiles with the
cores shared among the workers (VSS_THREADS: 2 for one worker, 1 each for two on two cores,
as bench_batch.py does). The workers are warmed first (one small job each), then the clock runs
from the POST to the poll that sees every job of the group finished. Prints, per number of
workers, the wall time and rides/s, the group's own created→finished time, the ratio, and
whether every run produced the same tracks (sha256).
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import httpx
from _service import start_service

ROOT = Path(__file__).resolve().parents[1]
KEY = "vss_bench_groups_key"
#: Seconds between two polls of the group.
POLL_S = 0.25


def _create_db(admin: str) -> tuple[str, str]:
    import psycopg

    name = f"vss_bench_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(admin, autocommit=True) as c:
        c.execute(f'CREATE DATABASE "{name}"')
    return f"{admin.rsplit('/', 1)[0]}/{name}", name


def _drop_db(admin: str, name: str) -> None:
    import psycopg

    with psycopg.connect(admin, autocommit=True) as c:
        c.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def _library(copies: int) -> list[dict]:
    """The sample rides as documents (`copies` > 1: renamed copies, distinct computations)."""
    sys.path.insert(0, str(ROOT))
    from planner.model.ride import load_ride

    docs = []
    for p in sorted((ROOT / "rides").glob("*.yaml")):
        doc = load_ride(p).model_dump(mode="json")
        docs += [dict(doc, name=f"{doc['name']}-{c}") if copies > 1 else doc for c in range(copies)]
    return docs


def _warm_ride(i: int) -> dict:
    return {"format": "vss-ride/1", "name": f"warm-{i}", "rig": "williams2007", "output_rate_hz": 50,
            "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.03 + 0.001 * i, 0, 1.5, 0, 0, 0]}]}


def _wait(c: httpx.Client, gid: str, timeout: float) -> dict:
    deadline = time.time() + timeout
    while time.time() < deadline:
        g = c.get(f"/v1/job-groups/{gid}").json()
        if g["done"] == g["total"]:
            return g
        time.sleep(POLL_S)
    raise RuntimeError(f"group {gid} did not finish in {timeout:.0f} s: {g['counts']}")


def run(admin: str, workers: int, docs: list[dict], threads: int, timeout: float) -> dict:
    """One service and `workers` `vss worker` processes on a fresh database: the group's figures."""
    url_db, name = _create_db(admin)
    procs: list[subprocess.Popen] = []
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, VSS_DATA_DIR=str(Path(tmp) / "data"), VSS_DATABASE_URL=url_db, VSS_JOB_BACKEND="procrastinate",
                   VSS_WORKERS="0", VSS_BOOTSTRAP_API_KEY=KEY, VSS_LOAD_SAMPLE_RIDES="false", VSS_MAX_QUEUED_JOBS="1000",
                   VSS_MAX_GROUP_RIDES="1000", VSS_THREADS=str(threads), PYTHONPATH=str(ROOT))
        log = open(Path(tmp) / "serve.log", "w")
        try:
            serve, base = start_service(env, log=log)
            procs.append(serve)
            for _ in range(workers):
                procs.append(subprocess.Popen([sys.executable, "-m", "planner.cli", "worker"], env=env, cwd=ROOT, stdout=log,
                                              stderr=subprocess.STDOUT, start_new_session=True))
            with httpx.Client(base_url=base, headers={"Authorization": f"Bearer {KEY}"}, timeout=120) as c:
                warm = c.post("/v1/job-groups", json={"name": "warm-up", "rides": [_warm_ride(i) for i in range(workers)]}).json()
                _wait(c, warm["id"], timeout)
                load = os.getloadavg()[0]
                t0 = time.perf_counter()
                r = c.post("/v1/job-groups", json={"name": "sample rides", "rides": docs})
                r.raise_for_status()
                g = _wait(c, r.json()["id"], timeout)
                wall = time.perf_counter() - t0
            bad = [(j["name"], j["state"], (j["error"] or {}).get("message")) for j in g["jobs"] if j["state"] != "succeeded"]
            if bad:
                raise RuntimeError(f"jobs did not succeed: {bad}")
            return {"wall_s": wall, "server_s": g["elapsed_s"], "rides": g["total"], "load": (load, os.getloadavg()[0]),
                    "tracks": {j["name"]: j["track_sha256"] for j in g["jobs"]}}
        finally:
            for p in reversed(procs):
                if p.poll() is None:
                    os.killpg(p.pid, signal.SIGTERM)
            for p in procs:
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
            log.close()
            _drop_db(admin, name)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--copies", type=int, default=1)
    ap.add_argument("--postgres", default=os.environ.get("VSS_TEST_POSTGRES_URL", "postgresql://vss:vss@127.0.0.1:5432/postgres"))
    ap.add_argument("--timeout", type=float, default=1800.0, help="for one group [s]")
    args = ap.parse_args()
    docs = _library(args.copies)
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    results = {}
    for w in args.workers:
        threads = max(1, cores // w)
        res = results[w] = run(args.postgres, w, docs, threads, args.timeout)
        print(f"{w} vss worker(s) × {threads} thread(s): {res['rides']} rides in {res['wall_s']:.1f} s, "
              f"{res['rides'] / res['wall_s']:.2f} rides/s (group created→finished {res['server_s']:.1f} s; "
              f"load average {res['load'][0]:.1f} → {res['load'][1]:.1f})", flush=True)
    if len(results) > 1:
        lo, hi = min(results), max(results)
        ratio = results[lo]["wall_s"] / results[hi]["wall_s"]
        print(f"throughput with {hi} workers / with {lo}: {ratio:.2f}×")
    same = len({tuple(sorted(r["tracks"].items())) for r in results.values()}) == 1
    print(f"the same tracks with every number of workers: {same}")


if __name__ == "__main__":
    main()
