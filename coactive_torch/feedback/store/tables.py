"""The store's tables (SQLAlchemy Core) and its schema version.

Every table is append-only: rows are inserted, never updated or deleted. ``event`` is one
numbering across the three event tables (the order things happened, which replay follows);
an interaction is answered at most once (``interaction`` is unique in ``corrections`` and in
``accepts``, and the writer checks the other table in the same transaction).
"""

from __future__ import annotations

from sqlalchemy import (
    Column,
    Float,
    ForeignKey,
    Integer,
    MetaData,
    String,
    Table,
    Text,
)

SCHEMA_VERSION = 1
"""1: store_meta, interactions, corrections, accepts."""

METADATA = MetaData()

store_meta = Table(
    "store_meta",
    METADATA,
    Column("key", String(64), primary_key=True),
    Column("value", Text, nullable=False),
)
"""``schema_version`` and ``origin`` (what learner state the events apply to)."""

interactions = Table(
    "interactions",
    METADATA,
    Column("event", Integer, primary_key=True, autoincrement=False),
    Column("id", String(64), nullable=False, unique=True),
    Column("scene", String(200), nullable=False),
    Column("text", Text, nullable=False),
    Column("task_id", String(200), nullable=False),
    Column("sequence", Text, nullable=False),
    Column("trajectory", Text, nullable=False),
    Column("theta_version", Integer, nullable=False),
    Column("created", Float, nullable=False),
)

corrections = Table(
    "corrections",
    METADATA,
    Column("event", Integer, primary_key=True, autoincrement=False),
    Column("interaction", String(64), ForeignKey("interactions.id"), nullable=False, unique=True),
    Column("edits", Text, nullable=False),
    Column("corrected", Text, nullable=False),
    Column("decomposition", Text, nullable=False),
    Column("update", Text, nullable=False),
    Column("theta_version", Integer, nullable=False, unique=True),
    Column("created", Float, nullable=False),
)

accepts = Table(
    "accepts",
    METADATA,
    Column("event", Integer, primary_key=True, autoincrement=False),
    Column("interaction", String(64), ForeignKey("interactions.id"), nullable=False, unique=True),
    Column("theta_version", Integer, nullable=False),
    Column("created", Float, nullable=False),
)
