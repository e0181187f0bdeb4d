"""Job groups over a real server: the in-process runner (SQLite and PostgreSQL), and
procrastinate on PostgreSQL with a real `vss worker` process; the errors of a group."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import httpx
import pytest

from tests.api.conftest import BACKENDS, ROOT, SMALL_RIDE, make_server, wait_job
from tests.api.test_job_limits import LONG

MAX_GROUP_RIDES = 8
MAX_QUEUED_JOBS = 6


def tiny(i: int) -> dict:
    return dict(SMALL_RIDE, name=f"g-{i}", output_rate_hz=50,
                keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.04 + 0.001 * i, 0.01, 1.5, 0, 0, 0]}])


def wait_group(c: httpx.Client, gid: str, timeout: float = 180) -> dict:
    deadline = time.time() + timeout
    while time.time() < deadline:
        g = c.get(f"/v1/job-groups/{gid}")
        assert g.status_code == 200, g.text
        g = g.json()
        if g["done"] == g["total"]:
            return g
        time.sleep(0.2)
    raise AssertionError(f"group {gid} did not finish: {g['counts']}")


@pytest.fixture(scope="module", params=BACKENDS)
def srv(request, tmp_path_factory):
    s, cleanup = make_server(tmp_path_factory.mktemp(f"groups-{request.param}"), request.param, VSS_WORKERS=2,
                             VSS_MAX_GROUP_RIDES=MAX_GROUP_RIDES, VSS_MAX_QUEUED_JOBS=MAX_QUEUED_JOBS)
    s.start()
    yield s
    s.stop()
    cleanup()


def test_a_group_compiles_stored_rides_and_documents_with_the_local_runner(srv):
    c = srv.client()
    ids = [c.post("/v1/rides", json=tiny(i)).json()["id"] for i in range(2)]
    rides = [ids[0], tiny(10), ids[1], ids[0], tiny(11)]  # ids[0] twice: one computation
    r = c.post("/v1/job-groups", json={"name": "library", "rides": rides})
    assert r.status_code == 202, r.text
    created = r.json()
    gid = created["id"]
    assert r.headers["location"] == f"/v1/job-groups/{gid}"
    assert created["total"] == 5 and [j["index"] for j in created["jobs"]] == list(range(5))
    assert created["jobs"][3]["follows"] == created["jobs"][0]["id"]
    g = wait_group(c, gid)
    assert g["state"] == "succeeded" and g["done"] == 5 and g["progress"] == 1.0, g
    assert g["counts"] == {"queued": 0, "running": 0, "succeeded": 5, "failed": 0, "cancelled": 0}
    assert g["finished"] is not None and g["elapsed_s"] >= 0 and g["name"] == "library"
    assert [j["name"] for j in g["jobs"]] == ["g-0", "g-10", "g-1", "g-0", "g-11"]
    assert [j["ride_id"] for j in g["jobs"]] == [ids[0], None, ids[1], ids[0], None]
    assert g["jobs"][3]["track_sha256"] == g["jobs"][0]["track_sha256"]
    for j in g["jobs"]:
        full = c.get(j["url"]).json()
        assert full["group_id"] == gid and full["state"] == "succeeded" and full["report"]["verification"]["ok"]
        track = c.get(j["track_url"])
        assert track.status_code == 200 and track.headers["etag"] == f'"{j["track_sha256"]}"'
    assert {j["id"] for j in c.get(g["jobs_url"]).json()} == {j["id"] for j in g["jobs"]}
    assert gid in [x["id"] for x in c.get("/v1/job-groups").json()]
    # the same library again: every job reuses an artifact, nothing is computed
    again = c.post("/v1/job-groups", json={"rides": rides}).json()
    assert again["state"] == "succeeded" and all(j["reused_from"] for j in again["jobs"])
    # a finished group is deleted with its jobs
    assert c.delete(f"/v1/job-groups/{again['id']}").status_code == 204
    assert c.get(f"/v1/job-groups/{again['id']}").status_code == 404
    assert c.get(again["jobs"][0]["url"]).status_code == 404
    assert c.get(g["jobs"][0]["url"]).status_code == 200  # the other group's jobs stay


def test_cancelling_a_group_stops_its_jobs(srv):
    c = srv.client()
    long = [dict(LONG, name=f"long-{i}", planning={"grid_points": 900 + i}) for i in range(3)]
    g = c.post("/v1/job-groups", json={"rides": long}).json()
    deadline = time.time() + 60
    while c.get(f"/v1/job-groups/{g['id']}").json()["counts"]["running"] == 0:
        assert time.time() < deadline, "no job of the group started"
        time.sleep(0.1)
    r = c.delete(f"/v1/job-groups/{g['id']}")
    assert r.status_code == 200, r.text
    assert r.json()["state"] == "cancelled" and r.json()["counts"]["cancelled"] == 3
    # the workers are free again within seconds
    nxt = c.post("/v1/rides", json=tiny(20)).json()["id"]
    assert wait_job(c, c.post(f"/v1/rides/{nxt}/compile").json()["id"], timeout=60)["state"] == "succeeded"
    assert c.delete(f"/v1/job-groups/{g['id']}").status_code == 204  # now finished: deleted


def _problem(r: httpx.Response, status: int) -> dict:
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    return r.json()


def test_group_errors_name_the_bad_ride_and_record_nothing(srv):
    c = srv.client()
    before = (len(c.get("/v1/jobs", params={"limit": 500}).json()), len(c.get("/v1/job-groups", params={"limit": 100}).json()))
    p = _problem(c.post("/v1/job-groups", json={"rides": []}), 422)
    assert p["errors"][0]["loc"] == "rides"
    p = _problem(c.post("/v1/job-groups", json={"rides": [tiny(i) for i in range(MAX_GROUP_RIDES + 1)]}), 422)
    assert p["errors"] == [{"loc": "rides", "msg": f"{MAX_GROUP_RIDES + 1} rides exceed the service limit of {MAX_GROUP_RIDES} "
                                                   "per group (VSS_MAX_GROUP_RIDES)"}]
    good = c.post("/v1/rides", json=tiny(30)).json()["id"]
    other = srv.vss("keys", "create", "--tenant", "other")
    assert other.returncode == 0, other.stderr
    theirs = srv.client(other.stdout.strip()).post("/v1/rides", json=tiny(31)).json()["id"]
    bad_pose = dict(tiny(32), keyframes=[{"pose": [0, 0, 1e308, 0, 0, 0]}, {"pose": [0, 0, 1.6, 0, 0, 0]}])
    fast = dict(tiny(33), output_rate_hz=5000)
    p = _problem(c.post("/v1/job-groups", json={"rides": [good, bad_pose, "no-such-ride", fast, theirs, 7]}), 422)
    locs = [e["loc"] for e in p["errors"]]
    assert locs[0] == "rides[1].ride.keyframes[0].pose[2]", p
    assert "rides[5]" in locs, p  # neither a ride id nor a document
    # the rides that parse are checked as a single compile or upload checks them, all at once
    p = _problem(c.post("/v1/job-groups", json={"rides": [good, "no-such-ride", fast, theirs, {**tiny(34), "rig": "nope"}]}), 422)
    assert p["errors"] == [
        {"loc": "rides[1].ride_id", "msg": "no ride no-such-ride"},
        {"loc": "rides[2].ride.output_rate_hz", "msg": "5000.0 Hz exceeds the service limit of 2000.0 Hz"},
        {"loc": "rides[3].ride_id", "msg": f"no ride {theirs}"},  # another tenant's ride is not revealed
        {"loc": "rides[4].ride.rig", "msg": "unknown rig"},
    ], p["errors"]
    assert p["detail"].startswith("rides[1].ride_id: no ride no-such-ride (and 3 more)")
    assert c.get("/v1/job-groups/nope").status_code == 404
    after = (len(c.get("/v1/jobs", params={"limit": 500}).json()), len(c.get("/v1/job-groups", params={"limit": 100}).json()))
    assert after == before, "a refused group recorded nothing"


def test_a_group_must_fit_the_queue_quota_as_a_whole(srv):
    c = srv.client()
    before = len(c.get("/v1/jobs", params={"limit": 500}).json())
    rides = [dict(LONG, name=f"q-{i}", planning={"grid_points": 950 + i}) for i in range(MAX_QUEUED_JOBS + 1)]
    r = c.post("/v1/job-groups", json={"rides": rides})
    p = _problem(r, 429)
    assert r.headers["retry-after"] and p["quota"] == MAX_QUEUED_JOBS and f"would add {MAX_QUEUED_JOBS + 1}" in p["detail"], p
    assert len(c.get("/v1/jobs", params={"limit": 500}).json()) == before


@pytest.mark.slow
def test_a_group_through_procrastinate_runs_on_a_vss_worker(tmp_path):
    """PostgreSQL + procrastinate, no runner in the service: a `vss worker` process (as on
    another host) computes every job of the group."""
    s, cleanup = make_server(tmp_path, "postgresql", VSS_JOB_BACKEND="procrastinate", VSS_WORKERS=0, VSS_MAX_QUEUED_JOBS=50)
    worker = None
    try:
        s.start()
        c = s.client()
        rid = c.post("/v1/rides", json=tiny(0)).json()["id"]
        g = c.post("/v1/job-groups", json={"rides": [rid, tiny(1), tiny(2), rid, tiny(3)]})
        assert g.status_code == 202, g.text
        gid = g.json()["id"]
        time.sleep(1.0)
        assert c.get(f"/v1/job-groups/{gid}").json()["state"] == "queued"  # nothing runs without a worker
        worker = subprocess.Popen([sys.executable, "-m", "planner.cli", "worker"], env=s.env, cwd=ROOT, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, start_new_session=True)
        done = wait_group(c, gid, timeout=240)
        # cancelling a group frees the worker: its running computation stops, its queued tasks are skipped
        rides = [dict(LONG, name=f"pl-{i}", planning={"grid_points": 900 + i}) for i in range(2)]
        long = c.post("/v1/job-groups", json={"rides": rides}).json()
        deadline = time.time() + 60
        while c.get(f"/v1/job-groups/{long['id']}").json()["counts"]["running"] == 0:
            assert time.time() < deadline, "no job of the group started"
            time.sleep(0.1)
        cancelled = c.delete(f"/v1/job-groups/{long['id']}").json()
        after = wait_job(c, c.post(f"/v1/rides/{c.post('/v1/rides', json=tiny(9)).json()['id']}/compile").json()["id"], timeout=60)
        import psycopg  # (tests/api shadows the package `api` here: the database is read directly)

        with psycopg.connect(s.env["VSS_DATABASE_URL"]) as db:
            hosts = {w for (w,) in db.execute("SELECT worker FROM jobs WHERE group_id = %s AND follows IS NULL", (gid,))}
    finally:
        if worker is not None and worker.poll() is None:
            os.killpg(worker.pid, signal.SIGTERM)
            worker.wait(timeout=30)
        s.stop()
        cleanup()
    assert done["state"] == "succeeded", done
    assert done["counts"]["succeeded"] == 5 and done["jobs"][3]["follows"] == done["jobs"][0]["id"]
    assert hosts == {f"{os.uname().nodename}:{worker.pid}"}, hosts
    assert cancelled["state"] == "cancelled" and cancelled["counts"]["cancelled"] == 2, cancelled
    assert after["state"] == "succeeded", after
