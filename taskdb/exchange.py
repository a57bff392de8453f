"""Export a user's learned parameters and events as JSON; validate and import such a document."""
from __future__ import annotations

import datetime as _dt
import json
import math
import sqlite3
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from fbcli.errors import TaskDBError

from taskdb.models import dump_model
from taskdb.names import find_user
from taskdb.schema import SCHEMA_VERSION

if TYPE_CHECKING:
    from taskdb.db import TaskDB

FORMAT = "fbcli-export"
FORMAT_VERSION = 1
MAX_NAME = 1000
MAX_TEXT = 10000


@dataclass(frozen=True)
class ParamRow:
    task: str
    args_key: str
    param: str
    model: str                       # validated compact JSON
    value: float | None


@dataclass(frozen=True)
class EventRow:
    uid: str
    time: float
    task: str
    args_key: str
    param: str
    kind: str
    utterance: str | None
    intent: str | None
    value_before: float | None
    value_after: float | None
    model_before: str | None
    model_after: str | None
    undoes: str | None               # uid of the event it undoes
    batch: str | None
    had_before: bool


@dataclass(frozen=True)
class ExportDoc:
    user: str
    parameters: tuple[ParamRow, ...]
    events: tuple[EventRow, ...]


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


# ------------------------------------------------------------------------- validation
class _Bad(Exception):
    def __init__(self, where: str, en: str, es: str):
        super().__init__(en)
        self.where, self.en, self.es = where, en, es


def _str(where: str, v: Any, limit: int = MAX_NAME, optional: bool = False) -> str | None:
    if v is None and optional:
        return None
    if not isinstance(v, str) or (not optional and not v.strip()) or len(v) > limit or "\x00" in v:
        raise _Bad(where, f"must be a non-empty text of at most {limit} characters",
                   f"debe ser un texto no vacío de como mucho {limit} caracteres")
    return v


def _num(where: str, v: Any, optional: bool = True) -> float | None:
    if v is None and optional:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise _Bad(where, "must be a finite number" + (" or null" if optional else ""),
                   "debe ser un número finito" + (" o null" if optional else ""))
    return float(v)


def _akey(where: str, d: dict[str, Any]) -> str:
    if "args_key" in d:
        k = _str(f"{where}.args_key", d["args_key"], MAX_TEXT)
        try:
            ok = isinstance(json.loads(k), dict)
        except ValueError:
            ok = False
        if not ok:
            raise _Bad(f"{where}.args_key", "must be a JSON object", "debe ser un objeto JSON")
        return k
    if isinstance(d.get("args"), dict):
        return json.dumps(d["args"], sort_keys=True)
    raise _Bad(where, "needs args_key", "necesita args_key")


def _model(where: str, v: Any, optional: bool) -> str | None:
    if v is None:
        if optional:
            return None
        raise _Bad(where, "a model is required here", "aquí hace falta un modelo")
    try:
        return dump_model(v, where)
    except TaskDBError as exc:
        raise _Bad("", exc.message_en, exc.message_es) from None


def _intent(where: str, v: Any) -> str | None:
    if v is None:
        return None
    try:
        return json.dumps(v, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError):
        raise _Bad(where, "must be JSON", "debe ser JSON") from None


def _validate(d: Any) -> ExportDoc:
    if not isinstance(d, dict):
        raise _Bad("the file", "must hold a JSON object", "debe contener un objeto JSON")
    if "format" in d and d["format"] != FORMAT:
        raise _Bad("format", f"must be {FORMAT!r}", f"debe ser {FORMAT!r}")
    ver = d.get("version", FORMAT_VERSION)
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 1:
        raise _Bad("version", "must be a positive integer", "debe ser un entero positivo")
    if ver > FORMAT_VERSION:
        raise _Bad("version", f"{ver} is newer than this fbcli reads ({FORMAT_VERSION}); upgrade fbcli",
                   f"{ver} es más nueva de lo que lee este fbcli ({FORMAT_VERSION}); actualice fbcli")
    for k in ("user", "parameters", "events"):
        if k not in d:
            raise _Bad(k, "is missing", "falta")
    user = _str("user", d["user"])
    if not isinstance(d["parameters"], list):
        raise _Bad("parameters", "must be a list", "debe ser una lista")
    if not isinstance(d["events"], list):
        raise _Bad("events", "must be a list", "debe ser una lista")
    params, seen = [], set()
    for i, p in enumerate(d["parameters"]):
        w = f"parameters[{i}]"
        if not isinstance(p, dict):
            raise _Bad(w, "must be an object", "debe ser un objeto")
        row = ParamRow(_str(f"{w}.task", p.get("task"), 200), _akey(w, p), _str(f"{w}.param", p.get("param"), 200),
                       _model(f"{w}.model", p.get("model"), optional=False), _num(f"{w}.value", p.get("value")))
        key = (row.task, row.args_key, row.param)
        if key in seen:
            raise _Bad(w, "repeats a parameter given before", "repite un parámetro ya dado")
        seen.add(key)
        params.append(row)
    events, uids = [], set()
    for i, e in enumerate(d["events"]):
        w = f"events[{i}]"
        if not isinstance(e, dict):
            raise _Bad(w, "must be an object", "debe ser un objeto")
        uid = _str(f"{w}.uid", e.get("uid"), 64)
        if uid in uids:
            raise _Bad(f"{w}.uid", "repeats an earlier event's uid", "repite el uid de un evento anterior")
        kind = _str(f"{w}.kind", e.get("kind"), 40)
        undoes = _str(f"{w}.undoes", e.get("undoes"), 64, optional=True)
        if undoes is not None and undoes not in uids:
            raise _Bad(f"{w}.undoes", "must name an earlier event of the file", "debe nombrar un evento anterior del archivo")
        if (kind == "undo") != (undoes is not None):
            raise _Bad(w, "an undo event (and only one) names the event it undoes",
                       "un evento undo (y solo él) nombra el evento que deshace")
        had = e.get("had_before", False)
        if not isinstance(had, (bool, int)):
            raise _Bad(f"{w}.had_before", "must be true or false", "debe ser true o false")
        t = _num(f"{w}.time", e.get("time"), optional=False)
        ev = EventRow(uid, t, _str(f"{w}.task", e.get("task"), 200), _akey(w, e),
                      _str(f"{w}.param", e.get("param"), 200), kind,
                      _str(f"{w}.utterance", e.get("utterance"), MAX_TEXT, optional=True),
                      _intent(f"{w}.intent", e.get("intent")),
                      _num(f"{w}.value_before", e.get("value_before")), _num(f"{w}.value_after", e.get("value_after")),
                      _model(f"{w}.model_before", e.get("model_before"), optional=True),
                      _model(f"{w}.model_after", e.get("model_after"), optional=kind in ("undo", "reset")),
                      undoes, _str(f"{w}.batch", e.get("batch"), 64, optional=True), bool(had))
        if kind == "reset" and ev.model_after is not None:
            raise _Bad(f"{w}.model_after", "a reset event goes back to defaults (null)",
                       "un evento reset vuelve a los valores por defecto (null)")
        uids.add(uid)
        events.append(ev)
    return ExportDoc(user, tuple(params), tuple(events))


def validate_export(d: Any) -> ExportDoc:
    """The checked contents of an export document; TaskDBError saying where and why otherwise."""
    try:
        return _validate(d)
    except _Bad as bad:
        en, es = (f"{bad.where}: {bad.en}", f"{bad.where}: {bad.es}") if bad.where else (bad.en, bad.es)
        raise TaskDBError(f"Not a valid fbcli export, nothing was changed: {en}.",
                          f"No es una exportación válida de fbcli, no se ha cambiado nada: {es}.") from None


def load_export(text: str, source: str = "the file") -> ExportDoc:
    """Parse and validate the JSON text of an export."""
    try:
        d = json.loads(text)
    except ValueError as exc:
        raise TaskDBError(f"{source} is not JSON ({exc}); nothing was changed.",
                          f"{source} no es JSON ({exc}); no se ha cambiado nada.") from None
    return validate_export(d)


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
