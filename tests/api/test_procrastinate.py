"""Several `vss worker` hosts through procrastinate on PostgreSQL; kill -9 one of them mid-job."""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time

import pytest

from tests.api.conftest import ROOT, make_server, wait_job
from tests.api.test_crash import TINY


@pytest.mark.slow
def test_procrastinate_workers_survive_kill_9(tmp_path):
    srv, cleanup = make_server(tmp_path, "postgresql", VSS_JOB_BACKEND="procrastinate", VSS_WORKERS=0, VSS_JOB_LEASE_S=3,
                               VSS_MAX_QUEUED_JOBS=200)
    workers = []
    try:
        srv.start()
        c = srv.client()

        def worker():
            return subprocess.Popen([sys.executable, "-m", "planner.cli", "worker"], env=srv.env, cwd=ROOT,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)

        workers = [worker(), worker()]
        jobs = []
        for i in range(30):
            doc = dict(TINY, name=f"pq-{i}", output_rate_hz=400)
            doc["keyframes"] = [TINY["keyframes"][0], {"pose": [0.05 + 0.001 * i, 0.0, 1.5, 0, 0, 0]}]
            rid = c.post("/v1/rides", json=doc).json()["id"]
            jobs.append(c.post(f"/v1/rides/{rid}/compile").json()["id"])
        deadline = time.time() + 120
        victim_jobs: set[str] = set()
        while time.time() < deadline:
            js = c.get("/v1/jobs", params={"limit": 500}).json()
            running = [j for j in js if j["state"] == "running"]
            if sum(j["state"] == "succeeded" for j in js) >= 3 and len(running) >= 2:  # both hosts busy
                victim_jobs = {j["id"] for j in running}
                break
            time.sleep(0.05)
        assert victim_jobs, "no job was ever running"
        os.killpg(workers[0].pid, signal.SIGKILL)  # one host dies, with its compile mid-way
        workers[0].wait()
        from sqlalchemy import select

        from api.db import JobRow, make_engine, sessions

        engine = make_engine(srv.env["VSS_DATABASE_URL"])
        with sessions(engine)() as s:
            orphaned = set(s.scalars(select(JobRow.id).where(JobRow.state == "running", JobRow.worker.like(f"%:{workers[0].pid}"))))
        engine.dispose()
        final = [wait_job(c, j, timeout=300) for j in jobs]
    finally:
        for w in workers:
            if w.poll() is None:
                os.killpg(w.pid, signal.SIGTERM)
                w.wait(timeout=30)
        srv.stop()
        cleanup()
    assert all(j["state"] == "succeeded" for j in final), [j for j in final if j["state"] != "succeeded"][:2]
    retried = [j for j in final if j["attempts"] >= 2]
    assert all("retried" in (j["note"] or "") for j in retried)
    print(f"orphaned by the kill: {len(orphaned)}, retried: {len(retried)}")
    # exactly the jobs the killed host was running were taken over by the other one
    assert {j["id"] for j in retried} == orphaned
    for p in (srv.data_dir / "artifacts").rglob("*.mcap"):
        assert hashlib.sha256(p.read_bytes()).hexdigest() == p.stem
