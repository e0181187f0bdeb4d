"""api/submit.py on a real SQLite file and a real PostgreSQL server: a job submitted while the
computation of its input ends takes that computation's outcome. It is never left queued behind
a lead that has ended (CI once saw one of 20 equal submissions wait forever that way), nor
queued as a second computation of the same input."""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import pytest
from sqlalchemy import event, text

from api.db import JobRow, make_engine, migrate, sessions
from api.job_state import artifact_path, claim, finish_run
from api.security import Principal, ensure_tenant
from api.settings import Settings
from api.submit import JobSpec, record_jobs
from tests.api.conftest import BACKENDS, _postgres_db

SPEC = JobSpec(kind="workspace", rig_doc={"name": "test-rig"}, doc={"grid": 5})


@dataclass(frozen=True)
class Db:
    url: str
    engine: object
    Session: object
    settings: Settings
    who: Principal


@pytest.fixture(params=BACKENDS)
def db(request, tmp_path):
    """A fresh database with tenant 'studio', its sessions and the service's settings on it."""
    if request.param == "postgresql":
        url, cleanup = _postgres_db()
    else:
        url, cleanup = f"sqlite:///{tmp_path / 'vss.db'}", lambda: None
    migrate(url)
    engine = make_engine(url)
    Session = sessions(engine)
    with Session() as s:
        who = Principal(tenant_id=ensure_tenant(s, "studio").id, tenant_name="studio")
        s.commit()
    yield Db(url, engine, Session, Settings(data_dir=tmp_path / "data", database_url=url), who)
    engine.dispose()
    cleanup()


#: The moments at which the lead ends: right after the submission looked for a stored artifact
#: (none yet), and right after it found the lead active (before it records its follower).
MOMENTS = {"after the artifact look-up": lambda sql: "ORDER BY jobs.created" in sql,
           "after the lead look-up": lambda sql: "follows IS NULL" in sql and "count(" not in sql}


@pytest.mark.parametrize("moment", MOMENTS)
def test_a_job_recorded_while_its_lead_ends_takes_the_leads_outcome(db, moment):
    Session, settings, who = db.Session, db.settings, db.who
    with Session() as s:
        (lead,) = record_jobs(s, who, settings, [SPEC])
        token = claim(s, lead.id, "test:1")
        s.commit()
    sha = "ab" * 32
    path = artifact_path(settings.artifact_dir, sha, SPEC.kind)
    path.parent.mkdir(parents=True)
    path.write_bytes(b"map")

    worker_engine = make_engine(db.url)  # the worker's own connections

    def end_the_lead():
        with sessions(worker_engine)() as s:
            assert finish_run(s, token, state="succeeded", progress=1.0, stage="done", artifact_sha256=sha, artifact_size=3)
            s.commit()

    worker = threading.Thread(target=end_the_lead)
    looked_up = []

    def after_lead_lookup(conn, cursor, statement, *_):
        if not looked_up and MOMENTS[moment](statement):
            looked_up.append(statement)
            worker.start()
            worker.join(1.0)  # PostgreSQL: the lead's row is locked until the submission commits

    event.listen(db.engine, "after_cursor_execute", after_lead_lookup)
    try:
        with Session() as s:
            (job,) = record_jobs(s, who, settings, [SPEC])
            job_id = job.id
    finally:
        event.remove(db.engine, "after_cursor_execute", after_lead_lookup)
    worker.join(30)
    worker_engine.dispose()
    assert looked_up and not worker.is_alive()
    with Session() as s:
        row = s.get(JobRow, job_id)
        assert (row.state, row.artifact_sha256, row.reused_from) == ("succeeded", sha, lead.id), (row.state, row.follows)


def test_equal_submissions_make_one_computation_and_follow_it(db):
    with db.Session() as s:
        first, second = record_jobs(s, db.who, db.settings, [SPEC, SPEC])
        (third,) = record_jobs(s, db.who, db.settings, [SPEC])
        assert first.follows is None and second.follows == first.id and third.follows == first.id


def test_a_submission_that_deadlocks_is_recorded_again(db):
    """A group's submission holds one lead FOR SHARE and waits for the other, which another
    transaction holds while it waits to update the first (a cancel of both, in the other
    order): PostgreSQL fails the submission to break the cycle, and the submission runs again."""
    if not db.url.startswith("postgresql"):
        pytest.skip("SQLite takes one writer at a time: no cycle of row locks")
    specs = [JobSpec(kind="workspace", rig_doc={"name": "test-rig"}, doc={"grid": g}) for g in (1, 2)]
    with db.Session() as s:
        l1, l2 = record_jobs(s, db.who, db.settings, specs)
    other = make_engine(db.url)
    held, go = threading.Event(), threading.Event()

    def hold():  # the other transaction: the second lead, then (once told) an update of the first
        with other.connect() as c:
            c.execute(text("SET deadlock_timeout = '30s'"))  # the submission's detector (1 s) finds the cycle first
            c.execute(text("SELECT 1 FROM jobs WHERE id = :id FOR UPDATE"), {"id": l2.id})
            held.set()
            go.wait(20)
            c.execute(text("UPDATE jobs SET note = 'held' WHERE id = :id"), {"id": l1.id})
            c.commit()

    def waiting(watcher, sql_start: str) -> bool:
        return bool(watcher.scalar(text("SELECT count(*) FROM pg_stat_activity WHERE wait_event_type = 'Lock' AND query LIKE :q"),
                                   {"q": sql_start + "%"}))

    def first_lead_locked(conn, cursor, statement, *_):  # the submission holds the first lead: the other waits for it
        if "FOR SHARE" in statement and not go.is_set():
            go.set()
            with other.connect() as watcher:
                deadline = time.time() + 20
                while time.time() < deadline and not waiting(watcher, "UPDATE jobs SET note"):
                    time.sleep(0.02)

    deadlocks = []
    event.listen(db.engine, "handle_error", lambda ctx: deadlocks.append(getattr(ctx.original_exception, "sqlstate", None)))
    event.listen(db.engine, "after_cursor_execute", first_lead_locked)
    holder = threading.Thread(target=hold)
    holder.start()
    assert held.wait(20)
    try:
        with db.Session() as s:
            jobs = [(j.follows, j.state) for j in record_jobs(s, db.who, db.settings, specs)]
    finally:
        event.remove(db.engine, "after_cursor_execute", first_lead_locked)
        go.set()
        holder.join(30)
        other.dispose()
    assert deadlocks == ["40P01"] and not holder.is_alive()
    assert jobs == [(l1.id, "queued"), (l2.id, "queued")]
