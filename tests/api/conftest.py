"""A real uvicorn process on loopback, on SQLite (a real file) or on a real PostgreSQL server.

PostgreSQL: set VSS_TEST_POSTGRES_URL to an admin URL (e.g. postgresql://vss:vss@127.0.0.1:5432/postgres);
`.ci/run` installs and starts a server and sets it. Each server fixture gets a fresh database.
"""

from __future__ import annotations

import os
import secrets
import signal
import subprocess
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import pytest

from tests.conftest import free_port

ROOT = Path(__file__).resolve().parents[2]
BACKENDS = ["sqlite", "postgresql"]


@dataclass
class Server:
    url: str
    key: str
    env: dict
    data_dir: Path
    proc: subprocess.Popen | None = None
    port: int = 0
    log: Path | None = None
    extra: dict = field(default_factory=dict)

    def client(self, key: str | None = None) -> httpx.Client:
        return httpx.Client(base_url=self.url, headers={"Authorization": f"Bearer {key or self.key}"}, timeout=60)

    def start(self) -> None:
        self.log = self.data_dir / f"server-{int(time.time() * 1000)}.log"
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "planner.cli", "serve", "--port", str(self.port), "--log-level", "warning"],
            env=self.env, stdout=open(self.log, "w"), stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True,
        )
        deadline = time.time() + 60
        while time.time() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited: {self.log.read_text()}")
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise RuntimeError(f"server did not become ready: {self.log.read_text()}")

    def kill_hard(self) -> None:
        """kill -9 the server and its worker processes (its whole process group)."""
        os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait()

    def stop(self, sig=signal.SIGTERM) -> None:
        if self.proc and self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def vss(self, *args) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "planner.cli", *args], env=self.env, capture_output=True, text=True, cwd=ROOT, timeout=120)


def _postgres_db() -> tuple[str, callable]:
    admin = os.environ.get("VSS_TEST_POSTGRES_URL")
    if not admin:
        pytest.skip("VSS_TEST_POSTGRES_URL is not set (.ci/run starts a PostgreSQL server and sets it)")
    import psycopg

    name = f"vss_test_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(admin, autocommit=True) as c:
        c.execute(f'CREATE DATABASE "{name}"')
    base = admin.rsplit("/", 1)[0]

    def drop():
        with psycopg.connect(admin, autocommit=True) as c:
            c.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')

    return f"{base}/{name}", drop


def make_server(tmp: Path, backend: str, **env_over) -> tuple[Server, callable]:
    key = "vss_test_" + secrets.token_urlsafe(16)
    env = dict(os.environ)
    env.update({"VSS_DATA_DIR": str(tmp / "data"), "VSS_BOOTSTRAP_API_KEY": key, "VSS_WORKERS": "2", "VSS_JOB_LEASE_S": "5",
                "VSS_LOAD_SAMPLE_RIDES": "false"})
    cleanup = lambda: None  # noqa: E731
    if backend == "postgresql":
        url, cleanup = _postgres_db()
        env["VSS_DATABASE_URL"] = url
    else:
        env.pop("VSS_DATABASE_URL", None)
    env.update({k: str(v) for k, v in env_over.items()})
    port = free_port()
    (tmp / "data").mkdir(parents=True, exist_ok=True)
    return Server(url=f"http://127.0.0.1:{port}", key=key, env=env, data_dir=tmp / "data", port=port), cleanup


@pytest.fixture(scope="module", params=BACKENDS)
def server(request, tmp_path_factory):
    srv, cleanup = make_server(tmp_path_factory.mktemp(f"srv-{request.param}"), request.param, VSS_MAX_KEYFRAMES=100,
                               VSS_MAX_OUTPUT_RATE_HZ=1000, VSS_MAX_BODY_BYTES=262144,
                               VSS_CORS_ORIGINS='["http://authoring.test"]')
    srv.extra["backend"] = request.param
    srv.start()
    yield srv
    srv.stop()
    cleanup()


SMALL_RIDE = {
    "format": "vss-ride/1",
    "name": "small",
    "rig": "williams2007",
    "output_rate_hz": 200,
    "keyframes": [{"pose": [0, 0, 1.5, 0, 0, 0]}, {"pose": [0.2, 0.1, 1.6, 5, 3, 0], "hold": 0.2}],
}


def wait_job(c: httpx.Client, job_id: str, timeout: float = 120) -> dict:
    deadline = time.time() + timeout
    seen = []
    while time.time() < deadline:
        j = c.get(f"/v1/jobs/{job_id}").json()
        seen.append((j["state"], j["progress"]))
        if j["state"] in ("succeeded", "failed", "cancelled"):
            j["_seen"] = seen
            return j
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} did not finish: {seen[-3:]}")
