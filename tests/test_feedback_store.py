"""The feedback store: exact records, one order, append-only answers, schema and origin checks.

The same tests run against SQLite (default suite) and a real PostgreSQL cluster started for
the test (slow; skipped with the reason where the server binaries are absent).
"""

from __future__ import annotations

import pytest
import torch
from sqlalchemy import text

from coactive_torch.feedback.store import (
    AcceptRecord,
    CorrectionRecord,
    FeedbackStore,
    ShownRecord,
    trajectory_from_json,
    trajectory_to_json,
)
from coactive_torch.feedback.store.database import AlreadyAnswered, StoreError
from coactive_torch.world.trajectory import Trajectory
from tests.postgres_server import missing_reason, postgres_cluster


@pytest.fixture(scope="module")
def postgres_url():
    reason = missing_reason()
    if reason:
        pytest.skip(reason)
    with postgres_cluster() as url:
        yield url


@pytest.fixture(params=["sqlite", pytest.param("postgresql", marks=pytest.mark.slow)])
def url(request, tmp_path):
    if request.param == "sqlite":
        return str(tmp_path / "fb.sqlite")
    base = request.getfixturevalue("postgres_url")
    # A fresh database per test: the cluster is shared by the module.
    name = f"t{abs(hash(request.node.name)) % 10**8}"
    admin = FeedbackStore(url=base).engine
    with admin.connect().execution_options(isolation_level="AUTOCOMMIT") as conn:
        conn.execute(text(f"DROP DATABASE IF EXISTS {name}"))
        conn.execute(text(f"CREATE DATABASE {name}"))
    admin.dispose()
    return base.rsplit("/", 1)[0] + "/" + name


def trajectory(seed: int, dtype=torch.float32) -> Trajectory:
    g = torch.Generator().manual_seed(seed)
    return Trajectory(torch.randn(7, 9, generator=g, dtype=dtype) / 3, (3, 6))


def shown(i: int, version: int = 0) -> ShownRecord:
    return ShownRecord(
        id=f"{i:04x}",
        scene="bedroom_01",
        text="switch off the lamp",
        task_id="web-1",
        sequence=["NAVIGATE(lamp_2)", "TURN_OFF(lamp_2)"],
        trajectory=trajectory_to_json(trajectory(i)),
        theta_version=version,
        created=1.5,
    )


def correction(i: int, version: int) -> CorrectionRecord:
    return CorrectionRecord(
        interaction=f"{i:04x}",
        edits=[{"op": "drag_stop", "stop": 0, "delta": [0.1, -0.2]}],
        corrected=trajectory_to_json(trajectory(100 + i)),
        decomposition={"weights": {"lang": 0.0, "plan": 1.0}, "lang_target": None},
        update={"applied": True},
        theta_version=version,
        created=2.5,
    )


@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_trajectory_json_round_trips_bit_for_bit(dtype):
    t = trajectory(3, dtype)
    back = trajectory_from_json(trajectory_to_json(t))
    assert back.q.dtype == dtype and torch.equal(back.q, t.q) and back.keyframes == t.keyframes
    bad = trajectory_to_json(t) | {"dtype": "int8"}
    with pytest.raises(ValueError, match=r"trajectory\.dtype"):
        trajectory_from_json(bad)


def test_events_come_back_exactly_and_in_order(url):
    store = FeedbackStore(url=url, origin="config:abc")
    try:
        assert store.add_shown(shown(1)) == 1
        assert store.add_shown(shown(2)) == 2
        assert store.add_correction(correction(2, 1)) == 3
        assert store.add_accept(AcceptRecord(interaction="0001", theta_version=1, created=3.0)) == 4
    finally:
        store.close()
    again = FeedbackStore(url=url, origin="config:abc")
    try:
        events = list(again.events())
        assert [(e.number, e.kind) for e in events] == [
            (1, "shown"),
            (2, "shown"),
            (3, "correction"),
            (4, "accept"),
        ]
        assert events[1].record == shown(2)
        assert events[2].record == correction(2, 1)
        assert trajectory_from_json(events[2].record.corrected) == trajectory(102)
        assert [e.number for e in again.events(after=2)] == [3, 4]
        assert again.counts() == {"shown": 2, "corrections": 1, "accepts": 1, "last_event": 4}
        assert again.add_shown(shown(3)) == 5  # numbering continues after a reopen
        assert again.answer("0002") == "correction" and again.answer("0003") is None
    finally:
        again.close()


def test_an_interaction_is_answered_at_most_once(url):
    store = FeedbackStore(url=url)
    try:
        store.add_shown(shown(1))
        store.add_correction(correction(1, 1))
        with pytest.raises(AlreadyAnswered):
            store.add_correction(correction(1, 2))
        with pytest.raises(AlreadyAnswered):
            store.add_accept(AcceptRecord(interaction="0001", theta_version=1, created=0.0))
        store.add_shown(shown(2))
        store.add_accept(AcceptRecord(interaction="0002", theta_version=1, created=0.0))
        with pytest.raises(AlreadyAnswered):
            store.add_correction(correction(2, 2))
        with pytest.raises(AlreadyAnswered):  # a correction of nothing shown
            store.add_correction(correction(9, 3))
        assert store.counts()["corrections"] == 1 and store.counts()["accepts"] == 1
    finally:
        store.close()


def test_another_origin_or_schema_is_refused(url):
    FeedbackStore(url=url, origin="checkpoint:aaa").close()
    with pytest.raises(StoreError, match="not to this one"):
        FeedbackStore(url=url, origin="checkpoint:bbb")
    store = FeedbackStore(url=url)
    with store.engine.begin() as conn:
        conn.execute(text("DELETE FROM store_meta WHERE key = 'schema_version'"))
        conn.execute(text("INSERT INTO store_meta VALUES ('schema_version', '99')"))
    store.close()
    with pytest.raises(StoreError, match="schema version 99"):
        FeedbackStore(url=url)


def test_sqlite_runs_in_wal_mode_with_full_sync(tmp_path):
    store = FeedbackStore(url=str(tmp_path / "fb.sqlite"))
    try:
        with store.engine.connect() as conn:
            assert conn.execute(text("PRAGMA journal_mode")).scalar() == "wal"
            assert conn.execute(text("PRAGMA synchronous")).scalar() == 2  # FULL
    finally:
        store.close()


def test_a_bad_url_names_the_store():
    with pytest.raises(StoreError, match="nosuchdb"):
        FeedbackStore(url="nosuchdb+nodriver://x/y")
