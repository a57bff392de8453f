"""TaskDB: what each user taught, in SQLite (a file) or PostgreSQL (a lab's server); every learned
value rebuildable from the append-only log. The SQL is written once; taskdb/backends/ holds the rest."""
from __future__ import annotations

import json
import os
import secrets
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Iterator

from fbcli.errors import TaskDBError
from fbcli.sanitise import visible

from taskdb import backends
from taskdb import validate as v
from taskdb.check import CheckReport
from taskdb.check import check as check_database
from taskdb.exchange import ExportDoc, ImportResult, export_document, validate_export
from taskdb.library import Library, load_library
from taskdb.models import dump_model, load_model
from taskdb.known import args_key  # noqa: F401 - taskdb.args_key, the one canonical form
from taskdb.names import compatible_folded, find_user, kept_apart, name_refusal, user_key
from taskdb.schema import ACCENT_FREE_KEYS

BUSY_TIMEOUT_S = 10.0
RESERVED_KINDS = ("undo", "reset", "import")   # written by TaskDB itself; record() refuses them
BOUNDARY_KIND = "import"                       # undo never walks back past an import
NOT_UNDOABLE = ("undo", "import")              # what undo() never reverts (a reset it does)
MAX_NAME = v.MAX_NAME
MAX_TEXT = v.MAX_TEXT

Key = tuple[str, str, str]                     # (task, args_key, param)
User = int | str                               # a user id (from user()) or a name

_UNDOABLE = ("FROM events e WHERE e.user_id = ? AND e.id > ? AND e.kind NOT IN (?, ?)"     # not undone yet
             " AND NOT EXISTS (SELECT 1 FROM events u WHERE u.undoes = e.id)")
_INSERT_EVENT = ("INSERT INTO events (time, user_id, task, args_key, param, kind, utterance, intent, value_before,"
                 " value_after, model_before, model_after, undoes, session_id, uid, batch, had_before)"
                 " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, {model_before}, ?, ?, ?, ?, ?, {had_before}) RETURNING id")
_UPSERT_LEARNED = ("INSERT INTO learned (user_id, task, args_key, param, model, value, updated, event_id) {source}"
                   " ON CONFLICT (user_id, task, args_key, param) DO UPDATE SET model = excluded.model,"
                   " value = excluded.value, updated = excluded.updated, event_id = excluded.event_id")
_STORED = "FROM learned WHERE user_id = ? AND task = ? AND args_key = ? AND param = ?"   # one learned row
_EVENT_COLS = ("e.id, e.time, u.name, e.task, e.args_key, e.param, e.kind, e.utterance, e.intent, "
               "e.value_before, e.value_after, e.model_before, e.model_after, e.undoes, e.batch, e.uid, "
               "e.session_id, e.had_before")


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


def _check(step, *args, **kw):
    """Run a validate.* check with an English label; its TaskDBError names the label in both languages."""
    try:
        return step(*args, **kw)
    except v.Invalid as bad:
        raise bad.as_error() from None


def _text(where: str, value: Any, limit: int = v.MAX_NAME, optional: bool = False) -> str | None:
    return _check(v.text, where, value, limit, optional, where_es=_LABELS_ES.get(where, where))


def new_name_refused(name: str) -> TaskDBError | None:
    """The error an import of a file whose user is `name` meets when `name` cannot be a new user's
    (names.name_refusal) and the database does not hold it; None when it can be."""
    why = name_refusal(name)
    if why is None:
        return None
    shown = visible(name)
    return TaskDBError(
        f"The file's user '{shown}' is not one of this database's, and {why[0]}; nothing was imported. "
        f"Rename that user where it was exported (fbcli db rename-user NAME NEW_NAME), export again and "
        f"import that file.",
        f"El usuario del archivo, «{shown}», no es de esta base de datos y {why[1]}; no se ha importado nada. "
        f"Renombra a ese usuario donde se exportó (fbcli db rename-user NOMBRE NUEVO_NOMBRE), expórtalo de "
        f"nuevo e importa ese archivo.")


class TaskDB:
    """A connection to one task database. Open with `TaskDB.open(path_or_url)`; not shared across threads."""

    def __init__(self, conn: backends.Connection, library: Library):
        self._conn = conn
        self.path = conn.where               # the file, or the server URL without a password
        self.library = library
        self._depth = 0
        self._batch = ""
        self._users: dict[str, int] = {}
        self._locked: set[int] = set()       # users locked by the current transaction
        # the namesakes migration 005 kept apart while this open brought the database forward (else []):
        # what the station that migrated must tell its operator once (fbcli/modes/common.py)
        self.kept_apart_by_migration: list[list[str]] = []

    # ---------------------------------------------------------------- opening
    @classmethod
    def open(cls, target: str, *, readonly: bool = False, library: Library | None = None,
             busy_timeout: float = BUSY_TIMEOUT_S) -> "TaskDB":
        """Open (creating or migrating) the task database `target`: a file (":memory:" works) or a
        `postgresql://user@host:port/dbname` URL.

        Refuses, changing nothing, a database that is not fbcli's or is newer, and a missing or
        read-only place; each with a TaskDBError saying so. `readonly` opens an existing, current
        database for reading only (export from read-only media or with a read-only role).
        """
        library = library or load_library()
        conn = backends.connect(os.fspath(target), readonly=readonly, busy_timeout=busy_timeout)
        db = cls(conn, library)
        if not readonly:
            try:
                db._sync_library()
                if 0 < conn.opened_version < ACCENT_FREE_KEYS:
                    db.kept_apart_by_migration = db.kept_apart()
            except BaseException:
                conn.close()
                raise
        return db

    def _sync_library(self) -> None:
        """Store the library's task definitions (one row per task and library version) if new."""
        lib = self.library
        with self._guard():
            have = self._conn.execute("SELECT count(*) FROM tasks WHERE version = ?", (lib.version,)).fetchone()[0]
        if have >= len(lib.tasks):
            return
        with self.transaction():
            now = time.time()
            self._conn.executemany(
                "INSERT INTO tasks (id, version, definition, loaded) VALUES (?, ?, ?, ?) ON CONFLICT DO NOTHING",
                [(t.id, lib.version, json.dumps(t.to_dict(), sort_keys=True), now) for t in lib.tasks.values()])

    def close(self) -> None:
        self._conn.close()

    def __enter__(self) -> "TaskDB":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def dialect(self) -> str:
        """"sqlite" or "postgres"."""
        return self._conn.dialect

    @property
    def schema_version(self) -> int:
        with self._guard():
            return self._conn.schema_version()

    # ---------------------------------------------------------------- transactions
    @contextmanager
    def _guard(self) -> Iterator[None]:
        """Driver errors become TaskDBError; outside a transaction, first check the database is still there."""
        try:
            if not self._depth:
                self._conn.ensure()
            yield
        except TaskDBError:
            self._users.clear()      # the database may be another one now (replaced, reconnected)
            raise
        except Exception as exc:
            err = self._conn.translate(exc)
            if err is None:
                raise
            self._users.clear()
            raise err from None

    @contextmanager
    def transaction(self) -> Iterator["TaskDB"]:
        """BEGIN (SQLite: IMMEDIATE) ... COMMIT, ROLLBACK on any exception; nested use is a savepoint.

        Read `learned()`, compute and `record()` inside one so no other process writes in between
        (PostgreSQL: the user's row is locked on first use); every event written inside one
        outermost transaction is one feedback (undone together).
        """
        if self._depth:
            yield from self._savepoint()
            return
        with self._guard():
            self._conn.begin()
        self._depth, self._batch = 1, secrets.token_hex(8)
        try:
            yield self
            with self._guard():
                self._conn.commit()
        except BaseException as exc:
            self._users.clear()      # ids of users created in the rolled-back transaction are gone
            try:
                self._conn.rollback()
            except Exception:        # the connection is gone: the server rolled it back
                pass
            err = None if isinstance(exc, TaskDBError) else self._conn.translate(exc)
            if err is not None:
                raise err from None
            raise
        finally:
            self._depth = 0
            self._locked.clear()

    @contextmanager
    def _step(self) -> Iterator["TaskDB"]:
        """One write that must be all or nothing: its own transaction, or a savepoint inside the
        caller's -- except where any failed statement aborts the whole transaction anyway
        (PostgreSQL): there the savepoint's two round trips buy nothing."""
        if self._depth and self._conn.aborts_on_error:
            yield self
        else:
            with self.transaction():
                yield self

    def _savepoint(self) -> Iterator["TaskDB"]:
        conn, name = self._conn, f"taskdb_sp{self._depth}"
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
                    new = compatible_folded(name)     # "ｔｅａｃｈ" is created as "teach"
                    self._conn.execute("INSERT INTO users (name, created, key) VALUES (?, ?, ?)"
                                       " ON CONFLICT DO NOTHING", (new, time.time(), user_key(new)))
                    row = self._find_user(name)
        self._users[name] = row[0]
        return row[0]

    def _refuse_new_name(self, name: str) -> None:
        """new_name_refused(name) raised when no user has `name` yet: an import does not create such a
        user (one an older fbcli let in keeps it)."""
        refused = new_name_refused(name)
        if refused is not None and self._find_user(name) is None:
            raise refused

    def _find_user(self, name: str) -> tuple[int, str] | None:
        return find_user(self._conn, name)

    def _uid(self, user: User, create: bool) -> int | None:
        """The id of `user` (None if unknown and not `create`). Inside a transaction the user is
        locked (PostgreSQL), so what is read next is what the transaction writes on top of."""
        if isinstance(user, int) and not isinstance(user, bool):
            uid = user
        elif create:
            uid = self.user(user)
        else:
            _text("A user name", user)
            if user in self._users:
                uid = self._users[user]
            else:
                row = self._find_user(user)
                if row is None:
                    return None
                uid = self._users[user] = row[0]
        if self._depth and uid not in self._locked:
            self._conn.lock_user(uid)
            self._locked.add(uid)
        return uid

    def user_name(self, name: str) -> str | None:
        """The user `name` as first typed ("Ana" for "ana"), or None if there is none."""
        _text("A user name", name)
        with self._guard():
            row = self._find_user(name)
        return None if row is None else row[1]

    def users(self) -> list[str]:
        with self._guard():
            return sorted(r[0] for r in self._conn.execute("SELECT name FROM users"))

    def kept_apart(self) -> list[list[str]]:
        """Users whose names share a key (case and accents aside) but were not merged, because each
        taught something (migration 005; or an older database's): their names, each group oldest first."""
        with self._guard():
            return kept_apart(self._conn)

    def rename_user(self, name: str, new_name: str) -> str:
        """Give user `name` the name `new_name` (what it taught stays its own); the name it had.

        Refuses, changing nothing, an unknown user and a new name that is another user's (case and
        accents aside). A key the rename frees goes to the oldest namesake that was kept apart."""
        _text("A user name", name)
        _text("A user name", new_name)
        with self.transaction():
            row = self._find_user(name)
            if row is None:
                raise TaskDBError(f"There is no user '{visible(name)}' in this task database; nothing was changed.",
                                  f"No hay ningún usuario «{visible(name)}» en esta base de datos de tareas; no se "
                                  "ha cambiado nada.")
            uid, old = row
            self._uid(uid, create=False)                  # locked: no station teaches it meanwhile
            other = self._conn.execute("SELECT id, name FROM users WHERE (name = ? OR key = ?) AND id != ?",
                                       (new_name, user_key(new_name), uid)).fetchone()
            if other is not None:
                raise TaskDBError(f"There is already a user '{visible(other[1])}' (the same name, case and accents "
                                  "aside); nothing was changed. Choose another name.",
                                  f"Ya hay un usuario «{visible(other[1])}» (el mismo nombre, sin contar mayúsculas ni "
                                  "acentos); no se ha cambiado nada. Elige otro nombre.")
            self._conn.execute("UPDATE users SET name = ?, key = ? WHERE id = ?", (new_name, user_key(new_name), uid))
            for other_id, other_name in self._conn.execute(
                    "SELECT id, name FROM users WHERE key IS NULL ORDER BY id").fetchall():
                self._conn.execute("UPDATE users SET key = ? WHERE id = ? AND NOT EXISTS"
                                   " (SELECT 1 FROM users WHERE key = ?)",
                                   (user_key(other_name), other_id, user_key(other_name)))
        self._users.clear()
        return old

    # ---------------------------------------------------------------- sessions
    def start_session(self, user: User, info: dict[str, Any] | None = None) -> int:
        """A new session of `user` (info: model family, rules, seed, front end); its id for record()."""
        info_json = _check(v.intent, "The session info", info)
        with self.transaction():
            uid = self._uid(user, create=True)
            return int(self._conn.execute("INSERT INTO sessions (user_id, started, info) VALUES (?, ?, ?)"
                                          " RETURNING id", (uid, time.time(), info_json)).fetchone()[0])

    def end_session(self, session: int) -> None:
        with self.transaction():
            self._conn.execute("UPDATE sessions SET ended = ? WHERE id = ?", (time.time(), session))

    # ---------------------------------------------------------------- learned parameters
    def learned(self, user: User, task: str, args_key: str, param: str) -> dict[str, Any] | None:
        """The user's learned model of `param` for (task, args_key), or None: use the defaults/prior.

        Inside a transaction a new user is created there and then, so that two stations teaching
        one new user at once serialise on that user (PostgreSQL) rather than both start from None.
        """
        with self._guard():
            uid = self._uid(user, create=self._depth > 0)
            if uid is None:
                return None
            row = self._current(uid, (task, args_key, param))
        return None if row is None else json.loads(row[0])

    def others_learned(self, user: User, task: str, args_key: str, param: str) -> list[dict[str, Any]]:
        """What every other user of this database taught for `param` of (task, args_key): their current
        model dicts, oldest user first (for the learning issue's pooled prior). Unreadable rows are left
        out (a damaged row of someone else must not stop this user)."""
        return self._others(user, task, args_key, param).get(param, [])

    def others_learned_all(self, user: User, task: str, args_key: str) -> dict[str, list[dict[str, Any]]]:
        """others_learned() of every parameter of (task, args_key) in one read: {param: models}, each
        list as others_learned(user, task, args_key, param) returns it; parameters nobody taught are absent."""
        return self._others(user, task, args_key, None)

    def _others(self, user: User, task: str, args_key: str, param: str | None) -> dict[str, list[dict[str, Any]]]:
        with self._guard():
            uid = self._uid(user, create=False)
            sql = "SELECT param, model FROM learned WHERE task = ? AND args_key = ? AND user_id != ?"
            args: tuple = (task, args_key, -1 if uid is None else uid)
            if param is not None:
                sql, args = sql + " AND param = ?", (*args, param)
            rows = self._conn.execute(sql + " ORDER BY user_id", args).fetchall()
        out: dict[str, list[dict[str, Any]]] = {}
        for name, text in rows:
            try:
                d = json.loads(text)
            except (TypeError, ValueError):
                continue
            if isinstance(d, dict):
                out.setdefault(name, []).append(d)
        return out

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
        return int(self._conn.execute(_INSERT_EVENT.format(model_before="?", had_before="?"), (
            time.time() if when is None else when, uid, task, akey, param, kind, utterance, intent, vb, va,
            mb, ma, undoes, session, uid_text or secrets.token_hex(16), batch or self._batch,
            int(had_before))).fetchone()[0])

    def _set_learned(self, uid: int, key: Key, model: str | None, value: float | None, event_id: int) -> None:
        if model is None:
            self._conn.execute(f"DELETE {_STORED}", (uid, *key))
        else:
            self._conn.execute(_UPSERT_LEARNED.format(source="VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
                               (uid, *key, model, value, time.time(), event_id))

    def _current(self, uid: int, key: Key) -> tuple[str, float | None] | None:
        return self._conn.execute(f"SELECT model, value {_STORED}", (uid, *key)).fetchone()

    def record(self, user: User, task: str, args_key: str, param: str, event_kind: str, utterance: str | None,
               intent_json: Any, value_before: float | None, value_after: float | None,
               model_before: dict[str, Any] | None, model_after: dict[str, Any], *,
               session: int | None = None) -> int:
        """Set the user's model of `param` to `model_after` and log the event, in one transaction.

        Inside `transaction()` it joins it; otherwise it opens its own. Returns the event id.
        """
        _text("The task", task, 200)
        akey = _check(v.args_key, "The task arguments", args_key, where_es=_LABELS_ES["The task arguments"])
        _text("The parameter name", param, 200)
        _text("The event kind", event_kind, 40)
        if event_kind in RESERVED_KINDS:
            raise TaskDBError(f"The event kind {event_kind!r} is reserved (use undo() or reset()).",
                              f"El tipo de evento {event_kind!r} está reservado (usa undo() o reset()).")
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        intent = _check(v.intent, "The intent", intent_json, where_es="La intención")
        vb, va = _check(v.number, "value_before", value_before), _check(v.number, "value_after", value_after)
        mb, ma = dump_model(model_before, "model_before"), dump_model(model_after, "model_after")
        if ma is None:
            raise TaskDBError("record() needs the model after the feedback (use reset() to go back to defaults).",
                              "record() necesita el modelo tras la corrección (usa reset() para volver a los valores "
                              "por defecto).")
        key, event_uid, now = (task, akey, param), secrets.token_hex(16), time.time()
        with self._step():
            uid = self._uid(user, create=True)
            # one round trip (PostgreSQL): the event, whose INSERT reads the stored model for
            # model_before (if not given) and had_before, and the learned row, which finds the event by uid
            event, _ = self._conn.execute_together([
                (_INSERT_EVENT.format(model_before=f"coalesce(?, (SELECT model {_STORED}))",
                                      had_before=f"CASE WHEN EXISTS (SELECT 1 {_STORED}) THEN 1 ELSE 0 END"),
                 (now, uid, *key, event_kind, utterance, intent, vb, va, mb, uid, *key, ma, None, session,
                  event_uid, self._batch, uid, *key)),
                (_UPSERT_LEARNED.format(source="SELECT ?, ?, ?, ?, ?, ?, ?, id FROM events WHERE uid = ?"),
                 (uid, *key, ma, va, now, event_uid))])
            eid = int(event.fetchone()[0])
        return eid

    # ---------------------------------------------------------------- undo, reset
    def undo(self, user: User, task: str | None, *, utterance: str | None = None,
             session: int | None = None) -> Event | None:
        """Revert the user's last not-yet-undone feedback or reset on `task` (on any task if None):
        all events of its transaction, in one transaction.

        Each reverted event gets an "undo" event (model_before = the model undone, model_after =
        the one restored, or None = back to defaults); repeated undo walks further back, through
        resets (a reset undone restores what it forgot), never past an import. A `reset(user, None)`
        is one feedback over every task: undone from any task it touched (or with task None), it
        restores them all, except a key of another task taught again since (the newer teaching is
        kept). Returns the event reverted (the latest of its batch: its kind, param, utterance, and
        value_before = the value to go back to), or None when nothing is left.
        """
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        with self.transaction():
            uid = self._uid(user, create=False)
            found = None if uid is None else self._last_batch(uid, task)
            if found is None:
                return None
            rows = self._conn.execute(
                f"SELECT e.id, e.task, e.args_key, e.param, e.value_before, e.value_after, e.model_before,"
                f" e.model_after, e.had_before, e.kind {_UNDOABLE} AND e.batch = ? ORDER BY e.id DESC",
                (uid, found[1], *NOT_UNDOABLE, found[0])).fetchall()
            first = None
            for eid, etask, akey, param, vb, va, mb, ma, had, kind in rows:
                key = (etask, akey, param)
                cur = self._current(uid, key)
                if task is not None and etask != task and (cur[0] if cur is not None else None) != \
                        (None if kind == "reset" else ma):
                    continue                      # another task's key taught again since: kept
                restored = mb if had else None
                new = self._insert_event(uid, *key, "undo", utterance, None, va, vb if had else None,
                                         None if cur is None else cur[0], restored, undoes=eid, session=session,
                                         had_before=cur is not None)
                self._set_learned(uid, key, restored, vb, new)
                first = eid if first is None else first
            return self._event(first)

    def undoable(self, user: User, task: str | None = None) -> Event | None:
        """The event `undo(user, task)` would revert now (the latest of its batch), or None; changes nothing."""
        with self._guard():
            uid = self._uid(user, create=False)
            found = None if uid is None else self._last_batch(uid, task)
        return None if found is None else self._event(found[2])

    def _last_batch(self, uid: int, task: str | None) -> tuple[str, int, int] | None:
        """(batch, boundary, latest event id) of the user's last not-yet-undone feedback or reset on
        `task` (any task if None) after the last import of it, or None."""
        c = self._conn
        of_task, targs = ("e.task = ?", (task,)) if task is not None else ("1 = 1", ())
        boundary = c.execute(
            f"SELECT coalesce(max(id), 0) FROM events e WHERE e.user_id = ? AND {of_task} AND e.kind = ?",
            (uid, *targs, BOUNDARY_KIND)).fetchone()[0]
        last = c.execute(f"SELECT e.batch, e.id {_UNDOABLE} AND {of_task} ORDER BY e.id DESC LIMIT 1",
                         (uid, boundary, *NOT_UNDOABLE, *targs)).fetchone()
        return None if last is None else (last[0], boundary, last[1])

    def reset(self, user: User, task: str | None, *, args_key: str | None = None, utterance: str | None = None,
              session: int | None = None, intent_json: Any = None) -> int:
        """Delete the user's learned parameters of `task` (of one task key if `args_key` is given:
        object, place, region; of every task if `task` is None), back to defaults, one "reset"
        event each, all in one transaction (one undo takes it back).

        Returns how many were deleted; other users (and tasks, keys) are untouched.
        """
        _text("The utterance", utterance, MAX_TEXT, optional=True)
        intent = _check(v.intent, "The intent", intent_json, where_es="La intención")
        with self.transaction():
            uid = self._uid(user, create=False)
            if uid is None:
                return 0
            sql, args = "SELECT task, args_key, param, model, value FROM learned WHERE user_id = ?", (uid,)
            if task is not None:
                sql, args = sql + " AND task = ?", (uid, task)
            if args_key is not None:
                akey = _check(v.args_key, "The task arguments", args_key, where_es=_LABELS_ES["The task arguments"])
                sql, args = sql + " AND args_key = ?", (*args, akey)
            rows = sorted(self._conn.execute(sql, args).fetchall())
            for etask, akey, param, model, value in rows:
                eid = self._insert_event(uid, etask, akey, param, "reset", utterance, intent, value, None, model,
                                         None, session=session, had_before=True)
                self._set_learned(uid, (etask, akey, param), None, None, eid)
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
        return {k: json.loads(m) for k, m in last.items() if m is not None}

    def check(self) -> "CheckReport":
        """`fbcli db check`: the engine's check, version, counts, learned == replay, references."""
        with self._guard():
            return check_database(self._conn)

    @property
    def opened_version(self) -> int:
        """The schema version the database had when opened (before a migration)."""
        return self._conn.opened_version

    def integrity_check(self) -> str:
        """"ok", or the problems the engine finds (SQLite: integrity and foreign-key checks), one a line."""
        with self._guard():
            return "\n".join(self._conn.integrity()) or "ok"

    # ---------------------------------------------------------------- export / import
    def export_user(self, user: str) -> dict[str, Any]:
        """JSON-able {"user", "parameters", "events", ...} of everything `user` taught (see docs/taskdb.md)."""
        _text("A user name", user)
        with self._guard():
            row = self._find_user(user)
            if row is None:
                raise TaskDBError(f"There is no user '{visible(user)}' in this task database.",
                                  f"No hay ningún usuario «{visible(user)}» en esta base de datos de tareas.")
            uid, name = row
            params = self._conn.execute("SELECT task, args_key, param, model, value, updated FROM learned"
                                        " WHERE user_id = ?", (uid,)).fetchall()
            events = self._conn.execute(
                "SELECT e.uid, e.time, e.task, e.args_key, e.param, e.kind, e.utterance, e.intent, e.value_before,"
                " e.value_after, e.model_before, e.model_after, t.uid, e.batch, e.had_before"
                " FROM events e LEFT JOIN events t ON t.id = e.undoes WHERE e.user_id = ? ORDER BY e.id",
                (uid,)).fetchall()
        return export_document(name, params, events)

    def import_data(self, d: Any) -> ImportResult:
        """Import a document written by export_user (or a validated ExportDoc): a bad one changes nothing.

        Events already present (same uid) are skipped; the file's parameters win for the keys it
        names, each change logged as an "import" event. Returns an ImportResult.
        """
        doc = d if isinstance(d, ExportDoc) else validate_export(d)
        with self.transaction():
            self._refuse_new_name(doc.user)
            uid = self._uid(doc.user, create=True)
            before = self._learned_models(uid)
            added, skipped, touched = self._import_events(uid, doc)
            for key in sorted(touched):        # learned = the replay of the log for every key the file touched
                last = self._conn.execute(
                    "SELECT id, model_after, value_after FROM events WHERE user_id = ? AND task = ?"
                    " AND args_key = ? AND param = ? ORDER BY id DESC LIMIT 1", (uid, *key)).fetchone()
                self._set_learned(uid, key, last[1], last[2], last[0])
            self._import_parameters(uid, doc)
            after = self._learned_models(uid)
        # what the import changed, by either road (the file's events replayed, or its parameters)
        changed = sum(before.get(k) != after.get(k) for k in before.keys() | after.keys())
        return ImportResult(doc.user, added, skipped, changed)

    def _learned_models(self, uid: int) -> dict[Key, Any]:
        """Every learned model of user `uid`, parsed (so equal models compare equal whatever their text)."""
        return {(t, a, p): json.loads(m) for t, a, p, m in self._conn.execute(
            "SELECT task, args_key, param, model FROM learned WHERE user_id = ?", (uid,)).fetchall()}

    def _import_events(self, uid: int, doc: ExportDoc) -> tuple[int, int, set[Key]]:
        """Append the file's events this database lacks (by uid); (added, skipped, keys touched)."""
        ids: dict[str, int] = {}
        added = skipped = 0
        touched: set[Key] = set()
        for ev in doc.events:
            row = self._conn.execute("SELECT id, user_id FROM events WHERE uid = ?", (ev.uid,)).fetchone()
            if row is not None:
                if row[1] != uid:
                    raise TaskDBError(f"Event {ev.uid} of the file already belongs to another user in this "
                                      "database; nothing was changed.",
                                      f"El evento {ev.uid} del archivo ya pertenece a otro usuario en esta base de "
                                      "datos; no se ha cambiado nada.")
                ids[ev.uid] = row[0]
                skipped += 1
                continue
            key = (ev.task, ev.args_key, ev.param)
            ids[ev.uid] = self._insert_event(uid, *key, ev.kind, ev.utterance, ev.intent, ev.value_before,
                                             ev.value_after, ev.model_before, ev.model_after,
                                             undoes=None if ev.undoes is None else ids[ev.undoes],
                                             had_before=ev.had_before, when=ev.time, uid_text=ev.uid,
                                             batch=ev.batch or "import-" + ev.uid)
            touched.add(key)
            added += 1
        return added, skipped, touched

    def _import_parameters(self, uid: int, doc: ExportDoc) -> None:
        """The file's parameters win; each change is an "import" event."""
        for p in doc.parameters:
            key = (p.task, p.args_key, p.param)
            cur = self._current(uid, key)
            if cur is not None and json.loads(cur[0]) == json.loads(p.model):
                continue
            eid = self._insert_event(uid, *key, "import", None, None, None if cur is None else cur[1], p.value,
                                     None if cur is None else cur[0], p.model, had_before=cur is not None)
            self._set_learned(uid, key, p.model, p.value, eid)
