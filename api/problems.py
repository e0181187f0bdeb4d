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
    body: dict[str, Any] = {"type": "about:blank", "title": title, "status": status, "detail": detail, "instance": instance}
    if errors:
        body["errors"] = errors
    body.update({k: v for k, v in extra.items() if v is not None})
    return JSONResponse(body, status_code=status, media_type=PROBLEM, headers=headers)


def install(app: FastAPI) -> None:
    @app.exception_handler(Problem)
    async def _problem(request: Request, exc: Problem):
        return problem_response(exc.status, exc.title, exc.detail, request.url.path, errors=exc.errors, headers=exc.headers, **exc.extra)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError):
        from planner.base.errors import _loc

        errors = [{"loc": _loc(tuple(e.get("loc", ()))[1:] if e.get("loc", ("",))[0] == "body" else tuple(e.get("loc", ()))),
                   "msg": str(e.get("msg", "")).removeprefix("Value error, ")} for e in exc.errors()]
        detail = f"{errors[0]['loc']}: {errors[0]['msg']}" if errors else "invalid request"
        return problem_response(422, "Invalid request", detail, request.url.path, errors=errors)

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


class BodySizeLimit:
    """ASGI middleware: 413 for bodies over `limit` bytes (declared or streamed)."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        cl = headers.get(b"content-length")
        if cl is not None and cl.isdigit() and int(cl) > self.limit:
            return await self._reject(scope, send)
        seen = 0

        async def guarded():
            nonlocal seen
            msg = await receive()
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                if seen > self.limit:
                    raise _TooLarge()
            return msg

        try:
            await self.app(scope, guarded, send)
        except _TooLarge:
            await self._reject(scope, send)

    async def _reject(self, scope, send):
        resp = problem_response(413, "Request body too large", f"the body exceeds {self.limit} bytes", scope.get("path", ""))
        await resp(scope, None, send)


class _TooLarge(Exception):
    pass
