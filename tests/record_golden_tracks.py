"""Record tests/data/golden_tracks.json anew: the sha256 of every sample ride's MCAP bytes, with
the planner version and the versions of the packages that shape them.

    .venv/bin/python -m tests.record_golden_tracks

Run it in the commit that changes the bytes (and bumps the planner version), and say in the
commit message why the bytes changed. The bytes are those of an x86-64-v3 machine
(`planner.base.dispatch`: numpy's and OpenBLAS's CPU dispatch pinned there, recorded too).
`test_every_sample_ride_gives_its_golden_track` checks it.
"""

from __future__ import annotations

import hashlib
import json
from importlib.metadata import version

from tests.conftest import RIDES, ROOT

PATH = ROOT / "tests" / "data" / "golden_tracks.json"
PACKAGES = ("numpy", "scipy", "toppra", "casadi", "highspy", "ruckig", "mcap", "zstandard")


def main() -> None:
    from planner import __version__
    from planner.export import bundle_mcap_bytes
    from planner.model.ride import load_ride
    from planner.pipeline.compile import compile_ride

    sha = {}
    for p in RIDES:
        sha[p.stem] = hashlib.sha256(bundle_mcap_bytes(compile_ride(load_ride(p)).bundle)).hexdigest()
        print(f"{p.stem}: {sha[p.stem]}")
    from planner.base.dispatch import active

    doc = {"planner_version": __version__, "recorded_with": {k: version(k) for k in PACKAGES} | {"cpu_dispatch": active()}, "sha256": sha}
    PATH.write_text(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {PATH.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
