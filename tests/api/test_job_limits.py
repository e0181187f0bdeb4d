"""Issue 16 over a real server: every accepted job has a bounded cost and tells the truth.

One worker process, a 3 s lease, a 6 s wall-time limit, 3 s of track at most, 3 queued
computations per tenant. The long ride plans two segments on a 1000-point grid (about 12 s of
jerk-limited timing each on one core with planner 0.10.0's warm LPs, 40 s before, 4.5 s on the
quick machine of 2026-12-25; with no progress report in between), in one thread: the two in
turn (two threads planned them side by side in 4.5 s there, inside the 6 s limit)."""

from __future__ import annotations

import concurrent.futures as cf
import time

import pytest

from tests.api.conftest import BACKENDS, SMALL_RIDE, make_server, wait_job

pytestmark = pytest.mark.slow  # long computations on purpose (the container's fast suite leaves them out)
MAX_SECONDS = 6
LONG = dict(SMALL_RIDE, name="long", planning={"grid_points": 1000},
            keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.3, 0.2, 1.8, 10, 5, 0]}, {"pose": [-0.2, 0.1, 1.6, -5, 0, 5], "stop": True},
                       {"pose": [0.2, -0.1, 1.7, 5, 0, 5]}, {"pose": [0, 0, 1.5, 0, 0, 0]}])


def tiny(i: int) -> dict:
    return dict(SMALL_RIDE, name=f"tiny-{i}", output_rate_hz=50,
                keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.05 + 0.001 * i, 0.0, 1.5, 0, 0, 0]}])


@pytest.fixture(scope="module", params=BACKENDS)
def tight(request, tmp_path_factory):
    srv, cleanup = make_server(tmp_path_factory.mktemp(f"tight-{request.param}"), request.param, VSS_WORKERS=1, VSS_JOB_LEASE_S=3,
                               VSS_JOB_MAX_SECONDS=MAX_SECONDS, VSS_MAX_RIDE_DURATION_S=3, VSS_MAX_QUEUED_JOBS=3, VSS_THREADS=1)
    srv.extra["backend"] = request.param
    srv.start()
    yield srv
    srv.stop()
    cleanup()


def _submit(c, doc) -> str:
    rid = c.post("/v1/rides", json=doc)
    assert rid.status_code == 201, rid.text
    r = c.post(f"/v1/rides/{rid.json()['id']}/compile")
    assert r.status_code == 202, r.text
    return r.json()["id"]


def _wait_running(c, jid: str, timeout: float = 60) -> dict:
    deadline = time.time() + timeout
    while time.time() < deadline:
        j = c.get(f"/v1/jobs/{jid}").json()
        if j["state"] != "queued":
            return j
        time.sleep(0.1)
    raise AssertionError(f"job {jid} never started")


def test_planned_duration_is_bounded_before_sampling(tight):
    """Planned stops count: the old check summed only t, hold and sine durations (0 s here)."""
    stops = [{"pose": [0.3 * (i % 2), 0.2 * (i % 2), 1.5 + 0.2 * (i % 2), 10 * (i % 2), 0, 0], "stop": True} for i in range(1, 7)]
    doc = dict(SMALL_RIDE, name="many-stops", keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, *stops])
    c = tight.client()
    job = wait_job(c, _submit(c, doc), timeout=180)
    assert job["state"] == "failed", job
    err = job["error"]
    assert err["error"] == "BudgetExceeded" and err["planned_duration_s"] > 3 and "over the limit of 3 s" in err["message"], err
    assert job["progress"] < 0.5, "refused before sampling"


def test_a_silent_long_computation_keeps_its_lease_and_meets_its_wall_time(tight):
    """No progress report for twice the 3 s lease: heartbeats keep the job (attempt 1,
    never 'went silent'); the wall-time limit fails it with the reason, and the computation
    stops (the next job runs right after)."""
    c = tight.client()
    jid = _submit(c, LONG)
    job = wait_job(c, jid, timeout=MAX_SECONDS + 60)
    assert job["state"] == "failed" and job["error"]["error"] == "TimeLimit", job
    assert job["attempts"] == 1 and not job["note"], job
    ended = time.time()
    nxt = wait_job(c, _submit(c, tiny(1)), timeout=60)
    assert nxt["state"] == "succeeded", nxt["error"]
    assert time.time() - ended < 45, "the failed job's computation held the only worker"


def test_cancel_stops_the_computation_within_seconds(tight):
    c = tight.client()
    jid = _submit(c, dict(LONG, name="long-cancelled"))
    assert _wait_running(c, jid)["state"] == "running"
    time.sleep(2)
    t0 = time.time()
    assert c.delete(f"/v1/jobs/{jid}").json()["state"] == "cancelled"
    nxt = wait_job(c, _submit(c, tiny(2)), timeout=60)
    assert nxt["state"] == "succeeded", nxt["error"]
    assert time.time() - t0 < 45, "the cancelled computation held the only worker"


def test_equal_compiles_share_one_computation(tight):
    c = tight.client()
    rid = c.post("/v1/rides", json=tiny(3)).json()["id"]
    with cf.ThreadPoolExecutor(20) as ex:
        resp = list(ex.map(lambda _: tight.client().post(f"/v1/rides/{rid}/compile"), range(20)))
    assert [r.status_code for r in resp] == [202] * 20
    jobs = [wait_job(c, r.json()["id"]) for r in resp]
    assert {j["state"] for j in jobs} == {"succeeded"}
    assert len({j["track_sha256"] for j in jobs}) == 1
    computed = [j for j in jobs if j["follows"] is None and j["reused_from"] is None]
    assert len(computed) == 1, [(j["follows"], j["reused_from"]) for j in jobs]
    assert all(j["follows"] == computed[0]["id"] or j["reused_from"] == computed[0]["id"] for j in jobs if j is not computed[0])


def test_cancelling_a_shared_computation_hands_it_to_the_waiting_job(tight):
    c = tight.client()
    doc = dict(LONG, name="shared", planning={"grid_points": 300},
               keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.15, 0.1, 1.6, 5, 2, 0]}, {"pose": [-0.1, 0.05, 1.55, -3, 0, 2]}])
    rid = c.post("/v1/rides", json=doc).json()["id"]
    lead = c.post(f"/v1/rides/{rid}/compile").json()
    follower = c.post(f"/v1/rides/{rid}/compile").json()
    assert follower["follows"] == lead["id"]
    _wait_running(c, lead["id"])
    assert c.delete(f"/v1/jobs/{lead['id']}").json()["state"] == "cancelled"
    done = wait_job(c, follower["id"], timeout=120)
    assert done["state"] == "succeeded", done["error"]
    assert "took over" in done["note"] and done["attempts"] == 1
    assert c.get(f"/v1/jobs/{lead['id']}").json()["state"] == "cancelled"


def test_queued_computations_per_tenant_are_bounded(tight):
    c = tight.client()
    ids = [_submit(c, dict(LONG, name=f"q{i}", planning={"grid_points": 990 + i})) for i in range(3)]
    try:
        rid = c.post("/v1/rides", json=dict(LONG, name="q-over", planning={"grid_points": 999})).json()["id"]
        over = c.post(f"/v1/rides/{rid}/compile")
        assert over.status_code == 429 and over.headers["retry-after"] and over.headers["content-type"] == "application/problem+json"
        # sharing a queued computation costs nothing: allowed
        same = c.post(f"/v1/rides/{c.get(f'/v1/jobs/{ids[0]}').json()['ride_id']}/compile")
        assert same.status_code == 202 and same.json()["follows"] == ids[0]
        ids.append(same.json()["id"])
    finally:
        for j in ids:
            c.delete(f"/v1/jobs/{j}")
    for j in ids:
        assert wait_job(c, j)["state"] == "cancelled"


@pytest.fixture
def small_store(tmp_path):
    srv, cleanup = make_server(tmp_path, "sqlite", VSS_WORKERS=1, VSS_MAX_ARTIFACT_BYTES=2**20)
    srv.start()
    yield srv
    srv.stop()
    cleanup()


def _hold(name: str, z: float) -> dict:
    return dict(SMALL_RIDE, name=name, output_rate_hz=1000, keyframes=[{"pose": [0, 0, z, 0, 0, 0], "hold": 8.0}])


def test_artifact_quota_and_deleting_frees_the_store(small_store):
    c = small_store.client()
    store = small_store.data_dir / "artifacts"
    r1 = c.post("/v1/rides", json=_hold("a", 1.5))
    same = c.post("/v1/rides", json=_hold("a", 1.5))  # the same document: its compile reuses the artifact
    j1 = wait_job(c, c.post(f"/v1/rides/{r1.json()['id']}/compile").json()["id"])
    assert j1["state"] == "succeeded" and 2**19 < j1["track_bytes"] < 2**20, j1
    js = wait_job(c, c.post(f"/v1/rides/{same.json()['id']}/compile").json()["id"])
    assert js["reused_from"] == j1["id"]
    files = lambda: sorted(p.name for p in store.rglob("*.mcap"))  # noqa: E731
    assert files() == [f"{j1['track_sha256']}.mcap"]
    r2 = c.post("/v1/rides", json=_hold("b", 1.6)).json()
    j2 = wait_job(c, c.post(f"/v1/rides/{r2['id']}/compile").json()["id"])
    assert j2["state"] == "failed" and j2["error"]["error"] == "QuotaExceeded", j2
    assert files() == [f"{j1['track_sha256']}.mcap"]
    # deleting one of the two rides keeps the shared artifact, deleting the other frees it
    assert c.delete(f"/v1/rides/{r1.json()['id']}", headers={"If-Match": r1.headers["etag"]}).status_code == 204
    assert c.get(f"/v1/jobs/{j1['id']}").status_code == 404 and files() == [f"{j1['track_sha256']}.mcap"]
    assert c.delete(f"/v1/rides/{same.json()['id']}", headers={"If-Match": same.headers["etag"]}).status_code == 204
    assert files() == []
    j3 = wait_job(c, c.post(f"/v1/rides/{r2['id']}/compile").json()["id"])
    assert j3["state"] == "succeeded", j3["error"]
    # deleting a finished job frees its artifact too
    assert c.delete(f"/v1/jobs/{j3['id']}").status_code == 204 and files() == []
