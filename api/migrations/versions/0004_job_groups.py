"""job groups: a ride library submitted at once, one compile job per ride

Revision ID: 0004
Revises: 0003
"""
from alembic import op
import sqlalchemy as sa


revision = '0004'
down_revision = '0003'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table('job_groups',
                    sa.Column('id', sa.String(length=32), nullable=False),
                    sa.Column('tenant_id', sa.String(length=32), nullable=False),
                    sa.Column('name', sa.String(length=200), nullable=True),
                    sa.Column('created', sa.DateTime(timezone=True), nullable=False),
                    sa.ForeignKeyConstraint(['tenant_id'], ['tenants.id']),
                    sa.PrimaryKeyConstraint('id'))
    op.create_index('ix_job_groups_tenant_id', 'job_groups', ['tenant_id'])
    # plain columns (no foreign key): SQLite adds them with ALTER TABLE, the jobs table and its
    # partial unique index stay as they are
    op.add_column('jobs', sa.Column('group_id', sa.String(length=32), nullable=True))
    op.add_column('jobs', sa.Column('group_index', sa.Integer(), nullable=True))
    op.create_index('ix_jobs_group_id', 'jobs', ['group_id'])


def downgrade() -> None:
    op.drop_index('ix_jobs_group_id', table_name='jobs')
    op.drop_column('jobs', 'group_index')  # (SQLite ≥ 3.35 drops columns in place)
    op.drop_column('jobs', 'group_id')
    op.drop_index('ix_job_groups_tenant_id', table_name='job_groups')
    op.drop_table('job_groups')
