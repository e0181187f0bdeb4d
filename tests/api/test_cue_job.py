"""POST /v1/cue: telemetry → a cue job in a worker: a new ride and its verified track (issue 19)."""

import base64

import pytest

from tests.api.conftest import make_server, wait_job
from tests.conftest import ROOT

TELEMETRY = ROOT / "rides" / "telemetry"


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    srv, cleanup = make_server(tmp_path_factory.mktemp("srv-cue"), "sqlite")
    srv.start()
    yield srv
    srv.stop()
    cleanup()


def _short_csv(seconds=6.0):
    lines = (TELEMETRY / "car_lap.csv").read_text().splitlines()
    return "\n".join(lines[:2] + lines[2 + 1300:2 + 1300 + int(seconds * 100)]) + "\n"  # braking, from a wall clock


def test_cue_job_makes_a_ride_and_its_verified_track(server):
    c = server.client()
    r = c.post("/v1/cue", json={"name": "braking cue", "format": "csv", "telemetry": _short_csv(), "output_rate_hz": 200})
    assert r.status_code == 202, r.text
    assert r.json()["kind"] == "cue" and "telemetry" not in r.json()["params"]
    job = wait_job(c, r.headers["location"].rsplit("/", 1)[-1], timeout=300)
    assert job["state"] == "succeeded", job["error"]
    rep = job["report"]
    assert rep["verification"]["ok"] and rep["scorecard"]["scale"] > 0 and rep["duration_s"] == pytest.approx(5.99)
    ride = c.get(f"/v1/rides/{job['ride_id']}")
    assert ride.status_code == 200 and ride.json()["name"] == "braking cue" and ride.json()["keyframes"][1]["motion"] == "samples"
    mcap = c.get(job["track_url"])
    assert mcap.status_code == 200 and mcap.content[:8] == b"\x89MCAP0\r\n" and b"/vss/cue/rider" in mcap.content
    assert [j["id"] for j in c.get("/v1/jobs", params={"kind": "cue"}).json()] == [job["id"]]


def test_cue_job_errors_are_problems(server):
    c = server.client()
    bad = c.post("/v1/cue", json={"name": "x", "format": "csv", "telemetry": "t_s,fx_m_s2,fy_m_s2,fz_m_s2\n0,0,0,9.81\n"})
    assert bad.status_code == 422 and "missing columns: the angular velocity" in bad.json()["detail"]
    junk = c.post("/v1/cue", json={"name": "x", "format": "mcap", "telemetry": "not base64!"})
    assert junk.status_code == 422 and "base64" in junk.json()["detail"]
    notmcap = c.post("/v1/cue", json={"name": "x", "format": "mcap", "telemetry": base64.b64encode(b"nope").decode()})
    assert notmcap.status_code == 422 and "not a readable MCAP" in notmcap.json()["detail"]
    assert c.post("/v1/cue", json={"name": "x", "format": "csv", "telemetry": _short_csv(), "method": "lqr"}).status_code == 422
    assert c.post("/v1/cue", json={"name": "x", "format": "csv", "telemetry": _short_csv(), "speed": 1}).status_code == 422
