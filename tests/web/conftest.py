"""Fixtures of the web app's tests: a real `vss serve` on a free loopback port with a fresh
SQLite data directory, and Debian's Chromium driven by Playwright (no browser download).

Without a `chromium` on PATH (or without the `playwright` package) the browser tests skip,
unless VSS_REQUIRE_BROWSER=1 (set by .ci/run on the host), where they fail instead."""

from __future__ import annotations

import os
import secrets
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

from tests.conftest import free_port

ROOT = Path(__file__).resolve().parents[2]
REQUIRED = os.environ.get("VSS_REQUIRE_BROWSER") == "1"

#: Chromium flags: root needs --no-sandbox; SwiftShader gives WebGL headless; the rest keep a
#: closed network quiet (no background connections, component updates, sync or first-run UI).
CHROMIUM_ARGS = ["--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-default-apps", "--mute-audio"]


def _missing(why: str):
    if REQUIRED:
        pytest.fail(f"{why} (VSS_REQUIRE_BROWSER=1)")
    pytest.skip(why)


def chromium_path() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if not path:
        _missing("Debian's chromium is not installed (.ci/run installs it: apt-get install chromium)")
    return path


@dataclass
class WebServer:
    url: str
    key: str
    data_dir: Path
    proc: subprocess.Popen
    log: Path

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, headers={"Authorization": f"Bearer {self.key}"}, timeout=60)


def start_server(tmp: Path, **env_over) -> WebServer:
    key = "vss_web_" + secrets.token_urlsafe(16)
    port = free_port()
    data = tmp / "data"
    data.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env.pop("VSS_DATABASE_URL", None)
    env.update({"VSS_DATA_DIR": str(data), "VSS_BOOTSTRAP_API_KEY": key, "VSS_WORKERS": "2", "VSS_LOAD_SAMPLE_RIDES": "true",
                "VSS_JOB_BACKEND": "local"})
    env.update({k: str(v) for k, v in env_over.items()})
    log = tmp / "server.log"
    proc = subprocess.Popen([sys.executable, "-m", "planner.cli", "serve", "--port", str(port), "--log-level", "warning"],
                            env=env, stdout=open(log, "w"), stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 60
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited: {log.read_text()}")
        try:
            if httpx.get(f"{url}/readyz", timeout=1).status_code == 200:
                return WebServer(url, key, data, proc, log)
        except httpx.HTTPError:
            pass
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)
    raise RuntimeError(f"server did not become ready: {log.read_text()}")


def stop_server(srv: WebServer) -> None:
    if srv.proc.poll() is None:
        srv.proc.send_signal(signal.SIGTERM)
        try:
            srv.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(srv.proc.pid, signal.SIGKILL)
            srv.proc.wait()


@pytest.fixture(scope="module")
def chromium():
    path = chromium_path()
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _missing("the playwright package is not installed (the test extra)")
    pw = sync_playwright().start()
    try:
        browser = pw.chromium.launch(executable_path=path, args=CHROMIUM_ARGS, headless=True)
    except Exception as exc:  # a broken install: say so rather than error in every test
        pw.stop()
        _missing(f"chromium did not start: {exc}")
    yield browser
    browser.close()
    pw.stop()


@pytest.fixture(scope="module")
def web(tmp_path_factory, chromium):
    """A fresh service with the sample rides, for the module's browser tests."""
    srv = start_server(tmp_path_factory.mktemp("web"))
    yield srv
    stop_server(srv)
