"""Where a task database lives: an SQLite file (the embedded default) or a PostgreSQL server.

`connect(target)` opens either and returns a `Connection`: the one surface `TaskDB` uses. SQL
is written once, with `?` placeholders, where the dialects agree; what differs (connecting,
marking and versioning a database, locking, error translation, the schema scripts) lives in
`sqlite.py` and `postgres.py`. The SQLite road never imports psycopg.
"""
from __future__ import annotations

from typing import Any, Iterable, Protocol, Sequence

from fbcli.errors import TaskDBError

from taskdb.backends import sqlite

URL_PREFIXES = ("postgresql://", "postgres://")


def is_server_url(target: str) -> bool:
    """Whether `target` names a PostgreSQL server (a libpq URL) rather than an SQLite file."""
    return target.lower().startswith(URL_PREFIXES)


class Connection(Protocol):
    """One open task database, as TaskDB sees it (not shared across threads)."""

    dialect: str                 # "sqlite" | "postgres"
    where: str                   # the path or the URL without a password: for messages
    opened_version: int          # the schema version found on opening, before any migration
    aborts_on_error: bool        # a failed statement aborts the whole transaction (PostgreSQL)

    def execute(self, sql: str, params: Sequence[Any] = ()) -> Any: ...
    # in order, in one round trip where there are round trips (PostgreSQL: a pipeline); the cursors
    def execute_together(self, statements: Sequence[tuple[str, Sequence[Any]]]) -> list[Any]: ...
    def executemany(self, sql: str, rows: Iterable[Sequence[Any]]) -> None: ...
    def begin(self) -> None: ...                  # a write transaction (SQLite: BEGIN IMMEDIATE; PostgreSQL:
                                                  # BEGIN, sent with the first statement)
    def commit(self) -> None: ...
    def rollback(self) -> None: ...
    @property
    def in_transaction(self) -> bool: ...
    def lock_user(self, uid: int) -> None: ...    # serialise read-compute-write of one user (before a read)
    def ensure(self) -> None: ...                 # before a transaction: still the same database?
    def translate(self, exc: BaseException) -> TaskDBError | None: ...
    def schema_version(self) -> int: ...
    def tables(self) -> list[str]: ...
    def integrity(self) -> list[str]: ...         # problems the engine finds ([] = sound)
    def close(self) -> None: ...


def connect(target: str, *, readonly: bool = False, busy_timeout: float = 10.0) -> Connection:
    """Open (creating or migrating unless `readonly`) the task database `target`: a path or a URL."""
    if is_server_url(target):
        from taskdb.backends import postgres      # lazy: psycopg is an optional extra
        return postgres.connect(target, readonly=readonly, busy_timeout=busy_timeout)
    return sqlite.connect(target, readonly=readonly, busy_timeout=busy_timeout)
