"""What a worker process keeps warm from one job to the next (issue 17): its cache of compile
steps (`planner.base.cache.ContentCache`) and the hash states of the artifacts it hashed
(`planner.base.cache.Sha256Prefixes`). One of each per process; nothing here is shared with
another process but the cache's disk tier."""

from __future__ import annotations

from pathlib import Path

#: This worker process's cache of compile steps, by (directory, bytes).
_CACHES: dict = {}


def compile_cache(artifact_dir: str | Path, max_bytes: int):
    """The `planner.base.cache.ContentCache` of this worker process: entries in memory, and
    the planned segments, the verification's blocks and the tracks' chunks also on disk in
    `cache/` beside the artifact directory (shared by the host's workers; not an artifact, not
    in any tenant's quota). None when `max_bytes` is 0."""
    if max_bytes <= 0:
        return None
    key = (str(artifact_dir), int(max_bytes))
    if key not in _CACHES:
        from planner.base.cache import ContentCache

        _CACHES.clear()
        _CACHES[key] = ContentCache(max_bytes, Path(artifact_dir).with_name("cache"))
    return _CACHES[key]


_SHA256: list = []


def artifact_sha256(data: bytes) -> str:
    """The sha256 (hex) of an artifact, through this worker process's `Sha256Prefixes`: the
    unchanged first chunks of a recompiled track are not hashed again."""
    if not _SHA256:
        from planner.base.cache import Sha256Prefixes

        _SHA256.append(Sha256Prefixes(entries=2048))
    return _SHA256[0].hexdigest(data)
