"""Switching a parameter between the families: centre = mean, spread from sigma."""
from __future__ import annotations

from fbcli.domain import FAMILIES
from fbcli.errors import ParamError
from fbcli.params.beta import Beta
from fbcli.params.fuzzy import FuzzyLR
from fbcli.params.serialise import ALPHA0, SIGMA0
from fbcli.params.shapes import Shape

#: beta sigma per unit of the membership's sigma: the paper's two defaults map onto each other
#: (alpha = 0.225, a triangle of sigma 0.092 <-> alpha = beta = 10, sigma 0.109), so a converted model
#: keeps its place in its family's calibration and a hedge moves the same share of the default spread.
RHO = SIGMA0 / (ALPHA0 * Shape.LINEAR.sigma_per_spread)


def family_of(model) -> str:
    """"beta" or "fuzzy" (any membership function)."""
    return "beta" if model.kind == "beta" else "fuzzy"


def convert(model, family: str, *, integer: bool = True, shape: Shape = Shape.LINEAR):
    """The model in `family`. To beta: mean = the fuzzy centre, sigma = RHO times the sigma of mu read as
    a density. To fuzzy: a symmetric L-R number at the mean whose membership has sigma / RHO
    (alpha = sigma / (RHO sigma_per_spread)). Either default converts to the other's default and a
    round trip is the identity (exact in real mode). Learning state carries over, the prior dispersion
    converted the same way. A model already in `family` is returned as it is."""
    if family not in FAMILIES:
        raise ParamError(f"unknown model family {family!r} (use 'fuzzy' or 'beta')",
                         f"familia de modelo desconocida «{family}» (usa «fuzzy» o «beta»)")
    if family_of(model) == family:
        return model
    if family == "beta":
        _, sigma = model.mean_sigma()
        ratio = RHO * sigma / model.dispersion
        return Beta.fit(model.center, RHO * sigma, integer, **_state(model, model.prior * ratio))
    shape = Shape(shape)
    per = RHO * shape.sigma_per_spread
    alpha = model.dispersion / per
    return FuzzyLR(model.center, alpha, alpha, shape, shape, **_state(model, model.prior / per))


def _state(model, prior: float) -> dict:
    """The learning state a converted model keeps: all of it (the steps c_i multiply a dispersion that
    RHO keeps in the same place of the family's calibration)."""
    return {"streak": model.streak, "prior": prior, "approvals": model.approvals, "steps": model.steps,
            "last_level": model.last_level}
