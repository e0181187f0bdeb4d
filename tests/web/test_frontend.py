"""The front end's own checks, from the Python suite (so `make test` runs them): its unit tests
(vitest: ride ↔ table, MCAP decoding, decimation, rider G and MSDV, …), the type check, and a
reproducible build — `npm ci` + `vite build` from the sources and the lock file give exactly
the bundle committed in api/webapp (which `vss serve` ships)."""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
from pathlib import Path

import pytest

pytestmark = [pytest.mark.node, pytest.mark.xdist_group("frontend")]

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "web"
BUNDLE = ROOT / "api" / "webapp"


@pytest.fixture(scope="module")
def npm():
    if not (WEB / "package.json").is_file():
        pytest.skip("web/ sources are not in this tree (the container image ships only the bundle)")
    if shutil.which("node") is None or shutil.which("npm") is None:
        pytest.skip("node/npm are not installed (.ci/run installs them)")
    lock = (WEB / "package-lock.json").read_bytes()
    stamp = WEB / "node_modules" / ".vss-lock"
    if not stamp.is_file() or stamp.read_bytes() != lock:
        p = subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=WEB, capture_output=True, text=True, timeout=900)
        assert p.returncode == 0, p.stdout + p.stderr
        stamp.write_bytes(lock)
    env = dict(os.environ, CI="true", NO_COLOR="1")
    return lambda *args, **kw: subprocess.run(["npx", "--no-install", *args], cwd=WEB, capture_output=True, text=True, env=env, **kw)


def test_unit_tests(npm):
    # the fixtures (a schema, two compiled tracks and their reports) come from this planner, so
    # the front end is checked against what the planner makes now (they are not committed)
    import sys

    made = subprocess.run([sys.executable, str(WEB / "test" / "fixtures" / "make_fixtures.py")], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert made.returncode == 0, made.stdout + made.stderr
    p = npm("vitest", "run", "--reporter=dot", timeout=600)
    assert p.returncode == 0, p.stdout[-6000:] + p.stderr[-3000:]
    assert " passed" in p.stdout and "failed" not in p.stdout.split("Tests")[-1]


def test_types(npm):
    p = npm("tsc", "--noEmit", timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr


def test_build_is_reproducible_and_committed(npm, tmp_path):
    out = tmp_path / "webapp"
    p = npm("vite", "build", "--outDir", str(out), "--emptyOutDir", "--logLevel", "warn", timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr

    def files(d: Path) -> list[str]:
        return sorted(str(f.relative_to(d)) for f in d.rglob("*") if f.is_file())

    assert files(out) == files(BUNDLE), "api/webapp is not the build of web/: run `npm run build --prefix web` and commit it"
    _, mismatch, errors = filecmp.cmpfiles(out, BUNDLE, files(out), shallow=False)
    assert not mismatch and not errors, f"api/webapp differs from the build of web/ in {mismatch + errors}: rebuild and commit"
