"""The web app's routes (no browser): / and its hashed assets from the committed bundle, the
sample rides, and nothing of the API shadowed."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

ROOT = Path(__file__).resolve().parents[2]
WEBAPP = ROOT / "api" / "webapp"


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    from api.app import create_app
    from api.settings import Settings

    tmp = tmp_path_factory.mktemp("web")
    app = create_app(Settings(data_dir=tmp, bootstrap_api_key="vss_web_routes_key", load_sample_rides=False), run_jobs=False)
    with TestClient(app) as c:
        yield c


def test_index_is_the_app_and_not_cached(client):
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert r.headers["cache-control"] == "no-cache"
    assert '<div id="app">' in r.text and "VSS ride planner" in r.text
    assert not re.search(r"https?://(?!www\.w3\.org/)", r.text)  # offline: nothing from elsewhere (XML namespaces aside)
    assert client.head("/").status_code == 200


def test_assets_are_hashed_immutable_and_typed(client):
    html = client.get("/").text
    refs = re.findall(r'(?:src|href)="(/assets/[^"]+)"', html)
    assert refs, html
    files = {p.name for p in (WEBAPP / "assets").iterdir()}
    assert any(f.endswith(".wasm") for f in files) and any(f.endswith(".css") for f in files)
    for ref in refs + [f"/assets/{f}" for f in files]:
        r = client.get(ref)
        assert r.status_code == 200, ref
        assert r.headers["cache-control"] == "public, max-age=31536000, immutable"
        assert re.search(r"-[A-Za-z0-9_-]{8}\.", ref), f"{ref} is not content-hashed"
        ext = ref.rsplit(".", 1)[-1]
        assert r.headers["content-type"].split(";")[0] == {"js": "text/javascript", "css": "text/css", "wasm": "application/wasm"}[ext]
        if ext in ("js", "css"):
            remote = re.findall(r"""(?:src|href|url\(|fetch\(|import\()\s*["']?(https?://[^"')\s]+)""", r.text)
            assert not remote, f"{ref} loads from elsewhere: {remote[:3]}"
    assert client.get("/assets/nope.js").status_code == 404
    assert client.get("/assets/..%2Fapp.py").status_code == 404


def test_api_routes_are_not_shadowed(client):
    assert client.get("/healthz").json() == {"status": "ok"}
    assert client.get("/readyz").status_code == 200
    assert client.get("/openapi.json").json()["info"]["title"] == "VSS ride planner"
    assert client.get("/docs").status_code == 200
    r = client.get("/v1/rides")
    assert r.status_code == 401 and r.headers["content-type"] == "application/problem+json"
    assert client.get("/v1/nope").status_code == 404
    paths = client.get("/openapi.json").json()["paths"]
    assert "/" not in paths and "/samples.json" not in paths  # the app is not part of the API


def test_samples_are_the_repository_rides(client):
    s = client.get("/samples.json").json()
    names = sorted(p.stem for p in (ROOT / "rides").glob("*.yaml"))
    assert [x["name"] for x in s] == names
    assert all(x["doc"]["format"] == "vss-ride/1" and x["doc"]["keyframes"] for x in s)
