"""Position feedback (III.C.1), accuracy feedback (III.C.2) and approval: each returns an Update."""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real
from typing import Any

from fbcli.errors import ParamError
from fbcli.params import rules as R
from fbcli.params.spec import ParamSpec, check_rules
from fbcli.params.units import amount_to_delta


@dataclass(frozen=True)
class Update:
    """The adapted model, the value to use (normalised), the signed move from the old value, and
    whether the move stopped at the domain's edge."""

    model: Any
    value: float
    delta: float
    clipped: bool


def _check(value: float, direction: int | None, level: int | None, amount) -> float:
    if not isinstance(value, Real) or not math.isfinite(value):
        raise ParamError(f"not a parameter value: {value!r}", f"no es un valor de parámetro: {value!r}")
    if direction is not None and direction not in (1, -1):
        raise ParamError(f"direction must be +1 or -1, not {direction!r}",
                         f"la dirección debe ser +1 o -1, no {direction!r}")
    if level is None and amount is None:
        raise ParamError("a correction needs a hedge level or an amount",
                         "una corrección necesita un grado o una cantidad")
    return float(value)


def _move(model, spec: ParamSpec, value: float, direction: int, level: int | None, amount, rules: str):
    """Shared by both feedbacks: (new value, delta, clipped, widening factor, c_i)."""
    value, _ = spec.clip(value)
    f = R.move_factor(model, spec, direction, level, rules)
    c = spec.constant(level if level is not None else 3)
    if amount is not None:
        size = amount_to_delta(spec, value, amount)
    else:
        size = c * model.side_spread(direction) * f     # delta = c_i * dispersion (III.C.1)
    new, clipped = spec.clip(value + direction * size)
    return new, new - value, clipped, f, c


def position_feedback(model, spec: ParamSpec, value: float, direction: int, level: int | None,
                      amount: tuple[float, str] | None = None, rules: str = "adaptive") -> Update:
    """III.C.1: move now by delta = direction * c_level * dispersion (or exactly `amount`); the new
    centre / mean is the corrected value (eq. 12 for beta); the dispersion shrinks by the spec's rule
    (eq. 11 halving, or eqs. 7-9 square root); "adaptive" adds the floor and re-widening."""
    check_rules(rules)
    value = _check(value, direction, level, amount)
    new, delta, clipped, f, _ = _move(model, spec, value, direction, level, amount, rules)
    shrink = R.shrink(spec, rules)
    state = {"streak": R.next_streak(model.streak, direction)}
    adapted = _refit(model, new, lambda s: shrink(s * f), spec, rules, state)
    return Update(adapted, new, delta, clipped)


def accuracy_feedback(model, spec: ParamSpec, value: float, direction: int, level: int | None,
                      amount: tuple[float, str] | None = None, rules: str = "adaptive") -> Update:
    """III.C.2: no move now; the centre / mean moves by direction * c_level * dispersion from the value
    in use (or by `amount`), and the dispersion follows eq. (10): up for an increase, down for a
    decrease, by a step proportional to |d sigma / d alpha| (beta) or to the spread (fuzzy)."""
    check_rules(rules)
    value = _check(value, direction, level, amount)
    new, delta, clipped, f, c = _move(model, spec, value, direction, level, amount, rules)
    if model.kind == "beta":
        step = R.eq10_beta(direction, c, model.dsigma_dalpha())
    else:
        step = R.eq10_fuzzy(direction, c)
    floor = spec.floor if rules == "adaptive" else 0.0
    state = {"streak": R.next_streak(model.streak, direction)}
    adapted = _refit(model, new, lambda s: max(step(s * f), floor), spec, rules, state)
    return Update(adapted, new, new - value, clipped)


def approve(model, spec: ParamSpec, value: float, rules: str = "adaptive", reinforce: bool = True) -> Update:
    """"OK": centre / mean = the value just executed, dispersion shrinks by the rule (the paper's
    suggestion, left out of its real-time system; reinforce=False leaves the model unchanged)."""
    check_rules(rules)
    value = _check(value, None, 0, None)
    new, clipped = spec.clip(value)
    if not reinforce:
        return Update(model, new, 0.0, clipped)
    adapted = _refit(model, new, R.shrink(spec, rules), spec, rules, {"streak": 0})
    return Update(adapted, new, 0.0, clipped)


def _refit(model, center: float, spread, spec: ParamSpec, rules: str, state: dict):
    if model.kind == "beta":
        s_min = spec.floor if rules == "adaptive" else 0.0
        return model.refit(center, spread, s_min=s_min, **state)
    return model.refit(center, spread, **state)
