"""Models to and from small JSON dicts (the task database's form), and the paper's default models."""
from __future__ import annotations

from typing import Any, Union

from fbcli.errors import ParamError
from fbcli.params.beta import Beta, sigma_of
from fbcli.params.fuzzy import FuzzyLR, Trapezoidal, Triangular
from fbcli.params.shapes import Shape

Model = Union[FuzzyLR, Triangular, Trapezoidal, Beta]
KINDS: dict[str, type] = {"fuzzy-lr": FuzzyLR, "triangular": Triangular, "trapezoidal": Trapezoidal, "beta": Beta}

#: The paper's initial beta: alpha = beta = 10 (section IV); its sigma (eq. 4) is 0.1091.
PAPER_AB = 10
SIGMA0 = sigma_of(PAPER_AB, PAPER_AB)
#: The initial L-R spread: Table I's first row moved 0.225 for "more to the right" (c_3 = 1) from 0.5.
#: Its triangle's sigma, 0.225 / sqrt(6) = 0.092, is within 16 % of the beta's 0.109.
ALPHA0 = 0.225


def model_from_dict(d: dict[str, Any]) -> Model:
    """Inverse of `Model.to_dict()`; raises ParamError for anything else."""
    if not isinstance(d, dict) or d.get("kind") not in KINDS:
        kind = d.get("kind") if isinstance(d, dict) else None
        raise ParamError(f"not a parameter model (kind {kind!r})", f"no es un modelo de parámetro (tipo {kind!r})")
    fields = {k: v for k, v in d.items() if k != "kind"}
    try:
        model = KINDS[d["kind"]](**fields)
    except ParamError as e:
        raise ParamError(f"bad {d['kind']} model: {e.message('en')}",
                         f"modelo {d['kind']} incorrecto: {e.message('es')}") from None
    except (TypeError, ValueError, OverflowError) as e:
        raise ParamError(f"bad {d['kind']} model: {e}", f"modelo {d['kind']} incorrecto: {e}") from None
    if not 0.0 <= model.center <= 1.0:
        raise ParamError(f"bad {d['kind']} model: its centre {model.center:g} is outside [0, 1]",
                         f"modelo {d['kind']} incorrecto: su centro {model.center:g} está fuera de [0, 1]")
    return model


def new_model(family: str, center: float = 0.5, dispersion: float | None = None, *,
              integer: bool = True, shape: Shape = Shape.LINEAR) -> Model:
    """A parameter's first model.

    beta: alpha = beta = 10 at 0.5 (the paper); at another centre, the integer (or real) alpha, beta
    with that mean and the same sigma 0.109; `dispersion` gives sigma. fuzzy: a symmetric L-R number,
    alpha_L = alpha_R = ALPHA0 = 0.225 (Table I; for another shape, the alpha with the linear one's
    sigma); `dispersion` gives alpha directly.
    """
    if not 0.0 <= float(center) <= 1.0:
        raise ParamError(f"centre must be in [0, 1], not {center}", f"el centro debe estar en [0, 1], no {center}")
    if dispersion is not None and not (float(dispersion) > 0):
        raise ParamError(f"dispersion must be positive, not {dispersion}",
                         f"la dispersión debe ser positiva, no {dispersion}")
    if family == "beta":
        if dispersion is None and center == 0.5:
            return Beta(PAPER_AB, PAPER_AB, integer) if integer else Beta(10.0, 10.0, False)
        return Beta.fit(float(center), SIGMA0 if dispersion is None else float(dispersion), integer)
    if family == "fuzzy":
        shape = Shape(shape)
        sig = ALPHA0 * Shape.LINEAR.sigma_per_spread
        a = sig / shape.sigma_per_spread if dispersion is None else float(dispersion)
        return FuzzyLR(float(center), a, a, shape, shape)
    raise ParamError(f"unknown model family {family!r} (use 'fuzzy' or 'beta')",
                     f"familia de modelo desconocida «{family}» (usa «fuzzy» o «beta»)")
