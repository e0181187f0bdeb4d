"""RFC 9457 problem details for every error the service returns."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from planner.base.errors import InfeasibleError, InputError, UnreachableError, VerificationError, VssError

PROBLEM = "application/problem+json"


class Problem(Exception):
    def __init__(self, status: int, title: str, detail: str = "", *, errors: list | None = None, headers: dict | None = None, **extra: Any):
        self.status, self.title, self.detail = status, title, detail
        self.errors, self.headers, self.extra = errors, headers or {}, extra


def problem_response(status: int, title: str, detail: str, instance: str, *, errors=None, headers=None, **extra) -> JSONResponse:
    body: dict[str, Any] = {"type": "about:blank", "title": title, "status": status, "detail": detail}
    if instance:
        body["instance"] = instance
    if errors:
        body["errors"] = errors
    body.update({k: v for k, v in extra.items() if v is not None})
    return JSONResponse(json_safe(body), status_code=status, media_type=PROBLEM, headers=headers)


def json_safe(obj: Any) -> Any:
    """`obj` with every non-finite float (which JSON cannot carry) as None."""
    import math

    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    return obj


def install(app: FastAPI) -> None:
    @app.exception_handler(Problem)
    async def _problem(request: Request, exc: Problem):
        return problem_response(exc.status, exc.title, exc.detail, request.url.path, errors=exc.errors, headers=exc.headers, **exc.extra)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError):
        from planner.base.errors import pydantic_error_item

        raw = exc.errors()
        if raw and all(tuple(e.get("loc", ())) == ("header", "if-match") and e.get("type") == "missing" for e in raw):
            return problem_response(428, "Precondition required", "send If-Match with the ride's ETag (from GET): "
                                    "changing or deleting a ride without it could overwrite someone else's revision",
                                    request.url.path, errors=[{"loc": "If-Match", "msg": "required"}])
        errors = []
        for e in raw:  # (a request body's locations start with "body")
            loc, msg, _ = pydantic_error_item(e, skip=int(tuple(e.get("loc", ()))[:1] == ("body",)))
            errors.append({"loc": loc, "msg": msg})
        detail = f"{errors[0]['loc']}: {errors[0]['msg']}" if errors else "invalid request"
        return problem_response(422, "Invalid request", detail, request.url.path, errors=errors)

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception):  # a bug: a problem without details, the traceback in the log
        import logging

        logging.getLogger("vss.api").error("unhandled error on %s %s", request.method, request.url.path, exc_info=exc)
        return problem_response(500, "Internal server error", "an unexpected error; it has been logged", request.url.path)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException):
        return problem_response(exc.status_code, str(exc.detail) if exc.status_code != 404 else "Not found", str(exc.detail),
                                request.url.path, headers=getattr(exc, "headers", None))

    @app.exception_handler(VssError)
    async def _vss(request: Request, exc: VssError):
        if isinstance(exc, (InputError, UnreachableError)):
            return problem_response(422, "Invalid input", str(exc), request.url.path, errors=getattr(exc, "errors", None))
        if isinstance(exc, (InfeasibleError, VerificationError)):
            return problem_response(422, "Infeasible", str(exc), request.url.path, report=exc.report)
        return problem_response(400, "Planner error", str(exc), request.url.path)
