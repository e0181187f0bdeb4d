import itertools
import json
import os
import socket
from pathlib import Path

import planner  # noqa: F401  (first: it pins numpy's CPU dispatch before numpy is imported)

import numpy as np
import pytest
from hypothesis import settings

ROOT = Path(__file__).resolve().parents[1]


def _shared() -> Path:
    for cand in (os.environ.get("VSS_SHARED"), ROOT.parent / "shared", ROOT / "shared"):
        if cand and (Path(cand) / "reference" / "paper_cases.json").is_file():
            return Path(cand)
    # fallback: a copy kept in the repo so a clone without ../shared still tests the numbers
    return ROOT / "tests" / "data"


#: Loopback ports for the servers the tests start: a block per xdist worker, below Linux's
#: ephemeral range (32768-60999, where bind(0) and outgoing connections draw from).
PORT_BASE, PORT_BLOCK = 20000, 1000
_ports = itertools.count()


def free_port() -> int:
    """A loopback port no other test process is handed: this xdist worker's block, counted up
    (a port in use by something else is skipped). bind(0)'s choice is free only at that moment:
    the server binds it a second or more later, once Python has started, and CI once saw another
    worker's server bind the same port meanwhile, so a readiness check reached the wrong server.
    A server restarted on its own port (a crash test) cannot lose it either."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "gw0")
    index = int(worker[2:]) if worker[2:].isdigit() else 0
    base = PORT_BASE + PORT_BLOCK * (index % 12)
    for _ in range(PORT_BLOCK):
        port = base + next(_ports) % PORT_BLOCK
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError(f"no free loopback port in {base}-{base + PORT_BLOCK - 1}")


settings.register_profile("ci", max_examples=150, deadline=None, derandomize=True)
settings.register_profile("dev", max_examples=60, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def paper_cases() -> dict:
    p = _shared() / "reference" / "paper_cases.json"
    if not p.is_file():
        p = ROOT / "tests" / "data" / "paper_cases.json"
    return json.loads(p.read_text())


@pytest.fixture(scope="session")
def rig():
    from planner.rigs.loading import load_rig

    return load_rig("williams2007")


@pytest.fixture
def rng():
    return np.random.default_rng(20071)


RIDES = sorted((ROOT / "rides").glob("*.yaml"))


@pytest.fixture(scope="session")
def compiled_rides():
    """Every sample ride compiled once per test session (name → CompiledRide)."""
    from planner.model.ride import load_ride
    from planner.pipeline.compile import compile_ride

    return {p.stem: compile_ride(load_ride(p)) for p in RIDES}


def ride_doc(**over):
    """A small valid ride document with overrides."""
    doc = {
        "format": "vss-ride/1",
        "name": "t",
        "rig": "williams2007",
        "output_rate_hz": 200,
        "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0]}],
    }
    doc.update(over)
    return doc


def npm_ci_once(folder: Path, timeout: float = 600) -> None:
    """`npm ci` in `folder` (from its lock file) unless a complete install is there: one test
    process at a time (an exclusive lock beside it), so that a test in another xdist worker never
    runs a tool while this one is half installed; done is a stamp written after npm's success."""
    import fcntl
    import subprocess

    stamp = folder / "node_modules" / ".vss-npm-ci-done"
    with open(folder / ".npm-ci.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if stamp.exists():
            return
        p = subprocess.run(["npm", "ci", "--prefix", str(folder), "--no-audit", "--no-fund", "--silent"], capture_output=True, text=True,
                           timeout=timeout)
        assert p.returncode == 0, p.stdout + p.stderr
        stamp.write_text("npm ci done\n")
