"""The import validator: an export document checked whole before anything is written (pure).

Everything in an import file comes from outside, so every part is checked: the document's
structure, names (user, task, parameter, event kind), events (uids, undo links), numbers (finite,
in range) and sizes; and every model is built with `fbcli.params.model_from_dict`, the code the
session builds models with, then held to the ranges a learned model can reach. One bad part
refuses the whole file: `validate_export` raises TaskDBError and the caller changes nothing.
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import MISSING, dataclass, fields
from typing import Any

from fbcli.errors import FbcliError, TaskDBError

FORMAT = "fbcli-export"
FORMAT_VERSION = 1
MAX_NAME = 1000                  # a user name (as taskdb.db allows)
MAX_TEXT = 10000                 # an utterance, an args key, an intent's JSON
MAX_IDENT = 200                  # a task or parameter name
MAX_ITEMS = 1_000_000            # parameters, events
MAX_DEPTH = 8                    # nesting of an intent or a model
MAX_NUMBER = 1e6                 # any number in a model (streaks and counts included)
MAX_SPREAD = 10.0                # a spread or dispersion, on the 0-1 scale of a normalised parameter
MAX_MODEL_CHARS = 65536
# Task, parameter and event-kind names: what the library and TaskDB write ("store", "place.x", "position").
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*\Z")
# Keys a model may carry besides its class's fields (learning state added by fbcli.params); checked
# here when the installed params code does not know them yet, passed on to it when it does.
_EXTRA_KEYS = ("steps", "approvals", "last_level", "source")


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


class _Bad(Exception):
    def __init__(self, where: str, en: str, es: str):
        super().__init__(en)
        self.where, self.en, self.es = where, en, es


# ------------------------------------------------------------------------- leaves
def _str(where: str, v: Any, limit: int = MAX_NAME, optional: bool = False) -> str | None:
    if v is None and optional:
        return None
    if not isinstance(v, str) or (not optional and not v.strip()) or len(v) > limit or "\x00" in v:
        raise _Bad(where, f"must be a non-empty text of at most {limit} characters, without NUL",
                   f"debe ser un texto no vacío de como mucho {limit} caracteres, sin NUL")
    return v


def _ident(where: str, v: Any, limit: int = MAX_IDENT) -> str:
    if not isinstance(v, str) or len(v) > limit or not _IDENT.match(v):
        raise _Bad(where, f"must be a name of letters, digits, '_', '.' or '-' (at most {limit})",
                   f"debe ser un nombre de letras, dígitos, '_', '.' o '-' (como mucho {limit})")
    return v


def _is_num(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _num(where: str, v: Any, optional: bool = True, lo: float = -math.inf, hi: float = math.inf) -> float | None:
    if v is None and optional:
        return None
    if not _is_num(v) or not math.isfinite(v) or not lo <= v <= hi:
        rng = "" if (lo, hi) == (-math.inf, math.inf) else f" in [{lo:g}, {hi:g}]"
        raise _Bad(where, f"must be a finite number{rng}" + (" or null" if optional else ""),
                   f"debe ser un número finito{rng}" + (" o null" if optional else ""))
    return float(v)


def _depth(v: Any, limit: int) -> bool:
    """Whether `v` nests at most `limit` lists/objects deep (iterative: no recursion to exhaust)."""
    stack = [(v, 0)]
    while stack:
        x, d = stack.pop()
        if isinstance(x, (list, dict)):
            if d >= limit:
                return False
            stack.extend((y, d + 1) for y in (x.values() if isinstance(x, dict) else x))
    return True


def _akey(where: str, d: dict[str, Any]) -> str:
    if "args_key" in d:
        k = _str(f"{where}.args_key", d["args_key"], MAX_TEXT)
        try:
            obj = json.loads(k)
            ok = isinstance(obj, dict) and _depth(obj, 1) and all(
                isinstance(x, str) or x is None for x in obj.values())
        except (ValueError, RecursionError):
            ok = False
        if not ok:
            raise _Bad(f"{where}.args_key", "must be a JSON object of texts", "debe ser un objeto JSON de textos")
        return k
    args = d.get("args")
    if isinstance(args, dict) and all(isinstance(x, str) or x is None for x in args.values()) \
            and all(len(str(k)) <= MAX_IDENT and (x is None or len(x) <= MAX_IDENT) for k, x in args.items()):
        return json.dumps(args, sort_keys=True)
    raise _Bad(where, "needs args_key (or args, an object of texts)", "necesita args_key (o args, un objeto de textos)")


def _intent(where: str, v: Any) -> str | None:
    if v is None:
        return None
    if not _depth(v, MAX_DEPTH):
        raise _Bad(where, "nested too deeply", "anidado demasiado")
    try:
        text = json.dumps(v, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError):
        raise _Bad(where, "must be JSON with finite numbers", "debe ser JSON con números finitos") from None
    if len(text) > MAX_TEXT:
        raise _Bad(where, f"is longer than {MAX_TEXT} characters", f"tiene más de {MAX_TEXT} caracteres")
    return text


# ------------------------------------------------------------------------- models
_TYPES = {"float": "number", "int": "integer", "bool": "true or false", "Shape": "shape name", "str": "text"}
_TYPES_ES = {"number": "un número", "integer": "un entero", "true or false": "true o false",
             "shape name": "un nombre de forma", "text": "un texto"}


def _field_ok(type_name: str, v: Any) -> bool:
    if type_name == "float":
        return _is_num(v)
    if type_name == "int":
        return _is_num(v) and float(v).is_integer()
    if type_name == "bool":
        return isinstance(v, bool)
    if type_name in ("Shape", "str"):
        return isinstance(v, str)
    return True                      # a type this validator does not know: model_from_dict decides


def _extra_ok(key: str, v: Any) -> bool:
    if key == "steps":
        return isinstance(v, list) and len(v) == 5 and all(_is_num(x) and math.isfinite(x) and 0 < x <= MAX_SPREAD
                                                           for x in v)
    if key == "approvals":
        return _is_num(v) and float(v).is_integer() and 0 <= v <= MAX_NUMBER
    if key == "last_level":
        return v is None or (_is_num(v) and float(v).is_integer() and 1 <= v <= 5)
    if key == "source":
        return isinstance(v, str) and len(v) <= MAX_IDENT and "\x00" not in v
    return False


def check_model(where: str, d: Any) -> Any:
    """The Model `d` describes, built by fbcli.params.model_from_dict; _Bad if any part is not a model's.

    Beyond what model_from_dict checks: only the fields of its kind (and the learning-state keys
    in _EXTRA_KEYS), each of its type; every number finite and at most MAX_NUMBER; the centre in
    [0, 1]; spreads, dispersion and prior positive and at most MAX_SPREAD.
    """
    from fbcli.params import model_from_dict
    from fbcli.params.serialise import KINDS
    if not isinstance(d, dict):
        raise _Bad(where, "a model must be a JSON object", "un modelo debe ser un objeto JSON")
    cls = KINDS.get(d.get("kind")) if isinstance(d.get("kind"), str) else None
    if cls is None:
        raise _Bad(where, f"kind {d.get('kind')!r} is not one of {', '.join(KINDS)}",
                   f"el tipo {d.get('kind')!r} no es ninguno de {', '.join(KINDS)}")
    known = {f.name: f for f in fields(cls) if f.init}
    passed = {"kind": d["kind"]}
    for k, v in d.items():
        if k == "kind":
            continue
        if _is_num(v) and (not math.isfinite(v) or abs(v) > MAX_NUMBER):
            raise _Bad(f"{where}.{k}", f"{v} is not a finite number of at most {MAX_NUMBER:g}",
                       f"{v} no es un número finito de como mucho {MAX_NUMBER:g}")
        if k in known:
            t = known[k].type if isinstance(known[k].type, str) else getattr(known[k].type, "__name__", "")
            if not _field_ok(t, v):
                what = _TYPES.get(t, t)
                raise _Bad(f"{where}.{k}", f"must be a {what}", f"debe ser {_TYPES_ES.get(what, what)}")
            passed[k] = v
        elif k in _EXTRA_KEYS:
            if not _extra_ok(k, v):
                raise _Bad(f"{where}.{k}", "is not a valid learning state", "no es un estado de aprendizaje válido")
        else:
            raise _Bad(f"{where}.{k}", f"is not a field of a {d['kind']} model",
                       f"no es un campo de un modelo {d['kind']}")
    missing = [n for n, f in known.items() if f.default is MISSING and f.default_factory is MISSING and n not in d]
    if missing:
        raise _Bad(where, f"a {d['kind']} model needs {', '.join(missing)}",
                   f"un modelo {d['kind']} necesita {', '.join(missing)}")
    try:
        m = model_from_dict(passed)
    except FbcliError as exc:
        raise _Bad(where, exc.message_en, exc.message_es) from None
    except (TypeError, ValueError, ArithmeticError) as exc:      # a params check not yet as strict as ours
        raise _Bad(where, f"not a valid model ({exc})", f"no es un modelo válido ({exc})") from None
    try:
        center, disp = float(m.center), float(m.dispersion)
        spreads = tuple(float(s) for s in (m.spreads() if hasattr(m, "spreads") else ()))
        prior = float(getattr(m, "prior", disp) or 0.0)
    except (TypeError, ValueError, ArithmeticError) as exc:
        raise _Bad(where, f"not a valid model ({exc})", f"no es un modelo válido ({exc})") from None
    if not (math.isfinite(center) and 0.0 <= center <= 1.0):
        raise _Bad(where, f"its centre {center:g} is outside [0, 1]", f"su centro {center:g} está fuera de [0, 1]")
    for name, v in (("dispersion", disp), ("prior", prior)) + tuple(("spread", s) for s in spreads):
        if not (math.isfinite(v) and 0.0 < v <= MAX_SPREAD) and not (name == "prior" and v == 0.0):
            raise _Bad(where, f"its {name} {v:g} is not in (0, {MAX_SPREAD:g}]",
                       f"su {name} {v:g} no está en (0, {MAX_SPREAD:g}]")
    return m


def _model(where: str, v: Any, optional: bool) -> str | None:
    if v is None:
        if optional:
            return None
        raise _Bad(where, "a model is required here", "aquí hace falta un modelo")
    if not _depth(v, 2):
        raise _Bad(where, "nested too deeply", "anidado demasiado")
    check_model(where, v)
    text = json.dumps(v, sort_keys=True, separators=(",", ":"), allow_nan=False)
    if len(text) > MAX_MODEL_CHARS:
        raise _Bad(where, "model too large", "modelo demasiado grande")
    return text


# ------------------------------------------------------------------------- the document
def _list(d: dict[str, Any], key: str) -> list:
    v = d[key]
    if not isinstance(v, list):
        raise _Bad(key, "must be a list", "debe ser una lista")
    if len(v) > MAX_ITEMS:
        raise _Bad(key, f"has more than {MAX_ITEMS} items", f"tiene más de {MAX_ITEMS} elementos")
    return v


def _parameter(w: str, p: Any) -> ParamRow:
    if not isinstance(p, dict):
        raise _Bad(w, "must be an object", "debe ser un objeto")
    return ParamRow(_ident(f"{w}.task", p.get("task")), _akey(w, p), _ident(f"{w}.param", p.get("param")),
                    _model(f"{w}.model", p.get("model"), optional=False),
                    _num(f"{w}.value", p.get("value"), lo=0.0, hi=1.0))


def _event(w: str, e: Any, uids: set[str]) -> EventRow:
    if not isinstance(e, dict):
        raise _Bad(w, "must be an object", "debe ser un objeto")
    uid = _str(f"{w}.uid", e.get("uid"), 64)
    if uid in uids:
        raise _Bad(f"{w}.uid", "repeats an earlier event's uid", "repite el uid de un evento anterior")
    kind = _ident(f"{w}.kind", e.get("kind"), 40)
    undoes = _str(f"{w}.undoes", e.get("undoes"), 64, optional=True)
    if undoes is not None and undoes not in uids:
        raise _Bad(f"{w}.undoes", "must name an earlier event of the file", "debe nombrar un evento anterior del archivo")
    if (kind == "undo") != (undoes is not None):
        raise _Bad(w, "an undo event (and only one) names the event it undoes",
                   "un evento undo (y solo él) nombra el evento que deshace")
    had = e.get("had_before", False)
    if not isinstance(had, bool) and not (isinstance(had, int) and had in (0, 1)):
        raise _Bad(f"{w}.had_before", "must be true or false", "debe ser true o false")
    ev = EventRow(uid, _num(f"{w}.time", e.get("time"), optional=False, lo=0.0, hi=1e11),
                  _ident(f"{w}.task", e.get("task")), _akey(w, e), _ident(f"{w}.param", e.get("param")), kind,
                  _str(f"{w}.utterance", e.get("utterance"), MAX_TEXT, optional=True),
                  _intent(f"{w}.intent", e.get("intent")),
                  _num(f"{w}.value_before", e.get("value_before"), lo=0.0, hi=1.0),
                  _num(f"{w}.value_after", e.get("value_after"), lo=0.0, hi=1.0),
                  _model(f"{w}.model_before", e.get("model_before"), optional=True),
                  _model(f"{w}.model_after", e.get("model_after"), optional=kind in ("undo", "reset")),
                  undoes, _str(f"{w}.batch", e.get("batch"), 64, optional=True), bool(had))
    if kind == "reset" and ev.model_after is not None:
        raise _Bad(f"{w}.model_after", "a reset event goes back to defaults (null)",
                   "un evento reset vuelve a los valores por defecto (null)")
    return ev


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
    params, seen = [], set()
    for i, p in enumerate(_list(d, "parameters")):
        row = _parameter(f"parameters[{i}]", p)
        key = (row.task, row.args_key, row.param)
        if key in seen:
            raise _Bad(f"parameters[{i}]", "repeats a parameter given before", "repite un parámetro ya dado")
        seen.add(key)
        params.append(row)
    events, uids = [], set()
    for i, e in enumerate(_list(d, "events")):
        ev = _event(f"events[{i}]", e, uids)
        uids.add(ev.uid)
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
    """Parse and validate the JSON text of an export (nesting too deep for the parser is refused too)."""
    try:
        d = json.loads(text)
    except (ValueError, RecursionError) as exc:
        why = "nested too deeply" if isinstance(exc, RecursionError) else str(exc)
        why_es = "anidado demasiado" if isinstance(exc, RecursionError) else str(exc)
        raise TaskDBError(f"{source} is not JSON fbcli can read ({why}); nothing was changed.",
                          f"{source} no es un JSON que fbcli pueda leer ({why_es}); no se ha cambiado nada.") from None
    return validate_export(d)
