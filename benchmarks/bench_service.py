"""Service figures on loopback: requests/s and p50/p99 of the analysis endpoints (wrk when
installed, else a Python load generator), /healthz p99 while 40 clients load the analysis
endpoints, compile-job throughput with 1 and 2 worker processes, and the peak memory of a
compile per second and per sample of track (the cost model's BYTES_PER_SAMPLE).

    python benchmarks/bench_service.py [--duration 10] [--connections 4 16] [--jobs 20]

Starts its own `vss serve` processes (SQLite in a temp dir); sends traffic only to 127.0.0.1.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx
from _service import start_service

ROOT = Path(__file__).resolve().parents[1]
KEY = "vss_bench_key"
IK = {"rig": "williams2007", "pose": [0.2, 0.6, 1.5, 15, 10, 5]}
ANALYSIS = {
    "ik": IK,
    "fk": {"lengths": [2.1224, 2.1153, 2.8805, 3.0514, 2.5667, 3.0092, 1.3142, 1.7152, 1.618]},
    "tensions": {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "method": "qp"},
    "feasibility": {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "margin_N": 10},
}


def start(workers: int, tmp: Path) -> tuple[subprocess.Popen, str]:
    env = dict(os.environ, VSS_DATA_DIR=str(tmp / f"data{workers}"), VSS_BOOTSTRAP_API_KEY=KEY, VSS_WORKERS=str(workers),
               VSS_LOAD_SAMPLE_RIDES="false")
    return start_service(env, timeout_s=30)


def wrk(url: str, duration: int, connections: int, op: str = "ik") -> dict | None:
    if not shutil.which("wrk"):
        return None
    script = Path(tempfile.mkstemp(suffix=".lua")[1])
    script.write_text(
        'wrk.method = "POST"\nwrk.body = \'%s\'\nwrk.headers["Content-Type"] = "application/json"\n'
        'wrk.headers["Authorization"] = "Bearer %s"\n'
        'done = function(summary, latency, requests)\n'
        '  io.write(string.format("JSON {\\"rps\\": %%f, \\"p50_ms\\": %%f, \\"p99_ms\\": %%f, \\"errors\\": %%d}\\n",\n'
        '    summary.requests / (summary.duration / 1e6), latency:percentile(50) / 1000, latency:percentile(99) / 1000,\n'
        '    summary.errors.status + summary.errors.connect + summary.errors.timeout))\nend\n' % (json.dumps(ANALYSIS[op]), KEY)
    )
    out = subprocess.run(["wrk", "-t2", f"-c{connections}", f"-d{duration}s", "-s", str(script), f"{url}/v1/analysis/{op}"],
                         capture_output=True, text=True).stdout
    line = next(line for line in out.splitlines() if line.startswith("JSON "))
    return json.loads(line[5:])


def python_load(url: str, duration: int, connections: int, op: str = "ik") -> dict:
    lat: list[float] = []
    stop = time.time() + duration
    errors = [0]

    def run():
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {KEY}"}, timeout=30) as c:
            while time.time() < stop:
                t = time.perf_counter()
                r = c.post(f"/v1/analysis/{op}", json=ANALYSIS[op])
                if r.status_code == 200:
                    lat.append(time.perf_counter() - t)
                else:
                    errors[0] += 1
                    time.sleep(0.05)

    ts = [threading.Thread(target=run) for _ in range(connections)]
    t0 = time.time()
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    q = statistics.quantiles(lat, n=100, method="inclusive")
    return {"rps": len(lat) / (time.time() - t0), "p50_ms": q[49] * 1e3, "p99_ms": q[98] * 1e3, "errors": errors[0]}


def healthz_under_load(url: str, duration: int, clients: int = 40) -> dict:
    """/healthz latency (a probe every 0.1 s) while `clients` loop over the analysis endpoints."""
    stop = threading.Event()
    probes: list[float] = []
    served = [0, 0]  # 200s, 503s

    def load(i: int) -> None:
        ops = list(ANALYSIS)
        with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {KEY}"}, timeout=30) as c:
            k = i
            while not stop.is_set():
                op = ops[k % len(ops)]
                k += 1
                r = c.post(f"/v1/analysis/{op}", json=ANALYSIS[op])
                served[r.status_code != 200] += 1
                if r.status_code == 503:
                    time.sleep(0.05)

    def probe() -> None:
        with httpx.Client(base_url=url, timeout=10) as c:
            while not stop.is_set():
                t = time.perf_counter()
                c.get("/healthz")
                probes.append(time.perf_counter() - t)
                time.sleep(0.1)

    ts = [threading.Thread(target=load, args=(i,)) for i in range(clients)] + [threading.Thread(target=probe)]
    for t in ts:
        t.start()
    time.sleep(duration)
    stop.set()
    for t in ts:
        t.join()
    q = statistics.quantiles(probes, n=100, method="inclusive")
    return {"p50_ms": q[49] * 1e3, "p99_ms": q[98] * 1e3, "max_ms": max(probes) * 1e3, "probes": len(probes),
            "analysis_rps": served[0] / duration, "busy_503": served[1]}


MEMORY_PROBE = """
import json, resource, sys, time
from api.job_work import _compile
from planner.model.ride import ride_from_document
seconds, rate = float(sys.argv[1]), float(sys.argv[2])
doc = {"format": "vss-ride/1", "name": "mem", "output_rate_hz": rate,
       "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"motion": "sine", "duration": seconds, "amplitude": [0.05, 0, 0.05, 2, 0, 0],
                      "omega_rad_s": [0.5, 0, 0.7, 0.6, 0, 0]}]}
t = time.perf_counter()
write, report = _compile(ride_from_document(doc).model_dump(mode="json"), __import__("planner.rigs.loading", fromlist=["x"]).load_rig("williams2007").to_json_dict(), lambda s, f: None)
with open(sys.argv[3], "wb") as f:  # as the store does: the track file streamed to a staged file
    write(f)
    size = f.tell()
print(json.dumps({"samples": report["samples"], "rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "seconds": time.perf_counter() - t, "mcap_mb": size / 2**20}))
"""


def compile_memory(rate_hz: float = 1000.0, lengths=(30.0, 120.0)) -> list[dict]:
    """Peak RSS of a compile (as a job runs it, the MCAP bytes included) for tracks of `lengths`
    seconds at `rate_hz`, each in a fresh process."""
    out = []
    with tempfile.TemporaryDirectory(prefix="vss-bench-mem-") as d:
        for sec in lengths:
            p = subprocess.run([sys.executable, "-c", MEMORY_PROBE, str(sec), str(rate_hz), str(Path(d) / "track.mcap")],
                               capture_output=True, text=True, cwd=ROOT, check=True)
            out.append(json.loads(p.stdout.strip().splitlines()[-1]) | {"track_s": sec})
    return out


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
    ap.add_argument("--memory-only", action="store_true", help="only the peak memory of compiles (the cost model)")
    ap.add_argument("--lengths", type=float, nargs="+", default=[30.0, 120.0], help="track seconds of the memory probes")
    args = ap.parse_args()
    if not args.memory_only:
        throughput(args)
    memory(args.lengths)


def throughput(args) -> None:
    tmp = Path(tempfile.mkdtemp())
    p, url = start(0, tmp)
    try:
        for op in ANALYSIS:  # warm up (the analysis workers start with the service)
            for _ in range(100):
                if httpx.post(f"{url}/v1/analysis/{op}", json=ANALYSIS[op], headers={"Authorization": f"Bearer {KEY}"}).status_code == 200:
                    break
                time.sleep(0.2)
        for op in ANALYSIS:
            for conns in args.connections:
                res = wrk(url, args.duration, conns, op)
                tool = "wrk"
                if res is None:
                    res, tool = python_load(url, args.duration, conns, op), "python threads"
                print(f"POST /v1/analysis/{op} ({tool}, {conns} connections, {args.duration} s): "
                      f"{res['rps']:.0f} req/s, p50 {res['p50_ms']:.2f} ms, p99 {res['p99_ms']:.2f} ms, non-200 {res['errors']}", flush=True)
        h = healthz_under_load(url, args.duration)
        print(f"/healthz under 40 analysis clients ({args.duration} s): p50 {h['p50_ms']:.1f} ms, p99 {h['p99_ms']:.1f} ms, "
              f"max {h['max_ms']:.1f} ms over {h['probes']} probes; analysis {h['analysis_rps']:.0f} req/s, {h['busy_503']} × 503", flush=True)
    finally:
        p.terminate()
        p.wait()
    for w in (1, 2):
        p, url = start(w, tmp)
        try:
            job_throughput(url, 2)  # warm the worker processes
            rate = job_throughput(url, args.jobs)
            print(f"compile jobs, {w} worker process(es): {rate:.2f} jobs/s ({args.jobs} jobs of a 1.6 s ride at 1 kHz)", flush=True)
        finally:
            p.terminate()
            p.wait()


def memory(lengths: list[float]) -> None:
    mem = compile_memory(lengths=tuple(lengths))
    (a, b) = mem[0], mem[-1]
    per_sample = (b["rss_mb"] - a["rss_mb"]) * 2**20 / (b["samples"] - a["samples"])
    base = a["rss_mb"] - per_sample * a["samples"] / 2**20
    for m in mem:
        print(f"compile of a {m['track_s']:g} s track at 1 kHz ({m['samples']} samples, MCAP {m['mcap_mb']:.1f} MB): peak RSS "
              f"{m['rss_mb']:.0f} MB, {m['rss_mb'] / m['track_s']:.1f} MB per second of track, {m['seconds']:.1f} s")
    print(f"peak RSS ≈ {base:.0f} MB + {per_sample / 1024:.2f} KB per sample ({per_sample * 1000 / 2**20:.1f} MB per second at 1 kHz); "
          "the cost model assumes planner.pipeline.compile.BASE_BYTES + BYTES_PER_SAMPLE")


if __name__ == "__main__":
    main()
