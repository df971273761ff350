"""The feedback store: SQLAlchemy Core over any database URL, one transaction per event.

SQLite (the default, one file) runs in WAL mode with ``synchronous=FULL``: a transaction is on
disk when its commit returns, so a server killed with SIGKILL right after acknowledging an
event still has it when it restarts, and a torn write is rolled back by SQLite itself.
PostgreSQL (``postgresql+psycopg://...``) commits durably by default.
"""

from __future__ import annotations

import json
import logging
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sqlalchemy import create_engine, event, func, insert, inspect, select, union_all
from sqlalchemy.engine import Connection, Engine, make_url
from sqlalchemy.exc import ArgumentError, IntegrityError, SQLAlchemyError

from coactive_torch.feedback.store import tables as t
from coactive_torch.feedback.store.records import (
    AcceptRecord,
    CorrectionRecord,
    Event,
    ShownRecord,
)


class StoreError(RuntimeError):
    """The store cannot be opened or written (names the store and the problem)."""


class AlreadyAnswered(StoreError):
    """The interaction was already corrected or accepted (or was never shown)."""


def store_url(store: str) -> str:
    """A SQLAlchemy URL for ``store``: a URL as it is, a plain path as a SQLite file."""
    if "://" in store:
        return store
    return f"sqlite:///{Path(store).expanduser().resolve()}"


def _dumps(value: Any) -> str:
    return json.dumps(value, separators=(",", ":"), allow_nan=False)


class FeedbackStore:
    """Append-only store of interactions shown, corrections and accepts.

    Args:
        url: A SQLAlchemy URL or a SQLite file path (:func:`store_url`).
        origin: What learner state the events apply to (e.g. the starting checkpoint's
            checksum). A new store records it; an existing one must have recorded the same,
            so events are never replayed onto another learner. ``None``: not checked.
        create: Make the store if it does not exist (else: a missing store is an error, for
            readers such as export and replay).
        logger: Where opening and schema messages go.

    Raises:
        StoreError: for a bad URL, an unreachable database, another schema version or
            another origin.
    """

    def __init__(
        self,
        *,
        url: str,
        origin: str | None = None,
        create: bool = True,
        logger: logging.Logger | None = None,
    ) -> None:
        self.url = store_url(url)
        self.log = logger or logging.getLogger(__name__)
        try:
            parsed = make_url(self.url)
        except ArgumentError as exc:
            raise StoreError(f"store={url!r}: not a database URL ({exc})") from None
        self.name = parsed.render_as_string(hide_password=True)
        self.is_sqlite = parsed.get_backend_name() == "sqlite"
        self.path = Path(parsed.database) if self.is_sqlite and parsed.database else None
        try:
            self.engine: Engine = create_engine(self.url, pool_pre_ping=not self.is_sqlite)
        except (ArgumentError, ImportError) as exc:
            raise StoreError(f"{self.name}: cannot open ({exc})") from None
        if self.is_sqlite:
            event.listen(self.engine, "connect", _sqlite_pragmas)
        self._lock = threading.Lock()
        if not create and self.path is not None and not self.path.is_file():
            raise StoreError(f"{self.name}: no such store ({self.path} does not exist)")
        try:
            self._open(origin, create)
        except StoreError:
            self.engine.dispose()
            raise
        except SQLAlchemyError as exc:
            self.engine.dispose()
            raise StoreError(f"{self.name}: cannot open ({type(exc).__name__}: {exc})") from None
        self.log.info("feedback store %s: %d events", self.name, self._next_event - 1)

    # ---------------------------------------------------------------- open
    def _open(self, origin: str | None, create: bool) -> None:
        if not create and not inspect(self.engine).has_table("store_meta"):
            raise StoreError(f"{self.name}: not a feedback store (no store_meta table)")
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        t.METADATA.create_all(self.engine)
        with self.engine.begin() as conn:
            meta = dict(conn.execute(select(t.store_meta.c.key, t.store_meta.c.value)).all())
            if "schema_version" not in meta:
                rows = [{"key": "schema_version", "value": str(t.SCHEMA_VERSION)}]
                if origin is not None:
                    rows.append({"key": "origin", "value": origin})
                conn.execute(insert(t.store_meta), rows)
                meta = {r["key"]: r["value"] for r in rows}
        if meta["schema_version"] != str(t.SCHEMA_VERSION):
            raise StoreError(
                f"{self.name}: schema version {meta['schema_version']} (this code reads "
                f"{t.SCHEMA_VERSION})"
            )
        self.origin = meta.get("origin")
        if origin is not None and self.origin is not None and self.origin != origin:
            raise StoreError(
                f"{self.name}: its events apply to learner {self.origin[:16]}…, not to this "
                f"one ({origin[:16]}…): start from the checkpoint the store began with, or use "
                "another store"
            )
        with self.engine.connect() as conn:
            self._next_event = self._max_event(conn) + 1

    @staticmethod
    def _max_event(conn: Connection) -> int:
        parts = [
            select(func.max(tab.c.event)) for tab in (t.interactions, t.corrections, t.accepts)
        ]
        return max((v or 0) for v in (conn.execute(p).scalar() for p in parts))

    def close(self) -> None:
        """Release the database connections (every event is already committed)."""
        self.engine.dispose()

    # --------------------------------------------------------------- write
    def _append(self, write) -> int:
        """Run ``write(conn, number)`` in one transaction; returns the event number."""
        with self._lock:
            number = self._next_event
            try:
                with self.engine.begin() as conn:
                    write(conn, number)
            except IntegrityError as exc:
                raise AlreadyAnswered(f"{self.name}: refused: {exc.orig}") from None
            except SQLAlchemyError as exc:
                raise StoreError(
                    f"{self.name}: write failed ({type(exc).__name__}: {exc})"
                ) from None
            self._next_event += 1
            return number

    def add_shown(self, rec: ShownRecord) -> int:
        """Record a trajectory shown; returns its event number."""

        def write(conn: Connection, number: int) -> None:
            conn.execute(
                insert(t.interactions).values(
                    event=number,
                    id=rec.id,
                    scene=rec.scene,
                    text=rec.text,
                    task_id=rec.task_id,
                    sequence=_dumps(rec.sequence),
                    trajectory=_dumps(rec.trajectory),
                    theta_version=rec.theta_version,
                    created=rec.created,
                )
            )

        return self._append(write)

    def _check_open(self, conn: Connection, interaction: str) -> None:
        for tab in (t.corrections, t.accepts):
            if conn.execute(select(tab.c.event).where(tab.c.interaction == interaction)).first():
                raise AlreadyAnswered(f"interaction {interaction} was already answered")

    def add_correction(self, rec: CorrectionRecord) -> int:
        """Record a correction and the update it caused; returns its event number.

        Raises:
            AlreadyAnswered: if the interaction was already corrected or accepted.
        """

        def write(conn: Connection, number: int) -> None:
            self._check_open(conn, rec.interaction)
            conn.execute(
                insert(t.corrections).values(
                    event=number,
                    interaction=rec.interaction,
                    edits=_dumps(rec.edits),
                    corrected=_dumps(rec.corrected),
                    decomposition=_dumps(rec.decomposition),
                    update=_dumps(rec.update),
                    theta_version=rec.theta_version,
                    created=rec.created,
                )
            )

        return self._append(write)

    def add_accept(self, rec: AcceptRecord) -> int:
        """Record an accept; returns its event number.

        Raises:
            AlreadyAnswered: if the interaction was already corrected or accepted.
        """

        def write(conn: Connection, number: int) -> None:
            self._check_open(conn, rec.interaction)
            conn.execute(
                insert(t.accepts).values(
                    event=number,
                    interaction=rec.interaction,
                    theta_version=rec.theta_version,
                    created=rec.created,
                )
            )

        return self._append(write)

    # ---------------------------------------------------------------- read
    def shown(self, interaction: str) -> ShownRecord | None:
        """The interaction ``interaction`` as shown, or ``None``."""
        with self.engine.connect() as conn:
            row = conn.execute(
                select(t.interactions).where(t.interactions.c.id == interaction)
            ).first()
        return None if row is None else _shown(row._mapping)

    def answer(self, interaction: str) -> str | None:
        """``correction``, ``accept`` or ``None`` (not answered yet)."""
        with self.engine.connect() as conn:
            for kind, tab in (("correction", t.corrections), ("accept", t.accepts)):
                q = select(tab.c.event).where(tab.c.interaction == interaction)
                if conn.execute(q).first():
                    return kind
        return None

    def open_events(self, *, since: float) -> list[int]:
        """Event numbers of interactions shown at or after ``since`` and not answered yet."""
        answered = select(t.corrections.c.interaction).union(select(t.accepts.c.interaction))
        q = (
            select(t.interactions.c.event)
            .where(t.interactions.c.created >= since)
            .where(t.interactions.c.id.not_in(answered))
            .order_by(t.interactions.c.event)
        )
        with self.engine.connect() as conn:
            return [int(r[0]) for r in conn.execute(q)]

    def counts(self) -> dict[str, int]:
        """Rows per table and the last event number."""
        with self.engine.connect() as conn:
            out = {
                name: int(conn.execute(select(func.count()).select_from(tab)).scalar() or 0)
                for name, tab in (
                    ("shown", t.interactions),
                    ("corrections", t.corrections),
                    ("accepts", t.accepts),
                )
            }
            out["last_event"] = self._max_event(conn)
        return out

    def events(self, *, after: int = 0) -> Iterator[Event]:
        """Every event numbered above ``after``, in order."""
        numbers = union_all(
            *(
                select(tab.c.event.label("event")).where(tab.c.event > after)
                for tab in (t.interactions, t.corrections, t.accepts)
            )
        ).subquery()
        with self.engine.connect() as conn:
            order = [r[0] for r in conn.execute(select(numbers.c.event).order_by(numbers.c.event))]
            rows: dict[int, Any] = {}
            for tab, make in (
                (t.interactions, _shown),
                (t.corrections, _correction),
                (t.accepts, _accept),
            ):
                for row in conn.execute(select(tab).where(tab.c.event > after)):
                    rows[row.event] = make(row._mapping)
        for n in order:
            yield Event(number=n, record=rows[n])


def _shown(m) -> ShownRecord:
    return ShownRecord(
        id=m["id"],
        scene=m["scene"],
        text=m["text"],
        task_id=m["task_id"],
        sequence=json.loads(m["sequence"]),
        trajectory=json.loads(m["trajectory"]),
        theta_version=int(m["theta_version"]),
        created=float(m["created"]),
    )


def _correction(m) -> CorrectionRecord:
    return CorrectionRecord(
        interaction=m["interaction"],
        edits=json.loads(m["edits"]),
        corrected=json.loads(m["corrected"]),
        decomposition=json.loads(m["decomposition"]),
        update=json.loads(m["update"]),
        theta_version=int(m["theta_version"]),
        created=float(m["created"]),
    )


def _accept(m) -> AcceptRecord:
    return AcceptRecord(
        interaction=m["interaction"],
        theta_version=int(m["theta_version"]),
        created=float(m["created"]),
    )


def _sqlite_pragmas(dbapi_connection, _record) -> None:
    # WAL lets readers run beside the writer; FULL syncs the WAL at every commit, so an
    # acknowledged event survives a kill or a power cut, not only a clean exit.
    cur = dbapi_connection.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=FULL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.close()
