"""The checks of every value taskdb stores: one set, used by `TaskDB.record()` and by an import
(which adds the stricter checks of a file from outside, at the end: names, ranges, sizes, and
every model built by fbcli.params).

Each check returns the value as it is stored (text, float, compact JSON) or raises `Invalid`
saying where and why; the caller turns that into a `TaskDBError` worded for its context.
"""
from __future__ import annotations

import json
import math
import re
from typing import Any

from fbcli.errors import FbcliError, TaskDBError
from fbcli.numerals import number as numeral, number_list  # not number(): this module's own check

from taskdb.models import dump_model

MAX_NAME = 1000          # characters of a user, task, parameter or event-kind name
MAX_TEXT = 10000         # characters of an utterance or an arguments key
MAX_ID = 64              # characters of an event uid or batch id


class Invalid(Exception):
    """A value that fails a check: `where` it is (English, Spanish) and `en` / `es` why."""

    def __init__(self, where: str, en: str, es: str, where_es: str | None = None):
        super().__init__(f"{where}: {en}")
        self.where, self.where_es, self.en, self.es = where, where_es or where, en, es

    def as_error(self, lead_en: str = "", lead_es: str = "") -> TaskDBError:
        """The TaskDBError: `lead` + "where: why." (or "Where why." when there is no lead)."""
        if lead_en:
            en = f"{lead_en}{self.where}: {self.en}." if self.where else f"{lead_en}{self.en}."
            es = f"{lead_es}{self.where_es}: {self.es}." if self.where_es else f"{lead_es}{self.es}."
            return TaskDBError(en, es)
        if not self.where:
            return TaskDBError(f"{self.en}.", f"{self.es}.")
        return TaskDBError(f"{self.where} {self.en}.", f"{self.where_es} {self.es}.")


def text(where: str, v: Any, limit: int = MAX_NAME, optional: bool = False, where_es: str | None = None) -> str | None:
    """A str of at most `limit` characters without NUL; non-blank unless `optional` (which also allows None)."""
    if v is None and optional:
        return None
    if not isinstance(v, str) or (not optional and not v.strip()) or len(v) > limit or "\x00" in v:
        raise Invalid(where, f"must be a{'' if optional else ' non-empty'} text of at most {limit} characters, "
                      "without NUL",
                      f"debe ser un texto{'' if optional else ' no vacío'} de como mucho {limit} caracteres, sin NUL",
                      where_es)
    if _SURROGATE.search(v):
        raise Invalid(where, "is not valid text (it holds a lone surrogate, such as \\ud800)",
                      "no es texto válido (contiene un sustituto suelto, como \\ud800)", where_es)
    return v


_SURROGATE = re.compile("[\ud800-\udfff]")     # a str that cannot be UTF-8: JSON's lone "\ud800", bad argv bytes


def unicode_only(where: str, doc: Any, where_es: str | None = None) -> None:
    """Every key and string anywhere in the JSON value `doc` is valid Unicode (no lone surrogate,
    which JSON's \\uXXXX escapes can spell and no database can store); Invalid otherwise.
    Iterative: a deep document cannot exhaust the stack here."""
    stack = [doc]
    while stack:
        x = stack.pop()
        if isinstance(x, str):
            if _SURROGATE.search(x):
                raise Invalid(where, "holds text that is not valid Unicode (a lone surrogate, such as \\ud800)",
                              "contiene texto que no es Unicode válido (un sustituto suelto, como \\ud800)", where_es)
        elif isinstance(x, dict):
            stack.extend(x.keys())
            stack.extend(x.values())
        elif isinstance(x, list):
            stack.extend(x)


def number(where: str, v: Any, optional: bool = True) -> float | None:
    """A finite int or float (not a bool) as float; None when `optional`."""
    if v is None and optional:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise Invalid(where, "must be a finite number" + (" or null" if optional else ""),
                      "debe ser un número finito" + (" o null" if optional else ""))
    return float(v)


def args_key(where: str, v: Any, where_es: str | None = None) -> str:
    """The text of a task-arguments key (taskdb.args_key): a JSON object."""
    text(where, v, MAX_TEXT, where_es=where_es)
    try:
        ok = isinstance(json.loads(v), dict)
    except ValueError:
        ok = False
    if not ok:
        raise Invalid(where, "must be a JSON object (see taskdb.args_key)",
                      "debe ser un objeto JSON (ver taskdb.args_key)", where_es)
    return v


def intent(where: str, v: Any, where_es: str | None = None) -> str | None:
    """Intent JSON as stored: JSON text as given, or any JSON-able value dumped (sorted keys, finite)."""
    if v is None:
        return None
    if isinstance(v, str):
        try:
            json.loads(v)
        except ValueError:
            raise Invalid(where, "must be JSON", "debe ser JSON", where_es) from None
        return v
    try:
        return json.dumps(v, sort_keys=True, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError):
        raise Invalid(where, "must be JSON-serialisable", "debe poder pasarse a JSON", where_es) from None


def model(where: str, v: Any, optional: bool) -> str | None:
    """A model's compact JSON (taskdb.models: a known kind, finite numbers); None only when `optional`."""
    if v is None:
        if optional:
            return None
        raise Invalid(where, "a model is required here", "aquí hace falta un modelo")
    try:
        return dump_model(v, where)
    except TaskDBError as exc:
        raise Invalid("", exc.message_en, exc.message_es) from None


def flag(where: str, v: Any) -> bool:
    """true / false (0 / 1 accepted, as older exports wrote)."""
    if not isinstance(v, (bool, int)) or v not in (0, 1):
        raise Invalid(where, "must be true or false", "debe ser true o false")
    return bool(v)


# ------------------------------------------------------------------------- what an import adds
# An import file comes from outside, so beyond the checks above (which `record` shares) its names
# must be names, its numbers in the ranges fbcli itself writes, its sizes bounded, and every model
# one that fbcli.params builds: the code the session builds models with (issue 14: a model fbcli
# cannot use poisons the task it is stored for).
MAX_ITEMS = 1_000_000            # parameters, events of one file
MAX_DEPTH = 8                    # nesting of an intent
MAX_SPREAD = 10.0                # a spread, dispersion or prior, on a normalised parameter's 0-1 scale
MAX_TIME = 1e11                  # an event's Unix time (year 5138)
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*\Z")     # "store", "place.x", "position"


def ident(where: str, v: Any, limit: int = 200) -> str:
    """A task, parameter or event-kind name: letters, digits, '_', '.', '-', at most `limit`."""
    if not isinstance(v, str) or len(v) > limit or not _IDENT.match(v):
        raise Invalid(where, f"must be a name of letters, digits, '_', '.' or '-' (at most {limit})",
                      f"debe ser un nombre de letras, dígitos, «_», «.» o «-» (como mucho {limit})")
    return v


def within(where: str, v: Any, lo: float, hi: float, optional: bool = True) -> float | None:
    """number(), and in [lo, hi]."""
    x = number(where, v, optional)
    if x is not None and not lo <= x <= hi:
        raise Invalid(where, f"must be in [{lo:g}, {hi:g}]", f"debe estar en [{number_list((lo, hi), 'g', 'es')}]")
    return x


def items(where: str, v: Any) -> list:
    """A list of at most MAX_ITEMS."""
    if not isinstance(v, list):
        raise Invalid(where, "must be a list", "debe ser una lista")
    if len(v) > MAX_ITEMS:
        raise Invalid(where, f"has more than {MAX_ITEMS} items", f"tiene más de {MAX_ITEMS} elementos")
    return v


def shallow(v: Any, limit: int = MAX_DEPTH) -> bool:
    """Whether `v` nests at most `limit` lists/objects deep (iterative: no recursion to exhaust)."""
    stack = [(v, 0)]
    while stack:
        x, d = stack.pop()
        if isinstance(x, (list, dict)):
            if d >= limit:
                return False
            stack.extend((y, d + 1) for y in (x.values() if isinstance(x, dict) else x))
    return True


def imported_intent(where: str, v: Any) -> str | None:
    """intent(), nested at most MAX_DEPTH deep and at most MAX_TEXT characters."""
    if not isinstance(v, str) and not shallow(v):
        raise Invalid(where, "nested too deeply", "anidado demasiado")
    text = intent(where, v)
    if text is not None and len(text) > MAX_TEXT:
        raise Invalid(where, f"is longer than {MAX_TEXT} characters", f"tiene más de {MAX_TEXT} caracteres")
    return text


def params_model(where: str, d: Any) -> Any:
    """The Model `d` describes, built by fbcli.params.model_from_dict (which refuses other kinds,
    fields and types, non-positive or absurd spreads, a negative prior, bad learning state); Invalid
    otherwise, and also when the model is out of the ranges fbcli itself reaches: its centre outside
    [0, 1], a spread, its dispersion or a prior above MAX_SPREAD (a prior of 0 means "not set")."""
    from fbcli.params import model_from_dict      # lazy: numpy, needed by an import only
    if not isinstance(d, dict):
        raise Invalid(where, "a model must be a JSON object", "un modelo debe ser un objeto JSON")
    try:
        m = model_from_dict(d)
        center, disp = float(m.center), float(m.dispersion)
        spreads = tuple(float(s) for s in (m.spreads() if hasattr(m, "spreads") else ()))
        prior = float(getattr(m, "prior", 0.0) or 0.0)
    except FbcliError as exc:
        raise Invalid(where, exc.message("en"), exc.message("es")) from None
    except (TypeError, ValueError, ArithmeticError) as exc:     # in case a params check lets one through
        raise Invalid(where, f"not a valid model ({exc})", f"no es un modelo válido ({exc})") from None
    if not (math.isfinite(center) and 0.0 <= center <= 1.0):
        raise Invalid(where, f"its centre {center:g} is outside [0, 1]",
                      f"su centro {numeral(center, 'g', 'es')} está fuera de [0; 1]")
    for name, x in (("dispersion", disp), ("prior", prior)) + tuple(("spread", s) for s in spreads):
        if not (math.isfinite(x) and 0.0 < x <= MAX_SPREAD) and not (name == "prior" and x == 0.0):
            raise Invalid(where, f"its {name} {x:g} is not in (0, {MAX_SPREAD:g}]",
                          f"su {name} {numeral(x, 'g', 'es')} no está en (0; {numeral(MAX_SPREAD, 'g', 'es')}]")
    return m


def imported_model(where: str, d: Any, optional: bool) -> str | None:
    """model() (which names a non-finite number's key), then, for a model read from outside, params_model."""
    text = model(where, d, optional)
    if d is not None:
        params_model(where, d)
    return text
