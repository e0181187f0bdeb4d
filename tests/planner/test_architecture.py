"""The layered house: import contracts (lint-imports), no import cycles, small modules, and a
planner that works without the service's packages."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

#: No module of the planner or the service is longer than this [lines].
MODULE_LINES_MAX = 450


def test_import_contracts_hold():
    """pyproject.toml's [tool.importlinter]: layers import only downward, the planner never
    imports the service, verification never imports the planner's physics or timing."""
    exe = Path(sys.executable).with_name("lint-imports")
    out = subprocess.run([str(exe)], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "3 kept, 0 broken" in out.stdout


def _sccs(graph, modules):
    """Strongly connected components (Tarjan) of the module import graph."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.find_modules_directly_imported_by(v):
            if w not in modules:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(comp)

    for v in sorted(modules):
        if v not in index:
            visit(v)
    return out


@pytest.mark.parametrize("package", ["planner", "api"])
def test_no_import_cycles(package):
    import grimp

    g = grimp.build_graph(package)
    # a package's __init__ re-exporting its modules is not a cycle of the code itself
    modules = {m for m in g.modules if not (ROOT / (m.replace(".", "/") + "/__init__.py")).is_file()}
    cycles = [sorted(c) for c in _sccs(g, modules) if len(c) > 1]
    assert cycles == []


def test_no_module_is_over_the_size_limit():
    long = {str(p.relative_to(ROOT)): n for d in ("planner", "api") for p in (ROOT / d).rglob("*.py")
            if (n := len(p.read_text().splitlines())) > MODULE_LINES_MAX}
    assert long == {}


BLOCK_SERVICE = """
import sys
class _Blocked:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in {"fastapi", "starlette", "uvicorn", "sqlalchemy", "alembic", "psycopg", "procrastinate", "pydantic_settings"}:
            raise ImportError(f"No module named {name!r} (blocked by the test)")
sys.meta_path.insert(0, _Blocked())
from planner.cli import main
sys.exit(main(sys.argv[1:]))
"""


def _vss_without_service(*args, tmp_path):
    return subprocess.run([sys.executable, "-c", BLOCK_SERVICE, *args], cwd=tmp_path, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def test_the_planner_and_its_cli_need_no_service_packages(tmp_path):
    out = _vss_without_service("ik", "--pose", "0", "0", "1.5", "0", "0", "0", "--json", tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr
    assert '"lengths_m"' in out.stdout
    out = _vss_without_service("compile", str(ROOT / "rides" / "ptp_tour.yaml"), "-o", str(tmp_path / "t.mcap"), "--quiet",
                               tmp_path=tmp_path)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "t.mcap").stat().st_size > 0


def test_service_commands_without_the_service_packages_say_what_to_install(tmp_path):
    out = _vss_without_service("serve", tmp_path=tmp_path)
    assert out.returncode == 2
    assert "vss-planner[service]" in out.stderr and "Traceback" not in out.stderr
