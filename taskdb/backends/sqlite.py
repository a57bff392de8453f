"""The SQLite backend: one file in WAL mode, marked by PRAGMA application_id, versioned by user_version.

Opening is four steps, each its own function: check the place (directory, read-only media),
connect, check the file is fbcli's and not newer, then configure and migrate. While open, the
file's identity (device, inode) is checked before every transaction and commit: a database
deleted or replaced under a running fbcli is said, never written to in the dark.
"""
from __future__ import annotations

import os
import sqlite3
import time
import urllib.parse
from typing import Any, Iterable, Sequence

from fbcli.errors import TaskDBError

from taskdb.backends.sqlite_errors import from_sqlite
from taskdb.schema import APPLICATION_ID, SCHEMA_VERSION, migrate

MEMORY = ":memory:"


def _retry_busy(step, timeout: float):
    """Run `step`, retrying while SQLite reports the file busy (a lock change that skips the busy
    handler, as when two processes create the same new database at once), up to `timeout` s."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            return step()
        except sqlite3.OperationalError as exc:
            if "locked" not in str(exc) and "busy" not in str(exc) or time.monotonic() > deadline:
                raise
            time.sleep(0.01)


def _identity(path: str) -> tuple[int, int] | None:
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None
    return st.st_dev, st.st_ino


# ---------------------------------------------------------------- opening, step by step
def check_place(path: str, readonly: bool) -> None:
    """Refuse a missing or read-only directory, a directory as the file, or (readonly) no file."""
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise TaskDBError(f"The directory {parent} does not exist: create it or choose another --db.",
                          f"El directorio {parent} no existe: créalo o elige otro --db.")
    if os.path.isdir(path):
        raise TaskDBError(f"{path} is a directory, not a task database.",
                          f"{path} es un directorio, no una base de datos de tareas.")
    exists = os.path.exists(path)
    if readonly and not exists:
        raise TaskDBError(f"There is no task database at {path} (fbcli creates it on first use; "
                          "`fbcli db migrate` creates it now).",
                          f"No hay ninguna base de datos de tareas en {path} (fbcli la crea al usarla por primera "
                          "vez; `fbcli db migrate` la crea ahora).")
    if not readonly and not (os.access(parent, os.W_OK) and (not exists or os.access(path, os.W_OK))):
        raise TaskDBError(f"{path if exists else parent} is read-only: fbcli needs to write its task "
                          "database there. Nothing was changed; choose another --db.",
                          f"{path if exists else parent} es de solo lectura: fbcli necesita escribir ahí su "
                          "base de datos de tareas. No se ha cambiado nada; elige otro --db.")


def _connect_readonly(path: str, busy_timeout: float) -> sqlite3.Connection:
    """mode=ro; on a read-only filesystem, where a WAL file's -shm cannot be made, immutable=1."""
    uri = f"file:{urllib.parse.quote(os.path.abspath(path))}?mode=ro"
    conn = sqlite3.connect(uri, uri=True, timeout=busy_timeout, isolation_level=None, check_same_thread=False)
    try:
        conn.execute("SELECT count(*) FROM sqlite_master").fetchone()
        return conn
    except sqlite3.OperationalError:
        conn.close()
        if os.access(os.path.dirname(os.path.abspath(path)), os.W_OK):
            raise
    return sqlite3.connect(uri + "&immutable=1", uri=True, timeout=busy_timeout, isolation_level=None,
                           check_same_thread=False)


def open_file(path: str, readonly: bool, busy_timeout: float) -> sqlite3.Connection:
    """The sqlite3 connection (autocommit: TaskDB issues BEGIN itself)."""
    if readonly and path != MEMORY:
        return _connect_readonly(path, busy_timeout)
    # the REPL opens the database in a start-up thread and uses it in the main one
    return sqlite3.connect(path, timeout=busy_timeout, isolation_level=None, check_same_thread=False)


def check_file(conn: sqlite3.Connection, path: str) -> int:
    """Refuse a file that is not ours or is newer than this fbcli, before writing anything; its version."""
    conn.execute("BEGIN")          # one snapshot: another fbcli may be creating the file right now
    try:
        objects = conn.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
        app = conn.execute("PRAGMA application_id").fetchone()[0]
        version = conn.execute("PRAGMA user_version").fetchone()[0]
    finally:
        conn.execute("COMMIT")
    if app != APPLICATION_ID and (app != 0 or version != 0 or objects != 0):
        raise TaskDBError(f"{path} is an SQLite database but not an fbcli task database. Nothing was changed.",
                          f"{path} es una base de datos SQLite pero no de tareas de fbcli. No se ha cambiado nada.")
    if version > SCHEMA_VERSION:
        raise TaskDBError(f"{path} was written by a newer fbcli (database version {version}; this fbcli "
                          f"reads up to {SCHEMA_VERSION}). Upgrade fbcli. Nothing was changed.",
                          f"{path} la escribió un fbcli más nuevo (versión {version}; este fbcli lee hasta la "
                          f"{SCHEMA_VERSION}). Actualiza fbcli. No se ha cambiado nada.")
    return version


def check_current(path: str, version: int) -> None:
    """A read-only open needs a database of the current version (it cannot migrate)."""
    if version == 0:
        raise TaskDBError(f"There is no task database at {path} (the file is empty).",
                          f"No hay ninguna base de datos de tareas en {path} (el archivo está vacío).")
    if version != SCHEMA_VERSION:
        raise TaskDBError(f"{path} is from an older fbcli (database version {version}; this fbcli uses "
                          f"{SCHEMA_VERSION}): upgrade it with `fbcli db migrate` (or open it once for writing).",
                          f"{path} es de un fbcli anterior (versión {version}; este fbcli usa la {SCHEMA_VERSION}):"
                          " actualízala con `fbcli db migrate` (o ábrela una vez con escritura).")


def configure(conn: sqlite3.Connection, path: str, busy_timeout: float) -> None:
    """WAL (a file), synchronous=NORMAL, foreign keys; then every missing migration."""
    if path != MEMORY:
        _retry_busy(lambda: conn.execute("PRAGMA journal_mode = WAL"), busy_timeout)
    conn.execute("PRAGMA synchronous = NORMAL")
    conn.execute("PRAGMA foreign_keys = ON")
    _retry_busy(lambda: migrate(conn), busy_timeout)


def _open_error(exc: sqlite3.Error, path: str, readonly: bool) -> TaskDBError:
    parent = os.path.dirname(os.path.abspath(path))
    if not readonly and path != MEMORY and not os.access(parent, os.W_OK):
        return TaskDBError(f"The directory {parent} is read-only: cannot open {path} for writing.",
                           f"El directorio {parent} es de solo lectura: no se puede abrir {path} para escribir.")
    return from_sqlite(exc, path)


def connect(path: str, *, readonly: bool = False, busy_timeout: float = 10.0) -> "SQLiteConnection":
    """Open the file at `path` (":memory:" works) through the steps above; TaskDBError if it cannot."""
    path = os.fspath(path)
    if path != MEMORY:
        check_place(path, readonly)
    try:
        conn = open_file(path, readonly, busy_timeout)
    except sqlite3.Error as exc:
        raise _open_error(exc, path, readonly) from None
    try:
        version = check_file(conn, path)
        conn.execute(f"PRAGMA busy_timeout = {int(busy_timeout * 1000)}")
        if readonly:
            check_current(path, version)
            conn.execute("PRAGMA query_only = ON")
        else:
            configure(conn, path, busy_timeout)
        db = SQLiteConnection(conn, path, readonly, busy_timeout)
        db.opened_version = version
        return db
    except TaskDBError:
        conn.close()
        raise
    except sqlite3.Error as exc:
        conn.close()
        raise _open_error(exc, path, readonly) from None


# ---------------------------------------------------------------- the open connection
class SQLiteConnection:
    """An open SQLite task database (see backends.Connection)."""

    dialect = "sqlite"
    aborts_on_error = False          # a failed statement leaves the transaction open (hence savepoints)
    opened_version = 0               # the schema version found on opening (before any migration)

    def __init__(self, conn: sqlite3.Connection, path: str, readonly: bool, busy_timeout: float):
        self.raw = conn
        self.where = path
        self._file = os.path.abspath(path)       # what the identity checks stat (whatever the cwd is later)
        self._readonly, self._busy_timeout = readonly, busy_timeout
        self._identity = None if path == MEMORY else _identity(path)
        self._lost = False                       # the file went away and the connection was let go

    def execute(self, sql: str, params: Sequence[Any] = ()) -> sqlite3.Cursor:
        return self.raw.execute(sql, params)

    def execute_together(self, statements: Sequence[tuple[str, Sequence[Any]]]) -> list[sqlite3.Cursor]:
        """Run `statements` in order (in process: no round trips to save); their cursors."""
        return [self.raw.execute(sql, params) for sql, params in statements]

    def executemany(self, sql: str, rows: Iterable[Sequence[Any]]) -> None:
        self.raw.executemany(sql, rows)

    def begin(self) -> None:
        self.raw.execute("BEGIN IMMEDIATE")      # the write lock now: read-compute-write is atomic

    def commit(self) -> None:
        if self._moved():                        # deleted mid-transaction: roll back, do not acknowledge
            raise self._lost_error(os.path.exists(self._file))
        self.raw.execute("COMMIT")

    def rollback(self) -> None:
        if self.raw.in_transaction:
            self.raw.execute("ROLLBACK")

    @property
    def in_transaction(self) -> bool:
        return self.raw.in_transaction

    def lock_user(self, uid: int) -> None:
        """Nothing to do: BEGIN IMMEDIATE already holds the file's one write lock."""

    def ensure(self) -> None:
        """Before a transaction: the file is still the one opened. If it was deleted or replaced,
        let go of it (and of its now stale -wal / -shm, which would be replayed into whatever file
        takes the name next) and say so; a file back at the path is opened on the next call."""
        if not self._moved():
            return
        if not self._lost:
            self._let_go()
        if not os.path.exists(self._file):
            raise self._lost_error(False)
        new = connect(self._file, readonly=self._readonly, busy_timeout=self._busy_timeout)
        self.raw, self._identity, self._lost = new.raw, new._identity, False
        raise self._lost_error(True)

    def _moved(self) -> bool:
        return self._identity is not None and (self._lost or _identity(self._file) != self._identity)

    def _let_go(self) -> None:
        try:
            self.raw.close()
        except sqlite3.Error:
            pass
        for suffix in ("-wal", "-shm"):
            try:
                os.unlink(self._file + suffix)
            except OSError:
                pass
        self._lost = True

    def _lost_error(self, replaced: bool) -> TaskDBError:
        if replaced:
            return TaskDBError(
                f"The task database {self.where} was replaced by another file while fbcli was running: this was "
                "not saved. fbcli now uses the new file; say it again.",
                f"La base de datos de tareas {self.where} se ha sustituido por otro archivo mientras fbcli estaba "
                "en marcha: esto no se ha guardado. fbcli usa ahora el archivo nuevo; repítelo.")
        return TaskDBError(
            f"The task database {self.where} was deleted while fbcli was running: nothing was saved. "
            "Restore the file (or restart fbcli to begin a new one).",
            f"La base de datos de tareas {self.where} se ha borrado mientras fbcli estaba en marcha: no se ha "
            "guardado nada. Restaura el archivo (o reinicia fbcli para empezar una nueva).")

    def translate(self, exc: BaseException) -> TaskDBError | None:
        return from_sqlite(exc, self.where) if isinstance(exc, sqlite3.Error) else None

    def schema_version(self) -> int:
        return self.raw.execute("PRAGMA user_version").fetchone()[0]

    def tables(self) -> list[str]:
        return sorted(r[0] for r in self.raw.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'"))

    def integrity(self) -> list[str]:
        problems = [r[0] for r in self.raw.execute("PRAGMA integrity_check") if r[0] != "ok"]
        problems += [f"foreign key: {r[0]} row {r[1]} -> {r[2]}" for r in self.raw.execute("PRAGMA foreign_key_check")]
        return problems

    def close(self) -> None:
        if self._moved() and not self._lost:
            self._let_go()
        self.raw.close()
