"""The learning state every model carries beside its shape (all of it lives in the model's dict).

streak      signed count of consecutive same-direction corrections (the adaptive rules' re-widening)
prior       the dispersion the model was created with (re-widening never goes past it)
approvals   "OK"s since the last correction: > 0 means taught (the value used is the centre)
steps       this user's learned c_1..c_5 for this parameter (eq. 5), or None: the spec's
last_level  the hedge level of the last correction in this run (which c_i a repeat or reversal judges)
"""
from __future__ import annotations

import math
from typing import Any

from fbcli.errors import ParamError

#: No spread, prior or learned constant may exceed this (normalised units: 10^4 domain widths).
MAX_SPREAD = 1e4
#: |streak| and approvals are counts of feedback; anything above this came from a damaged file.
MAX_COUNT = 10**9
#: Defaults of the state fields: a field at its default is left out of the dict (old dicts stay as they were).
DEFAULTS: dict[str, Any] = {"approvals": 0, "steps": None, "last_level": None}


def _bad(what: str, es: str) -> ParamError:
    return ParamError(what, es)


def _count(name: str, v: Any, lo: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not float(v).is_integer() \
            or not lo <= int(v) <= MAX_COUNT:
        raise _bad(f"{name} must be a whole number in [{lo}, {MAX_COUNT}], not {v!r}",
                   f"{name} debe ser un número entero en [{lo}, {MAX_COUNT}], no {v!r}")
    return int(v)


def init_state(model, dispersion: float) -> None:
    """Validate and normalise the state fields of a frozen model in its __post_init__."""
    st = object.__setattr__
    if isinstance(model.streak, bool) or not isinstance(model.streak, (int, float)) \
            or not float(model.streak).is_integer() or abs(int(model.streak)) > MAX_COUNT:
        raise _bad(f"streak must be a whole number, not {model.streak!r}",
                   f"streak debe ser un número entero, no {model.streak!r}")
    st(model, "streak", int(model.streak))
    p = model.prior
    if isinstance(p, bool) or not isinstance(p, (int, float)) or not math.isfinite(p) or not 0 <= p <= MAX_SPREAD:
        raise _bad(f"prior must be a dispersion in [0, {MAX_SPREAD:g}], not {p!r}",
                   f"prior debe ser una dispersión en [0, {MAX_SPREAD:g}], no {p!r}")
    st(model, "prior", float(p) if p else dispersion)
    st(model, "approvals", _count("approvals", model.approvals, 0))
    if model.last_level is not None:
        st(model, "last_level", _count("last_level", model.last_level, 1))
        if model.last_level > 5:
            raise _bad(f"last_level must be 1..5, not {model.last_level}",
                       f"last_level debe ser 1..5, no {model.last_level}")
    if model.steps is not None:
        steps = model.steps
        if not isinstance(steps, (list, tuple)) or len(steps) != 5 or any(
                isinstance(c, bool) or not isinstance(c, (int, float)) or not math.isfinite(c)
                or not 0 < c <= MAX_SPREAD for c in steps) or any(a >= b for a, b in zip(steps, steps[1:])):
            raise _bad(f"steps must be 5 positive numbers c1 < ... < c5 (eq. 5), not {steps!r}",
                       f"steps deben ser 5 números positivos c1 < ... < c5 (ec. 5), no {steps!r}")
        st(model, "steps", tuple(float(c) for c in steps))


def state_dict(model) -> dict[str, Any]:
    """The state fields for `to_dict`: streak and prior always, the others when not at their default."""
    out: dict[str, Any] = {"streak": model.streak, "prior": model.prior}
    for key, default in DEFAULTS.items():
        v = getattr(model, key)
        if v != default:
            out[key] = list(v) if key == "steps" else v
    return out


def check_spread_bound(name: str, v: float) -> None:
    """Spreads above MAX_SPREAD are refused (a damaged or hostile file, never learned)."""
    if v > MAX_SPREAD:
        raise _bad(f"{name} {v:g} is beyond any dispersion fbcli learns (at most {MAX_SPREAD:g})",
                   f"{name} {v:g} supera toda dispersión que fbcli aprende (como mucho {MAX_SPREAD:g})")
