"""The same track bytes on every x86-64 machine: numpy's and OpenBLAS's CPU dispatch pinned.

numpy chooses its loops (sums, einsum, the transcendental functions) by the CPU's features when
it is imported, and OpenBLAS its kernels by the CPU's model; their last bits differ. Measured on
the sample rides: the track files of numpy's x86-64-v3 (AVX2) loops differ from those of its
x86-64-v2 ones, and OpenBLAS's Haswell kernels from its Sandybridge ones; the golden tracks of
planner 0.9.0, recorded on a CPU with AVX-512, were not those of an AVX2 one. So before numpy
is first imported (`planner/__init__.py` calls `pin()` first), the planner caps both at the
x86-64-v3 level (AVX2 and FMA, which every x86-64 server CPU of the last decade has): numpy's
AVX-512 loops off (`NPY_DISABLE_CPU_FEATURES`) and OpenBLAS's Haswell kernels
(`OPENBLAS_CORETYPE`, set only where the CPU has AVX2 and FMA). The variables go to the
processes the planner starts (batch workers, the service's workers) with the environment.

A variable already set is left as it is (NPY_DISABLE_CPU_FEATURES="" keeps numpy's own choice).
On a CPU without AVX2 and FMA, or another architecture, tracks verify the same but may differ in
their last bits from an x86-64-v3 machine's. Imports nothing (numpy must not be loaded yet).
"""

from __future__ import annotations

import os
import platform
import sys

#: numpy's dispatch targets above x86-64-v3, by the names of numpy 2.4 (its x86-64-v* groups)
#: and of the numpy releases before it.
NUMPY_ABOVE_V3 = "X86_V4 AVX512_ICL AVX512_SPR"
NUMPY_ABOVE_V3_BEFORE_2_4 = "AVX512F AVX512CD AVX512_KNL AVX512_KNM AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL AVX512_SPR"
#: OpenBLAS's kernels on every CPU with AVX2 and FMA.
OPENBLAS_CORE = "Haswell"


def _cpu_flags() -> set[str]:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def _numpy_names() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        major, minor = (int(x) for x in version("numpy").split(".")[:2])
    except (PackageNotFoundError, ValueError):
        return NUMPY_ABOVE_V3
    return NUMPY_ABOVE_V3 if (major, minor) >= (2, 4) else NUMPY_ABOVE_V3_BEFORE_2_4


def pin() -> None:
    """Set the two variables (unless set) on an x86-64 CPU; a warning if numpy was imported
    before, with loops above x86-64-v3 in use and no NPY_DISABLE_CPU_FEATURES of the user's
    (numpy's choice is made: tracks may then differ in their last bits from other machines')."""
    if platform.machine().lower() not in ("x86_64", "amd64"):
        return
    if "numpy" in sys.modules:
        if "NPY_DISABLE_CPU_FEATURES" not in os.environ and not pinned():  # (a set variable is a choice made)
            import warnings

            warnings.warn("numpy was imported before the planner and uses its AVX-512 loops: track files may differ in their last "
                          "bits from other machines' (import planner first, or set NPY_DISABLE_CPU_FEATURES="
                          f"'{NUMPY_ABOVE_V3}' and OPENBLAS_CORETYPE={OPENBLAS_CORE})", RuntimeWarning, stacklevel=3)
        return
    os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", _numpy_names())
    if {"avx2", "fma"} <= _cpu_flags():
        os.environ.setdefault("OPENBLAS_CORETYPE", OPENBLAS_CORE)


def active() -> dict:
    """What numpy (imported) and OpenBLAS run: numpy's dispatch targets in use, OpenBLAS's
    kernels as set (None: its own choice)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return {"numpy": [f for f in __cpu_dispatch__ if __cpu_features__.get(f)], "openblas": os.environ.get("OPENBLAS_CORETYPE")}


def pinned() -> bool:
    """True when numpy (imported) runs no loop above x86-64-v3."""
    return not set(active()["numpy"]) & set(NUMPY_ABOVE_V3.split() + NUMPY_ABOVE_V3_BEFORE_2_4.split())
