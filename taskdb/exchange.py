"""The export document (pure): its format, building it from stored rows, validating one read back.

`TaskDB.export_user` reads the rows and calls `export_document`; `TaskDB.import_data` writes
what `validate_export` returns. Nothing here touches a database.
"""
from __future__ import annotations

import datetime as _dt
import json
from dataclasses import dataclass
from typing import Any, Iterable

from fbcli.errors import TaskDBError

from taskdb import validate as v
from taskdb.known import unknown
from taskdb.library import load_library
from taskdb.schema import SCHEMA_VERSION

FORMAT = "fbcli-export"
FORMAT_VERSION = 1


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
    parameters_set: int              # learned parameters the import set or changed: by the file's events
                                     # (replayed) or by its parameters (each an "import" event)


def _json(text: str | None) -> Any:
    return None if text is None else json.loads(text)


def export_document(user: str, parameters: Iterable[tuple], events: Iterable[tuple]) -> dict[str, Any]:
    """{"format", "version", "schema", "exported", "user", "parameters": [...], "events": [...]}.

    `parameters`: (task, args_key, param, model JSON, value, updated) rows; `events`: (uid, time,
    task, args_key, param, kind, utterance, intent JSON, value_before, value_after, model_before
    JSON, model_after JSON, uid undone, batch, had_before) rows, oldest first.
    """
    params = [{"task": t, "args_key": k, "args": json.loads(k), "param": p, "model": json.loads(m),
               "value": val, "updated": u} for t, k, p, m, val, u in sorted(parameters, key=lambda r: r[:3])]
    evs = [{"uid": r[0], "time": r[1], "task": r[2], "args_key": r[3], "param": r[4], "kind": r[5],
            "utterance": r[6], "intent": _json(r[7]), "value_before": r[8], "value_after": r[9],
            "model_before": _json(r[10]), "model_after": _json(r[11]), "undoes": r[12], "batch": r[13],
            "had_before": bool(r[14])} for r in events]
    return {"format": FORMAT, "version": FORMAT_VERSION, "schema": SCHEMA_VERSION,
            "exported": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
            "user": user, "parameters": params, "events": evs}


# ------------------------------------------------------------------------- validation
def _texts(args: Any) -> bool:
    return isinstance(args, dict) and all(isinstance(x, str) and len(x) <= 200 or x is None for x in args.values())


def _akey(where: str, d: dict[str, Any]) -> str:
    if "args_key" in d:
        k = v.args_key(f"{where}.args_key", d["args_key"])
        if not _texts(json.loads(k)):
            raise v.Invalid(f"{where}.args_key", "must be a JSON object of texts", "debe ser un objeto JSON de textos")
        return k
    if _texts(d.get("args")):
        return json.dumps(d["args"], sort_keys=True)
    raise v.Invalid(where, "needs args_key (or args, an object of texts)",
                    "necesita args_key (o args, un objeto de textos)")


def _header(d: Any) -> None:
    if not isinstance(d, dict):
        raise v.Invalid("the file", "must hold a JSON object", "debe contener un objeto JSON", "el archivo")
    if "format" in d and d["format"] != FORMAT:
        raise v.Invalid("format", f"must be {FORMAT!r}", f"debe ser {FORMAT!r}")
    ver = d.get("version", FORMAT_VERSION)
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 1:
        raise v.Invalid("version", "must be a positive integer", "debe ser un entero positivo")
    if ver > FORMAT_VERSION:
        raise v.Invalid("version", f"{ver} is newer than this fbcli reads ({FORMAT_VERSION}); upgrade fbcli",
                        f"{ver} es más nueva de lo que lee este fbcli ({FORMAT_VERSION}); actualiza fbcli")
    missing = [k for k in ("user", "parameters", "events") if k not in d]
    if missing and "format" not in d:              # some other JSON: say what it is not
        raise v.Invalid("", f'it has no "format": "{FORMAT}" (fbcli export writes one)',
                        f'no tiene "format": "{FORMAT}" (fbcli export escribe una)')
    if missing:
        raise v.Invalid("", f"the key {missing[0]!r} is missing", f"falta la clave «{missing[0]}»")
    for k in ("parameters", "events"):
        v.items(k, d[k])


def _parameters(raw: list) -> tuple[ParamRow, ...]:
    params, seen = [], set()
    for i, p in enumerate(raw):
        w = f"parameters[{i}]"
        if not isinstance(p, dict):
            raise v.Invalid(w, "must be an object", "debe ser un objeto")
        row = ParamRow(v.ident(f"{w}.task", p.get("task")), _akey(w, p), v.ident(f"{w}.param", p.get("param")),
                       v.imported_model(f"{w}.model", p.get("model"), optional=False),
                       v.within(f"{w}.value", p.get("value"), 0.0, 1.0))
        key = (row.task, row.args_key, row.param)
        if key in seen:
            raise v.Invalid(w, "repeats a parameter given before", "repite un parámetro ya dado")
        seen.add(key)
        params.append(row)
    return tuple(params)


def _event(w: str, e: Any, uids: set[str]) -> EventRow:
    if not isinstance(e, dict):
        raise v.Invalid(w, "must be an object", "debe ser un objeto")
    uid = v.text(f"{w}.uid", e.get("uid"), v.MAX_ID)
    if uid in uids:
        raise v.Invalid(f"{w}.uid", "repeats an earlier event's uid", "repite el uid de un evento anterior")
    kind = v.ident(f"{w}.kind", e.get("kind"), 40)
    undoes = v.text(f"{w}.undoes", e.get("undoes"), v.MAX_ID, optional=True)
    if undoes is not None and undoes not in uids:
        raise v.Invalid(f"{w}.undoes", "must name an earlier event of the file",
                        "debe nombrar un evento anterior del archivo")
    if (kind == "undo") != (undoes is not None):
        raise v.Invalid(w, "an undo event (and only one) names the event it undoes",
                        "un evento undo (y solo él) nombra el evento que deshace")
    ev = EventRow(uid, v.within(f"{w}.time", e.get("time"), 0.0, v.MAX_TIME, optional=False),
                  v.ident(f"{w}.task", e.get("task")), _akey(w, e), v.ident(f"{w}.param", e.get("param")), kind,
                  v.text(f"{w}.utterance", e.get("utterance"), v.MAX_TEXT, optional=True),
                  v.imported_intent(f"{w}.intent", e.get("intent")),
                  v.within(f"{w}.value_before", e.get("value_before"), 0.0, 1.0),
                  v.within(f"{w}.value_after", e.get("value_after"), 0.0, 1.0),
                  v.imported_model(f"{w}.model_before", e.get("model_before"), optional=True),
                  v.imported_model(f"{w}.model_after", e.get("model_after"), optional=kind in ("undo", "reset")),
                  undoes, v.text(f"{w}.batch", e.get("batch"), v.MAX_ID, optional=True),
                  v.flag(f"{w}.had_before", e.get("had_before", False)))
    if kind == "reset" and ev.model_after is not None:
        raise v.Invalid(f"{w}.model_after", "a reset event goes back to defaults (null)",
                        "un evento reset vuelve a los valores por defecto (null)")
    return ev


def _known(where: str, row: ParamRow | EventRow, library: Any) -> None:
    """Invalid unless the row's task, parameter and arguments are ones fbcli knows (taskdb.known)."""
    why = unknown(row.task, row.args_key, row.param, library)
    if why is not None:
        raise v.Invalid(where, *why)


def _validate(d: Any, library: Any) -> ExportDoc:
    v.unicode_only("the file", d, "el archivo")
    _header(d)
    user = v.text("user", d["user"])
    params = _parameters(d["parameters"])
    for i, p in enumerate(params):
        _known(f"parameters[{i}]", p, library)
    events, uids = [], set()
    for i, e in enumerate(d["events"]):
        ev = _event(f"events[{i}]", e, uids)
        _known(f"events[{i}]", ev, library)
        uids.add(ev.uid)
        events.append(ev)
    return ExportDoc(user, params, tuple(events))


def validate_export(d: Any, library: Any = None) -> ExportDoc:
    """The checked contents of an export document; TaskDBError saying where and why otherwise.
    Every key must name a task of `library` (default: the seed library), one of its parameters,
    and objects, places and regions fbcli knows."""
    try:
        return _validate(d, library if library is not None else load_library())
    except v.Invalid as bad:
        raise bad.as_error("Not a valid fbcli export, nothing was changed: ",
                           "No es una exportación válida de fbcli, no se ha cambiado nada: ") from None


def load_export(text: str, source: str = "the file") -> ExportDoc:
    """Parse and validate the JSON text of an export (nesting too deep for the parser is refused too)."""
    try:
        d = json.loads(text)
    except RecursionError:
        raise TaskDBError(f"{source} is not JSON fbcli can read (nested too deeply); nothing was changed.",
                          f"{source} no es un JSON que fbcli pueda leer (anidado demasiado); no se ha cambiado nada.") \
            from None
    except ValueError as exc:
        raise TaskDBError(f"{source} is not JSON ({exc}); nothing was changed.",
                          f"{source} no es JSON ({exc}); no se ha cambiado nada.") from None
    return validate_export(d)
