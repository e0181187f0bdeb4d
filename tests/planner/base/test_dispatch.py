"""planner.base.dispatch: numpy's and OpenBLAS's CPU dispatch pinned before numpy is imported."""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys

import pytest

from planner.base import dispatch

x86 = pytest.mark.skipif(platform.machine().lower() not in ("x86_64", "amd64"), reason="the pin is for x86-64 CPUs")

PROBE = """
import json, os
import planner
from planner.base.dispatch import pinned
print(json.dumps({"npy": os.environ.get("NPY_DISABLE_CPU_FEATURES"), "blas": os.environ.get("OPENBLAS_CORETYPE"), "pinned": pinned()}))
"""


def _probe(**env) -> dict:
    base = {k: v for k, v in os.environ.items() if k not in ("NPY_DISABLE_CPU_FEATURES", "OPENBLAS_CORETYPE")}
    out = subprocess.run([sys.executable, "-c", PROBE], env=base | env, capture_output=True, text=True, check=True, timeout=120)
    return json.loads(out.stdout)


@x86
def test_importing_the_planner_first_pins_numpy_below_avx512():
    got = _probe()
    assert got["npy"] == dispatch._numpy_names() and got["pinned"]
    assert got["blas"] == (dispatch.OPENBLAS_CORE if {"avx2", "fma"} <= dispatch._cpu_flags() else None)


@x86
def test_a_variable_already_set_is_left_as_it_is():
    got = _probe(NPY_DISABLE_CPU_FEATURES="", OPENBLAS_CORETYPE="Sandybridge")
    assert got["npy"] == "" and got["blas"] == "Sandybridge"


@x86
def test_numpy_imported_first_with_avx512_loops_is_warned_about(monkeypatch):
    monkeypatch.setattr(dispatch, "pinned", lambda: False)
    monkeypatch.delenv("NPY_DISABLE_CPU_FEATURES", raising=False)
    with pytest.warns(RuntimeWarning, match="AVX-512"):
        dispatch.pin()
    import warnings

    monkeypatch.setenv("NPY_DISABLE_CPU_FEATURES", "")  # the user's own choice: nothing to say
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dispatch.pin()
    monkeypatch.delenv("NPY_DISABLE_CPU_FEATURES")
    monkeypatch.setattr(dispatch, "pinned", lambda: True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dispatch.pin()  # numpy is imported here, pinned: nothing to say


def test_the_test_process_itself_is_pinned():
    """conftest imports the planner before numpy: the goldens are checked as they are made."""
    if platform.machine().lower() in ("x86_64", "amd64"):
        assert dispatch.pinned()
