"""bounded, honest jobs: shared computations (follows), claims (run_token), heartbeats; unique rig names

Existing duplicates are resolved as the service resolved them before: of several active jobs
with one input, the oldest computes and the others follow it; of several rigs with one name,
the oldest keeps it and the others are renamed `name~<id prefix>`.

Revision ID: 0003
Revises: 0002
"""
from alembic import op
import sqlalchemy as sa


revision = '0003'
down_revision = '0002'
branch_labels = None
depends_on = None

ONE_LEADER = "follows IS NULL AND state IN ('queued', 'running')"


def upgrade() -> None:
    with op.batch_alter_table('jobs') as batch:
        batch.add_column(sa.Column('follows', sa.String(length=32), nullable=True))
        batch.add_column(sa.Column('run_token', sa.String(length=32), nullable=True))
        batch.add_column(sa.Column('heartbeat', sa.DateTime(timezone=True), nullable=True))
        batch.create_index('ix_jobs_follows', ['follows'])
        batch.create_index('ix_jobs_run_token', ['run_token'])
    conn = op.get_bind()
    leaders: dict[tuple, str] = {}
    for jid, tenant, key, state in conn.execute(sa.text(
            "SELECT id, tenant_id, cache_key, state FROM jobs WHERE state IN ('queued', 'running') ORDER BY created, id")):
        lead = leaders.setdefault((tenant, key), jid)
        if lead != jid:
            conn.execute(sa.text("UPDATE jobs SET follows = :lead, state = 'queued', worker = NULL, stage = 'queued' WHERE id = :id"),
                         {"lead": lead, "id": jid})
    op.create_index('uq_jobs_one_leader', 'jobs', ['tenant_id', 'cache_key'], unique=True,
                    sqlite_where=sa.text(ONE_LEADER), postgresql_where=sa.text(ONE_LEADER))
    seen: set[tuple] = set()
    for rid, tenant, name in conn.execute(sa.text("SELECT id, tenant_id, name FROM rigs ORDER BY created, id")).fetchall():
        if (tenant, name) in seen:
            conn.execute(sa.text("UPDATE rigs SET name = :n WHERE id = :id"), {"n": f"{name[:190]}~{rid[:8]}", "id": rid})
        else:
            seen.add((tenant, name))
    with op.batch_alter_table('rigs') as batch:
        batch.create_unique_constraint('uq_rigs_tenant_name', ['tenant_id', 'name'])


def downgrade() -> None:
    with op.batch_alter_table('rigs') as batch:
        batch.drop_constraint('uq_rigs_tenant_name', type_='unique')
    op.drop_index('uq_jobs_one_leader', table_name='jobs')
    with op.batch_alter_table('jobs') as batch:
        batch.drop_index('ix_jobs_run_token')
        batch.drop_index('ix_jobs_follows')
        batch.drop_column('heartbeat')
        batch.drop_column('run_token')
        batch.drop_column('follows')
