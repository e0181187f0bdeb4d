"""`import toppra` without the plotting stack it imports at module level.

toppra 0.6.10 imports `matplotlib.pyplot` in `toppra.algorithm.algorithm` and
`toppra.parametrizer` and uses it only in its plotting helpers, which the planner never calls.
That import is most of toppra's own (measured: 0.25 s of 0.7 s unloaded, 1.3 s of 1.7 s on a
loaded 2-core machine). While toppra is imported, `matplotlib` and `matplotlib.pyplot` stand in
`sys.modules` as placeholders that import the real module on their first attribute access;
afterwards they are taken out again, so any later `import matplotlib` (a `vss plot`) gets the
real package, and toppra's own `plt` still works if it is ever used.
"""

from __future__ import annotations

import importlib
import sys
import threading
import types

_LOCK = threading.RLock()
#: The placeholders in sys.modules while toppra is imported (by name).
_PLACED: dict[str, types.ModuleType] = {}


def _take_out_placeholders() -> None:
    for name, placeholder in list(_PLACED.items()):
        if sys.modules.get(name) is placeholder:
            del sys.modules[name]
    _PLACED.clear()


class _Deferred(types.ModuleType):
    """A placeholder module: its first attribute access imports the real module `name` (if
    that happens while the placeholders are still in sys.modules, from another thread or
    from toppra's own import, they are taken out first: the real package is imported)."""

    def __init__(self, name: str):
        super().__init__(name)
        self.__dict__["_deferred_real"] = None

    def __getattr__(self, attr: str):
        real = self.__dict__["_deferred_real"]
        if real is None:
            with _LOCK:
                _take_out_placeholders()
                real = importlib.import_module(self.__name__)
            self.__dict__["_deferred_real"] = real
        return getattr(real, attr)


def _put_placeholders() -> None:
    """matplotlib and matplotlib.pyplot as placeholders, unless matplotlib is imported."""
    if "matplotlib" in sys.modules:
        return
    top = _Deferred("matplotlib")
    top.__path__ = []  # a package (so `import matplotlib.pyplot` resolves the submodule here)
    pyplot = _Deferred("matplotlib.pyplot")
    top.__dict__["pyplot"] = pyplot  # `import matplotlib.pyplot as plt` reads this attribute
    _PLACED.update({"matplotlib": top, "matplotlib.pyplot": pyplot})
    sys.modules.update(_PLACED)


def import_toppra() -> types.ModuleType:
    """`toppra` with `toppra.algorithm`, `toppra.constraint` and `toppra.interpolator` loaded,
    without importing matplotlib (unless something imported it already)."""
    mod = sys.modules.get("toppra.algorithm")
    if mod is not None and "toppra" in sys.modules:
        return sys.modules["toppra"]
    with _LOCK:
        _put_placeholders()
        try:
            import toppra
            import toppra.algorithm  # noqa: F401
            import toppra.constraint  # noqa: F401
            import toppra.interpolator  # noqa: F401
        finally:
            _take_out_placeholders()
    return toppra
