"""A content-addressed cache of a compile's costly pure steps (issue 17: incremental recompiles).

An entry is reached only by presenting its exact inputs: its key is the BLAKE3 hash of the step's
name, the planner's own source code (`code_fingerprint`: any edit of the planner is a new key
space) and a canonical encoding of every input (`fingerprint`: arrays by dtype, shape and bytes,
floats by their IEEE bits, dataclasses by their fields, pydantic models by their JSON). A step
is cached only when all of its inputs can be encoded so (else `Uncacheable`: it is computed), and
only its successful results are stored, so a compile with a cache returns exactly the bytes of
one without (tested).

`ContentCache` keeps entries pickled (a cached value can never be changed through a result that
was handed out) in memory, least recently used first out beyond `max_bytes`, and optionally on
disk (one file per entry, written atomically, bounded by the same number of bytes, oldest access
first out). The disk tier is for steps whose result is small beside its cost (planned segments,
the verification's blocks) or costly to make again (a track file's compressed chunks); the
bulky per-sample steps that are quick to recompute stay in memory (`disk=False`). A value nothing can change (bytes,
and frozen dataclasses and tuples of them: a track file's chunks) may be kept as itself in
the memory tier (`shared=True`): every hit there hands out that one object, without a copy.
Several processes may share a directory: an entry another process evicted, or a damaged file,
is a miss. Thread-safe. Disk entries are pickles: the directory must be writable by the planner's own user alone (the service's data
directory is), as anyone who can write there can run code in the process that reads it.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import pickle
import struct
import threading
from collections import OrderedDict
from pathlib import Path
from typing import Any, Callable, TypeVar

import blake3
import numpy as np

R = TypeVar("R")

#: What `ContentCache.get` returns for a key it does not hold.
MISS = object()
#: Default bound of each tier [bytes] ($VSS_CACHE_BYTES).
DEFAULT_CACHE_BYTES = 512 * 2**20


class _Shared:
    """A memory entry kept as the value itself (`ContentCache.put(..., shared=True)`); its
    length is the bytes it accounts for."""

    __slots__ = ("nbytes", "value")

    def __init__(self, value: Any, nbytes: int):
        self.value, self.nbytes = value, int(nbytes)

    def __len__(self) -> int:
        return self.nbytes


class Uncacheable(TypeError):
    """An input of a step has no content encoding (the step is computed, not cached)."""


def _feed(h, x: Any) -> None:
    """Feed a canonical, type-tagged encoding of `x` into the hash `h`."""
    if x is None or isinstance(x, bool):
        h.update(b"N" if x is None else (b"T" if x else b"F"))
    elif isinstance(x, (int, np.integer)):
        s = str(int(x)).encode()
        h.update(b"i%d:" % len(s) + s)
    elif isinstance(x, (float, np.floating)):
        h.update(b"f" + struct.pack("<d", float(x)))
    elif isinstance(x, str):
        b = x.encode()
        h.update(b"s%d:" % len(b) + b)
    elif isinstance(x, bytes):
        h.update(b"b%d:" % len(x) + x)
    elif isinstance(x, np.ndarray):
        if x.dtype == object:
            raise Uncacheable("object arrays have no content encoding")
        a = np.ascontiguousarray(x)
        h.update(b"a" + a.dtype.str.encode() + repr(a.shape).encode())
        h.update(memoryview(a).cast("B"))
    elif isinstance(x, (tuple, list)):
        h.update(b"l%d:" % len(x))
        for v in x:
            _feed(h, v)
    elif isinstance(x, dict):
        h.update(b"d%d:" % len(x))
        for k in sorted(x, key=repr):
            _feed(h, k)
            _feed(h, x[k])
    elif hasattr(x, "content_key"):  # paths, contexts, rigs: what they are built from
        h.update(b"o" + type(x).__qualname__.encode() + _object_digest(x, lambda sub: _feed(sub, x.content_key())))
    elif dataclasses.is_dataclass(x) and not isinstance(x, type):
        def fields(sub):
            for f in dataclasses.fields(x):
                _feed(sub, f.name)
                _feed(sub, getattr(x, f.name))

        if x.__dataclass_params__.frozen:
            h.update(b"c" + type(x).__qualname__.encode() + _object_digest(x, fields))
        else:
            h.update(b"c" + type(x).__qualname__.encode())
            fields(h)
    elif hasattr(x, "model_dump_json"):  # pydantic models
        h.update(b"m" + type(x).__qualname__.encode())
        _feed(h, x.model_dump_json())
    else:
        raise Uncacheable(f"no content encoding for {type(x).__qualname__}")


def _object_digest(x: Any, encode: Callable[[Any], None]) -> bytes:
    """The digest of an immutable object's encoding (`encode(h)` feeds it into h), kept on the
    object after the first time: a timing or a path enters many keys of one compile. Objects
    without a __dict__ are encoded each time."""
    d = getattr(x, "__dict__", None)
    got = d.get("_content_digest") if d is not None else None
    if got is None:
        sub = hasher()
        encode(sub)
        got = sub.digest()
        if d is not None:
            d["_content_digest"] = got
    return got


def hasher():
    """A collision-resistant hash for keys (BLAKE3: the cache is shared by tenants, so keys
    must be cryptographic; it hashes here at ~8× the speed of blake2b)."""
    return blake3.blake3()


def digest(data) -> bytes:
    """The 32-byte BLAKE3 digest of a bytes-like object (arrays: C-contiguous)."""
    return blake3.blake3(data).digest()


def fingerprint(*parts: Any) -> str:
    """The hash (hex) of the canonical encoding of `parts`; raises `Uncacheable`."""
    h = hasher()
    _feed(h, parts)
    return h.hexdigest()


@functools.lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """The hash of the planner package's sources and data files (every file under `planner/`
    but caches): part of every key, so no entry outlives a change of the code."""
    root = Path(__file__).resolve().parents[1]
    h = hasher()
    for p in sorted(root.rglob("*")):
        if p.is_file() and "__pycache__" not in p.parts and p.suffix not in (".pyc", ".pyo"):
            h.update(str(p.relative_to(root)).encode() + b"\0")
            h.update(p.read_bytes())
    return h.hexdigest()


def step_key(name: str, *inputs: Any) -> str:
    """The key of step `name` on `inputs` within this code (raises `Uncacheable`)."""
    return fingerprint(code_fingerprint(), name, inputs)


class ContentCache:
    """Pickled entries by key, in memory (LRU beyond `memory_bytes`, default `max_bytes`) and,
    with `directory`, on disk (beyond `max_bytes` there, the entries accessed longest ago are
    removed)."""

    def __init__(self, max_bytes: int = DEFAULT_CACHE_BYTES, directory: str | os.PathLike | None = None, *,
                 memory_bytes: int | None = None):
        self.max_bytes = int(max_bytes)
        self.memory_max = self.max_bytes if memory_bytes is None else int(memory_bytes)
        self.directory = Path(directory) if directory is not None else None
        self._mem: OrderedDict[str, bytes | _Shared] = OrderedDict()
        self._mem_bytes = 0
        self._lock = threading.Lock()
        self.hits = self.misses = 0
        self._disk_bytes: int | None = None  # scanned at the first write

    @classmethod
    def from_env(cls, directory: str | os.PathLike | None = None, *, memory_bytes: int | None = None) -> ContentCache:
        """A cache bounded by $VSS_CACHE_BYTES (default 512 MiB per tier; `memory_bytes` bounds
        the memory tier instead)."""
        raw = os.environ.get("VSS_CACHE_BYTES", "").strip()
        try:
            n = int(float(raw)) if raw else DEFAULT_CACHE_BYTES
        except ValueError:
            from .errors import InputError

            raise InputError(f"must be a number of bytes, not {raw!r}", location="VSS_CACHE_BYTES") from None
        return cls(max(0, n), directory, memory_bytes=memory_bytes)

    # -- the tiers ---------------------------------------------------------------------------
    def _path(self, key: str) -> Path:
        assert self.directory is not None
        return self.directory / key[:2] / f"{key}.pkl"

    def get(self, key: str) -> Any:
        """The value stored under `key`, or `MISS`."""
        with self._lock:
            blob = self._mem.get(key)
            if blob is not None:
                self._mem.move_to_end(key)
        if isinstance(blob, _Shared):
            with self._lock:
                self.hits += 1
            return blob.value
        if blob is None and self.directory is not None:
            try:
                p = self._path(key)
                blob = p.read_bytes()
                os.utime(p)  # its access, for the disk tier's order
            except OSError:
                blob = None
            if blob is not None:
                self._remember(key, blob)
        try:
            value = MISS if blob is None else pickle.loads(blob)
        except Exception:  # noqa: BLE001  a damaged entry (a full disk, a killed writer elsewhere): a miss, and gone
            value = MISS
            self._forget(key)
        with self._lock:
            if value is MISS:
                self.misses += 1
            else:
                self.hits += 1
        return value

    def _forget(self, key: str) -> None:
        with self._lock:
            blob = self._mem.pop(key, None)
            self._mem_bytes -= len(blob) if blob is not None else 0
        if self.directory is not None:
            try:
                self._path(key).unlink()
            except OSError:
                pass

    def put(self, key: str, value: Any, *, disk: bool = True, shared: bool = False) -> None:
        """Store `value` under `key` (a value that cannot be pickled is not stored). `shared`:
        keep the value itself in the memory tier and hand it out to every hit; only for values
        nothing can change (bytes, frozen dataclasses and tuples of them). It accounts for
        `value.nbytes` when it has one, else its pickle's length. With `disk` (and a
        directory) the pickle goes to the disk tier too, shared or not."""
        blob = None
        if not shared or getattr(value, "nbytes", None) is None or (disk and self.directory is not None):
            try:
                blob = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
            except (TypeError, AttributeError, pickle.PicklingError):
                return
        if shared:
            nbytes = getattr(value, "nbytes", None)
            self._remember(key, _Shared(value, len(blob) if nbytes is None else nbytes))
        else:
            self._remember(key, blob)
        if disk and self.directory is not None and len(blob) <= self.max_bytes:
            self._write(key, blob)

    def _remember(self, key: str, blob: bytes | _Shared) -> None:
        if len(blob) > self.memory_max:
            return
        with self._lock:
            old = self._mem.pop(key, None)
            self._mem_bytes -= len(old) if old is not None else 0
            self._mem[key] = blob
            self._mem_bytes += len(blob)
            while self._mem_bytes > self.memory_max:
                _, gone = self._mem.popitem(last=False)
                self._mem_bytes -= len(gone)

    def _write(self, key: str, blob: bytes) -> None:
        p = self._path(key)
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            tmp = p.with_name(f".{p.name}.{os.getpid()}.{threading.get_ident()}")
            tmp.write_bytes(blob)
            os.replace(tmp, p)
        except OSError:  # a full or read-only disk: the memory tier still serves
            return
        with self._lock:
            if self._disk_bytes is None:
                self._disk_bytes = sum(f.stat().st_size for f in self._disk_files())
            else:
                self._disk_bytes += len(blob)
            over = self._disk_bytes > self.max_bytes
        if over:
            self._evict_disk()

    def _disk_files(self) -> list[Path]:
        return [f for f in self.directory.glob("??/*.pkl")] if self.directory is not None else []

    def _evict_disk(self) -> None:
        entries = []
        for f in self._disk_files():
            try:
                st = f.stat()
            except OSError:
                continue
            entries.append((st.st_mtime_ns, st.st_size, f))
        entries.sort(key=lambda e: e[0])
        total = sum(e[1] for e in entries)
        for _, size, f in entries:
            if total <= self.max_bytes:
                break
            try:
                f.unlink()
            except OSError:
                pass
            total -= size
        with self._lock:
            self._disk_bytes = total

    @property
    def memory_bytes(self) -> int:
        return self._mem_bytes

    def stats(self) -> dict[str, int]:
        return {"hits": self.hits, "misses": self.misses, "memory_bytes": self._mem_bytes, "entries": len(self._mem)}

    # -- steps -------------------------------------------------------------------------------
    def memo(self, name: str, inputs: tuple, compute: Callable[[], R], *, disk: bool = True, store: bool = True,
             shared: bool = False) -> R:
        """compute(), or the result it returned before on the same `inputs` (errors are not
        stored; inputs without an encoding are computed every time; with `store` False a miss
        is computed and not stored: a value that is not the step's result, a guess; `shared`:
        see `put`)."""
        try:
            key = step_key(name, *inputs)
        except Uncacheable:
            return compute()
        hit = self.get(key)
        if hit is not MISS:
            return hit
        value = compute()
        if store:
            self.put(key, value, disk=disk, shared=shared)
        return value


def memo(cache: ContentCache | None, name: str, inputs: tuple, compute: Callable[[], R], *, disk: bool = True) -> R:
    """`cache.memo(...)`, or compute() without a cache."""
    return compute() if cache is None else cache.memo(name, inputs, compute, disk=disk)


class Sha256Prefixes:
    """SHA-256 of byte strings that share prefixes with earlier ones, without hashing those
    prefixes again: the hash state after every whole `piece`-byte prefix is kept in memory (the
    last `entries` of them), found by a BLAKE3 chain over the pieces (keyᵢ = BLAKE3(keyᵢ₋₁ ‖
    BLAKE3 of piece i) from an empty key₋₁, so equal keys mean equal prefixes), and the hash
    resumes after the longest prefix it knows (also as the bytes come: `stream`). SHA-256 runs
    at ~0.2–0.3 GB/s here and BLAKE3 at ~3 GB/s: a recompiled track whose first chunks are
    unchanged is hashed in what its changed tail costs. The digests are hashlib's (tested).
    Thread-safe (a stream is one thread's)."""

    def __init__(self, piece: int = 1 << 20, entries: int = 8192):
        self.piece, self.entries = int(piece), int(entries)
        self._states: OrderedDict[bytes, Any] = OrderedDict()
        self._lock = threading.Lock()
        #: bytes fed to SHA-256 by the last `hexdigest` (the rest was resumed)
        self.hashed_bytes = 0

    def hexdigest(self, data) -> str:
        s = self.stream()
        s.update(data)
        return s.hexdigest()

    def stream(self) -> _Sha256Stream:
        """An incremental hash (`update(bytes)` any number of times, then `hexdigest()`):
        a known prefix is resumed as it is met, so bytes can be hashed as they are written."""
        return _Sha256Stream(self)

    def _known(self, key: bytes):
        with self._lock:
            state = self._states.get(key)
            if state is not None:
                self._states.move_to_end(key)
            return state

    def _keep(self, key: bytes, state) -> None:
        with self._lock:
            self._states[key] = state
            while len(self._states) > self.entries:
                self._states.popitem(last=False)


class _Sha256Stream:
    """`Sha256Prefixes.stream()`: whole pieces are chained (BLAKE3) as they come; while their
    prefix is known its state is taken, and after an unknown piece up to `AHEAD` more are held
    unhashed (a longer prefix may be known beyond an evicted one) before hashing resumes from
    the last known state; from then on every piece is hashed and its state kept."""

    AHEAD = 8

    def __init__(self, owner: Sha256Prefixes):
        import hashlib

        self._o, self._buf, self._key = owner, bytearray(), b""
        self._h = hashlib.sha256()  # the state after the prefix known or hashed so far
        self._pending: list[tuple[bytes, bytes]] = []  # (key, piece) after it, not hashed yet
        self._diverged = False
        self._hashed = 0

    def update(self, data) -> None:
        mv, P = memoryview(data).cast("B"), self._o.piece
        i = 0
        if self._buf:
            i = min(P - len(self._buf), len(mv))
            self._buf += mv[:i]
            if len(self._buf) < P:
                return
            self._piece(bytes(self._buf))
            self._buf = bytearray()
        while len(mv) - i >= P:
            self._piece(mv[i : i + P])
            i += P
        self._buf += mv[i:]

    def _piece(self, piece) -> None:
        self._key = key = blake3.blake3(self._key + blake3.blake3(piece).digest()).digest()
        if not self._diverged:
            state = self._o._known(key)
            if state is not None:
                self._h, self._pending = state.copy(), []
                return
            self._pending.append((key, bytes(piece)))
            if len(self._pending) <= self.AHEAD:
                return
            self._flush()
            return
        self._hash(key, piece)

    def _hash(self, key: bytes, piece) -> None:
        self._h.update(piece)
        self._hashed += len(piece)
        self._o._keep(key, self._h.copy())

    def _flush(self) -> None:
        self._diverged = True
        for key, piece in self._pending:
            self._hash(key, piece)
        self._pending = []

    def hexdigest(self) -> str:
        self._flush()
        h = self._h.copy()
        h.update(self._buf)
        self._o.hashed_bytes = self._hashed + len(self._buf)
        return h.hexdigest()
