"""Export a user's learned parameters and events as JSON; validate and import such a document."""
from __future__ import annotations

import datetime as _dt
import json
import sqlite3
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from fbcli.errors import TaskDBError

from taskdb.names import find_user
from taskdb.schema import SCHEMA_VERSION
# The document's validation (structure, names, events, numbers, sizes, every model built by
# fbcli.params) is taskdb/validate.py; import_data below writes only what it passed.
from taskdb.validate import (FORMAT, FORMAT_VERSION, MAX_NAME, MAX_TEXT, EventRow, ExportDoc,  # noqa: F401
                             ParamRow, load_export, validate_export)

if TYPE_CHECKING:
    from taskdb.db import TaskDB


@dataclass(frozen=True)
class ImportResult:
    user: str
    events_added: int
    events_skipped: int              # already in the database (same uid)
    parameters_set: int              # parameters the file changed (each an "import" event)


def export_user(conn: sqlite3.Connection, user: str) -> dict[str, Any]:
    """{"format", "version", "schema", "exported", "user", "parameters": [...], "events": [...]}."""
    row = find_user(conn, user)
    if row is None:
        raise TaskDBError(f"There is no user {user!r} in this task database.",
                          f"No hay ningún usuario {user!r} en esta base de datos de tareas.")
    uid, user = row
    params = [{"task": t, "args_key": k, "args": json.loads(k), "param": p, "model": json.loads(m),
               "value": v, "updated": u}
              for t, k, p, m, v, u in conn.execute(
                  "SELECT task, args_key, param, model, value, updated FROM learned WHERE user_id = ?"
                  " ORDER BY task, args_key, param", (uid,))]
    events = []
    for r in conn.execute(
            "SELECT e.uid, e.time, e.task, e.args_key, e.param, e.kind, e.utterance, e.intent, e.value_before,"
            " e.value_after, e.model_before, e.model_after, t.uid, e.batch, e.had_before"
            " FROM events e LEFT JOIN events t ON t.id = e.undoes WHERE e.user_id = ? ORDER BY e.id", (uid,)):
        events.append({"uid": r[0], "time": r[1], "task": r[2], "args_key": r[3], "param": r[4], "kind": r[5],
                       "utterance": r[6], "intent": None if r[7] is None else json.loads(r[7]),
                       "value_before": r[8], "value_after": r[9],
                       "model_before": None if r[10] is None else json.loads(r[10]),
                       "model_after": None if r[11] is None else json.loads(r[11]),
                       "undoes": r[12], "batch": r[13], "had_before": bool(r[14])})
    return {"format": FORMAT, "version": FORMAT_VERSION, "schema": SCHEMA_VERSION,
            "exported": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
            "user": user, "parameters": params, "events": events}


# ------------------------------------------------------------------------- import
def import_data(db: "TaskDB", uid: int, doc: ExportDoc) -> ImportResult:
    """Write a validated document for user id `uid`; the caller holds the transaction."""
    conn = db._conn
    ids: dict[str, int] = {}
    added = skipped = 0
    touched: set[tuple[str, str, str]] = set()
    for ev in doc.events:
        row = conn.execute("SELECT id, user_id FROM events WHERE uid = ?", (ev.uid,)).fetchone()
        if row is not None:
            if row[1] != uid:
                raise TaskDBError(f"Event {ev.uid} of the file already belongs to another user in this database; "
                                  "nothing was changed.",
                                  f"El evento {ev.uid} del archivo ya pertenece a otro usuario en esta base de datos; "
                                  "no se ha cambiado nada.")
            ids[ev.uid] = row[0]
            skipped += 1
            continue
        key = (ev.task, ev.args_key, ev.param)
        ids[ev.uid] = db._insert_event(uid, *key, ev.kind, ev.utterance, ev.intent, ev.value_before,
                                       ev.value_after, ev.model_before, ev.model_after,
                                       undoes=None if ev.undoes is None else ids[ev.undoes],
                                       had_before=ev.had_before, when=ev.time, uid_text=ev.uid,
                                       batch=ev.batch or "import-" + ev.uid)
        touched.add(key)
        added += 1
    for key in sorted(touched):        # learned = the replay of the log for every key the file touched
        last = conn.execute("SELECT id, model_after, value_after FROM events WHERE user_id = ? AND task = ?"
                            " AND args_key = ? AND param = ? ORDER BY id DESC LIMIT 1", (uid, *key)).fetchone()
        db._set_learned(uid, key, last[1], last[2], last[0])
    changed = 0
    for p in doc.parameters:           # the file's parameters win; each change is logged
        key = (p.task, p.args_key, p.param)
        cur = db._current(uid, key)
        if cur is not None and json.loads(cur[0]) == json.loads(p.model):
            continue
        eid = db._insert_event(uid, *key, "import", None, None, None if cur is None else cur[1], p.value,
                               None if cur is None else cur[0], p.model, had_before=cur is not None)
        db._set_learned(uid, key, p.model, p.value, eid)
        changed += 1
    return ImportResult(doc.user, added, skipped, changed)
