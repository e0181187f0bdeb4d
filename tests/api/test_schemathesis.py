"""Fuzzing the live API: schemathesis over every operation (positive and negative generation,
its coverage, fuzzing and stateful phases), then every number of every request body replaced
by NaN, ±Infinity and ±1e308, which schemathesis does not put into JSON by itself.

Nothing may answer 5xx (a 503 with Retry-After under saturation is the intended answer), drop
the connection, or answer with a status or media type the OpenAPI document does not declare."""

from __future__ import annotations

import copy
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from tests.api.conftest import SMALL_RIDE

#: Test cases per operation (with deterministic generation: the same requests every run; the
#: coverage phase adds its own, about 2500 cases in all at 10 on SQLite, ~100 s here).
EXAMPLES = {"sqlite": 10, "postgresql": 4}
TIMEOUT_S = 900


@pytest.mark.slow
def test_no_server_errors(server):
    st = Path(sys.executable).with_name("schemathesis")
    n = EXAMPLES[server.extra["backend"]]
    env = dict(os.environ, SCHEMATHESIS_HOOKS="schemathesis_hooks", PYTHONPATH=str(Path(__file__).parent))
    p = subprocess.run(
        [str(st), "run", f"{server.url}/openapi.json", "-H", f"Authorization: Bearer {server.key}",
         "--checks", "no_server_error,status_code_conformance,content_type_conformance", "--mode", "all",
         "--max-examples", str(n), "--generation-deterministic", "--workers", "1", "--request-timeout", "30", "--no-color"],
        capture_output=True, text=True, timeout=TIMEOUT_S, env=env, cwd=Path(__file__).parent,
    )
    out = p.stdout + p.stderr
    m = re.search(r"(\d+) generated", out)
    assert m, out[-3000:]
    generated = int(m.group(1))
    print(f"schemathesis ({server.extra['backend']}): {generated} generated requests")
    assert generated > 500
    assert p.returncode == 0, out[-6000:]
    assert "Traceback" not in server.log.read_text()


NUMBERS = [float("nan"), float("inf"), float("-inf"), 1e308, -1e308]


def _rich_ride() -> dict:
    return dict(SMALL_RIDE, name="rich", limits={"cable_speed_max_m_s": 1.5, "tension_min_N": 25.0},
                safety={"rider_point_m": [0, 0, 0.3], "envelope_scale": 0.9, "clearance_m": 0.03},
                planning={"tension_margin_N": 6.0, "tension_reference_N": 300.0, "limit_fraction": 0.95, "grid_points": 200, "jerk_fraction": 0.9},
                keyframes=[{"pose": [0, 0, 1.5, 0, 0, 0], "hold": 0.5},
                           {"pose": [0.1, 0.05, 1.55, 3, 2, 1], "t": 2.0},
                           {"motion": "sine", "duration": 4.0, "amplitude": [0, 0, 0.05, 2, 0, 0], "omega_rad_s": [0, 0, 1, 1, 0, 0],
                            "phase_deg": [0, 0, 0, 90, 0, 0], "ramp": 1.0}])


def _leaves(doc, path=()):
    if isinstance(doc, bool):
        return
    if isinstance(doc, (int, float)):
        yield path
    elif isinstance(doc, dict):
        for k, v in doc.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _leaves(v, (*path, i))


def _with(doc, path, value):
    out = copy.deepcopy(doc)
    d = out
    for p in path[:-1]:
        d = d[p]
    d[path[-1]] = value
    return out


def test_every_number_of_every_body_refuses_nan_infinity_and_1e308(server):
    """Each numeric field of a valid body of each JSON operation, one at a time: 422 naming a
    field, never accepted, never a server error (the bodies are valid as they are)."""
    c = server.client()
    rig = c.get("/v1/rigs/williams2007").json()
    rig.pop("id"), rig.pop("builtin")
    rig["name"] = "nan-probe"
    rig["ride_limits_widest"] = {"cable_jerk_max_m_s3": 60.0}
    r = c.post("/v1/rides", json=_rich_ride())
    assert r.status_code == 201, r.text
    rid, tag = r.json()["id"], r.headers["etag"]
    bodies = [
        ("POST", "/v1/rides", _rich_ride(), {}),
        ("PUT", f"/v1/rides/{rid}", _rich_ride(), {"If-Match": tag}),
        ("POST", "/v1/rigs", rig, {}),
        ("POST", "/v1/rigs/williams2007/workspace",
         {"grid": 4, "accel_m_s2": 0.5, "angular_accel_rad_s2": 0.5, "margin_N": 5, "orientation_deg": [5, 0, 0],
          "bounds_m": [[-0.5, 0.5], [-0.5, 0.5], [1.0, 2.0]]}, {}),
        ("POST", "/v1/job-groups", {"name": "probe", "rides": [rid, _rich_ride()]}, {}),
        ("POST", "/v1/analysis/ik", {"pose": [0.2, 0.6, 1.5, 15, 10, 5]}, {}),
        ("POST", "/v1/analysis/fk", {"lengths": [2.1224, 2.1153, 2.8805, 3.0514, 2.5667, 3.0092, 1.3142, 1.7152, 1.618]}, {}),
        ("POST", "/v1/analysis/tensions", {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "method": "lower", "lower": [50, 50, 50], "reference_N": 300}, {}),
        ("POST", "/v1/analysis/feasibility", {"pose": [0.2, 0.6, 1.5, 15, 10, 5], "margin_N": 10}, {}),
        ("POST", "/v1/cue", {"name": "probe", "format": "csv", "output_rate_hz": 200, "telemetry": "t_s,fx_m_s2,fy_m_s2,fz_m_s2,"
                             "wx_rad_s,wy_rad_s,wz_rad_s\n" + "".join(f"{k / 100},0,0,9.81,0,0,0\n" for k in range(101))}, {}),
    ]
    spec_ops = {(m.upper(), p) for p, ops in c.get("/openapi.json").json()["paths"].items() for m, o in ops.items() if "requestBody" in o}
    covered = {(m, re.sub(r"/[0-9a-f]{32}$", "/{ride_id}", p).replace("williams2007", "{rig_id}")) for m, p, _, _ in bodies}
    assert spec_ops <= covered, f"JSON operations without a probe: {spec_ops - covered}"
    tried = 0
    for method, path, body, headers in bodies:
        for leaf in _leaves(body):
            for x in NUMBERS:
                r = c.request(method, path, content=json.dumps(_with(body, leaf, x)), headers={"Content-Type": "application/json", **headers})
                tried += 1
                where = f"{method} {path} {'.'.join(map(str, leaf))} = {x}"
                assert r.status_code == 422, f"{where}: {r.status_code} {r.text[:300]}"
                assert r.headers["content-type"] == "application/problem+json" and r.json()["errors"], where
    print(f"{tried} requests with a non-finite or huge number, all 422")
    for q in ("limit=NaN", "limit=Infinity", "offset=1e308", "limit=1e308"):
        assert c.get(f"/v1/rides?{q}").status_code == 422, q
    assert httpx.get(f"{server.url}/healthz").status_code == 200
