"""Typed dependencies: settings, database sessions, the authenticated tenant."""

from __future__ import annotations

from typing import Annotated, Iterator

from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy.orm import Session

from .problems import Problem
from .security import Principal, principal_for
from .settings import Settings

_bearer = HTTPBearer(auto_error=False, description="API key: `Authorization: Bearer vss_...`")


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


def get_session(request: Request) -> Iterator[Session]:
    with request.app.state.Session() as s:
        yield s


#: Seconds a verified key stays in the in-process cache (a revoked key may live this long).
KEY_CACHE_S = 30.0


def _lookup(Session, key: str) -> Principal | None:
    with Session() as s:
        return principal_for(s, key)


async def get_principal(request: Request, creds: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]) -> Principal:
    """The tenant of the API key; verified keys are cached for KEY_CACHE_S (no DB hit per request)."""
    import time

    from starlette.concurrency import run_in_threadpool

    from .security import hash_key

    if creds is None or not creds.credentials:
        raise Problem(401, "Unauthorized", "send an API key as `Authorization: Bearer KEY`", headers={"WWW-Authenticate": "Bearer"})
    cache: dict = request.app.state.key_cache
    h = hash_key(creds.credentials)
    hit = cache.get(h)
    if hit is not None and hit[1] > time.monotonic():
        return hit[0]
    p = await run_in_threadpool(_lookup, request.app.state.Session, creds.credentials)
    if p is None:
        raise Problem(401, "Unauthorized", "unknown API key", headers={"WWW-Authenticate": "Bearer"})
    if len(cache) > 10_000:
        cache.clear()
    cache[h] = (p, time.monotonic() + KEY_CACHE_S)
    return p


SettingsDep = Annotated[Settings, Depends(get_settings)]
SessionDep = Annotated[Session, Depends(get_session)]
PrincipalDep = Annotated[Principal, Depends(get_principal)]
