"""The look-ahead: `build_segments`' costly steps run ahead of it in a thread pool, keyed
exactly by their arguments, so that the result is that of the serial build."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..trajectory.path import SinePath, SplinePath

_WAIT = object()


def _in_place(fn, args: tuple, where: tuple, guess=_WAIT):
    """Run a costly step where it is needed (the serial build): fn(*args, *where)."""
    return fn(*args, *where)


def _arg_key(x) -> Any:
    """A hashable stand-in for an argument of a costly step: its value (paths by the inputs
    they are built from, arrays by their bytes); the rig, limits and options by identity, as
    both passes share them."""
    if isinstance(x, (SplinePath, SinePath)):
        return _arg_key(x.key)
    if isinstance(x, np.ndarray):
        return (x.dtype.str, x.shape, x.tobytes())
    if isinstance(x, (list, tuple)):
        return tuple(_arg_key(v) for v in x)
    if x is None or isinstance(x, (bool, int, float, str)):
        return x
    return ("id", id(x))


class _StopDry(Exception):
    """The dry pass cannot go on without a result it may not guess."""


class _Ahead:
    """Runs build_segments' costly steps ahead of it in a thread pool.

    Each step is fn(*args, *where): `where` (segment index, keyframes, start time, wording) only
    names the place in reports and messages, so a successful result depends on `args` alone.
    A first, dry pass over the ride submits each step it meets, keyed by its args, and goes on
    with a guess (a move of no duration, an authored segment played as written). A step without
    a guess (a PTP move, whose end decides what follows) is waited for while nothing has been
    guessed yet, and ends the dry pass after that. The real pass takes each result from the
    future with the same args; a step that failed there is run again in place, so its error
    names this pass's place. Where a guess was wrong, later args differ: the first step
    without a future cancels the queued ones and is computed in place, as are all after it
    that find none. Either way the segments and errors are those of the serial build."""

    def __init__(self, pool):
        self.pool = pool
        self.futures: dict = {}
        self.dry = True
        self.guessed = False
        self.taken = self.computed = 0  # real-pass steps from a future, and in place

    def __call__(self, fn, args: tuple, where: tuple, guess=_WAIT):
        key = (fn.__name__, _arg_key(args))
        fut = self.futures.get(key)
        if self.dry:
            if guess is _WAIT and self.guessed:
                raise _StopDry
            if fut is None:
                fut = self.futures[key] = self.pool.submit(fn, *args, *where)
            if guess is _WAIT:
                return fut.result()
            self.guessed = True
            return guess
        if fut is None or fut.cancelled():
            self.cancel()
            self.computed += 1
            return fn(*args, *where)
        if fut.exception() is not None:
            return fn(*args, *where)  # the same error, named from here
        self.taken += 1
        return fut.result()

    def cancel(self) -> None:
        for fut in self.futures.values():
            fut.cancel()
