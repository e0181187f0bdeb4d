"""The verification's range checks, memoized by the samples they read (incremental recompiles).

A range check (FK, equilibrium, interference, the safe stops of a range) is a pure function of
the rig document, the limits and the track's arrays over a window of samples. Its key is the
digests of exactly the samples of that window, for every array it reads, with the window's
bounds: the fixed blocks of DIGEST_BLOCK samples that lie inside the window by their digests
(each block of each array is hashed once per verification), the parts of blocks at its edges
(a check's halo of neighbours) by digests of just those samples, so an edit outside a window
never changes its key. Equal keys mean equal inputs, so a stored result is the one the check
would compute (the verifier's own code computes every miss; nothing of the planner's is
trusted).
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

    def _digest(self, name: str, a: int, b: int) -> bytes:
        """The digest of samples [a, b) of array `name` (with their dtype and shape)."""
        key = (name, a, b)
        d = self._digests.get(key)
        if d is None:
            x = np.ascontiguousarray(self.arrays[name][a:b])
            d = digest(memoryview(x).cast("B")) + repr((x.dtype.str, x.shape)).encode()
            with self._lock:
                self._digests[key] = d
        return d

    def pieces(self, lo: int, hi: int) -> list[tuple[int, int]]:
        """[lo, hi) cut at the multiples of DIGEST_BLOCK: whole blocks, and at the edges the
        parts of blocks that the window reads."""
        size = DIGEST_BLOCK
        lo, hi = max(0, lo), min(self.K, hi)
        return [(max(lo, b * size), min(hi, (b + 1) * size)) for b in range(lo // size, -(-hi // size))] if hi > lo else []

    def key(self, name: str, lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> tuple:
        lo, hi = max(0, lo), min(self.K, hi)
        pieces = self.pieces(lo, hi)
        return (self.context, name, lo, hi, extra, tuple((n, tuple(self._digest(n, a, b) for a, b in pieces)) for n in arrays))

    def __call__(self, name: str, compute: Callable[[], R], lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> R:
        return self.cache.memo(f"verification.{name}", self.key(name, lo, hi, arrays, extra), compute)


def direct(name: str, compute: Callable[[], R], lo: int, hi: int, arrays: tuple[str, ...], extra: Any = ()) -> R:
    """The range check without memory (a verification without a cache)."""
    return compute()
