"""Record the golden sha256 of every sample ride's MCAP (tests/data/golden_tracks.json) for the
planner version at hand: run it in the commit that bumps the version, and say in the commit
why the bytes changed.

    .venv/bin/python tests/record_golden.py
"""

from __future__ import annotations

import hashlib
import importlib.metadata as md
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:] = [str(ROOT)] + [x for x in sys.path if Path(x or ".").resolve() != ROOT / "tests"]  # (tests/planner is not the planner)


def main() -> None:
    from planner import __version__
    from planner.export import bundle_mcap_bytes
    from planner.model.ride import load_ride
    from planner.pipeline import compile_ride

    out = {"planner_version": __version__,
           "recorded_with": {p: md.version(p) for p in ("numpy", "scipy", "toppra", "casadi", "highspy", "ruckig", "mcap", "zstandard")},
           "sha256": {}}
    for path in sorted((ROOT / "rides").glob("*.yaml")):
        out["sha256"][path.stem] = hashlib.sha256(bundle_mcap_bytes(compile_ride(load_ride(path)).bundle)).hexdigest()
        print(path.stem, out["sha256"][path.stem])
    (ROOT / "tests" / "data" / "golden_tracks.json").write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
