"""Position feedback (III.C.1), accuracy feedback (III.C.2) and approval: each returns an Update."""
from __future__ import annotations

import math
from dataclasses import dataclass
from numbers import Real
from typing import Any

from fbcli.errors import ParamError
from fbcli.params import rules as R
from fbcli.params.beta import Beta, mean_range, sigma_max, solve_integer, solve_real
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
    if isinstance(value, bool) or not isinstance(value, Real) or not math.isfinite(value):
        raise ParamError(f"not a parameter value: {value!r}", f"no es un valor de parámetro: {value!r}")
    if direction is not None and direction not in (1, -1):
        raise ParamError(f"direction must be +1 or -1, not {direction!r}",
                         f"la dirección debe ser +1 o -1, no {direction!r}")
    if level is None and amount is None:
        raise ParamError("a correction needs a hedge level or an amount",
                         "una corrección necesita un grado o una cantidad")
    return float(value)


def _move(model, spec: ParamSpec, value: float, direction: int, level: int | None, amount, rules: str):
    """Shared by both feedbacks: (new value, delta, clipped, widening factor, c_i, learned steps)."""
    value, _ = spec.clip(value)
    f = R.move_factor(model, spec, direction, level, rules)
    steps = R.learned_steps(model, spec, direction, rules) if amount is None else model.steps
    c = R.constant(spec, steps if rules == "adaptive" else None, level if level is not None else 3)
    if amount is not None:
        size = amount_to_delta(spec, value, amount)
    else:
        size = c * R.move_unit(model, direction, rules) * f     # delta = c_i * dispersion (III.C.1)
    new, clipped = spec.clip(value + direction * size)
    return new, new - value, clipped, f, c, steps


def _state(model, direction: int, level: int | None, amount, steps) -> dict[str, Any]:
    """Learning state after a correction: streak, no approvals since it, the level it used."""
    return {"streak": R.next_streak(model.streak, direction), "approvals": 0, "steps": steps,
            "last_level": level if amount is None else None}


def position_feedback(model, spec: ParamSpec, value: float, direction: int, level: int | None,
                      amount: tuple[float, str] | None = None, rules: str = "adaptive") -> Update:
    """III.C.1: move now by delta = direction * c_level * dispersion (or exactly `amount`); the new
    centre / mean is the corrected value (eq. 12 for beta); the dispersion shrinks by the spec's rule
    (eq. 11 halving, or eqs. 7-9 square root); "adaptive" adds the floor, re-widening and learned c_i."""
    check_rules(rules)
    value = _check(value, direction, level, amount)
    new, delta, clipped, f, _, steps = _move(model, spec, value, direction, level, amount, rules)
    shrink = R.shrink(spec, rules)
    widen = R.widen(model.side_spread(direction), f)
    state = _state(model, direction, level, amount, steps)
    adapted = _refit(model, new, lambda s: shrink(widen(s)), spec, rules, state)
    return Update(adapted, new, delta, clipped)


def accuracy_feedback(model, spec: ParamSpec, value: float, direction: int, level: int | None,
                      amount: tuple[float, str] | None = None, rules: str = "adaptive") -> Update:
    """III.C.2: no move now; the value to use moves by direction * c_level * dispersion from the value
    in use (or by `amount`), and the dispersion follows eq. (10): up for an increase, down for a
    decrease, by a step proportional to a gradient of sigma (beta) or to the spread (fuzzy).

    rules = "paper": eq. (10) literally (|d sigma / d alpha|; the centre is the new value).
    rules = "adaptive" (default) keeps three promises the literal reading breaks: the centre and the
    value never move against the asked direction, the spread moves only the way eq. (10) says and
    stays in [floor, K * prior] (and feasible for a beta's mean), and no model widens into a flat one.
    """
    check_rules(rules)
    value = _check(value, direction, level, amount)
    new, delta, clipped, f, c, steps = _move(model, spec, value, direction, level, amount, rules)
    state = _state(model, direction, level, amount, steps)
    if rules == "paper":
        if model.kind == "beta":
            step = R.eq10_beta(direction, c, model.dsigma_dalpha())
        else:
            step = R.eq10_fuzzy(direction, c)
        adapted = _refit(model, new, lambda s: step(s * f), spec, rules, state)
        return Update(adapted, new, new - value, clipped)
    centre = R.toward(direction, model.center, new)
    if model.kind == "beta":
        adapted = _accuracy_beta(model, spec, centre, direction, c, state)
    else:
        cap = R.spread_cap(model, spec)

        def spread(s: float) -> float:
            lo, hi = R.spread_bounds(direction, s, cap, spec.floor)
            return min(max(R.eq10_fuzzy(direction, c)(s), lo), hi)
        adapted = model.refit(centre, spread, **state)
    return Update(adapted, new, new - value, clipped)


def _accuracy_beta(model: Beta, spec: ParamSpec, centre: float, direction: int, c: float,
                   state: dict[str, Any]) -> Beta:
    """Default-rules accuracy feedback on a beta: mean `centre` (never the wrong way), sigma by the
    concentration form of eq. (10), held inside [floor, cap] and under sigma_max(mean); in integer mode
    only the integer (alpha, beta) that keep both directions are candidates (else nothing changes)."""
    s0, m0 = model.dispersion, model.center
    m_lo, m_hi = mean_range(1.1 * spec.floor)            # a mean at the very edge would force sigma under the floor
    centre = R.toward(direction, m0, min(max(centre, m_lo), m_hi))
    lo, hi = R.spread_bounds(direction, s0, R.spread_cap(model, spec), spec.floor)
    feasible = sigma_max(min(max(centre, 1e-9), 1 - 1e-9)) * (1 - 1e-9)
    hi = min(hi, feasible)
    lo = min(lo, hi)
    s = min(max(R.eq10_beta_adaptive(direction, c, s0, model.alpha + model.beta), lo), hi)
    st = {"prior": model.prior, **state}
    if not model.integer:
        a, b = solve_real(centre, s)
        return Beta(a, b, False, **st)
    eps = 1e-12

    def keeps_directions(means, sig):
        return (direction * (means - m0) >= -eps) & (sig >= lo * (1 - 1e-9)) & (sig <= hi * (1 + 1e-9))

    ab = solve_integer(centre, s, spec.floor, keeps_directions)
    if ab is None:
        ab = solve_integer(centre, s, spec.floor, lambda means, sig: direction * (means - m0) >= -eps)
    a, b = ab if ab is not None else (model.alpha, model.beta)
    return Beta(a, b, True, **st)


def approve(model, spec: ParamSpec, value: float, rules: str = "adaptive", reinforce: bool = True) -> Update:
    """"OK": centre / mean = the value just executed, dispersion shrinks by the rule (the paper's
    suggestion, left out of its real-time system; reinforce=False leaves the model unchanged).
    The approval is counted: a taught parameter is used at its centre (see choose.value_to_use)."""
    check_rules(rules)
    value = _check(value, None, 0, None)
    new, clipped = spec.clip(value)
    if not reinforce:
        return Update(model, new, 0.0, clipped)
    state = {"streak": 0, "approvals": model.approvals + 1, "last_level": None}
    adapted = _refit(model, new, R.shrink(spec, rules), spec, rules, state)
    return Update(adapted, new, 0.0, clipped)


def _refit(model, center: float, spread, spec: ParamSpec, rules: str, state: dict):
    if model.kind == "beta":
        s_min = spec.floor if rules == "adaptive" else 0.0
        return model.refit(center, spread, s_min=s_min, **state)
    return model.refit(center, spread, **state)
