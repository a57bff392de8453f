"""Models as the database sees them: opaque JSON dicts with a known "kind" and finite numbers."""
from __future__ import annotations

import json
import math
from typing import Any

from fbcli.errors import TaskDBError

KINDS = ("fuzzy-lr", "triangular", "trapezoidal", "beta")
MAX_MODEL_CHARS = 65536


def _bad(where: str, en: str, es: str) -> TaskDBError:
    return TaskDBError(f"{where}: {en}", f"{where}: {es}")


def _check_value(where: str, v: Any, depth: int = 0) -> None:
    if depth > 8:
        raise _bad(where, "nested too deeply", "anidado demasiado")
    if isinstance(v, bool) or v is None or isinstance(v, str):
        return
    if isinstance(v, (int, float)):
        if not math.isfinite(v):
            raise _bad(where, f"{v} is not a finite number", f"{v} no es un número finito")
        return
    if isinstance(v, list):
        for i, x in enumerate(v):
            _check_value(f"{where}[{i}]", x, depth + 1)
        return
    if isinstance(v, dict):
        for k, x in v.items():
            if not isinstance(k, str):
                raise _bad(where, "keys must be strings", "las claves deben ser textos")
            _check_value(f"{where}.{k}", x, depth + 1)
        return
    raise _bad(where, f"{type(v).__name__} is not a JSON value", f"{type(v).__name__} no es un valor JSON")


def check_model(d: Any, where: str = "model") -> dict[str, Any]:
    """`d` if it is a model dict: "kind" one of KINDS, at least one number, every number finite."""
    if not isinstance(d, dict):
        raise _bad(where, "a model must be a JSON object", "un modelo debe ser un objeto JSON")
    kind = d.get("kind")
    if kind not in KINDS:
        raise _bad(where, f"kind {kind!r} is not one of {', '.join(KINDS)}",
                   f"el tipo {kind!r} no es ninguno de {', '.join(KINDS)}")
    _check_value(where, d)
    if not any(isinstance(v, (int, float)) and not isinstance(v, bool) for v in d.values()):
        raise _bad(where, "a model needs numbers", "un modelo necesita números")
    return d


def dump_model(d: dict[str, Any] | None, where: str = "model") -> str | None:
    """Validated compact JSON text of a model (None stays None)."""
    if d is None:
        return None
    text = json.dumps(check_model(d, where), sort_keys=True, separators=(",", ":"), allow_nan=False)
    if len(text) > MAX_MODEL_CHARS:
        raise _bad(where, "model too large", "modelo demasiado grande")
    return text


def load_model(text: str | None) -> dict[str, Any] | None:
    return None if text is None else json.loads(text)
