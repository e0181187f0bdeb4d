"""API keys (stored as SHA-256 hashes) and tenants."""

from __future__ import annotations

import hashlib
import secrets
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.orm import Session

from .db import ApiKey, Tenant

KEY_PREFIX = "vss_"


def hash_key(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()


@dataclass(frozen=True)
class Principal:
    tenant_id: str
    tenant_name: str


def ensure_tenant(session: Session, name: str) -> Tenant:
    t = session.scalar(select(Tenant).where(Tenant.name == name))
    if t is None:
        t = Tenant(name=name)
        session.add(t)
        session.flush()
    return t


def create_key(session: Session, tenant_name: str, key: str | None = None) -> str:
    """A new key for the tenant (created if needed). Returns the key: shown once, stored hashed."""
    t = ensure_tenant(session, tenant_name)
    key = key or KEY_PREFIX + secrets.token_urlsafe(32)
    if session.scalar(select(ApiKey).where(ApiKey.key_hash == hash_key(key))) is None:
        session.add(ApiKey(tenant_id=t.id, prefix=key[:12], key_hash=hash_key(key)))
    session.commit()
    return key


def principal_for(session: Session, key: str) -> Principal | None:
    row = session.execute(
        select(ApiKey, Tenant).join(Tenant, Tenant.id == ApiKey.tenant_id).where(ApiKey.key_hash == hash_key(key))
    ).first()
    if row is None:
        return None
    return Principal(tenant_id=row[1].id, tenant_name=row[1].name)
