"""Service throughput on loopback: analysis requests/s with p50/p99 latency (wrk when installed,
else a Python load generator), and compile-job throughput with 1 and 2 worker processes.

    python benchmarks/bench_service.py [--duration 10] [--connections 16] [--jobs 20]

Starts its own `vss serve` processes (SQLite in a temp dir); sends traffic only to 127.0.0.1.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
KEY = "vss_bench_key"
IK = {"rig": "williams2007", "pose": [0.2, 0.6, 1.5, 15, 10, 5]}


def start(workers: int, tmp: Path) -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = dict(os.environ, VSS_DATA_DIR=str(tmp / f"data{workers}"), VSS_BOOTSTRAP_API_KEY=KEY, VSS_WORKERS=str(workers),
               VSS_LOAD_SAMPLE_RIDES="false")
    p = subprocess.Popen([sys.executable, "-m", "planner.cli", "serve", "--port", str(port), "--log-level", "warning"],
                         env=env, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    for _ in range(300):
        try:
            if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                return p, url
        except httpx.HTTPError:
            time.sleep(0.1)
    raise RuntimeError("server did not start")


def wrk(url: str, duration: int, connections: int) -> dict | None:
    if not shutil.which("wrk"):
        return None
    script = Path(tempfile.mkstemp(suffix=".lua")[1])
    script.write_text(
        'wrk.method = "POST"\nwrk.body = \'%s\'\nwrk.headers["Content-Type"] = "application/json"\n'
        'wrk.headers["Authorization"] = "Bearer %s"\n'
        'done = function(summary, latency, requests)\n'
        '  io.write(string.format("JSON {\\"rps\\": %%f, \\"p50_ms\\": %%f, \\"p99_ms\\": %%f, \\"errors\\": %%d}\\n",\n'
        '    summary.requests / (summary.duration / 1e6), latency:percentile(50) / 1000, latency:percentile(99) / 1000,\n'
        '    summary.errors.status + summary.errors.connect + summary.errors.timeout))\nend\n' % (json.dumps(IK), KEY)
    )
    out = subprocess.run(["wrk", "-t2", f"-c{connections}", f"-d{duration}s", "-s", str(script), f"{url}/v1/analysis/ik"],
                         capture_output=True, text=True).stdout
    line = next(line for line in out.splitlines() if line.startswith("JSON "))
    return json.loads(line[5:])


def python_load(url: str, duration: int, connections: int) -> dict:
    lat: list[float] = []
    stop = time.time() + duration
    errors = [0]

    def run():
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {KEY}"}) as c:
            while time.time() < stop:
                t = time.perf_counter()
                r = c.post("/v1/analysis/ik", json=IK)
                lat.append(time.perf_counter() - t)
                errors[0] += r.status_code != 200

    ts = [threading.Thread(target=run) for _ in range(connections)]
    t0 = time.time()
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    q = statistics.quantiles(lat, n=100)
    return {"rps": len(lat) / (time.time() - t0), "p50_ms": q[49] * 1e3, "p99_ms": q[98] * 1e3, "errors": errors[0]}


def job_throughput(url: str, n: int) -> float:
    with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {KEY}"}, timeout=60) as c:
        ids = []
        t0 = time.time()
        for i in range(n):
            doc = {"format": "vss-ride/1", "name": f"j{i}", "output_rate_hz": 1000,
                   "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.1 + 0.001 * i, 0.1, 1.6, 5, 3, 0], "hold": 0.5}]}
            rid = c.post("/v1/rides", json=doc).json()["id"]
            ids.append(c.post(f"/v1/rides/{rid}/compile").json()["id"])
        while True:
            states = [c.get(f"/v1/jobs/{j}").json()["state"] for j in ids]
            if all(s in ("succeeded", "failed", "cancelled") for s in states):
                break
            time.sleep(0.2)
        assert all(s == "succeeded" for s in states), states
        return n / (time.time() - t0)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=int, default=10)
    ap.add_argument("--connections", type=int, nargs="+", default=[4, 16])
    ap.add_argument("--jobs", type=int, default=20)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp())
    p, url = start(0, tmp)
    try:
        httpx.post(f"{url}/v1/analysis/ik", json=IK, headers={"Authorization": f"Bearer {KEY}"})  # warm up
        for conns in args.connections:
            res = wrk(url, args.duration, conns)
            tool = "wrk"
            if res is None:
                res, tool = python_load(url, args.duration, conns), "python threads"
            print(f"POST /v1/analysis/ik ({tool}, {conns} connections, {args.duration} s): "
                  f"{res['rps']:.0f} req/s, p50 {res['p50_ms']:.2f} ms, p99 {res['p99_ms']:.2f} ms, errors {res['errors']}")
    finally:
        p.terminate()
        p.wait()
    for w in (1, 2):
        p, url = start(w, tmp)
        try:
            job_throughput(url, 2)  # warm the worker processes
            rate = job_throughput(url, args.jobs)
            print(f"compile jobs, {w} worker process(es): {rate:.2f} jobs/s ({args.jobs} jobs of a 1.6 s ride at 1 kHz)")
        finally:
            p.terminate()
            p.wait()


if __name__ == "__main__":
    main()
