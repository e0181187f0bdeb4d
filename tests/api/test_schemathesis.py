"""schemathesis against the live OpenAPI: no generated request may produce a server error."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = {"sqlite": 20, "postgresql": 10}


@pytest.mark.slow
def test_no_server_errors(server):
    st = Path(sys.executable).with_name("schemathesis")
    n = EXAMPLES[server.extra["backend"]]
    p = subprocess.run(
        [str(st), "run", f"{server.url}/openapi.json", "-H", f"Authorization: Bearer {server.key}", "--checks", "not_a_server_error",
         "--max-examples", str(n), "--seed", "7", "--workers", "1"],
        capture_output=True, text=True, timeout=900,
    )
    out = p.stdout + p.stderr
    m = re.search(r"(\d+) generated, (\d+) (passed|found)", out)
    assert m, out[-3000:]
    generated = int(m.group(1))
    print(f"schemathesis ({server.extra['backend']}): {generated} generated requests")
    assert generated > 100
    assert p.returncode == 0 and "Server error" not in out, out[-4000:]
    assert "Traceback" not in server.log.read_text()
