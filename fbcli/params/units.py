"""Quantitative amounts ("3 cm", "20 %") turned into a normalised move through a ParamSpec."""
from __future__ import annotations

import math

from fbcli.domain import LENGTH_UNITS, UNITS  # noqa: F401  (UNITS: re-exported)
from fbcli.errors import ParamError
from fbcli.params.spec import ParamSpec

#: Metres per length unit (amounts and spec units alike).
LENGTHS = dict(zip(LENGTH_UNITS, (1e-3, 1e-2, 1.0)))


def amount_to_delta(spec: ParamSpec, value: float, amount: tuple[float, str]) -> float:
    """|move| in normalised units: a length moves by exactly that world distance (the spec's unit must
    be a length); "%" is relative to the current world value to_world(value)."""
    try:
        size, unit = float(amount[0]), str(amount[1])
    except (TypeError, ValueError, IndexError):
        raise ParamError(f"not an amount: {amount!r}", f"no es una cantidad: {amount!r}") from None
    if not math.isfinite(size) or size < 0:
        raise ParamError(f"an amount must be a positive number, not {size}",
                         f"una cantidad debe ser un número positivo, no {size}")
    if unit == "%":
        return abs(spec.to_world(value)) * size / 100.0 / abs(spec.span)
    if unit not in LENGTHS:
        raise ParamError(f"unknown unit {unit!r} (use mm, cm, m or %)",
                         f"unidad desconocida {unit!r} (usa mm, cm, m o %)")
    if spec.unit not in LENGTHS:
        raise ParamError(f"{spec.name} is measured in {spec.unit}, not a length: cannot move it by {size:g} {unit}",
                         f"{spec.name} se mide en {spec.unit}, no es una longitud: no se puede mover {size:g} {unit}")
    world = size * LENGTHS[unit] / LENGTHS[spec.unit]
    return world / abs(spec.span)
