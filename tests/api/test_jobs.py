"""Artifact store hygiene: a killed writer's temp files are swept, a live writer's are kept."""

import os
import socket
import subprocess
import sys
import time

import pytest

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


class _Slot:
    """A worker slot that records what it is handed (the dispatcher's choice is under test)."""

    def __init__(self, last_ride=None):
        self.last_ride, self.handed = last_ride, []

    def submit(self, job_id, token, args):
        self.handed.append(job_id)


def test_a_rides_job_goes_to_the_worker_that_compiled_it_last(tmp_path):
    """Cache affinity: of the free worker processes, the one whose last job was of the same
    ride gets it (its memory cache holds that ride's steps), a ride nobody ran goes to the
    first free one; jobs are still claimed oldest first."""
    from datetime import timedelta

    from sqlalchemy import select

    from api.db import JobRow, RideRow, Tenant, make_engine, migrate, now, sessions
    from api.jobs import JobRunner

    url = f"sqlite:///{tmp_path / 'vss.db'}"
    migrate(url)
    Session = sessions(make_engine(url))
    t0 = now()
    with Session() as s:
        tenant = Tenant(name="t")
        s.add(tenant)
        s.flush()
        rides = [RideRow(tenant_id=tenant.id) for _ in range(3)]
        s.add_all(rides)
        s.flush()
        ids = [r.id for r in rides]
        for i, rid in enumerate([ids[1], ids[2], ids[0]]):  # oldest first: ride 1, ride 2, ride 0
            s.add(JobRow(tenant_id=tenant.id, ride_id=rid, cache_key=f"k{i}", rig_doc={}, created=t0 + timedelta(seconds=i)))
        s.commit()
    runner = JobRunner(url, tmp_path / "artifacts", workers=0, lease_s=30, max_attempts=2)
    a, b = _Slot(last_ride=ids[0]), _Slot(last_ride=ids[1])
    assert runner._claim_one([a, b])  # ride 1's job: to b, which ran ride 1 last
    assert runner._claim_one([a])  # ride 2's: a alone is free
    assert runner._claim_one([a, b])  # ride 0's: a ran ride 2 since, b ride 1: the first free
    assert not runner._claim_one([a, b])  # nothing left
    with Session() as s:
        job_ride = dict(s.execute(select(JobRow.id, JobRow.ride_id)).all())
    assert [job_ride[j] for j in b.handed] == [ids[1]]
    assert [job_ride[j] for j in a.handed] == [ids[2], ids[0]]
    assert (a.last_ride, b.last_ride) == (ids[0], ids[1])


def test_a_staged_artifact_is_hashed_written_and_named_for_its_writer(tmp_path):
    """`stage_artifact`: the sha256 of the bytes (hashlib's, the second time resumed after
    the shared prefix), written whole or in writes of any size, its size,
    and an fsynced temp file in the store holding them, named so that the sweeper of dead
    writers' leftovers knows it; nothing under an artifact's name yet. A writer that fails
    leaves no file."""
    import hashlib

    from api.job_state import artifact_path
    from api.worker_cache import STAGING_DIR, stage_artifact

    data = os.urandom(3 * 2**20 + 123)

    def in_pieces(blob):
        def write(f):
            for i in range(0, len(blob), 300_001):
                f.write(memoryview(blob)[i : i + 300_001])
        return write

    for blob in (data, data[: 2 * 2**20] + b"edited", data[: 2**20 + 5] + b"again"):
        for given in (lambda f, blob=blob: f.write(blob), in_pieces(blob)):
            sha, tmp, size = stage_artifact(tmp_path, "compile", given)
            assert sha == hashlib.sha256(blob).hexdigest() and size == len(blob)
            assert tmp.read_bytes() == blob and tmp.name.startswith(".new.mcap.") and tmp.parent.parent == tmp_path
            assert not artifact_path(tmp_path, sha).exists()
            assert sweep_temp_files(tmp_path, lease_s=3600) == 0  # its writer (this process) is alive
            tmp.unlink()

    def failing(f):
        f.write(data[:12345])
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        stage_artifact(tmp_path, "compile", failing)
    assert list((tmp_path / STAGING_DIR).iterdir()) == []


def test_a_worker_whose_runner_died_while_it_started_exits():
    """A worker process is told its runner's pid: if the runner was killed while the worker was
    still starting (its parent is then the process that adopted it), it exits at once instead of
    waiting for a parent that never goes (an orphan found after a crash test held its memory)."""
    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True).stdout.strip()
    code = f"import time; from api.workers import _init_worker; _init_worker({gone}); time.sleep(60)"
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-c", code], timeout=60)
    assert p.returncode == 0 and time.monotonic() - t0 < 30
    alive = subprocess.Popen([sys.executable, "-c", f"import time; from api.workers import _init_worker; _init_worker({os.getpid()}); "
                              "time.sleep(3); print('still here', flush=True)"], stdout=subprocess.PIPE, text=True)
    assert alive.communicate(timeout=60)[0].strip() == "still here"  # its runner lives: it stays
