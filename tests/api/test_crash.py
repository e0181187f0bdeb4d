"""kill -9 the server and a worker while 100 compiles are queued: after a restart every accepted
job ends succeeded or failed with a reason, and the artifact store holds no partial file."""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time

import pytest

from tests.api.conftest import ROOT, make_server, wait_job

TINY = {"format": "vss-ride/1", "rig": "williams2007", "output_rate_hz": 50,
        "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.05, 0.0, 1.5, 0, 0, 0]}]}


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["sqlite", "postgresql"])
def test_kill_9_server_and_worker_with_100_queued(tmp_path, backend):
    srv, cleanup = make_server(tmp_path, backend, VSS_WORKERS=1, VSS_JOB_LEASE_S=3, VSS_MAX_QUEUED_JOBS=200)
    try:
        srv.start()
        c = srv.client()
        jobs = []
        for i in range(100):
            doc = dict(TINY, name=f"tiny-{i}")
            doc["keyframes"] = [TINY["keyframes"][0], {"pose": [0.05 + 0.001 * i, 0.0, 1.5, 0, 0, 0]}]
            rid = c.post("/v1/rides", json=doc).json()["id"]
            r = c.post(f"/v1/rides/{rid}/compile")
            assert r.status_code == 202
            jobs.append(r.json()["id"])
        # an external worker joins on the same database and artifact store
        worker = subprocess.Popen([sys.executable, "-m", "planner.cli", "worker", "--workers", "1"], env=srv.env, cwd=ROOT,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.time() + 60
        while time.time() < deadline:
            states = [j["state"] for j in c.get("/v1/jobs", params={"limit": 500}).json()]
            if states.count("succeeded") >= 5 and "running" in states:
                break
            time.sleep(0.1)
        # kill -9 both, with their compile processes, mid-job
        srv.kill_hard()
        os.killpg(worker.pid, signal.SIGKILL)
        worker.wait()
        from sqlalchemy import select

        from api.db import JobRow, make_engine, sessions
        from api.settings import Settings

        url = srv.env.get("VSS_DATABASE_URL") or Settings(data_dir=srv.data_dir).db_url
        engine = make_engine(url)
        with sessions(engine)() as s:
            abandoned = set(s.scalars(select(JobRow.id).where(JobRow.state == "running")))
        engine.dispose()
        srv.start()  # restart: recovers the dead runners' jobs
        c = srv.client()
        final = [wait_job(c, j, timeout=300) for j in jobs]
    finally:
        srv.stop()
        cleanup()
    for j in final:
        assert j["state"] in ("succeeded", "failed"), j
        if j["state"] == "failed":
            assert j["error"] and j["error"]["message"]
    assert sum(j["state"] == "succeeded" for j in final) >= 95
    # the jobs that were mid-compile when their processes died were retried
    for j in final:
        if j["id"] in abandoned:
            assert j["attempts"] >= 2 and "retried" in (j["note"] or ""), j
    store = srv.data_dir / "artifacts"
    for p in store.rglob("*"):
        if p.is_file():
            assert not p.name.startswith("."), f"leftover temp file {p}"
            assert hashlib.sha256(p.read_bytes()).hexdigest() == p.stem, f"partial artifact {p}"


def _children(pid: int) -> list[int]:
    out = []
    for stat in os.listdir("/proc"):
        if stat.isdigit():
            try:
                fields = open(f"/proc/{stat}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(stat))
    return out


def _alive(pid: int) -> bool:
    try:
        state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.parametrize("how", ["term", "kill_server_only"])
def test_worker_processes_do_not_outlive_the_service(tmp_path, how):
    """Stopped or killed alone, the service leaves no compile processes behind."""
    srv, cleanup = make_server(tmp_path, "sqlite", VSS_WORKERS=2)
    try:
        srv.start()
        c = srv.client()
        rid = c.post("/v1/rides", json=dict(TINY, name="one")).json()["id"]
        assert wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])["state"] == "succeeded"
        workers = [p for p in _children(srv.proc.pid) if "multiprocessing" in open(f"/proc/{p}/cmdline").read()]
        assert workers, "the compile ran in a worker process"
        if how == "term":
            srv.stop()
        else:
            srv.proc.kill()  # SIGKILL to the server process only, not its group
            srv.proc.wait()
        deadline = time.time() + 15
        while time.time() < deadline and any(_alive(p) for p in workers):
            time.sleep(0.2)
        assert not [p for p in workers if _alive(p)]
    finally:
        srv.stop()
        cleanup()
