"""The verification's range checks, memoized by the samples they read (incremental recompiles).

A range check (FK, equilibrium, interference, the safe stops of a range) is a pure function of
the rig document, the limits and the track's arrays over a window of samples. Its key is the
digests of the fixed blocks of DIGEST_BLOCK samples that overlap that window, for every array
it reads, with the window's bounds: equal keys mean equal inputs, so a stored result is the one
the check would compute (the verifier's own code computes every miss; nothing of the planner's
is trusted). Each block of each array is hashed once per verification.
"""

from __future__ import annotations

import threading
from typing import Any, Callable, TypeVar

import numpy as np

from ..base.cache import ContentCache, digest, fingerprint

R = TypeVar("R")

#: The track's arrays the verification reads. A per-sample range check is keyed by all of them:
#: which samples repeat the one before (computed once, `verify._repeats`) depends on every one.
TRACK_ARRAYS = ("p", "q", "v", "omega", "a", "alpha", "lengths", "speeds", "tensions")
#: Samples per hashed block (the ranges of `verify.sample_ranges` and of the safe stops are
#: multiples of it, so a window rarely reads a block it does not need).
DIGEST_BLOCK = 8192


class RangeMemo:
    """`memo(name, compute, lo, hi, arrays)`: compute(), or its stored result for the same
    samples [lo, hi) of `arrays` (names of the track's arrays), rig document and limits."""

    def __init__(self, cache: ContentCache, arrays: dict[str, np.ndarray], context: tuple):
        self.cache, self.arrays = cache, arrays
        self.K = next(iter(arrays.values())).shape[0]
        self.context = fingerprint(*context)
        self._digests: dict[tuple[str, int], bytes] = {}
        self._lock = threading.Lock()

    def _digest(self, name: str, block: int) -> bytes:
        key = (name, block)
        d = self._digests.get(key)
        if d is None:
            x = np.ascontiguousarray(self.arrays[name][block * DIGEST_BLOCK : (block + 1) * DIGEST_BLOCK])
            d = digest(memoryview(x).cast("B")) + repr((x.dtype.str, x.shape)).encode()
            with self._lock:
                self._digests[key] = d
        return d

    def key(self, name: str, lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> tuple:
        lo, hi = max(0, lo), min(self.K, hi)
        blocks = range(lo // DIGEST_BLOCK, -(-hi // DIGEST_BLOCK)) if hi > lo else range(0)
        return (self.context, name, lo, hi, extra, tuple((a, tuple(self._digest(a, b) for b in blocks)) for a in arrays))

    def __call__(self, name: str, compute: Callable[[], R], lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> R:
        return self.cache.memo(f"verification.{name}", self.key(name, lo, hi, arrays, extra), compute, disk=False)


def direct(name: str, compute: Callable[[], R], lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> R:
    """The range check without memory (a verification without a cache)."""
    return compute()
