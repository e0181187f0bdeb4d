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


def get_principal(
    request: Request,
    creds: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
    session: Annotated[Session, Depends(get_session)],
) -> Principal:
    if creds is None or not creds.credentials:
        raise Problem(401, "Unauthorized", "send an API key as `Authorization: Bearer KEY`", headers={"WWW-Authenticate": "Bearer"})
    p = principal_for(session, creds.credentials)
    if p is None:
        raise Problem(401, "Unauthorized", "unknown API key", headers={"WWW-Authenticate": "Bearer"})
    return p


SettingsDep = Annotated[Settings, Depends(get_settings)]
SessionDep = Annotated[Session, Depends(get_session)]
PrincipalDep = Annotated[Principal, Depends(get_principal)]
