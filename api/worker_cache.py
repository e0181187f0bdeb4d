"""What a worker process keeps warm from one job to the next (issue 17): its cache of compile
steps (`planner.base.cache.ContentCache`) and the hash states of the artifacts it hashed
(`planner.base.cache.Sha256Prefixes`), which `stage_artifact` uses as it writes one. One of
each per process; nothing here is shared with another process but the cache's disk tier."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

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


def _sha256_prefixes():
    """This worker process's `Sha256Prefixes`: the unchanged first chunks of a recompiled
    track are not hashed again."""
    if not _SHA256:
        from planner.base.cache import Sha256Prefixes

        _SHA256.append(Sha256Prefixes(entries=2048))
    return _SHA256[0]


#: Where an artifact is written before its name (its sha256) is known: a directory of the store.
STAGING_DIR = "staging"


class _HashedFile:
    """A binary file whose bytes are also fed to a sha256 stream by a second thread (hashing
    releases the GIL), as they are written: the hash costs the writer no time but the hand-over."""

    def __init__(self, f, stream):
        import queue
        import threading

        self._f, self._stream, self.size = f, stream, 0
        self._q: queue.SimpleQueue = queue.SimpleQueue()
        self._failed: list[BaseException] = []
        self._thread = threading.Thread(target=self._hash, name="vss-hash", daemon=True)
        self._thread.start()

    def _hash(self) -> None:
        while (data := self._q.get()) is not None:
            if not self._failed:
                try:
                    self._stream.update(data)
                except BaseException as exc:  # noqa: BLE001  (raised by hexdigest, in the writer's thread)
                    self._failed.append(exc)

    def write(self, data) -> int:
        self._f.write(data)
        self._q.put(data if isinstance(data, bytes) else bytes(data))
        self.size += len(data)
        return len(data)

    def hexdigest(self) -> str:
        self.close()
        if self._failed:
            raise self._failed[0]
        return self._stream.hexdigest()

    def close(self) -> None:
        if self._thread.is_alive():
            self._q.put(None)
            self._thread.join()


def stage_artifact(artifact_dir: Path, kind: str, write: Callable[[BinaryIO], object]) -> tuple[str, Path, int]:
    """The artifact's sha256, a temp file of the store holding it (fsynced, for the caller to
    rename to its name) and its size. `write` writes the artifact to a binary file (a track
    file: `planner.export.write_bundle` streams it there, never whole in memory);
    hashed as written, by this worker's `Sha256Prefixes` in a second thread, so the store costs
    the longer of the two, not their sum (what the hash has not reached yet is held by
    reference: the writer's own bytes objects)."""
    from planner.export.track_file import staged_file

    from .job_state import ARTIFACT_EXT

    box: list[_HashedFile] = []

    def hashed(f) -> None:
        hf = _HashedFile(f, _sha256_prefixes().stream())
        box.append(hf)
        try:
            write(hf)
        finally:
            hf.close()

    tmp = staged_file(artifact_dir / STAGING_DIR / f"new.{ARTIFACT_EXT[kind]}", hashed)
    try:
        return box[0].hexdigest(), tmp, box[0].size
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
