"""Load (bounded, loopback, run on its own by `make test`): 40 clients hammer the analysis
endpoints while a prober asks /healthz every 0.1 s. Every probe is answered 200 within the 10 s
client timeout (a liveness probe would never kill the service); analysis answers 200, or 503
with Retry-After when every worker is busy; no connection is dropped. The latency figures are
printed here and measured in benchmarks/bench_service.py, not asserted."""

from __future__ import annotations

import statistics
import threading
import time

import httpx
import pytest

from tests.api.conftest import make_server

CLIENTS = 40
LOAD_S = 10.0
PROBE_TIMEOUT_S = 10.0
BODIES = [
    ("/v1/analysis/ik", {"pose": [0.2, 0.6, 1.5, 15, 10, 5]}),
    ("/v1/analysis/fk", {"lengths": [2.1224, 2.1153, 2.8805, 3.0514, 2.5667, 3.0092, 1.3142, 1.7152, 1.618]}),
    ("/v1/analysis/tensions", {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "method": "qp"}),
    ("/v1/analysis/feasibility", {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "margin_N": 10}),
]


@pytest.mark.slow
@pytest.mark.load
def test_healthz_stays_answered_under_analysis_load(tmp_path):
    srv, cleanup = make_server(tmp_path, "sqlite", VSS_WORKERS=0)
    try:
        srv.start()
        with srv.client() as c:  # warm the analysis workers
            deadline = time.time() + 60
            while c.post(*BODIES[0][:1], json=BODIES[0][1]).status_code != 200:
                assert time.time() < deadline
                time.sleep(0.2)
        stop = threading.Event()
        codes: dict[int, int] = {}
        failures: list[str] = []
        lock = threading.Lock()

        def client(i: int) -> None:
            with httpx.Client(base_url=srv.url, headers={"Authorization": f"Bearer {srv.key}"}, timeout=30) as c:
                k = i
                while not stop.is_set():
                    path, body = BODIES[k % len(BODIES)]
                    k += 1
                    try:
                        r = c.post(path, json=body)
                    except httpx.HTTPError as exc:
                        with lock:
                            failures.append(f"{path}: {type(exc).__name__}")
                        continue
                    with lock:
                        codes[r.status_code] = codes.get(r.status_code, 0) + 1
                        if r.status_code == 503 and "retry-after" not in r.headers:
                            failures.append("503 without Retry-After")
                        elif r.status_code not in (200, 503):
                            failures.append(f"{path}: {r.status_code} {r.text[:200]}")
                    if r.status_code == 503:
                        time.sleep(0.05)

        probes: list[float] = []
        bad_probes: list[str] = []

        def prober() -> None:
            with httpx.Client(base_url=srv.url, timeout=PROBE_TIMEOUT_S) as c:
                while not stop.is_set():
                    t = time.perf_counter()
                    try:
                        r = c.get("/healthz")
                        if r.status_code != 200:
                            bad_probes.append(str(r.status_code))
                    except httpx.HTTPError as exc:
                        bad_probes.append(type(exc).__name__)
                    probes.append(time.perf_counter() - t)
                    time.sleep(0.1)

        threads = [threading.Thread(target=client, args=(i,)) for i in range(CLIENTS)] + [threading.Thread(target=prober)]
        for t in threads:
            t.start()
        time.sleep(LOAD_S)
        stop.set()
        for t in threads:
            t.join(timeout=60)
        assert "Traceback" not in srv.log.read_text()
    finally:
        srv.stop()
        cleanup()
    q = statistics.quantiles(probes, n=100, method="inclusive")
    print(f"load: {sum(codes.values())} analysis requests in {LOAD_S:g} s {codes}; /healthz p50 {q[49] * 1e3:.1f} ms, "
          f"p99 {q[98] * 1e3:.1f} ms, max {max(probes) * 1e3:.1f} ms over {len(probes)} probes")
    assert not bad_probes, bad_probes[:5]
    assert len(probes) >= 5
    assert not failures, failures[:5]
    assert codes.get(200, 0) > 100
