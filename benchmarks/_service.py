"""Start `vss serve` for a benchmark: a free loopback port, the environment given, ready when
`/readyz` answers 200 (shared by the benchmarks that drive the service)."""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_service(env: dict, *, log=subprocess.DEVNULL, timeout_s: float = 60.0) -> tuple[subprocess.Popen, str]:
    """`vss serve` with `env` (its own process group): (process, base URL) once it is ready."""
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "planner.cli", "serve", "--port", str(port), "--log-level", "warning"],
                            env=env, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and proc.poll() is None:
        try:
            if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.1)
    proc.kill()
    raise RuntimeError("the service did not start" + (f" (exit {proc.returncode})" if proc.poll() is not None else ""))
