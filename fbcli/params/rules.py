"""How a correction changes a dispersion: eq. (11) halving or eqs. (7)-(9) square root, the floor,
re-widening (rules = "adaptive"), and eq. (10) for accuracy feedback."""
from __future__ import annotations

import math
from typing import Callable

from fbcli.params.serialise import ALPHA0, SIGMA0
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


#: Default rules: a fuzzy number moves by c_i * KAPPA * alpha, so a hedge means the same distance in both
#: families (the paper's two calibrations made one: Table II's beta moved c_i sigma, Table I's fuzzy
#: number c_i alpha, about twice as far). KAPPA = sigma_0 / alpha_0 maps the defaults onto each other,
#: as convert.RHO does, so converting a model keeps how far every hedge moves. Paper rules: c_i alpha.
KAPPA = SIGMA0 / ALPHA0


def move_unit(model, direction: int, rules: str) -> float:
    """The dispersion a move multiplies (III.C.1): sigma for a beta; the spread on the side of the move
    for a fuzzy number, times KAPPA under the default rules."""
    s = model.side_spread(direction)
    return s * KAPPA if (rules == "adaptive" and model.kind != "beta") else s


def widen(side: float, f: float) -> Callable[[float], float]:
    """Re-widening applied to every spread of a model: the moving side's spread `side` becomes
    side * f; another spread s is widened by the same factor but never past side * f (nor narrowed),
    so an asymmetric model's wide side does not blow up when its narrow side is widened."""
    target = side * f
    return lambda s: min(s * f, max(s, target))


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


# ---------------------------------------------------------------- accuracy feedback, default rules

def eq10_beta_adaptive(direction: int, c: float, sigma: float, nu: float) -> float:
    """Eq. (10) as a gradient step with respect to the concentration nu = alpha + beta at a fixed mean:
    sigma + direction * c * GAIN_BETA * |d sigma / d nu|, |d sigma / d nu| = sigma / (2 (nu + 1)).

    At alpha = beta = 10 this is the literal step (c_i / 4 of sigma); unlike d sigma / d alpha it does
    not vanish near a mean of 1/3 nor change sign with the mean, so "more slowly" always narrows.
    Never below sigma / K."""
    step = c * GAIN_BETA * sigma / (2.0 * (nu + 1.0))
    return max(sigma + direction * step, sigma / K)


def spread_cap(model, spec: ParamSpec) -> float:
    """The widest spread accuracy feedback may reach under the default rules: K times the prior
    dispersion (the one the model was created with), and never more than the domain's width."""
    d0, d1 = spec.domain
    return min(K * max(model.prior, spec.floor), d1 - d0)


def toward(direction: int, old: float, new: float) -> float:
    """`new` if it lies on the asked side of `old` (or equals it), else `old`: never the wrong way."""
    return new if direction * (new - old) >= 0.0 else old


def spread_bounds(direction: int, s: float, cap: float, floor: float) -> tuple[float, float]:
    """Where a spread may land after an accuracy correction: up (or held) for an increase, down (or
    held) for a decrease, inside [floor, cap] (the bounded range wins over the direction)."""
    if direction > 0:
        lo, hi = min(max(s, floor), cap), cap
    else:
        lo, hi = min(floor, cap), min(max(s, floor), cap)
    return lo, hi


# ---------------------------------------------------------------- learned hedge steps

#: One repeat multiplies the judged constant by this; one reversal divides it.
STEP_GAIN = 1.15
#: A learned c_i stays within (c_{i-1} c_i)^... : at most this fraction of the way (on a log scale) to
#: each neighbour, so c_1 < c_2 < ... < c_5 holds for any history (eq. 5).
STEP_REACH = 0.45


def step_bounds(constants: tuple[float, ...]) -> list[tuple[float, float]]:
    """[lo, hi] of each learned c_i: STEP_REACH of the log-distance to each neighbour (the end levels
    mirror their one neighbour), so the intervals are disjoint and ordered."""
    c = constants
    out = []
    for i, ci in enumerate(c):
        below = c[i - 1] if i > 0 else ci * ci / c[1]
        above = c[i + 1] if i + 1 < len(c) else ci * ci / c[-2]
        out.append((ci * (below / ci) ** STEP_REACH, ci * (above / ci) ** STEP_REACH))
    return out


def learned_steps(model, spec: ParamSpec, direction: int, rules: str) -> tuple[float, ...] | None:
    """The paper's "c_i determined in the learning phase", per user and parameter: a correction in the
    same direction as the last one (a repeat) says the last hedge's step was too short, a reversal
    says too long; that level's constant moves by STEP_GAIN, within `step_bounds`. rules = "paper":
    the spec's constants, unchanged (None)."""
    if rules != "adaptive":
        return model.steps
    level = model.last_level
    if level is None or model.streak == 0:
        return model.steps
    steps = list(model.steps or spec.constants)
    i = level - 1
    factor = STEP_GAIN if model.streak * direction > 0 else 1.0 / STEP_GAIN
    lo, hi = step_bounds(spec.constants)[i]
    steps[i] = min(max(steps[i] * factor, lo), hi)
    return tuple(steps)


def constant(spec: ParamSpec, steps: tuple[float, ...] | None, level: int) -> float:
    """c_level: the learned one when there are learned steps, else the spec's (eq. 5)."""
    c = spec.constant(level)
    return steps[level - 1] if steps is not None else c
