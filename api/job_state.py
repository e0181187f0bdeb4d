"""Job state in the database: artifacts' names, claims, the fate of a job's followers
(shared computations), cancellation and hand-over, deletion, the artifact store's references.
Everything here is a statement on the `jobs` table (the caller commits) or on the store."""

from __future__ import annotations

import hashlib
import json
import time
import uuid
from pathlib import Path

from sqlalchemy import delete, func, select, update

from .db import ACTIVE, JobRow, make_engine, now, sessions

#: File extension of each job kind's artifact.
ARTIFACT_EXT = {"compile": "mcap", "workspace": "png", "cue": "mcap"}


def artifact_path(artifact_dir: Path, sha: str, kind: str = "compile") -> Path:
    return Path(artifact_dir) / sha[:2] / f"{sha}.{ARTIFACT_EXT[kind]}"


def cache_key(doc: dict, rig_doc: dict, kind: str = "compile") -> str:
    """Same input document (ride, or workspace request), rig and planner version → same key."""
    from planner import __version__

    blob = json.dumps({"ride" if kind == "compile" else kind: doc, "rig": rig_doc, "planner": __version__},
                      sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()


def new_token() -> str:
    return uuid.uuid4().hex


def settle_followers(s, leader: JobRow) -> None:
    """A computing job reached its final state: its followers take the outcome. A cancelled
    computing job hands the computation to its oldest follower instead (`hand_over`)."""
    if leader.state == "succeeded":
        s.execute(update(JobRow).where(JobRow.follows == leader.id, JobRow.state == "queued").values(
            state="succeeded", progress=1.0, stage="done", artifact_sha256=leader.artifact_sha256, artifact_size=leader.artifact_size,
            report=leader.report, reused_from=leader.reused_from or leader.id, updated=now()))
    elif leader.state == "failed":
        s.execute(update(JobRow).where(JobRow.follows == leader.id, JobRow.state == "queued").values(
            state="failed", stage="failed", error=leader.error, note=f"failed with job {leader.id}, whose computation it shared",
            updated=now()))


def hand_over(s, job: JobRow) -> JobRow | None:
    """Cancel `job` (queued or running). If other jobs follow it, the oldest takes over its
    computation (the same claim: a running computation goes on) and the others follow that
    one. Returns the new computing job, if any. The caller commits."""
    old = {k: getattr(job, k) for k in ("state", "worker", "run_token", "attempts", "progress", "stage", "heartbeat")}
    res = s.execute(update(JobRow).where(JobRow.id == job.id, JobRow.state.in_(ACTIVE))
                    .values(state="cancelled", stage="cancelled", updated=now()))
    if res.rowcount == 0:
        return None
    s.flush()
    if job.follows is not None:
        return None
    heir = s.scalar(select(JobRow).where(JobRow.follows == job.id, JobRow.state == "queued").order_by(JobRow.created, JobRow.id).limit(1))
    if heir is None:
        return None
    s.execute(update(JobRow).where(JobRow.id == heir.id, JobRow.state == "queued").values(
        follows=None, note=f"took over the computation of cancelled job {job.id}", updated=now(), **old))
    s.execute(update(JobRow).where(JobRow.follows == job.id, JobRow.state == "queued", JobRow.id != heir.id).values(follows=heir.id))
    s.flush()
    s.refresh(heir)
    return heir


def cancel(s, job: JobRow) -> JobRow | None:
    """Cancel a queued or running job (see `hand_over`). Returns a computing job that took over
    while still queued (the caller defers it with an external queue). The caller commits."""
    heir = hand_over(s, job)
    return heir if heir is not None and heir.state == "queued" else None


def tenant_artifact_bytes(s, tenant_id: str) -> int:
    """Bytes of the distinct artifacts the tenant's jobs reference."""
    sub = (select(JobRow.artifact_sha256, func.max(JobRow.artifact_size).label("size"))
           .where(JobRow.tenant_id == tenant_id, JobRow.artifact_sha256.is_not(None)).group_by(JobRow.artifact_sha256).subquery())
    return int(s.scalar(select(func.coalesce(func.sum(sub.c.size), 0))) or 0)


def collect_artifacts(s, artifact_dir: Path, shas=None, *, older_than_s: float = 0.0) -> int:
    """Remove artifacts that no job references (any tenant's): those of `shas`, or (None) every
    file of the store last changed more than `older_than_s` ago. Returns how many."""
    artifact_dir = Path(artifact_dir)
    if shas is None:
        cutoff = time.time() - older_than_s
        files = [p for p in artifact_dir.glob("*/*") if not p.name.startswith(".") and _mtime(p) < cutoff]
    else:
        files = [p for sha in shas if sha for p in artifact_dir.glob(f"{sha[:2]}/{sha}.*")]
    n = 0
    for p in files:
        sha = p.name.split(".", 1)[0]
        if s.scalar(select(func.count()).select_from(JobRow).where(JobRow.artifact_sha256 == sha)) == 0:
            try:
                p.unlink()
                n += 1
            except OSError:
                pass
    return n


def _mtime(p: Path) -> float:
    try:
        return p.stat().st_mtime
    except OSError:
        return float("inf")


def cancel_jobs(s, jobs: list[JobRow]) -> list[JobRow]:
    """Cancel the active ones of `jobs` together: their followers first, so that a computation
    passes only to a follower outside `jobs`. Returns the queued jobs that took over a
    computation (the caller defers them with an external queue). The caller commits."""
    for j in jobs:
        if j.state in ACTIVE and j.follows is not None:
            hand_over(s, j)
    heirs = []
    for j in jobs:
        if j.state in ACTIVE and j.follows is None:
            heir = hand_over(s, j)
            if heir is not None and heir.state == "queued":
                heirs.append(heir)
    return heirs


def delete_jobs(s, jobs: list[JobRow]) -> tuple[set[str], list[JobRow]]:
    """Delete jobs (active ones are cancelled first, `cancel_jobs`). Returns the artifacts they
    referenced (for `collect_artifacts`) and the queued jobs that took over a computation.
    The caller commits."""
    ids = {j.id for j in jobs}
    heirs = cancel_jobs(s, jobs)
    shas = {j.artifact_sha256 for j in jobs if j.artifact_sha256}
    s.execute(delete(JobRow).where(JobRow.id.in_(ids)))
    return shas, heirs


#: One engine per database in each process.
_ENGINES: dict[str, object] = {}


def _session(db_url: str):
    if db_url not in _ENGINES:
        _ENGINES[db_url] = sessions(make_engine(db_url))
    return _ENGINES[db_url]()


def update_run(s, token: str, **values) -> int:
    """UPDATE the running job of claim `token` (rows touched: 0 when the claim no longer runs).
    A computation handed over to a follower at this moment is missed by a statement that
    began before the hand-over committed (PostgreSQL re-checks only the rows it saw), so no
    match is tried once more, in a new transaction, before it counts."""
    for attempt in range(2):
        res = s.execute(update(JobRow).where(JobRow.run_token == token, JobRow.state == "running").values(**values))
        if res.rowcount or attempt:
            return res.rowcount
        s.commit()
    return 0


def finish_run(s, token: str, **values) -> JobRow | None:
    """Give the running job of claim `token` its final values and its followers the outcome.
    Returns the job, or None when the claim is no longer running (cancelled, failed, retried)."""
    if update_run(s, token, updated=now(), **values) == 0:
        return None
    job = s.scalar(select(JobRow).where(JobRow.run_token == token, JobRow.state == values.get("state", "running")))
    if job is not None:
        settle_followers(s, job)
    return job


def claim(s, job_id: str, owner: str, *, states=("queued",), **extra) -> str | None:
    """Claim a job for a run: a fresh token (conditional UPDATE: one claimant wins). The caller commits."""
    token = new_token()
    res = s.execute(update(JobRow).where(JobRow.id == job_id, JobRow.state.in_(states), JobRow.follows.is_(None)).values(
        state="running", worker=owner, run_token=token, stage="starting", attempts=JobRow.attempts + 1, updated=now(),
        heartbeat=now(), **extra))
    return token if res.rowcount == 1 else None
