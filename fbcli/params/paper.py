"""The paper's experiments (Tables I and II, Fig. 5) as data, and a replay of them through the rules."""
from __future__ import annotations

from dataclasses import dataclass

from fbcli.params.feedback import approve, position_feedback
from fbcli.params.spec import ParamSpec


@dataclass(frozen=True)
class Step:
    """One row: the value p the paper printed, the feedback said at p (direction, level; None = "OK")."""

    paper_p: float
    words: str
    direction: int | None
    level: int | None


#: Table I: L-R fuzzy numbers, centre 0.5. ("much more" continues the last direction: left.)
TABLE_I = (Step(0.500, "more to the right", 1, 3), Step(0.725, "much more to the right", 1, 4),
           Step(0.911, "a little more to the left", -1, 2), Step(0.886, "much more", -1, 4),
           Step(0.780, "OK", None, None))
#: Table II: beta, alpha = beta = 10. The last row (0.751 after "a little more" to the left from
#: 0.381) cannot follow from the paper's own rules: it moves right, and by more than any c_i sigma.
TABLE_II = (Step(0.500, "much more to the left", -1, 4), Step(0.300, "a little more to the right", 1, 2),
            Step(0.401, "a little more to the left", -1, 2), Step(0.381, "a little more", -1, 2),
            Step(0.751, "OK", None, None))


@dataclass(frozen=True)
class Row:
    step: Step
    p: float
    delta: float
    dispersion_before: float
    dispersion_after: float
    model: object


def replay(table, model, spec: ParamSpec, rules: str = "paper", start: float | None = None) -> list[Row]:
    """Drive `model` through a table from `start` (default: its centre); one Row per line."""
    p = model.center if start is None else start
    rows = []
    for step in table:
        before = model.dispersion
        if step.direction is None:
            u = approve(model, spec, p, rules=rules)
        else:
            u = position_feedback(model, spec, p, step.direction, step.level, rules=rules)
        rows.append(Row(step, p, u.delta, before, u.model.dispersion, u.model))
        model, p = u.model, u.value
    return rows


def fig5(model, spec: ParamSpec, moves: int = 4, level: int = 3, rules: str = "paper") -> list:
    """Fig. 5: the beta after each of `moves` corrections "more to the right" from its mean."""
    out = [model]
    p = model.center
    for _ in range(moves):
        u = position_feedback(model, spec, p, 1, level, rules=rules)
        model, p = u.model, u.value
        out.append(model)
    return out
