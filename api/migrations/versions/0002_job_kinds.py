"""job kinds: workspace maps next to compiles

Revision ID: 0002
Revises: 0001
"""
from alembic import op
import sqlalchemy as sa


revision = '0002'
down_revision = '0001'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('jobs') as batch:
        batch.add_column(sa.Column('kind', sa.String(length=16), nullable=False, server_default='compile'))
        batch.add_column(sa.Column('params', sa.JSON(), nullable=True))
        batch.alter_column('ride_id', existing_type=sa.String(length=32), nullable=True)
        batch.alter_column('revision', existing_type=sa.Integer(), nullable=True)
        batch.alter_column('ride_doc', existing_type=sa.JSON(), nullable=True)


def downgrade() -> None:
    op.execute("DELETE FROM jobs WHERE kind <> 'compile'")
    with op.batch_alter_table('jobs') as batch:
        batch.alter_column('ride_doc', existing_type=sa.JSON(), nullable=False)
        batch.alter_column('revision', existing_type=sa.Integer(), nullable=False)
        batch.alter_column('ride_id', existing_type=sa.String(length=32), nullable=False)
        batch.drop_column('params')
        batch.drop_column('kind')
