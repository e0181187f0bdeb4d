"""Issue 16 over a real server: no non-finite number gets in, rides cannot loosen the machine,
nine cables, stored rides the stricter validation refuses are flagged, HTTP details."""

from __future__ import annotations

import hashlib
import json
import socket

import httpx
import pytest

from tests.api.conftest import SMALL_RIDE, wait_job

NAN, INF = float("nan"), float("inf")


def _post_raw(server, path: str, doc) -> httpx.Response:
    """JSON with NaN / Infinity literals (what Python's json writes and parses): the body an
    unlucky client sends."""
    body = json.dumps(doc, allow_nan=True)
    return server.client().post(path, content=body, headers={"Content-Type": "application/json"})


def _rig(server, **over) -> dict:
    doc = server.client().get("/v1/rigs/williams2007").json()
    doc.pop("id"), doc.pop("builtin")
    doc.update(name=f"rig-{hashlib.sha1(json.dumps(over, default=str).encode()).hexdigest()[:8]}", **over)
    return doc


def _sine(**over) -> dict:
    return {"motion": "sine", "duration": 4, "amplitude": [0, 0, 0.05, 0, 0, 0], "omega_rad_s": [0, 0, 1, 0, 0, 0], **over}


START = {"pose": [0, 0, 1.5, 0, 0, 0]}
BAD_RIDES = [
    ({"keyframes": [START, {"pose": [NAN, 0, 1.6, 0, 0, 0]}]}, "keyframes[1].pose[0]"),
    ({"keyframes": [START, {"pose": [0, 0, 1e308, 0, 0, 0]}]}, "keyframes[1].pose"),
    ({"keyframes": [START, _sine(amplitude=[0, 0, INF, 0, 0, 0])]}, "keyframes[1].amplitude[2]"),
    ({"keyframes": [START, _sine(omega_rad_s=[0, 0, NAN, 0, 0, 0])]}, "keyframes[1].omega_rad_s[2]"),
    ({"keyframes": [START, {"pose": [0, 0, 1.6, 0, 0, 0], "hold": INF}]}, "keyframes[1].hold"),
    ({"limits": {"tension_min_N": NAN}}, "limits.tension_min_N"),
    ({"limits": {"tension_min_N": -5}}, "limits.tension_min_N"),
    ({"limits": {"cable_speed_max_m_s": INF}}, "limits.cable_speed_max_m_s"),
    ({"planning": {"tension_reference_N": NAN}}, "planning.tension_reference_N"),
    ({"planning": {"tension_margin_N": INF}}, "planning.tension_margin_N"),
    ({"planning": {"grid_points": 2000}}, "planning.grid_points"),
    ({"output_rate_hz": NAN}, "output_rate_hz"),
    # a ride may only tighten the rig's limits (the ride: accel 30, jerk 2000)
    ({"limits": {"cable_accel_max_m_s2": 30, "cable_jerk_max_m_s3": 2000}}, "limits.cable_accel_max_m_s2"),
    ({"limits": {"tension_min_N": 5}}, "limits.tension_min_N"),
    ({"safety": {"envelope_scale": 2}}, "safety"),
]


@pytest.mark.parametrize("over, loc", BAD_RIDES, ids=[loc for _, loc in BAD_RIDES])
def test_rides_with_bad_numbers_are_422_naming_the_field(server, over, loc):
    r = _post_raw(server, "/v1/rides", SMALL_RIDE | over)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"] == "application/problem+json"
    assert loc in [e["loc"] for e in r.json()["errors"]] or r.json()["errors"][0]["loc"].startswith(loc), r.json()


@pytest.mark.parametrize("cables", [6, 8, 10, 12])
def test_rigs_without_nine_cables_are_422_not_500(server, cables):
    doc = _rig(server)
    base = doc["cables"]
    doc["cables"] = (base * 2)[:cables] if cables <= 9 else base + [
        {"anchor_m": [1.0 + 0.1 * i, 1.0, 3.0], "attachment_m": [0.1, 0.1 * i, 0.0]} for i in range(cables - 9)]
    with server.client() as c:
        r = c.post("/v1/rigs", json=doc)
        assert r.status_code == 422 and r.headers["content-type"] == "application/problem+json", r.text
        assert "9 cables" in r.json()["detail"] and f"this rig has {cables}" in r.json()["detail"]
        assert c.get("/healthz").status_code == 200  # the same connection still serves


@pytest.mark.parametrize("over, loc", [
    ({"limits": {"tension_max_N": INF}}, "limits.tension_max_N"), ({"offload_force_N": INF}, "offload_force_N"),
    ({"mass_kg": NAN}, "mass_kg"), ({"ride_limits_widest": {"cable_jerk_max_m_s3": 10}}, "ride_limits_widest.cable_jerk_max_m_s3"),
])
def test_rigs_with_bad_numbers_are_422(server, over, loc):
    doc = _rig(server)
    for k, v in over.items():
        doc[k] = doc[k] | v if isinstance(v, dict) and isinstance(doc.get(k), dict) else v
    r = _post_raw(server, "/v1/rigs", doc)
    assert r.status_code == 422 and loc in json.dumps(r.json()), r.text


def test_workspace_and_analysis_refuse_non_finite_numbers(server):
    r = _post_raw(server, "/v1/rigs/williams2007/workspace", {"grid": 4, "bounds_m": [[-1e308, 1e308], [0, 1], [0, 1]]})
    assert r.status_code == 422 and "bounds_m" in r.text
    r = _post_raw(server, "/v1/analysis/tensions", {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "method": "qp", "reference_N": NAN})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == "reference_N", r.text
    r = _post_raw(server, "/v1/analysis/fk", {"lengths": [INF] * 9})
    assert r.status_code == 422, r.text


def test_a_rig_may_allow_wider_ride_limits(server):
    c = server.client()
    rig = c.post("/v1/rigs", json=_rig(server, ride_limits_widest={"cable_jerk_max_m_s3": 80.0}))
    assert rig.status_code == 201, rig.text
    ok = c.post("/v1/rides", json=SMALL_RIDE | {"rig": rig.json()["id"], "limits": {"cable_jerk_max_m_s3": 80.0}})
    assert ok.status_code == 201, ok.text
    too = c.post("/v1/rides", json=SMALL_RIDE | {"rig": rig.json()["id"], "limits": {"cable_jerk_max_m_s3": 81.0}})
    assert too.status_code == 422 and "up to 80.0" in too.text


def _store_raw(server, doc: dict) -> str:
    """A ride stored as an older, laxer service stored it (bypassing today's validation)."""
    from api.db import RideRevision, RideRow, Tenant, make_engine, sessions
    from api.settings import Settings
    from sqlalchemy import select

    url = server.env.get("VSS_DATABASE_URL") or Settings(data_dir=server.data_dir).db_url
    engine = make_engine(url)
    try:
        with sessions(engine)() as s:
            tenant = s.scalar(select(Tenant).where(Tenant.name == "default"))
            row = RideRow(tenant_id=tenant.id, revision=1)
            s.add(row)
            s.flush()
            s.add(RideRevision(ride_id=row.id, revision=1, doc=doc, sha256="0" * 64))
            s.commit()
            return row.id
    finally:
        engine.dispose()


def test_stored_rides_that_validation_now_refuses_are_flagged_and_fixable(server):
    c = server.client()
    loose = dict(SMALL_RIDE, name="old-loose", limits={"cable_jerk_max_m_s3": 2000.0})
    rid = _store_raw(server, loose)
    got = c.get(f"/v1/rides/{rid}")
    assert got.status_code == 200 and got.json()["problems"][0]["loc"] == "limits.cable_jerk_max_m_s3"
    listed = {i["id"]: i for i in c.get("/v1/rides", params={"limit": 100}).json()["items"]}
    assert listed[rid]["problems"] and listed[rid]["limits"]["cable_jerk_max_m_s3"] == 2000.0  # as stored, never deleted
    r = c.post(f"/v1/rides/{rid}/compile")
    assert r.status_code == 422 and "new revision" in r.json()["detail"]
    fixed = c.put(f"/v1/rides/{rid}", json=dict(loose, limits={"cable_jerk_max_m_s3": 40.0}), headers={"If-Match": got.headers["etag"]})
    assert fixed.status_code == 200 and "problems" not in fixed.json()
    assert "problems" not in c.get(f"/v1/rides/{rid}").json()
    assert c.get(f"/v1/rides/{rid}/revisions/1").json()["problems"]  # the old revision stays readable, flagged
    if server.extra["backend"] == "sqlite":  # NaN: SQLite's JSON keeps it (PostgreSQL never could store one)
        nan = _store_raw(server, dict(SMALL_RIDE, name="old-nan", keyframes=[START, {"pose": [NAN, 0, 1.6, 0, 0, 0]}]))
        body = c.get(f"/v1/rides/{nan}").json()
        assert body["keyframes"][1]["pose"][0] is None and body["problems"][0]["loc"] == "keyframes[1].pose[0]"


# ------------------------------------------------------------------------------ HTTP details


def _raw(server, request: bytes, read: int = 65536) -> bytes:
    with socket.create_connection(("127.0.0.1", server.port), timeout=30) as s:
        try:
            s.sendall(request)
        except (ConnectionResetError, BrokenPipeError):  # the server stopped reading: refused
            return b""
        out = b""
        while True:
            try:
                chunk = s.recv(read)
            except (ConnectionResetError, TimeoutError):
                break
            if not chunk:
                break
            out += chunk
            if b"\r\n\r\n" in out and (b"content-length: 0" in out.lower() or out.endswith(b"}")):
                break
    return out


def test_chunked_body_over_the_limit_is_413(server):
    def chunks():
        for _ in range(40):
            yield b"x" * 10_000

    r = server.client().post("/v1/rides", content=chunks(), headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and r.headers["content-type"] == "application/problem+json"


def test_header_size_is_bounded(server):
    r = httpx.get(f"{server.url}/healthz", headers={"X-Big": "a" * 40_000})
    assert r.status_code == 431 and r.headers["content-type"] == "application/problem+json"
    huge = b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Huge: " + b"a" * (4 * 1024 * 1024) + b"\r\n\r\n"
    out = _raw(server, huge)
    assert not out.startswith(b"HTTP/1.1 200"), out[:200]


def test_head_wherever_get_works(server):
    c = server.client()
    for path in ("/healthz", "/v1/rides"):
        get, head = c.get(path), c.head(path)
        assert head.status_code == 200 and head.content == b"" and head.headers["content-length"] == get.headers["content-length"], path
    rid = c.post("/v1/rides", json=dict(SMALL_RIDE, name="head")).json()["id"]
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])
    assert job["state"] == "succeeded", job["error"]
    head = c.head(job["track_url"])
    assert head.status_code == 200 and head.content == b"" and int(head.headers["content-length"]) == job["track_bytes"]
    assert head.headers["etag"] == f'"{job["track_sha256"]}"'


def test_conditional_requests_follow_rfc_9110(server):
    c = server.client()
    r = c.post("/v1/rides", json=dict(SMALL_RIDE, name="cond"))
    rid, tag = r.json()["id"], r.headers["etag"]
    assert c.get(f"/v1/rides/{rid}", headers={"If-None-Match": tag}).status_code == 304
    assert c.get(f"/v1/rides/{rid}", headers={"If-None-Match": f"W/{tag}"}).status_code == 304  # weak comparison
    assert c.get(f"/v1/rides/{rid}", headers={"If-None-Match": "*"}).status_code == 304
    assert c.get(f"/v1/rides/{rid}", headers={"If-None-Match": '"other"'}).status_code == 200
    # If-Match: strong comparison, and required for changes
    weak = c.put(f"/v1/rides/{rid}", json=SMALL_RIDE, headers={"If-Match": f"W/{tag}"})
    assert weak.status_code == 412 and weak.headers["content-type"] == "application/problem+json"
    for r in (c.put(f"/v1/rides/{rid}", json=SMALL_RIDE), c.delete(f"/v1/rides/{rid}")):
        assert r.status_code == 428 and r.headers["content-type"] == "application/problem+json" and "If-Match" in r.text
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])
    url, sha = job["track_url"], job["track_sha256"]
    for inm in (f'"{sha}"', f'W/"{sha}"', "*", f'"x", "{sha}"'):
        assert c.get(url, headers={"If-None-Match": inm}).status_code == 304, inm


def test_concurrent_puts_without_a_precondition_are_all_428(server):
    import concurrent.futures as cf

    c = server.client()
    rid = c.post("/v1/rides", json=dict(SMALL_RIDE, name="race")).json()["id"]
    with cf.ThreadPoolExecutor(10) as ex:
        codes = list(ex.map(lambda i: server.client().put(f"/v1/rides/{rid}", json=dict(SMALL_RIDE, name=f"r{i}")).status_code, range(10)))
    assert codes == [428] * 10


def test_range_errors_are_problems(server):
    c = server.client()
    rid = c.post("/v1/rides", json=dict(SMALL_RIDE, name="range")).json()["id"]
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])
    url, size = job["track_url"], job["track_bytes"]
    r = c.get(url, headers={"Range": f"bytes={size + 10}-"})
    assert r.status_code == 416 and r.headers["content-type"] == "application/problem+json"
    assert r.headers["content-range"] == f"bytes */{size}"
    full = c.get(url)
    for bad in ("bytes=oops", "bytes=5-2", "items=0-3", "bytes=0-1,5-9"):  # ignored: the whole file (RFC 9110 §14.2)
        r = c.get(url, headers={"Range": bad})
        assert r.status_code == 200 and r.content == full.content, bad
    tail = c.get(url, headers={"Range": "bytes=-100"})
    assert tail.status_code == 206 and tail.content == full.content[-100:]
    assert c.get(url, headers={"Range": "bytes=0-9", "If-Range": '"stale"'}).status_code == 200


def test_cors_rejection_is_a_problem(server):
    r = httpx.options(f"{server.url}/v1/rides", headers={"Origin": "http://evil.test", "Access-Control-Request-Method": "POST"})
    assert r.status_code == 400 and r.headers["content-type"] == "application/problem+json"
    assert "access-control-allow-origin" not in r.headers


def test_rig_names_are_unique_per_tenant(server):
    c = server.client()
    doc = _rig(server, mass_kg=110.0)
    first = c.post("/v1/rigs", json=doc)
    assert first.status_code == 201, first.text
    again = c.post("/v1/rigs", json=doc | {"mass_kg": 111.0})
    assert again.status_code == 409 and again.json()["existing"] == first.json()["id"]


def test_download_name_is_sanitised(server):
    c = server.client()
    rid = c.post("/v1/rides", json=dict(SMALL_RIDE, name="../../../etc/passwd")).json()["id"]
    job = wait_job(c, c.post(f"/v1/rides/{rid}/compile").json()["id"])
    cd = c.get(job["track_url"]).headers["content-disposition"]
    assert cd == 'attachment; filename="etc_passwd-r1.mcap"', cd


def test_no_redirect_built_from_the_host_header(server):
    r = server.client().get("/v1/rides/", headers={"Host": "evil.test"}, follow_redirects=False)
    assert r.status_code == 404 and "location" not in r.headers


def test_every_response_says_nosniff_and_how_to_cache(server):
    c = server.client()
    for r in (c.get("/healthz"), c.get("/v1/rides"), c.get("/v1/nope"), httpx.get(f"{server.url}/v1/rides")):
        assert r.headers["x-content-type-options"] == "nosniff" and r.headers["cache-control"], r.url


def test_docs_work_offline(server):
    page = httpx.get(f"{server.url}/docs")
    assert page.status_code == 200
    import re

    urls = re.findall(r"""(?:src|href)=["']([^"']+)["']|url: ?["']([^"']+)["']""", page.text)
    urls = [u for pair in urls for u in pair if u]
    assert urls and all(u.startswith("/") for u in urls), urls
    for u in urls:
        assert httpx.get(f"{server.url}{u}").status_code == 200, u
    assert "redoc" not in httpx.get(f"{server.url}/redoc").text.lower() or httpx.get(f"{server.url}/redoc").status_code == 404


def test_descriptions_are_capped(server):
    r = server.client().post("/v1/rides", json=dict(SMALL_RIDE, description="x" * 10_001))
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == "description"


def test_forwarded_headers_are_not_trusted_by_default(tmp_path):
    """X-Forwarded-For from any peer used to set the client address (logs, rate keys): only the
    proxies of VSS_FORWARDED_ALLOW_IPS are trusted, none by default."""
    import subprocess
    import sys
    import time

    from tests.api.conftest import ROOT, make_server

    srv, cleanup = make_server(tmp_path, "sqlite", VSS_WORKERS=0)
    log = tmp_path / "access.log"
    proc = subprocess.Popen([sys.executable, "-m", "planner.cli", "serve", "--port", str(srv.port), "--log-level", "info"],
                            env=srv.env, stdout=open(log, "w"), stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
    try:
        deadline = time.time() + 60
        while True:
            try:
                if httpx.get(f"{srv.url}/healthz", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert time.time() < deadline and proc.poll() is None, log.read_text()
            time.sleep(0.2)
        assert httpx.get(f"{srv.url}/readyz", headers={"X-Forwarded-For": "203.0.113.7"}).status_code == 200
        time.sleep(0.5)
    finally:
        proc.terminate()
        proc.wait(timeout=30)
        cleanup()
    lines = [line for line in log.read_text().splitlines() if "/readyz" in line]
    assert lines and "127.0.0.1" in lines[-1] and "203.0.113.7" not in lines[-1], lines
