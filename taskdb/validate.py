"""The checks of every value taskdb stores: one set, used by `TaskDB.record()` and by an import.

Each check returns the value as it is stored (text, float, compact JSON) or raises `Invalid`
saying where and why; the caller turns that into a `TaskDBError` worded for its context.
"""
from __future__ import annotations

import json
import math
from typing import Any

from fbcli.errors import TaskDBError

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
    return v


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
                      "debe ser un objeto JSON (véase taskdb.args_key)", where_es)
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
