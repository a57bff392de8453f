"""How a correction changes a dispersion: eq. (11) halving or eqs. (7)-(9) square root, the floor,
re-widening (rules = "adaptive"), and eq. (10) for accuracy feedback."""
from __future__ import annotations

import math
from typing import Callable

from fbcli.params.spec import K, ParamSpec

#: Re-widening never multiplies the moving spread by more than K ** MAX_REWIDEN.
MAX_REWIDEN = 3
#: Eq. (10) gain for fuzzy numbers: a level-c_i correction changes each spread by c_i * GAIN_FUZZY of it.
GAIN_FUZZY = 0.25
#: Eq. (10) gain k for beta: step = c_i * GAIN_BETA * |d sigma / d alpha|; at the paper's initial
#: alpha = beta = 10, |d sigma / d alpha| = sigma / 42, so a step is c_i / 4 of sigma, as for fuzzy.
GAIN_BETA = 10.5


def shrink(spec: ParamSpec, rules: str) -> Callable[[float], float]:
    """The dispersion after a correction or approval.

    "halve": eq. (11) with k = 2, s -> s / 2. "sqrt": eqs. (7)-(9), s -> sqrt(s) in the spec's world
    units (it shrinks only above one world unit; below, it holds instead of widening).
    rules = "adaptive" adds the floor: never below spec.floor.
    """
    span = abs(spec.span)
    if spec.shrink == "sqrt":
        def base(s: float) -> float:
            w = s * span
            return math.sqrt(w) / span if w > 1.0 else s
    else:
        def base(s: float) -> float:
            return s / K
    if rules == "adaptive":
        return lambda s: max(base(s), spec.floor)
    return base


def move_factor(model, spec: ParamSpec, direction: int, level: int | None, rules: str) -> float:
    """Re-widening (rules = "adaptive"): how much to widen the spread before a move.

    A correction in the same direction as the last one means the last move fell short: widen by
    K per repetition (at most K ** MAX_REWIDEN), never past the prior dispersion. A big move
    (level >= 4) as the first correction after an approval (streak 0) means the operator changed
    their mind: at least the prior dispersion. Right after a reversal nothing widens: the target
    is bracketed, so the dispersion shrinks. Never below the floor. rules = "paper": 1.
    """
    if rules != "adaptive":
        return 1.0
    s = model.side_spread(direction)
    wide = max(model.prior, spec.floor)
    target = s
    if model.streak * direction > 0:
        target = min(s * K ** min(abs(model.streak), MAX_REWIDEN), max(wide, s))
    if level is not None and level >= 4 and model.streak == 0:
        target = max(target, wide)
    target = max(target, spec.floor)
    return target / s


def next_streak(streak: int, direction: int) -> int:
    """Signed count of consecutive corrections in the same direction."""
    return streak + direction if streak * direction > 0 else direction


def eq10_fuzzy(direction: int, c: float) -> Callable[[float], float]:
    """Eq. (10) for a fuzzy spread: s -> s + direction * c * GAIN_FUZZY * s (never below s / K)."""
    return lambda s: max(s * (1.0 + direction * c * GAIN_FUZZY), s / K)


def eq10_beta(direction: int, c: float, dsig: float) -> Callable[[float], float]:
    """Eq. (10) for beta: sigma -> sigma + direction * c * GAIN_BETA * |d sigma / d alpha|
    (never below sigma / K)."""
    step = c * GAIN_BETA * abs(dsig)
    return lambda s: max(s + direction * step, s / K)
