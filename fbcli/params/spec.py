"""ParamSpec: a task parameter's normalised domain, its linear map to world units and its rules."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from fbcli.errors import ParamError

#: c_1 < ... < c_5 of eq. (5), multiplied by the dispersion (sigma or alpha) to give a move.
DEFAULT_CONSTANTS: tuple[float, ...] = (0.25, 0.5, 1.0, 2.0, 4.0)
#: k of eq. (11): each correction divides the dispersion by K (the paper's experiments: k = 2).
K = 2.0
SHRINKS = ("halve", "sqrt")
RULES = ("adaptive", "paper")
LEVELS = (1, 2, 3, 4, 5)
DEFAULT_FLOOR = 0.01


def check_rules(rules: str) -> str:
    """Validate a `rules` argument ("adaptive" | "paper")."""
    if rules not in RULES:
        raise ParamError(f"unknown update rules {rules!r} (use 'adaptive' or 'paper')",
                         f"reglas de actualización desconocidas «{rules}» (usa «adaptive» o «paper»)")
    return rules


@dataclass(frozen=True)
class ParamSpec:
    """How one parameter is taught: world map [world_lo, world_hi] <-> [0, 1], c_1..c_5, shrink rule, floor.

    `domain` is the part of [0, 1] the parameter may take; `floor` (normalised) is the smallest
    dispersion the adaptive rules allow, tied to the task's precision.
    """

    name: str
    world_lo: float
    world_hi: float
    unit: str
    constants: tuple[float, ...] = DEFAULT_CONSTANTS
    shrink: str = "halve"
    floor: float = DEFAULT_FLOOR
    domain: tuple[float, float] = (0.0, 1.0)

    def __post_init__(self) -> None:
        object.__setattr__(self, "constants", tuple(float(c) for c in self.constants))
        object.__setattr__(self, "domain", (float(self.domain[0]), float(self.domain[1])))
        lo, hi = self.world_lo, self.world_hi
        if not (math.isfinite(lo) and math.isfinite(hi)) or hi == lo:
            raise ParamError(f"{self.name}: world range [{lo}, {hi}] is empty or not finite",
                             f"{self.name}: el rango [{lo}, {hi}] está vacío o no es finito")
        c = self.constants
        if len(c) != len(LEVELS) or any(not math.isfinite(x) or x <= 0 for x in c) \
                or any(a >= b for a, b in zip(c, c[1:])):
            raise ParamError(f"{self.name}: constants must be 5 positive numbers c1 < ... < c5 (eq. 5)",
                             f"{self.name}: las constantes deben ser 5 números positivos c1 < ... < c5 (ec. 5)")
        if self.shrink not in SHRINKS:
            raise ParamError(f"{self.name}: shrink must be 'halve' or 'sqrt', not {self.shrink!r}",
                             f"{self.name}: shrink debe ser «halve» o «sqrt», no «{self.shrink}»")
        if self.shrink == "sqrt" and abs(hi - lo) <= 1.0:
            raise ParamError(f"{self.name}: 'sqrt' (eqs. 7-9) would widen any dispersion in {self.unit}; "
                             "use 'halve' or finer units",
                             f"{self.name}: «sqrt» (ecs. 7-9) ensancharía toda dispersión en {self.unit}; "
                             "usa «halve» o unidades más finas")
        if not (0.0 <= self.floor < 0.5):
            raise ParamError(f"{self.name}: floor must be in [0, 0.5)", f"{self.name}: el suelo debe estar en [0, 0.5)")
        d0, d1 = self.domain
        if not (0.0 <= d0 < d1 <= 1.0):
            raise ParamError(f"{self.name}: domain must lie inside [0, 1]",
                             f"{self.name}: el dominio debe estar dentro de [0, 1]")

    @property
    def span(self) -> float:
        """World units per normalised unit."""
        return self.world_hi - self.world_lo

    def to_world(self, x: float) -> float:
        """Normalised value -> world units (linear map)."""
        return self.world_lo + float(x) * self.span

    def from_world(self, w: float) -> float:
        """World units -> normalised value (linear map)."""
        return (float(w) - self.world_lo) / self.span

    def constant(self, level: int) -> float:
        """c_level of eq. (5); level is 1 (very small) .. 5 (very big)."""
        if level not in LEVELS:
            raise ParamError(f"hedge level must be 1..5, not {level!r}", f"el nivel debe ser 1..5, no {level!r}")
        return self.constants[level - 1]

    def clip(self, x: float) -> tuple[float, bool]:
        """x kept inside the domain; True when it had to stop at an edge."""
        lo, hi = self.domain
        if x < lo:
            return lo, True
        if x > hi:
            return hi, True
        return float(x), False

    def at_edge(self, x: float, direction: int, tol: float = 1e-4) -> bool:
        """True when x is at the domain's edge on the side `direction` points to (within `tol`,
        normalised): a correction that way can change nothing."""
        lo, hi = self.domain
        return x >= hi - tol if direction > 0 else x <= lo + tol

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "world_lo": self.world_lo, "world_hi": self.world_hi, "unit": self.unit,
                "constants": list(self.constants), "shrink": self.shrink, "floor": self.floor,
                "domain": list(self.domain)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "ParamSpec":
        """Inverse of `to_dict`; also reads the seed library's form ("world": [lo, hi], no name)."""
        try:
            if "world_lo" in d:
                lo, hi = d["world_lo"], d["world_hi"]
            else:
                lo, hi = d["world"]
            kw: dict[str, Any] = {}
            for key in ("constants", "shrink", "floor", "domain"):
                if d.get(key) is not None:
                    kw[key] = tuple(d[key]) if key in ("constants", "domain") else d[key]
            return cls(str(d.get("name", "")), float(lo), float(hi), str(d.get("unit", "")), **kw)
        except (KeyError, TypeError, ValueError) as e:
            raise ParamError(f"not a parameter spec: {e}", f"no es una especificación de parámetro: {e}") from None
