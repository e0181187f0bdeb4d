"""What a worker process keeps warm from one job to the next (issue 17): its cache of compile
steps (`planner.base.cache.ContentCache`) and the hash states of the artifacts it hashed
(`planner.base.cache.Sha256Prefixes`), which `stage_artifact` uses as it writes one. One of
each per process; nothing here is shared with another process but the cache's disk tier."""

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


#: Where an artifact is written before its name (its sha256) is known: a directory of the store.
STAGING_DIR = "staging"


def stage_artifact(artifact_dir: Path, kind: str, data: bytes) -> tuple[str, Path]:
    """The artifact's sha256 and a temp file of the store holding `data`, fsynced, for the
    caller to rename to its name: hashed (`artifact_sha256`) and written side by side in two
    threads (both release the GIL), so the store costs the longer of the two, not their sum."""
    from concurrent.futures import ThreadPoolExecutor

    from planner.export.track_file import staged_file

    from .job_state import ARTIFACT_EXT

    with ThreadPoolExecutor(1, thread_name_prefix="vss-hash") as pool:
        sha = pool.submit(artifact_sha256, data)
        tmp = staged_file(artifact_dir / STAGING_DIR / f"new.{ARTIFACT_EXT[kind]}", data)
        try:
            return sha.result(), tmp
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
