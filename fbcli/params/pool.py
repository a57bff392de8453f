"""A newcomer's first model from what other operators of the same database taught (a pooled prior)."""
from __future__ import annotations

import math
from typing import Iterable

from fbcli.params.convert import convert, family_of
from fbcli.params.serialise import new_model
from fbcli.params.shapes import Shape
from fbcli.params.spec import K, ParamSpec


def pool(models: Iterable, spec: ParamSpec, family: str, default) -> tuple[object, int] | None:
    """The pooled prior of other users' learned models of one task key, and how many were pooled.

    Each model is first put in `family` (convert). Centre: the mean of their centres weighted by how
    taught each is (1 + approvals). Dispersion: sqrt(weighted mean of their dispersions^2 + the
    weighted variance of their centres, in the family's spread units) — their own spread plus their
    disagreement — never narrower than half of `default`'s (the library's first model, which the pool
    replaces: a few operators who agree say little about how far the next one's target lies, and a
    taught start is used at its centre, so the spread sets only how far the newcomer's words move it),
    nor than the floor, never wider than `default`'s.
    When every pooled model was taught (approved since its last correction) and they agree within
    that dispersion, the pooled model counts as taught: the newcomer starts at the lab's value.
    None when there is nothing to pool.
    """
    ms = [convert(m, family) if family_of(m) != family else m for m in models]
    if not ms:
        return None
    w = [1.0 + m.approvals for m in ms]
    total = sum(w)
    centre = sum(wi * m.center for wi, m in zip(w, ms)) / total
    spread2 = sum(wi * m.dispersion ** 2 for wi, m in zip(w, ms)) / total
    disagree2 = sum(wi * (m.center - centre) ** 2 for wi, m in zip(w, ms)) / total
    per = 1.0 if family == "beta" else 1.0 / Shape.LINEAR.sigma_per_spread   # sigma -> a triangle's alpha
    top = default.dispersion
    d = min(max(math.sqrt(spread2 + per * per * disagree2), top / K, spec.floor), top)
    centre = spec.clip(centre)[0]
    taught = all(m.approvals > 0 for m in ms) and per * math.sqrt(disagree2) <= d
    model = new_model(family, center=centre, dispersion=d,
                      integer=getattr(default, "integer", True))
    model = model.with_state(prior=default.prior, approvals=1 if taught else 0)
    return model, len(ms)
