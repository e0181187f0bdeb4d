"""The service over a real uvicorn process on loopback, on SQLite and on PostgreSQL."""

from __future__ import annotations

import hashlib
import json
import threading

import numpy as np
import pytest

from tests.api.conftest import SMALL_RIDE, wait_job


def test_health_and_openapi(server):
    c = server.client()
    assert c.get("/healthz").json() == {"status": "ok"}
    assert c.get("/readyz").json()["database"] == ("sqlite" if server.extra["backend"] == "sqlite" else "postgresql")
    spec = c.get("/openapi.json").json()
    assert spec["openapi"].startswith("3.1")
    assert {"/v1/rides", "/v1/rides/{ride_id}/compile", "/v1/jobs/{job_id}/track.mcap", "/v1/analysis/ik"} <= set(spec["paths"])
    schema = c.get("/v1/schemas/ride").json()
    assert schema["additionalProperties"] is False


def test_auth_required(server):
    import httpx

    r = httpx.get(f"{server.url}/v1/rides")
    assert r.status_code == 401 and r.headers["content-type"] == "application/problem+json"
    assert r.headers["www-authenticate"] == "Bearer"
    r = httpx.get(f"{server.url}/v1/rides", headers={"Authorization": "Bearer nope"})
    assert r.status_code == 401


def test_create_compile_poll_download_verify(server, tmp_path):
    c = server.client()
    r = c.post("/v1/rides", json=SMALL_RIDE)
    assert r.status_code == 201, r.text
    ride = r.json()
    assert ride["id"] and ride["revision"] == 1 and ride["name"] == "small" and ride["keyframes"][1]["hold"] == 0.2
    assert r.headers["etag"] and r.headers["location"] == f"/v1/rides/{ride['id']}"
    r = c.post(f"/v1/rides/{ride['id']}/compile")
    assert r.status_code == 202
    job = wait_job(c, r.headers["location"].rsplit("/", 1)[-1])
    assert job["state"] == "succeeded", job["error"]
    assert all(0 <= p <= 1 for _, p in job["_seen"]) and job["progress"] == 1.0
    assert job["report"]["verification"]["ok"] is True
    r = c.get(job["track_url"])
    assert r.status_code == 200
    data = r.content
    assert int(r.headers["content-length"]) == len(data) == job["track_bytes"]
    assert r.headers["etag"] == f'"{hashlib.sha256(data).hexdigest()}"' == f'"{job["track_sha256"]}"'
    part = c.get(job["track_url"], headers={"Range": "bytes=10-109"})
    assert part.status_code == 206 and part.content == data[10:110]
    assert c.get(job["track_url"], headers={"If-None-Match": r.headers["etag"]}).status_code == 304
    path = tmp_path / "t.mcap"
    path.write_bytes(data)
    p = server.vss("verify", str(path), "--json")
    assert p.returncode == 0 and json.loads(p.stdout)["ok"] is True
    from rosbags.highlevel import AnyReader

    with AnyReader([path]) as reader:
        n = sum(1 for _ in reader.messages())
    assert n > 4 * job["report"]["samples"]
    # the same revision + rig + planner reuses the artifact
    r = c.post(f"/v1/rides/{ride['id']}/compile")
    again = c.get(r.headers["location"]).json()
    assert again["state"] == "succeeded" and again["reused_from"] == job["id"] and again["track_sha256"] == job["track_sha256"]


def test_lost_update_and_revisions(server):
    c = server.client()
    r = c.post("/v1/rides", json=SMALL_RIDE)
    rid, tag1 = r.json()["id"], r.headers["etag"]
    doc = dict(SMALL_RIDE, name="small-2")
    r = c.put(f"/v1/rides/{rid}", json=doc, headers={"If-Match": tag1})
    assert r.status_code == 200 and r.json()["revision"] == 2 and r.headers["etag"] != tag1
    stale = c.put(f"/v1/rides/{rid}", json=dict(SMALL_RIDE, name="lost"), headers={"If-Match": tag1})
    assert stale.status_code == 412 and stale.json()["current_revision"] == 2
    assert c.get(f"/v1/rides/{rid}").json()["name"] == "small-2"
    assert c.get(f"/v1/rides/{rid}/revisions/1").json()["name"] == "small"
    assert c.delete(f"/v1/rides/{rid}", headers={"If-Match": tag1}).status_code == 412
    assert c.delete(f"/v1/rides/{rid}", headers={"If-Match": r.headers["etag"]}).status_code == 204
    assert c.get(f"/v1/rides/{rid}").status_code == 404


def test_pagination(server):
    c = server.client()
    for i in range(3):
        c.post("/v1/rides", json=dict(SMALL_RIDE, name=f"page-{i}"))
    first = c.get("/v1/rides", params={"limit": 2}).json()
    assert len(first["items"]) == 2 and first["next_offset"] == 2 and first["total"] >= 3
    second = c.get("/v1/rides", params={"limit": 2, "offset": first["next_offset"]}).json()
    assert {i["id"] for i in first["items"]}.isdisjoint(i["id"] for i in second["items"])


def test_tenant_isolation(server):
    a = server.client()
    p = server.vss("keys", "create", "--tenant", "other-studio")
    assert p.returncode == 0, p.stderr
    b = server.client(p.stdout.strip())
    rid = a.post("/v1/rides", json=SMALL_RIDE).json()["id"]
    job = a.post(f"/v1/rides/{rid}/compile").headers["location"].rsplit("/", 1)[-1]
    for path in (f"/v1/rides/{rid}", f"/v1/jobs/{job}", f"/v1/jobs/{job}/track.mcap", f"/v1/rides/{rid}/revisions/1"):
        assert b.get(path).status_code == 404, path
    assert b.post(f"/v1/rides/{rid}/compile").status_code == 404
    assert b.put(f"/v1/rides/{rid}", json=SMALL_RIDE, headers={"If-Match": "*"}).status_code == 404
    assert b.delete(f"/v1/rides/{rid}", headers={"If-Match": "*"}).status_code == 404
    assert b.delete(f"/v1/jobs/{job}").status_code == 404
    assert rid not in {i["id"] for i in b.get("/v1/rides").json()["items"]}
    assert job not in {j["id"] for j in b.get("/v1/jobs").json()}
    rig = a.post("/v1/rigs", json=_custom_rig(a))
    assert rig.status_code == 201, rig.text
    assert b.get(f"/v1/rigs/{rig.json()['id']}").status_code == 404
    assert b.post("/v1/rides", json=dict(SMALL_RIDE, rig=rig.json()["id"])).status_code == 422
    assert a.post("/v1/rides", json=dict(SMALL_RIDE, rig=rig.json()["id"])).status_code == 201


def _custom_rig(c):
    doc = c.get("/v1/rigs/williams2007").json()
    doc.pop("id"), doc.pop("builtin")
    doc["name"] = "studio-a-rig"
    doc["mass_kg"] = 120.0
    return doc


def test_body_size_limit(server):
    c = server.client()
    big = dict(SMALL_RIDE, description="x" * 300_000)
    r = c.post("/v1/rides", json=big)
    assert r.status_code == 413 and r.headers["content-type"] == "application/problem+json"


@pytest.mark.parametrize(
    "doc, status, words",
    [
        (dict(SMALL_RIDE, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [1, 2]}]), 422, "keyframes[1].pose"),
        (dict(SMALL_RIDE, rig="/etc/passwd"), 422, "neither built-in"),
        (dict(SMALL_RIDE, output_rate_hz=5000), 422, "output_rate_hz"),
        (dict(SMALL_RIDE, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}] + [{"pose": [0.001 * i, 0, 1.5, 0, 0, 0]} for i in range(1, 120)]), 422, "service limit"),
        (dict(SMALL_RIDE, colour="red"), 422, "colour"),
        # (a run with some keyframes timed: refused as it is read, not as a failed job)
        (dict(SMALL_RIDE, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.1, 0, 1.5, 0, 0, 0], "t": 1.0},
                                     {"pose": [0.1, 0.1, 1.5, 0, 0, 0]}]), 422, "keyframes[2].t: keyframes [1] have a time"),
    ],
)
def test_bad_rides_are_problems_not_500s(server, doc, status, words):
    r = server.client().post("/v1/rides", json=doc)
    assert r.status_code == status, r.text
    body = r.json()
    assert r.headers["content-type"] == "application/problem+json" and words in json.dumps(body)


@pytest.mark.parametrize("kf2, loc, words", [
    ({"pose": [0.1, 0.1, 1.5, 0, 0, 0]}, "keyframes[2].t", "keyframes [1] have a time and [2] do not"),
    ({"pose": [0.1, 0.1, 1.5, 0, 0, 0], "t": 0.5}, "keyframes[2].t", "times must not decrease"),
])
def test_a_rides_own_check_names_the_field_it_is_about(server, kf2, loc, words):
    """A check of the whole ride (a model validator) names the keyframe field it found wrong, as
    the CLI does (`vss compile` prints its line): `loc` and the detail start with it."""
    doc = dict(SMALL_RIDE, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.1, 0, 1.5, 0, 0, 0], "t": 1.0}, kf2])
    r = server.client().post("/v1/rides", json=doc)
    assert r.status_code == 422, r.text
    body = r.json()
    assert body["errors"][0]["loc"] == loc and body["detail"].startswith(f"{loc}: ") and words in body["detail"]


def test_infeasible_ride_fails_with_a_report(server):
    c = server.client()
    doc = dict(SMALL_RIDE, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.4, 0.1, 1.7, 10, 5, 0], "t": 0.2}])
    rid = c.post("/v1/rides", json=doc).json()["id"]
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])
    assert job["state"] == "failed" and job["track_url"] is None
    rep = job["error"]["report"]
    assert rep["min_feasible_duration_s"] > 0.2 and rep["keyframe"] == 1 and rep["segment"] == 0
    assert c.get(f"/v1/jobs/{job['id']}/track.mcap").status_code == 409


def test_cancel(server):
    c = server.client()
    doc = dict(SMALL_RIDE, name="long", output_rate_hz=1000, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]},
               {"motion": "sine", "duration": 60, "amplitude": [0, 0, 0.2, 5, 0, 0], "omega_rad_s": [0, 0, 1, 1, 0, 0]}])
    rid = c.post("/v1/rides", json=doc).json()["id"]
    jid = c.post(f"/v1/rides/{rid}/compile").json()["id"]
    r = c.delete(f"/v1/jobs/{jid}")
    assert r.status_code == 200 and r.json()["state"] == "cancelled"
    assert wait_job(c, jid)["state"] == "cancelled"
    assert c.delete(f"/v1/jobs/{jid}").status_code == 204  # a finished job is deleted
    assert c.get(f"/v1/jobs/{jid}").status_code == 404 and c.delete(f"/v1/jobs/{jid}").status_code == 404


def test_a_long_poll_answers_when_the_job_finishes(server):
    """`wait_s`: one request sees the job from queued to its end (without it the same GET would
    answer at once, queued or running); a finished job, or one cancelled meanwhile, answers at
    once; a wait beyond the bound, or negative, is a 422 naming the parameter."""
    c = server.client()
    rid = c.post("/v1/rides", json=dict(SMALL_RIDE, name="long poll")).json()["id"]
    jid = c.post(f"/v1/rides/{rid}/compile").json()["id"]
    assert c.get(f"/v1/jobs/{jid}").json()["state"] in ("queued", "running")  # (a compile takes seconds)
    job = c.get(f"/v1/jobs/{jid}", params={"wait_s": 30}, timeout=60).json()
    assert job["state"] == "succeeded" and job["track_sha256"], job
    assert c.get(f"/v1/jobs/{jid}", params={"wait_s": 30}).json() == job
    doc = dict(SMALL_RIDE, name="long poll, cancelled", output_rate_hz=1000, keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0]},
               {"motion": "sine", "duration": 60, "amplitude": [0, 0, 0.2, 5, 0, 0], "omega_rad_s": [0, 0, 1, 1, 0, 0]}])
    long = c.post(f"/v1/rides/{c.post('/v1/rides', json=doc).json()['id']}/compile").json()["id"]
    threading.Timer(1.0, lambda: server.client().delete(f"/v1/jobs/{long}")).start()
    assert c.get(f"/v1/jobs/{long}", params={"wait_s": 30}, timeout=60).json()["state"] == "cancelled"
    for bad in (31, -1, "soon"):
        r = c.get(f"/v1/jobs/{jid}", params={"wait_s": bad})
        assert r.status_code == 422 and "wait_s" in r.text, r.text
    assert c.get("/v1/jobs/nope", params={"wait_s": 1}).status_code == 404


def test_analysis_matches_the_paper(server):
    c = server.client()
    ik = c.post("/v1/analysis/ik", json={"pose": [0.2, 0.6, 1.5, 15, 10, 5]}).json()
    np.testing.assert_allclose(ik["lengths_m"], [2.1224, 2.1153, 2.8805, 3.0514, 2.5667, 3.0092, 1.3142, 1.7152, 1.618], atol=5e-5)
    fk = c.post("/v1/analysis/fk", json={"lengths": ik["lengths_m"]}).json()
    assert fk["pose"]["alpha_deg"] == pytest.approx(15) and fk["residual_m"] < 1e-9
    t = c.post("/v1/analysis/tensions", json={"pose": [0.2, 0.6, 1.5, 15, 10, 5], "method": "lower", "lower": [50, 50, 50]}).json()
    np.testing.assert_allclose(t["tensions_N"][:6], [408.0, 439.76, 216.85, 186.81, 381.99, 173.33], atol=0.006)
    f = c.post("/v1/analysis/feasibility", json={"pose": [0.2, 0.6, 1.5, 15, 10, 5], "margin_N": 10}).json()
    assert f["feasible"] is True and f["tension_margin_N"] > 10
    bad = c.post("/v1/analysis/fk", json={"lengths": [9] * 9})
    assert bad.status_code == 422 and "residual" in bad.json()["detail"]


def test_cors_for_the_authoring_tool(server):
    import httpx

    pre = httpx.options(f"{server.url}/v1/rides", headers={"Origin": "http://authoring.test", "Access-Control-Request-Method": "POST",
                                                        "Access-Control-Request-Headers": "authorization,content-type"})
    assert pre.status_code == 200 and pre.headers["access-control-allow-origin"] == "http://authoring.test"
    r = server.client().get("/v1/rides", headers={"Origin": "http://authoring.test"})
    assert r.headers["access-control-allow-origin"] == "http://authoring.test" and "ETag" in r.headers["access-control-expose-headers"]
    other = httpx.options(f"{server.url}/v1/rides", headers={"Origin": "http://evil.test", "Access-Control-Request-Method": "POST"})
    assert "access-control-allow-origin" not in other.headers


def test_workspace_job(server, tmp_path):
    """A workspace map runs as a job in a worker process: summary as the report, PNG plot,
    the same request reused; bad requests are problems; the map equals the CLI's."""
    c = server.client()
    body = {"grid": 12, "accel_m_s2": 1.0, "orientation_deg": [10, 0, 0]}
    r = c.post("/v1/rigs/williams2007/workspace", json=body)
    assert r.status_code == 202, r.text
    assert r.json()["kind"] == "workspace" and r.json()["ride_id"] is None
    job = wait_job(c, r.headers["location"].rsplit("/", 1)[-1])
    assert job["state"] == "succeeded", job["error"]
    assert job["params"]["grid"] == 12 and job["track_url"] is None and job["plot_url"] == f"/v1/jobs/{job['id']}/workspace.png"
    rep = job["report"]
    assert rep["grid"] == [12, 12, 12] and rep["accel_m_s2"] == 1.0 and 0 < rep["volume_m3"] <= rep["wrench_feasible_volume_m3"]
    png = c.get(job["plot_url"])
    assert png.status_code == 200 and png.headers["content-type"] == "image/png" and png.content[:4] == b"\x89PNG"
    assert png.headers["etag"] == f'"{hashlib.sha256(png.content).hexdigest()}"'
    assert c.get(f"/v1/jobs/{job['id']}/track.mcap").status_code == 404
    cli = json.loads(server.vss("workspace", "--grid", "12", "--accel", "1", "--orientation", "10", "0", "0", "--plot", "-", "--json").stdout)
    assert cli["volume_m3"] == rep["volume_m3"] and cli["failing_points"] == rep["failing_points"]
    again = c.get(c.post("/v1/rigs/williams2007/workspace", json=body).headers["location"]).json()
    assert again["state"] == "succeeded" and again["reused_from"] == job["id"]
    assert [j["id"] for j in c.get("/v1/jobs", params={"kind": "workspace"}).json()] == [job["id"], again["id"]]
    assert c.post("/v1/rigs/williams2007/workspace", json={"grid": 0}).status_code == 422
    assert c.post("/v1/rigs/williams2007/workspace", json={"grid": 500}).status_code == 422
    assert c.post("/v1/rigs/williams2007/workspace", json={"grid": 10, "speed": 1}).status_code == 422
    assert c.post("/v1/rigs/nope/workspace", json={"grid": 10}).status_code == 404
    assert c.post("/v1/rigs/williams2007/workspace", json={"grid": 4, "bounds_m": [[0, 1], [1, 0], [0, 1]]}).status_code == 422


def test_an_edited_ride_recompiles_from_the_workers_cache_to_the_cold_bytes(server):
    """Issue 17: after an edit the worker replans only what changed (the report says what its
    cache served; the planned segments are on disk, shared by the host's workers), and the track
    is byte-identical to a compile without any cache."""
    import copy

    from planner.export import bundle_mcap_bytes
    from planner.model.ride import RideFile
    from planner.pipeline import compile_ride

    doc = {**SMALL_RIDE, "name": "edited", "keyframes": [
        {"pose": [0, 0, 1.5, 0, 0, 0]},
        {"pose": [0.1, 0.05, 1.55, 2, 1, 0]},
        {"pose": [0.15, -0.05, 1.6, -2, 2, 1], "t": 5.0, "stop": True},
        {"pose": [-0.1, 0.1, 1.45, 3, -2, 2]},
        {"pose": [0, 0, 1.5, 0, 0, 0], "t": 10.0},
    ]}
    c = server.client()
    r = c.post("/v1/rides", json=doc)
    rid, tag = r.json()["id"], r.headers["etag"]
    first = wait_job(c, c.post(f"/v1/rides/{rid}/compile").headers["location"].rsplit("/", 1)[-1])
    assert first["state"] == "succeeded", first["error"]
    edited = copy.deepcopy(doc)
    edited["keyframes"][3]["pose"][0] = -0.12  # the second planned move only
    assert c.put(f"/v1/rides/{rid}", json=edited, headers={"If-Match": tag}).status_code == 200
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").headers["location"].rsplit("/", 1)[-1])
    assert job["state"] == "succeeded", job["error"]
    assert job["report"]["cache"]["hits"] >= 1  # at least the unchanged first move
    stages = job["report"]["timings_s"]  # where the job's time went
    assert set(stages) == {"segments_and_timing", "sampling_and_tensions", "verification", "export", "store", "total"}
    assert all(v >= 0 for v in stages.values())
    assert stages["total"] >= sum(v for k, v in stages.items() if k != "total") - 1e-3  # (one after the other, in the worker)
    # (the track's sha256 below is resumed from the unchanged prefix of the first compile's)
    cold = bundle_mcap_bytes(compile_ride(RideFile.model_validate(edited)).bundle)
    assert hashlib.sha256(cold).hexdigest() == job["track_sha256"]
    assert list((server.data_dir / "cache").glob("??/*.pkl"))  # beside the artifacts, not among them
