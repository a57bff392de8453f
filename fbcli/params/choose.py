"""Which value a task run uses: the paper's sample (III.C), or the centre once the operator taught it."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from fbcli.params.sampling import sample
from fbcli.params.spec import ParamSpec

#: Where a value came from (Turn JSON "use"): sampled by III.C, or the taught centre.
SAMPLED, TAUGHT = "sampled", "taught"


class Choice(NamedTuple):
    value: float
    use: str          # SAMPLED | TAUGHT


def value_to_use(model, spec: ParamSpec, rng: np.random.Generator, rules: str = "adaptive") -> Choice:
    """The value for this run, inside the spec's domain.

    rules = "adaptive": a parameter approved since its last correction (model.approvals > 0) is used at
    its centre — the value the operator said OK to — so the robot adds no noise of its own that the
    operator would have to correct; a correction sets approvals to 0 and sampling (exploring) resumes.
    rules = "paper": always the paper's rejection sampler (III.C), as the paper's experiments did.
    """
    if rules == "adaptive" and model.approvals > 0:
        return Choice(spec.clip(float(model.center))[0], TAUGHT)
    return Choice(float(sample(model, rng, within=spec.domain)), SAMPLED)
