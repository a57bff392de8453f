"""A simulated operator for the learning benchmark: a hidden target, hedges picked by the size of the error."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fbcli.params.choose import value_to_use
from fbcli.params.feedback import approve, position_feedback
from fbcli.params.pool import pool
from fbcli.params.serialise import new_model
from fbcli.params.spec import ParamSpec

#: What the operator means by each hedge level 1..5 (normalised units): the initial beta's moves.
NOMINAL = (0.025, 0.05, 0.1, 0.2, 0.4)
TOLERANCE = 0.02
MAX_CORRECTIONS = 40


def hedge(error: float, nominal: tuple[float, ...] = NOMINAL) -> int:
    """The level whose nominal size is nearest |error| on a log scale."""
    e = max(abs(error), 1e-12)
    return 1 + int(np.argmin([abs(math.log(e / n)) for n in nominal]))


@dataclass(frozen=True)
class Episode:
    """One task run: how many corrections until the value was within tolerance, and the model after."""

    corrections: int
    model: object
    converged: bool


def run_once(model, spec: ParamSpec, target: float, rng: np.random.Generator, rules: str,
             approval: bool = True, tol: float = TOLERANCE, nominal: tuple[float, ...] = NOMINAL) -> Episode:
    """The run's value (sampled, or the taught centre); the operator corrects until within `tol`, then
    says OK (if `approval`)."""
    x = value_to_use(model, spec, rng, rules).value
    n = 0
    while abs(target - x) > tol:
        if n >= MAX_CORRECTIONS:
            return Episode(n, model, False)
        e = target - x
        u = position_feedback(model, spec, x, 1 if e > 0 else -1, hedge(e, nominal), rules=rules)
        model, x, n = u.model, u.value, n + 1
    if approval:
        model = approve(model, spec, x, rules=rules).model
    return Episode(n, model, True)


@dataclass(frozen=True)
class Trial:
    first: int
    later_right: float
    reteach: int


def trial(model, spec: ParamSpec, target: float, moved: float, rng: np.random.Generator, rules: str,
          later: int = 10, approval: bool = True) -> Trial:
    """First run, `later` runs (share right with no correction), then the target moves to `moved`."""
    ep = run_once(model, spec, target, rng, rules, approval)
    first, model = ep.corrections, ep.model
    right = 0
    for _ in range(later):
        ep = run_once(model, spec, target, rng, rules, approval)
        right += ep.corrections == 0
        model = ep.model
    ep = run_once(model, spec, moved, rng, rules, approval)
    return Trial(first, right / later, ep.corrections)


def newcomer(family: str, spec: ParamSpec, target: float, rng: np.random.Generator, rules: str,
             teachers: int = 3, spread: float = 0.03, shared: bool = True) -> int:
    """Corrections a new operator needs on the first run after `teachers` others taught nearby targets
    (each within `spread` of `target`, as is the newcomer's): from the pooled prior when `shared`,
    else from the library default."""
    taught = [run_once(new_model(family), spec, target + float(rng.uniform(-spread, spread)), rng, rules).model
              for _ in range(teachers)]
    default = new_model(family)
    pooled = pool(taught, spec, family, default) if shared else None
    model = pooled[0] if pooled else default
    return run_once(model, spec, target + float(rng.uniform(-spread, spread)), rng, rules).corrections
