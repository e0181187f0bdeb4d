"""The OpenAPI document is a contract: a client generated from the served document with
`openapi-python-client` does the whole authoring round trip without hand-written HTTP, and
the document passes a lint (Redocly's recommended rules)."""

from __future__ import annotations

import hashlib
import importlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.api.conftest import SMALL_RIDE
from tests.conftest import npm_ci_once

HERE = Path(__file__).resolve().parent
CONFIG = """\
project_name_override: vss-client
package_name_override: vss_client
post_hooks: []
content_type_overrides:
  image/png: application/octet-stream
"""


@pytest.fixture(scope="module")
def spec(server) -> dict:
    import httpx

    return httpx.get(f"{server.url}/openapi.json", timeout=120).json()


@pytest.fixture(scope="module")
def vss_client(server, spec, tmp_path_factory):
    """The `vss_client` package, generated now from the served document."""
    tmp = tmp_path_factory.mktemp("client")
    (tmp / "spec.json").write_text(json.dumps(spec))
    (tmp / "config.yaml").write_text(CONFIG)
    gen = Path(sys.executable).with_name("openapi-python-client")
    p = subprocess.run([str(gen), "generate", "--path", str(tmp / "spec.json"), "--output-path", str(tmp / "vss_client"),
                        "--config", str(tmp / "config.yaml"), "--meta", "none"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "Warning" not in p.stdout + p.stderr, p.stdout + p.stderr  # every operation and response was understood
    sys.path.insert(0, str(tmp))
    for name in [m for m in sys.modules if m == "vss_client" or m.startswith("vss_client.")]:
        del sys.modules[name]
    try:
        yield importlib.import_module("vss_client")
    finally:
        sys.path.remove(str(tmp))


def test_the_generated_client_does_the_authoring_round_trip(server, vss_client):
    from vss_client import AuthenticatedClient
    from vss_client.api.analysis import compute_ik
    from vss_client.api.jobs import compile_ride, download_track, get_job
    from vss_client.api.rides import create_ride, get_ride, list_rides, update_ride
    from vss_client.models import JobOut, PoseRequest, Problem, RideFile, RideOut, RidePage

    api = AuthenticatedClient(base_url=server.url, token=server.key, raise_on_unexpected_status=True, timeout=None)
    with api as c:
        page = list_rides.sync(client=c, limit=10)
        assert isinstance(page, RidePage)
        doc = dict(SMALL_RIDE, name="generated-client")
        created = create_ride.sync_detailed(client=c, body=RideFile.from_dict(doc))
        assert created.status_code == 201 and isinstance(created.parsed, RideOut)
        ride, tag = created.parsed, created.headers["etag"]
        assert created.headers["location"] == f"/v1/rides/{ride.id}"
        again = get_ride.sync_detailed(ride.id, client=c)
        assert again.headers["etag"] == tag and again.parsed.name == "generated-client"
        changed = update_ride.sync_detailed(ride.id, client=c, body=RideFile.from_dict(dict(doc, name="generated-client-2")), if_match=tag)
        assert changed.status_code == 200 and changed.parsed.revision == 2
        stale = update_ride.sync_detailed(ride.id, client=c, body=RideFile.from_dict(doc), if_match=tag)
        assert stale.status_code == 412 and isinstance(stale.parsed, Problem) and stale.parsed.status == 412
        job = compile_ride.sync_detailed(ride.id, client=c)
        assert job.status_code == 202 and isinstance(job.parsed, JobOut) and job.headers["location"] == f"/v1/jobs/{job.parsed.id}"
        deadline = time.time() + 120  # a long poll through the generated client: it answers when the job is done
        while (j := get_job.sync(job.parsed.id, client=c, wait_s=20.0)).state.value not in ("succeeded", "failed", "cancelled"):
            assert time.time() < deadline
        assert j.state.value == "succeeded", j.error
        assert j.report.verification.ok and j.report.samples > 0
        track = download_track.sync_detailed(j.id, client=c)
        data = track.parsed.payload.read()
        assert track.status_code == 200 and track.headers["etag"] == f'"{hashlib.sha256(data).hexdigest()}"' == f'"{j.track_sha256}"'
        ik = compute_ik.sync(client=c, body=PoseRequest(pose=[0.2, 0.6, 1.5, 15, 10, 5]))
        assert abs(ik.lengths_m[0] - 2.1224) < 5e-5
        bad = create_ride.sync_detailed(client=c, body=RideFile.from_dict(dict(doc, keyframes=[{"pose": [0, 0, 1e308, 0, 0, 0]},
                                                                                               {"pose": [0, 0, 1.6, 0, 0, 0]}])))
        assert bad.status_code == 422 and isinstance(bad.parsed, Problem)
        assert bad.parsed.errors[0].loc == "keyframes[0].pose[2]" and bad.parsed.detail


def test_every_operation_is_a_contract(spec):
    """Named operations, security on each, a Problem for every error status, declared headers."""
    ops = [(p, m, o) for p, d in spec["paths"].items() for m, o in d.items()]
    ids = [o["operationId"] for _, _, o in ops]
    assert len(ids) == len(set(ids)) and all("_v1_" not in i and not i.endswith(("_get", "_post")) for i in ids), ids
    assert "HTTPValidationError" not in spec["components"]["schemas"]
    for path, method, op in ops:
        where = f"{method.upper()} {path}"
        assert "security" in op, where
        errors = {int(c): r for c, r in op["responses"].items() if c.isdigit() and int(c) >= 400}
        assert errors, where
        for code, r in errors.items():
            assert r["content"] == {"application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}}, (where, code)
        if op["security"]:
            assert 401 in errors, where
    put = spec["paths"]["/v1/rides/{ride_id}"]["put"]
    assert any(p["name"].lower() == "if-match" and p["required"] for p in put["parameters"])
    assert "428" in put["responses"] and "ETag" in put["responses"]["200"]["headers"]
    assert "Location" in spec["paths"]["/v1/rides"]["post"]["responses"]["201"]["headers"]
    assert "Location" in spec["paths"]["/v1/rides/{ride_id}/compile"]["post"]["responses"]["202"]["headers"]
    track = spec["paths"]["/v1/jobs/{job_id}/track.mcap"]["get"]["responses"]
    assert track["200"]["content"] == {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}}
    assert set(spec["paths"]["/v1/jobs/{job_id}/workspace.png"]["get"]["responses"]["200"]["content"]) == {"image/png"}
    assert "Retry-After" in spec["paths"]["/v1/analysis/ik"]["post"]["responses"]["503"]["headers"]


@pytest.mark.node
def test_redocly_lint(spec, tmp_path):
    """Redocly CLI (npm, installed here from tests/openapi's lock file) with its recommended rules."""
    if shutil.which("npm") is None:
        pytest.skip("npm is not installed (.ci/run installs Node.js)")
    folder = HERE.parent / "openapi"
    npm_ci_once(folder)  # (both database parameters may run at once, in two workers)
    (tmp_path / "openapi.json").write_text(json.dumps(spec))
    env = dict(os.environ, REDOCLY_TELEMETRY="off", REDOCLY_SUPPRESS_UPDATE_NOTICE="true", NO_UPDATE_NOTIFIER="1")
    p = subprocess.run([str(folder / "node_modules" / ".bin" / "redocly"), "lint", "--config", str(folder / "redocly.yaml"),
                        "--format", "stylish", str(tmp_path / "openapi.json")], capture_output=True, text=True, timeout=300, env=env)
    print(p.stdout[-3000:], p.stderr[-2000:])
    out = p.stdout + p.stderr
    assert p.returncode == 0 and "Your API description is valid" in out, out[-6000:]
    assert not re.search(r"You have \d+ warnings?", out), out[-6000:]
