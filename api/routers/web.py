"""The authoring tool (web app) at `/`: the built bundle in api/webapp (from web/, see the README),
served from the same origin as /v1 so the app needs no CORS and works offline.

- `GET /`: index.html, `Cache-Control: no-cache` (a new bundle is picked up at once);
- `GET /assets/{name}`: content-hashed files, cached for a year (`immutable`);
- `GET /samples.json`: the repository's sample rides (rides/*.yaml) for "new from sample".

Only these paths: /v1, /docs, /openapi.json, /healthz and /readyz are untouched. Not in the
OpenAPI document (they are not part of the API)."""

from __future__ import annotations

import mimetypes
from functools import lru_cache
from pathlib import Path

from fastapi import APIRouter
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse

from ..problems import Problem

router = APIRouter(include_in_schema=False)

WEBAPP = Path(__file__).resolve().parents[1] / "webapp"
RIDES = Path(__file__).resolve().parents[2] / "rides"
IMMUTABLE = "public, max-age=31536000, immutable"
TYPES = {".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css", ".wasm": "application/wasm",
         ".svg": "image/svg+xml", ".png": "image/png", ".json": "application/json", ".woff2": "font/woff2"}

#: The bundle's fingerprint in index.html's headers; security headers for every web response.
HEADERS = {"X-Content-Type-Options": "nosniff", "Referrer-Policy": "no-referrer",
           "Content-Security-Policy": "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self' blob:; "
                                      "img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; connect-src 'self' data:; "
                                      "object-src 'none'; base-uri 'none'; frame-ancestors 'none'"}


@router.api_route("/", methods=["GET", "HEAD"], response_class=HTMLResponse)
def index():
    page = WEBAPP / "index.html"
    if not page.is_file():
        raise Problem(404, "Not found", "the web app is not built: run `npm ci --prefix web && npm run build --prefix web` (README, 'The authoring tool')")
    return FileResponse(page, media_type="text/html; charset=utf-8", headers={"Cache-Control": "no-cache", **HEADERS})


@router.api_route("/assets/{name}", methods=["GET", "HEAD"])
def asset(name: str):
    path = (WEBAPP / "assets" / name).resolve()
    if path.parent != (WEBAPP / "assets").resolve() or not path.is_file():
        raise Problem(404, "Not found", f"no asset {name}")
    media = TYPES.get(path.suffix) or mimetypes.guess_type(path.name)[0] or "application/octet-stream"
    return FileResponse(path, media_type=media, headers={"Cache-Control": IMMUTABLE, **HEADERS})


@lru_cache(maxsize=1)
def _samples(stamp: tuple) -> list[dict]:
    import yaml

    out = []
    for p in sorted(RIDES.glob("*.yaml")):
        try:
            doc = yaml.safe_load(p.read_text())
        except yaml.YAMLError:
            continue
        if isinstance(doc, dict) and "keyframes" in doc:
            out.append({"name": p.stem, "description": str(doc.get("description", "")), "doc": doc})
    return out


@router.get("/samples.json")
def samples():
    """The sample rides as documents (the library's "new from sample"); [] where rides/ is absent."""
    stamp = tuple((p.name, p.stat().st_mtime_ns) for p in sorted(RIDES.glob("*.yaml"))) if RIDES.is_dir() else ()
    return JSONResponse(_samples(stamp), headers={"Cache-Control": "no-cache"})
