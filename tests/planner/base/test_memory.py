"""glibc's malloc tuned by the project's programs (planner/base/memory.py), in fresh interpreters:
a setting of the allocator is the process's own."""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys

import pytest

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux") or platform.libc_ver()[0] != "glibc",
                                reason="glibc's malloc only")

#: Rounds of the arrays of a 180 s track at 1 kHz (their sizes in MB), allocated, written and
#: freed: the page faults of each round (the first faults its pages in either way).
PROBE = """
import json, resource, sys
from planner.base.memory import keep_freed_memory
tuned = keep_freed_memory() if sys.argv[1] == "1" else None  # (first, as the programs call it)
import numpy as np
sizes = [13, 13, 13, 4.3, 4.3, 4.3, 4.3, 4.3, 5.8, 1.4, 13, 13]
faults = []
for _ in range(6):
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    arrays = [np.ones(int(s * 1e6 / 8)) for s in sizes]
    del arrays
    faults.append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
print(json.dumps({"tuned": tuned, "faults": faults}))
"""


def _probe(tune: bool, **env) -> dict:
    clean = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_") and k != "GLIBC_TUNABLES"}
    out = subprocess.run([sys.executable, "-c", PROBE, "1" if tune else "0"], env=clean | env, capture_output=True, text=True,
                         check=True, timeout=120)
    return json.loads(out.stdout)


def test_freed_arrays_are_reused_without_faulting_their_pages_in_again():
    plain, tuned = _probe(False), _probe(True)
    assert tuned["tuned"] is True and plain["tuned"] is None
    # glibc's own thresholds hand part of the freed memory back: every round faults it in again
    # (measured: 5.9 k faults a round here, pages of 4 KB and 2 MB alike)
    assert min(plain["faults"][1:]) > 1000
    # kept: the later rounds take the memory of the first (measured: none)
    assert max(tuned["faults"][1:]) * 10 < min(plain["faults"][1:])


@pytest.mark.parametrize("env", [{"MALLOC_TRIM_THRESHOLD_": "1000000"}, {"GLIBC_TUNABLES": "glibc.malloc.trim_threshold=1000000"}])
def test_a_users_malloc_setting_is_left_as_it_is(env):
    assert _probe(True, **env)["tuned"] is False
