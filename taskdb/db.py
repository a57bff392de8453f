"""TaskDB: what each user taught, kept in SQLite (WAL); every learned value rebuildable from the log."""
from __future__ import annotations

import json
import math
import os
import secrets
import sqlite3
import time
import urllib.parse
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Iterator

from fbcli.errors import TaskDBError

from taskdb.errors import from_sqlite
from taskdb.library import Library, load_library
from taskdb.models import dump_model, load_model
from taskdb.names import find_user, user_key
from taskdb.schema import APPLICATION_ID, SCHEMA_VERSION, migrate

BUSY_TIMEOUT_S = 10.0
RESERVED_KINDS = ("undo", "reset", "import")   # written by TaskDB itself; record() refuses them
BOUNDARY_KINDS = ("reset", "import")           # undo never walks back past these
MAX_NAME = 1000
MAX_TEXT = 10000

Key = tuple[str, str, str]                     # (task, args_key, param)
User = int | str                               # a user id (from user()) or a name

_EVENT_COLS = ("e.id, e.time, u.name, e.task, e.args_key, e.param, e.kind, e.utterance, e.intent, "
               "e.value_before, e.value_after, e.model_before, e.model_after, e.undoes, e.batch, e.uid, "
               "e.session_id, e.had_before")


def args_key(object: str | None = None, place: str | None = None, region: str | None = None) -> str:
    """The key of a task's arguments (docs/interfaces.md): sorted JSON of object, place, region."""
    return json.dumps({"object": object, "place": place, "region": region}, sort_keys=True)


@dataclass(frozen=True)
class Event:
    """One row of the append-only feedback log."""

    id: int
    time: float
    user: str
    task: str
    args_key: str
    param: str
    kind: str
    utterance: str | None
    intent: Any
    value_before: float | None
    value_after: float | None
    model_before: dict[str, Any] | None
    model_after: dict[str, Any] | None
    undoes: int | None
    batch: str
    uid: str
    session: int | None = None
    had_before: bool = False

    @staticmethod
    def _from_row(r: tuple) -> "Event":
        return Event(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7],
                     None if r[8] is None else json.loads(r[8]), r[9], r[10],
                     load_model(r[11]), load_model(r[12]), r[13], r[14], r[15], r[16], bool(r[17]))

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "time": self.time, "user": self.user, "task": self.task,
                "args_key": self.args_key, "param": self.param, "kind": self.kind,
                "utterance": self.utterance, "intent": self.intent, "value_before": self.value_before,
                "value_after": self.value_after, "model_before": self.model_before,
                "model_after": self.model_after, "undoes": self.undoes, "batch": self.batch,
                "uid": self.uid, "session": self.session, "had_before": self.had_before}


_LABELS_ES = {"A user name": "El nombre de usuario", "The task arguments": "Los argumentos de la tarea",
              "The task": "La tarea", "The parameter name": "El nombre del parámetro",
              "The event kind": "El tipo de evento", "The utterance": "La frase"}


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


def _text(where: str, v: Any, limit: int = MAX_NAME, optional: bool = False) -> str | None:
    if v is None and optional:
        return None
    if not isinstance(v, str) or (not optional and not v.strip()) or len(v) > limit or "\x00" in v:
        raise TaskDBError(f"{where} must be a{'' if optional else ' non-empty'} text of at most {limit} "
                          "characters, without NUL.",
                          f"{_LABELS_ES.get(where, where)} debe ser un texto{'' if optional else ' no vacío'} de "
                          f"como mucho {limit} caracteres, sin NUL.")
    return v


def _number(where: str, v: Any) -> float | None:
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise TaskDBError(f"{where} must be a finite number or null.", f"{where} debe ser un número finito o null.")
    return float(v)


def _args_key(v: Any) -> str:
    _text("The task arguments", v, MAX_TEXT)
    try:
        ok = isinstance(json.loads(v), dict)
    except ValueError:
        ok = False
    if not ok:
        raise TaskDBError("The task arguments key must be a JSON object (see taskdb.args_key).",
                          "La clave de argumentos de la tarea debe ser un objeto JSON (véase taskdb.args_key).")
    return v


def _intent(v: Any) -> str | None:
    if v is None:
        return None
    if isinstance(v, str):
        try:
            json.loads(v)
        except ValueError:
            raise TaskDBError("The intent must be JSON.", "La intención debe ser JSON.") from None
        return v
    try:
        return json.dumps(v, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError):
        raise TaskDBError("The intent must be JSON-serialisable.", "La intención debe poder pasarse a JSON.") from None


class TaskDB:
    """A connection to one task database. Open with `TaskDB.open(path)`; not shared across threads."""

    def __init__(self, conn: sqlite3.Connection, path: str, library: Library):
        self._conn = conn
        self.path = path
        self.library = library
        self._depth = 0
        self._batch = ""
        self._users: dict[str, int] = {}

    # ---------------------------------------------------------------- opening
    @classmethod
    def open(cls, path: str, *, readonly: bool = False, library: Library | None = None,
             busy_timeout: float = BUSY_TIMEOUT_S) -> "TaskDB":
        """Open (creating or migrating) the database at `path` (":memory:" works).

        Refuses, changing nothing, a file that is not an fbcli database, one from a newer fbcli,
        and a missing or read-only directory; each with a TaskDBError saying so. `readonly`
        opens an existing, current database for reading only (export from read-only media).
        """
        path = os.fspath(path)
        library = library or load_library()
        memory = path == ":memory:"
        if not memory:
            parent = os.path.dirname(os.path.abspath(path))
            if not os.path.isdir(parent):
                raise TaskDBError(f"The directory {parent} does not exist: create it or choose another --db.",
                                  f"El directorio {parent} no existe: créelo o elija otro --db.")
            if os.path.isdir(path):
                raise TaskDBError(f"{path} is a directory, not a task database.",
                                  f"{path} es un directorio, no una base de datos de tareas.")
            exists = os.path.exists(path)
            if readonly and not exists:
                raise TaskDBError(f"There is no task database at {path}.",
                                  f"No hay ninguna base de datos de tareas en {path}.")
            if not readonly and not (os.access(parent, os.W_OK) and (not exists or os.access(path, os.W_OK))):
                raise TaskDBError(f"{path if exists else parent} is read-only: fbcli needs to write its task "
                                  "database there. Nothing was changed; choose another --db.",
                                  f"{path if exists else parent} es de solo lectura: fbcli necesita escribir ahí su "
                                  "base de datos de tareas. No se ha cambiado nada; elija otro --db.")
        try:
            if readonly and not memory:
                conn = cls._connect_readonly(path, busy_timeout)
            else:
                # the REPL opens the database in a start-up thread and uses it in the main one
                conn = sqlite3.connect(path, timeout=busy_timeout, isolation_level=None,
                                       check_same_thread=False)
        except sqlite3.Error as exc:
            raise (from_sqlite(exc, path) if readonly else cls._open_error(exc, path)) from None
        try:
            cls._check_file(conn, path)
            conn.execute(f"PRAGMA busy_timeout = {int(busy_timeout * 1000)}")
            if readonly:
                if conn.execute("PRAGMA user_version").fetchone()[0] == 0:
                    raise TaskDBError(f"There is no task database at {path} (the file is empty).",
                                      f"No hay ninguna base de datos de tareas en {path} (el archivo está vacío).")
                if conn.execute("PRAGMA user_version").fetchone()[0] != SCHEMA_VERSION:
                    raise TaskDBError(f"{path} is from an older fbcli and must be opened once for writing "
                                      "to be upgraded.",
                                      f"{path} es de un fbcli anterior y hay que abrirla una vez con escritura "
                                      "para actualizarla.")
                conn.execute("PRAGMA query_only = ON")
                return cls(conn, path, library)
            if not memory:
                _retry_busy(lambda: conn.execute("PRAGMA journal_mode = WAL"), busy_timeout)
            conn.execute("PRAGMA synchronous = NORMAL")
            conn.execute("PRAGMA foreign_keys = ON")
            _retry_busy(lambda: migrate(conn), busy_timeout)
            db = cls(conn, path, library)
            db._sync_library()
            return db
        except TaskDBError:
            conn.close()
            raise
        except sqlite3.Error as exc:
            conn.close()
            raise (from_sqlite(exc, path) if readonly else cls._open_error(exc, path)) from None

    @staticmethod
    def _connect_readonly(path: str, busy_timeout: float) -> sqlite3.Connection:
        """mode=ro; on a read-only filesystem, where a WAL file's -shm cannot be made, immutable=1."""
        uri = f"file:{urllib.parse.quote(os.path.abspath(path))}?mode=ro"
        conn = sqlite3.connect(uri, uri=True, timeout=busy_timeout, isolation_level=None,
                               check_same_thread=False)
        try:
            conn.execute("SELECT count(*) FROM sqlite_master").fetchone()
            return conn
        except sqlite3.OperationalError:
            conn.close()
            if os.access(os.path.dirname(os.path.abspath(path)), os.W_OK):
                raise
        return sqlite3.connect(uri + "&immutable=1", uri=True, timeout=busy_timeout, isolation_level=None,
                               check_same_thread=False)

    @staticmethod
    def _open_error(exc: sqlite3.Error, path: str) -> TaskDBError:
        parent = os.path.dirname(os.path.abspath(path))
        if path != ":memory:" and not os.access(parent, os.W_OK):
            return TaskDBError(f"The directory {parent} is read-only: cannot open {path} for writing.",
                               f"El directorio {parent} es de solo lectura: no se puede abrir {path} para escribir.")
        return from_sqlite(exc, path)

    @staticmethod
    def _check_file(conn: sqlite3.Connection, path: str) -> None:
        """Refuse a file that is not ours or is newer than this fbcli, before writing anything."""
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
                              f"{SCHEMA_VERSION}). Actualice fbcli. No se ha cambiado nada.")

    def _sync_library(self) -> None:
        """Store the library's task definitions (one row per task and library version) if new."""
        lib = self.library
        have = self._conn.execute("SELECT count(*) FROM tasks WHERE version = ?", (lib.version,)).fetchone()[0]
        if have >= len(lib.tasks):
            return
        with self.transaction():
            now = time.time()
            self._conn.executemany(
                "INSERT OR IGNORE INTO tasks (id, version, definition, loaded) VALUES (?, ?, ?, ?)",
                [(t.id, lib.version, json.dumps(t.to_dict(), sort_keys=True), now) for t in lib.tasks.values()])

    def close(self) -> None:
        self._conn.close()

    def __enter__(self) -> "TaskDB":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def schema_version(self) -> int:
        return self._conn.execute("PRAGMA user_version").fetchone()[0]

    # ---------------------------------------------------------------- transactions
    @contextmanager
    def _guard(self) -> Iterator[None]:
        try:
            yield
        except sqlite3.Error as exc:
            raise from_sqlite(exc, self.path) from None

    @contextmanager
    def transaction(self) -> Iterator["TaskDB"]:
        """BEGIN IMMEDIATE ... COMMIT (ROLLBACK on any exception); nested use is a savepoint.

        Read `learned()`, compute and `record()` inside one so no other process writes in between;
        every event written inside one outermost transaction is one feedback (undone together).
        """
        conn = self._conn
        if self._depth:
            name = f"taskdb_sp{self._depth}"
            with self._guard():
                conn.execute(f"SAVEPOINT {name}")
            self._depth += 1
            try:
                yield self
            except BaseException:
                self._users.clear()
                if conn.in_transaction:
                    with self._guard():
                        conn.execute(f"ROLLBACK TO {name}")
                        conn.execute(f"RELEASE {name}")
                raise
            else:
                with self._guard():
                    conn.execute(f"RELEASE {name}")
            finally:
                self._depth -= 1
            return
        with self._guard():
            conn.execute("BEGIN IMMEDIATE")
        self._depth, self._batch = 1, secrets.token_hex(8)
        try:
            yield self
            with self._guard():
                conn.execute("COMMIT")
        except BaseException as exc:
            self._users.clear()      # ids of users created in the rolled-back transaction are gone
            if conn.in_transaction:
                try:
                    conn.execute("ROLLBACK")
                except sqlite3.Error:
                    pass
            if isinstance(exc, sqlite3.Error):
                raise from_sqlite(exc, self.path) from None
            raise
        finally:
            self._depth = 0

    # ---------------------------------------------------------------- users
    def user(self, name: str) -> int:
        """The id of user `name` (any case: taskdb/names.py), created if new."""
        _text("A user name", name)
        if name in self._users:
            return self._users[name]
        with self._guard():
            row = self._find_user(name)
            if row is None:
                with self.transaction():
                    self._conn.execute("INSERT OR IGNORE INTO users (name, created, key) VALUES (?, ?, ?)",
                                       (name, time.time(), user_key(name)))
                    row = self._find_user(name)
        self._users[name] = row[0]
        return row[0]

    def _find_user(self, name: str) -> tuple[int, str] | None:
        return find_user(self._conn, name)

    def _uid(self, user: User, create: bool) -> int | None:
        if isinstance(user, int) and not isinstance(user, bool):
            return user
        if create:
            return self.user(user)
        _text("A user name", user)
        if user in self._users:
            return self._users[user]
        row = self._find_user(user)
        if row is not None:
            self._users[user] = row[0]
        return None if row is None else row[0]

    def user_name(self, name: str) -> str | None:
        """The user `name` as first typed ("Ana" for "ana"), or None if there is none."""
        _text("A user name", name)
        with self._guard():
            row = self._find_user(name)
        return None if row is None else row[1]

    def users(self) -> list[str]:
        with self._guard():
            return [r[0] for r in self._conn.execute("SELECT name FROM users ORDER BY name")]

    # ---------------------------------------------------------------- sessions
    def start_session(self, user: User, info: dict[str, Any] | None = None) -> int:
        """A new session of `user` (info: model family, rules, seed, front end); its id for record()."""
        with self.transaction():
            uid = self._uid(user, create=True)
            cur = self._conn.execute("INSERT INTO sessions (user_id, started, info) VALUES (?, ?, ?)",
                                     (uid, time.time(), _intent(info)))
            return int(cur.lastrowid)

    def end_session(self, session: int) -> None:
        with self.transaction():
            self._conn.execute("UPDATE sessions SET ended = ? WHERE id = ?", (time.time(), session))

    # ---------------------------------------------------------------- learned parameters
    def learned(self, user: User, task: str, args_key: str, param: str) -> dict[str, Any] | None:
        """The user's learned model of `param` for (task, args_key), or None: use the defaults/prior."""
        with self._guard():
            uid = self._uid(user, create=False)
            if uid is None:
                return None
            row = self._conn.execute(
                "SELECT model FROM learned WHERE user_id = ? AND task = ? AND args_key = ? AND param = ?",
                (uid, task, args_key, param)).fetchone()
        return None if row is None else json.loads(row[0])

    def parameters(self, user: User, task: str | None = None) -> dict[Key, dict[str, Any]]:
        """Every learned model of `user` (of one task if given), keyed (task, args_key, param)."""
        with self._guard():
            uid = self._uid(user, create=False)
            if uid is None:
                return {}
            sql = "SELECT task, args_key, param, model FROM learned WHERE user_id = ?"
            rows = self._conn.execute(sql + (" AND task = ?" if task else ""),
                                      (uid, task) if task else (uid,)).fetchall()
        return {(r[0], r[1], r[2]): json.loads(r[3]) for r in rows}

    def _insert_event(self, uid: int, task: str, akey: str, param: str, kind: str, utterance: str | None,
                      intent: str | None, vb: float | None, va: float | None, mb: str | None, ma: str | None,
                      *, undoes: int | None = None, session: int | None = None, had_before: bool = False,
                      when: float | None = None, uid_text: str | None = None, batch: str | None = None) -> int:
        cur = self._conn.execute(
            "INSERT INTO events (time, user_id, task, args_key, param, kind, utterance, intent, value_before,"
            " value_after, model_before, model_after, undoes, session_id, uid, batch, had_before)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (time.time() if when is None else when, uid, task, akey, param, kind, utterance, intent, vb, va,
             mb, ma, undoes, session, uid_text or secrets.token_hex(16), batch or self._batch, int(had_before)))
        return int(cur.lastrowid)

    def _set_learned(self, uid: int, key: Key, model: str | None, value: float | None, event_id: int) -> None:
        if model is None:
            self._conn.execute("DELETE FROM learned WHERE user_id = ? AND task = ? AND args_key = ? AND param = ?",
                               (uid, *key))
        else:
            self._conn.execute(
                "INSERT INTO learned (user_id, task, args_key, param, model, value, updated, event_id)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (user_id, task, args_key, param) DO UPDATE SET"
                " model = excluded.model, value = excluded.value, updated = excluded.updated,"
                " event_id = excluded.event_id", (uid, *key, model, value, time.time(), event_id))

    def _current(self, uid: int, key: Key) -> tuple[str, float | None] | None:
        return self._conn.execute(
            "SELECT model, value FROM learned WHERE user_id = ? AND task = ? AND args_key = ? AND param = ?",
            (uid, *key)).fetchone()

    def record(self, user: User, task: str, args_key: str, param: str, event_kind: str, utterance: str | None,
               intent_json: Any, value_before: float | None, value_after: float | None,
               model_before: dict[str, Any] | None, model_after: dict[str, Any], *,
               session: int | None = None) -> int:
        """Set the user's model of `param` to `model_after` and log the event, in one transaction.

        Inside `transaction()` it joins it; otherwise it opens its own. Returns the event id.
        """
        _text("The task", task, 200)
        akey = _args_key(args_key)
        _text("The parameter name", param, 200)
        _text("The event kind", event_kind, 40)
        if event_kind in RESERVED_KINDS:
            raise TaskDBError(f"The event kind {event_kind!r} is reserved (use undo() or reset()).",
                              f"El tipo de evento {event_kind!r} está reservado (use undo() o reset()).")
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        intent = _intent(intent_json)
        vb, va = _number("value_before", value_before), _number("value_after", value_after)
        mb, ma = dump_model(model_before, "model_before"), dump_model(model_after, "model_after")
        if ma is None:
            raise TaskDBError("record() needs the model after the feedback (use reset() to go back to defaults).",
                              "record() necesita el modelo tras la corrección (use reset() para volver a los valores "
                              "por defecto).")
        key = (task, akey, param)
        with self.transaction():
            uid = self._uid(user, create=True)
            cur = self._current(uid, key)
            if mb is None and cur is not None:
                mb = cur[0]
            eid = self._insert_event(uid, *key, event_kind, utterance, intent, vb, va, mb, ma,
                                     session=session, had_before=cur is not None)
            self._set_learned(uid, key, ma, va, eid)
        return eid

    # ---------------------------------------------------------------- undo, reset
    def undo(self, user: User, task: str, *, utterance: str | None = None,
             session: int | None = None) -> Event | None:
        """Revert the user's last not-yet-undone feedback on `task` (all events of its transaction).

        Each reverted event gets an "undo" event (model_before = the model undone, model_after =
        the one restored, or None = back to defaults); repeated undo walks further back, never
        past a reset or an import. Returns the feedback event reverted (the latest of its batch:
        its param, utterance, and value_before = the value to go back to), or None when nothing is left.
        """
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        with self.transaction():
            uid = self._uid(user, create=False)
            if uid is None:
                return None
            c = self._conn
            boundary = c.execute(
                "SELECT coalesce(max(id), 0) FROM events WHERE user_id = ? AND task = ? AND kind IN (?, ?)",
                (uid, task, *BOUNDARY_KINDS)).fetchone()[0]
            undoable = ("FROM events e WHERE e.user_id = ? AND e.task = ? AND e.id > ? AND e.kind NOT IN (?, ?, ?)"
                        " AND NOT EXISTS (SELECT 1 FROM events u WHERE u.undoes = e.id)")
            last = c.execute(f"SELECT e.batch {undoable} ORDER BY e.id DESC LIMIT 1",
                             (uid, task, boundary, *RESERVED_KINDS)).fetchone()
            if last is None:
                return None
            rows = c.execute(
                f"SELECT e.id, e.args_key, e.param, e.value_before, e.value_after, e.model_before, e.had_before"
                f" {undoable} AND e.batch = ? ORDER BY e.id DESC",
                (uid, task, boundary, *RESERVED_KINDS, last[0])).fetchall()
            for eid, akey, param, vb, va, mb, had in rows:
                key = (task, akey, param)
                cur = self._current(uid, key)
                restored = mb if had else None
                new = self._insert_event(uid, *key, "undo", utterance, None, va, vb if had else None,
                                         None if cur is None else cur[0], restored, undoes=eid, session=session,
                                         had_before=cur is not None)
                self._set_learned(uid, key, restored, vb, new)
            return self._event(rows[0][0])

    def reset(self, user: User, task: str, *, utterance: str | None = None, session: int | None = None) -> int:
        """Delete the user's learned parameters of `task` (back to defaults), one "reset" event each.

        Returns how many were deleted; other users and tasks are untouched.
        """
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        with self.transaction():
            uid = self._uid(user, create=False)
            if uid is None:
                return 0
            rows = self._conn.execute("SELECT args_key, param, model, value FROM learned"
                                      " WHERE user_id = ? AND task = ? ORDER BY args_key, param",
                                      (uid, task)).fetchall()
            for akey, param, model, value in rows:
                eid = self._insert_event(uid, task, akey, param, "reset", utterance, None, value, None, model, None,
                                         session=session, had_before=True)
                self._set_learned(uid, (task, akey, param), None, None, eid)
            return len(rows)

    # ---------------------------------------------------------------- the log
    def _event(self, event_id: int) -> Event:
        row = self._conn.execute(f"SELECT {_EVENT_COLS} FROM events e JOIN users u ON u.id = e.user_id"
                                 " WHERE e.id = ?", (event_id,)).fetchone()
        return Event._from_row(row)

    def history(self, user: User, task: str | None = None, limit: int = 20) -> list[Event]:
        """The user's last `limit` events (of `task` if given), newest first."""
        with self._guard():
            uid = self._uid(user, create=False)
            if uid is None:
                return []
            where, args = "e.user_id = ?", [uid]
            if task is not None:
                where, args = where + " AND e.task = ?", [uid, task]
            rows = self._conn.execute(f"SELECT {_EVENT_COLS} FROM events e JOIN users u ON u.id = e.user_id"
                                      f" WHERE {where} ORDER BY e.id DESC LIMIT ?", (*args, int(limit))).fetchall()
        return [Event._from_row(r) for r in rows]

    def events(self, users: list[str] | None = None, task: str | None = None,
               since: float | None = None, batch_rows: int = 2000) -> Iterator[Event]:
        """Every event of `users` (all users if None; names in any case, unknown ones match nothing),
        of `task` if given, at or after Unix time `since` if given, oldest first, streamed."""
        where, args = ["1 = 1"], []
        if users is not None:
            ids = [i for i in (self._uid(u, create=False) for u in users) if i is not None]
            where.append(f"e.user_id IN ({', '.join('?' * len(ids)) or 'NULL'})")
            args += ids
        if task is not None:
            where.append("e.task = ?")
            args.append(task)
        if since is not None:
            where.append("e.time >= ?")
            args.append(float(since))
        with self._guard():
            cur = self._conn.execute(f"SELECT {_EVENT_COLS} FROM events e JOIN users u ON u.id = e.user_id"
                                     f" WHERE {' AND '.join(where)} ORDER BY e.id", args)
            while rows := cur.fetchmany(batch_rows):
                yield from (Event._from_row(r) for r in rows)

    def session_info(self, session_ids: list[int]) -> dict[int, dict[str, Any]]:
        """The `info` JSON (model family, rules, ...) of the sessions with these ids, by id."""
        out: dict[int, dict[str, Any]] = {}
        ids = sorted(set(session_ids))
        with self._guard():
            for i in range(0, len(ids), 500):
                part = ids[i:i + 500]
                for sid, info in self._conn.execute(
                        f"SELECT id, info FROM sessions WHERE id IN ({', '.join('?' * len(part))})", part):
                    out[sid] = json.loads(info) if info else {}
        return out

    def event_count(self, user: User | None = None) -> int:
        with self._guard():
            if user is None:
                return self._conn.execute("SELECT count(*) FROM events").fetchone()[0]
            uid = self._uid(user, create=False)
            if uid is None:
                return 0
            return self._conn.execute("SELECT count(*) FROM events WHERE user_id = ?", (uid,)).fetchone()[0]

    def replay(self, user: User) -> dict[Key, dict[str, Any]]:
        """Rebuild every learned model of `user` from the log alone: the last model_after of each key
        (undo and reset events included; None means back to defaults)."""
        with self._guard():
            uid = self._uid(user, create=False)
            if uid is None:
                return {}
            last: dict[Key, str | None] = {}
            for task, akey, param, ma in self._conn.execute(
                    "SELECT task, args_key, param, model_after FROM events WHERE user_id = ? ORDER BY id", (uid,)):
                last[(task, akey, param)] = ma
        return {k: json.loads(v) for k, v in last.items() if v is not None}

    def integrity_check(self) -> str:
        with self._guard():
            return self._conn.execute("PRAGMA integrity_check").fetchone()[0]

    # ---------------------------------------------------------------- export / import
    def export_user(self, user: str) -> dict[str, Any]:
        """JSON-able {"user", "parameters", "events", ...} of everything `user` taught (see docs/taskdb.md)."""
        from taskdb.exchange import export_user
        with self._guard():
            return export_user(self._conn, user)

    def import_data(self, d: Any):
        """Import a document written by export_user (or a validated ExportDoc): a bad one changes nothing.

        Events already present (same uid) are skipped; the file's parameters win for the keys it
        names, each change logged as an "import" event. Returns an ImportResult.
        """
        from taskdb.exchange import ExportDoc, import_data, validate_export
        doc = d if isinstance(d, ExportDoc) else validate_export(d)
        with self.transaction():
            uid = self._uid(doc.user, create=True)
            return import_data(self, uid, doc)
