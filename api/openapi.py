"""The OpenAPI document as a contract a generated client can use: every error status declared
with the one `Problem` schema under `application/problem+json`, named operations, binary
downloads with their media types, declared headers, `security` on every operation."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.routing import APIRoute

PROBLEM = "application/problem+json"

#: What each error status means here (the response descriptions of the document).
STATUS = {
    400: "Bad request",
    401: "No valid API key (`Authorization: Bearer KEY`)",
    404: "No such resource, or another tenant's",
    409: "Conflict with the resource's state (e.g. a job that has not succeeded, a rig name in use)",
    410: "The artifact is no longer in the store",
    412: "Precondition failed: If-Match names a stale ETag",
    413: "Request body larger than VSS_MAX_BODY_BYTES",
    416: "Range not satisfiable",
    422: "Invalid input: `errors` names each offending field",
    428: "Precondition required: send If-Match with the current ETag",
    429: "Quota: too many of the tenant's computations queued or running (VSS_MAX_QUEUED_JOBS)",
    431: "Request header fields larger than VSS_MAX_HEADER_BYTES",
    503: "Busy (every analysis worker occupied) or not ready: retry after Retry-After seconds",
}
RETRY_AFTER = {"Retry-After": {"description": "seconds to wait before retrying", "schema": {"type": "integer"}}}


def errors(*codes: int) -> dict[int | str, dict[str, Any]]:
    """`responses=` entries for error statuses (their content becomes the Problem schema)."""
    from .models import Problem

    out: dict[int | str, dict[str, Any]] = {}
    for c in codes:
        out[c] = {"description": STATUS[c], "model": Problem}
        if c in (429, 503):
            out[c]["headers"] = RETRY_AFTER
    return out


def headers(**described: str) -> dict[str, dict[str, Any]]:
    """Response header declarations: name=description, string-valued."""
    return {k.replace("_", "-"): {"description": v, "schema": {"type": "string"}} for k, v in described.items()}


def binary(media_type: str, description: str) -> dict[str, Any]:
    return {"description": description, "content": {media_type: {"schema": {"type": "string", "format": "binary"}}}}


def operation_id(route: APIRoute) -> str:
    """Operations are named after their functions (`list_rides`, `download_track`)."""
    return route.name


def install(app: FastAPI) -> None:
    """Replace `app.openapi` by the post-processed document (built once, then cached)."""
    from fastapi.openapi.utils import get_openapi

    from .models import Problem

    def openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        doc = get_openapi(title=app.title, version=app.version, summary=app.summary, description=app.description,
                          routes=app.routes, servers=[{"url": "/", "description": "this service"}], license_info=app.license_info)
        comps = doc.setdefault("components", {}).setdefault("schemas", {})
        comps.setdefault("Problem", Problem.model_json_schema(ref_template="#/components/schemas/{model}"))
        for name, sub in Problem.model_json_schema(ref_template="#/components/schemas/{model}").get("$defs", {}).items():
            comps.setdefault(name, sub)
        comps["Problem"].pop("$defs", None)
        problem = {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}}
        for path, ops in doc.get("paths", {}).items():
            for method, op in ops.items():
                if not isinstance(op, dict) or "responses" not in op:
                    continue
                resp = op["responses"]
                public = "security" not in op
                if public:
                    op["security"] = []
                else:
                    resp.setdefault("401", {"description": STATUS[401]})
                if "requestBody" in op:
                    resp.setdefault("400", {"description": "The body is not JSON (or not UTF-8)"})
                    resp.setdefault("413", {"description": STATUS[413]})
                    resp.setdefault("422", {"description": STATUS[422]})
                resp.setdefault("431", {"description": STATUS[431]})
                for code, r in resp.items():
                    if code.isdigit() and int(code) >= 400:
                        r["content"] = problem
                        r["description"] = r.get("description") if r.get("description") not in (None, "", "Validation Error") else STATUS.get(int(code), "Error")
                    elif code == "304":
                        r.pop("content", None)
                    elif code in ("200", "206"):
                        content = r.get("content", {})
                        if any(k != "application/json" for k in content):  # a binary download: only its own media type
                            content.pop("application/json", None)
        _add_links(doc)
        for unused in ("HTTPValidationError", "ValidationError"):
            if not _referenced(doc, unused):
                comps.pop(unused, None)
        app.openapi_schema = doc
        return doc

    app.openapi = openapi  # type: ignore[method-assign]


#: OpenAPI links: the id a creation answers with is the path parameter of these operations
#: (a generated client and a fuzzer can follow them).
LINKS = {
    ("/v1/rides", "post", "201"): ("ride_id", ["get_ride", "update_ride", "delete_ride", "get_ride_revision", "compile_ride"]),
    ("/v1/rides/{ride_id}/compile", "post", "202"): ("job_id", ["get_job", "delete_job", "download_track"]),
    ("/v1/rigs/{rig_id}/workspace", "post", "202"): ("job_id", ["get_job", "download_workspace_plot"]),
    ("/v1/rigs", "post", "201"): ("rig_id", ["get_rig", "create_workspace_job"]),
    ("/v1/job-groups", "post", "202"): ("group_id", ["get_job_group", "delete_job_group"]),
}


def _add_links(doc: dict) -> None:
    for (path, method, status), (param, targets) in LINKS.items():
        resp = doc.get("paths", {}).get(path, {}).get(method, {}).get("responses", {}).get(status)
        if resp is None:
            continue
        resp["links"] = {t: {"operationId": t, "parameters": {param: "$response.body#/id"}} for t in targets}


def _referenced(doc: dict, name: str) -> bool:
    import json

    return f'"#/components/schemas/{name}"' in json.dumps(doc)
