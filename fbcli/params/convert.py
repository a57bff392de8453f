"""Switching a parameter between the families: centre = mean, spread from sigma."""
from __future__ import annotations

from fbcli.domain import FAMILIES
from fbcli.errors import ParamError
from fbcli.params.beta import Beta
from fbcli.params.fuzzy import FuzzyLR
from fbcli.params.shapes import Shape



def family_of(model) -> str:
    """"beta" or "fuzzy" (any membership function)."""
    return "beta" if model.kind == "beta" else "fuzzy"


def convert(model, family: str, *, integer: bool = True, shape: Shape = Shape.LINEAR):
    """The model in `family`. To beta: mean = the fuzzy centre, sigma = the sigma of mu read as a density.
    To fuzzy: a symmetric L-R number at the mean whose membership has that sigma
    (alpha = sigma / sigma_per_spread, sqrt(6) sigma for the linear shape). Learning state carries over,
    the prior dispersion converted the same way. A model already in `family` is returned as it is."""
    if family not in FAMILIES:
        raise ParamError(f"unknown model family {family!r} (use 'fuzzy' or 'beta')",
                         f"familia de modelo desconocida {family!r} (use 'fuzzy' o 'beta')")
    if family_of(model) == family:
        return model
    if family == "beta":
        _, sigma = model.mean_sigma()
        ratio = sigma / model.dispersion
        return Beta.fit(model.center, sigma, integer, streak=model.streak, prior=model.prior * ratio)
    shape = Shape(shape)
    alpha = model.dispersion / shape.sigma_per_spread
    return FuzzyLR(model.center, alpha, alpha, shape, shape, streak=model.streak,
                   prior=model.prior / shape.sigma_per_spread)
