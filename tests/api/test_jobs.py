"""Artifact store hygiene: a killed writer's temp files are swept, a live writer's are kept."""

import os
import socket
import subprocess
import sys
import time

from api.jobs import sweep_temp_files
from planner.export.track_file import write_atomic


def test_write_atomic_names_its_writer(tmp_path, monkeypatch):
    seen = []
    real = os.replace

    def spy(src, dst):
        seen.append(os.path.basename(src))
        real(src, dst)

    monkeypatch.setattr(os, "replace", spy)
    write_atomic(tmp_path / "ab" / "x.mcap", b"data")
    assert (tmp_path / "ab" / "x.mcap").read_bytes() == b"data"
    assert seen[0].startswith(f".x.mcap.{socket.gethostname()}-{os.getpid()}.")
    assert [p.name for p in (tmp_path / "ab").iterdir()] == ["x.mcap"]


def test_sweep(tmp_path):
    d = tmp_path / "ab"
    d.mkdir()
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True).stdout.strip()
    host = socket.gethostname()
    f_dead = d / f".aa.mcap.{host}-{dead}.k3x_q"
    f_live = d / f".bb.mcap.{host}-{os.getpid()}.k3x_q"
    f_old = d / f".cc.mcap.otherhost-{os.getpid()}.k3x_q"
    f_fresh_other = d / f".dd.mcap.otherhost-1.k3x_q"
    artifact = d / "ee.mcap"
    for f in (f_dead, f_live, f_old, f_fresh_other, artifact):
        f.write_bytes(b"x")
    old = time.time() - 3600
    os.utime(f_old, (old, old))
    assert sweep_temp_files(tmp_path, lease_s=60) == 2
    assert not f_dead.exists() and not f_old.exists()
    assert f_live.exists() and f_fresh_other.exists() and artifact.exists()
