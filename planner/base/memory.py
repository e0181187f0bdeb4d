"""Freed memory kept for the next arrays: glibc's malloc tuned for compiles (issue 17).

A compile allocates and frees arrays of whole tracks again and again (a 180 s track at 1 kHz
is 1.4–13 MB per array). glibc serves such arrays from the heap once a large one has been freed
(its threshold for mmap follows the largest freed block, up to 32 MiB), but it hands the top of
the heap back to the kernel as soon as more than twice that is free there. So the next
arrays, a few milliseconds later, fault their pages in again, and the kernel zeroes each page
as it does so. Measured on the 180 s benchmark ride on a 2-core machine, against the commit
before (three alternating pairs): `vss compile` took 200–233 k minor faults and 1.09–1.22 s
of system time, and 110–111 k faults and 0.76–0.82 s with these settings (the same bytes; peak
RSS 278–281 MB against 261–263 MB). An edit recompiled through a cache: 21–24 k faults and
0.11–0.16 s, against 8.4 k and 0.05–0.07 s.

`keep_freed_memory()` sets, for this process and the processes it forks:

* the mmap threshold at glibc's largest, 32 MiB (smaller arrays come from the heap at once);
* the trim threshold at 1 GiB (up to that much free memory at the heap's top is kept);
* a top pad of 64 MiB (the heap grows in steps of at least that).

Only the programs of the project call it (the CLI, its batch workers and the service's worker
processes), first, before numpy is imported: a library must not retune the allocator of a
program that imports it, and set after numpy's and OpenBLAS's start the settings kept half as
much (an edit: 15.7 k faults instead of 8.4 k). Where the user has set any of glibc's malloc
variables (`MALLOC_*_` or `glibc.malloc` in `GLIBC_TUNABLES`), nothing is changed: theirs is
the choice. Not glibc (musl, macOS, Windows): nothing is changed.
"""

from __future__ import annotations

import os
import platform
import sys

#: mallopt's parameters (glibc's malloc.h).
M_TRIM_THRESHOLD, M_TOP_PAD, M_MMAP_THRESHOLD = -1, -2, -3
#: The values set (glibc accepts an mmap threshold of at most 32 MiB on 64-bit systems).
SETTINGS = ((M_MMAP_THRESHOLD, 32 << 20), (M_TRIM_THRESHOLD, 1 << 30), (M_TOP_PAD, 64 << 20))
#: glibc's own variables for these: where one is set, the user chose.
USER_VARIABLES = ("MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_", "MALLOC_MMAP_MAX_")


def _user_chose() -> bool:
    return any(v in os.environ for v in USER_VARIABLES) or "glibc.malloc" in os.environ.get("GLIBC_TUNABLES", "")


def keep_freed_memory() -> bool:
    """Tune glibc's malloc as the module docstring says; True when it was set (Linux with
    glibc, no malloc variable of the user's), else False and nothing changed."""
    if not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc" or _user_chose():
        return False
    import ctypes

    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    return all(mallopt(param, value) == 1 for param, value in SETTINGS)
