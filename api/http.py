"""HTTP behaviour below the routers (ASGI middleware): header and body size limits, HEAD,
response headers every response carries, the CORS rejection as a problem, entity tags."""

from __future__ import annotations

from starlette.middleware.cors import CORSMiddleware

from .problems import problem_response


class HeaderLimit:
    """431 for a request whose header block exceeds `limit` bytes (uvicorn's h11 parser bounds
    what it buffers before this, see `api.cli`)."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http":
            size = sum(len(k) + len(v) + 4 for k, v in scope.get("headers") or [])
            if size > self.limit:
                resp = problem_response(431, "Request header fields too large",
                                        f"the request's headers take {size} bytes, over the limit of {self.limit}", scope.get("path", ""))
                return await resp(scope, receive, send)
        return await self.app(scope, receive, send)


class BodyLimit:
    """413 for bodies over `limit` bytes, declared (Content-Length) or streamed (chunked): the
    body is read here, at most `limit` bytes of it, before the application sees it."""

    def __init__(self, app, limit: int):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        cl = headers.get(b"content-length")
        if cl is not None and cl.strip().isdigit() and int(cl) > self.limit:
            return await self._reject(scope, send)
        if cl is None and b"chunked" not in headers.get(b"transfer-encoding", b"").lower():
            return await self.app(scope, receive, send)
        chunks, seen = [], 0
        while True:
            msg = await receive()
            if msg["type"] == "http.disconnect":
                return
            body = msg.get("body", b"")
            seen += len(body)
            if seen > self.limit:
                return await self._reject(scope, send)
            chunks.append(body)
            if not msg.get("more_body", False):
                break
        whole = b"".join(chunks)
        sent = False

        async def replay():
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": whole, "more_body": False}
            return await receive()

        return await self.app(scope, replay, send)

    async def _reject(self, scope, send):
        resp = problem_response(413, "Request body too large", f"the body exceeds {self.limit} bytes", scope.get("path", ""),
                                headers={"Connection": "close"})
        await resp(scope, None, send)


class Head:
    """HEAD wherever GET works (RFC 9110 §9.3.2): the GET route answers, without its body.
    `scope["vss.head"]` tells a route that it need not produce the body."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["method"] != "HEAD":
            return await self.app(scope, receive, send)
        scope = dict(scope, method="GET")
        scope["vss.head"] = True
        done = False

        async def headers_only(msg):
            nonlocal done
            if msg["type"] == "http.response.body":
                if done:
                    return
                done = True
                return await send({"type": "http.response.body", "body": b"", "more_body": False})
            return await send(msg)

        return await self.app(scope, receive, headers_only)


class ResponseHeaders:
    """Every response: `X-Content-Type-Options: nosniff`, and `Cache-Control: no-store` unless
    the route chose its own (tenant data must not sit in shared caches)."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)

        async def add(msg):
            if msg["type"] == "http.response.start":
                headers = list(msg.get("headers") or [])
                names = {k.lower() for k, _ in headers}
                headers.append((b"x-content-type-options", b"nosniff"))
                if b"cache-control" not in names:
                    headers.append((b"cache-control", b"no-store"))
                msg = dict(msg, headers=headers)
            return await send(msg)

        return await self.app(scope, receive, add)


class ProblemCORS(CORSMiddleware):
    """Starlette's CORS middleware, with a rejected preflight answered as a problem."""

    def preflight_response(self, request_headers):
        resp = super().preflight_response(request_headers)
        if resp.status_code < 400:
            return resp
        detail = resp.body.decode(errors="replace") or "CORS preflight rejected"
        keep = {k: v for k, v in resp.headers.items() if k.lower() not in ("content-length", "content-type")}
        return problem_response(resp.status_code, "CORS preflight rejected", detail, "", headers=keep)


# ------------------------------------------------------------------------- entity tags (RFC 9110 §8.8.3, §13.1)


def _tags(header: str) -> list[str]:
    return [t.strip() for t in header.split(",") if t.strip()]


def none_match(header: str | None, etag: str) -> bool:
    """If-None-Match (weak comparison): whether `etag` (a strong tag, quoted) matches."""
    if not header:
        return False
    for t in _tags(header):
        if t == "*" or t.removeprefix("W/") == etag:
            return True
    return False


def match(header: str, etag: str) -> bool:
    """If-Match (strong comparison): whether `etag` matches; a weak tag never does."""
    return any(t == "*" or t == etag for t in _tags(header))
