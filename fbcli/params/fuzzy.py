"""Possibilistic models: L-R fuzzy numbers (eq. 6), triangular and trapezoidal membership functions."""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Callable

import numpy as np

from fbcli.errors import ParamError
from fbcli.params.shapes import Shape
from fbcli.params.state import MAX_SPREAD, check_spread_bound, init_state, state_dict

#: No spread goes below this (eqs. 8-9 applied forever would underflow to 0 and divide by it).
MIN_SPREAD = 1e-12


def _bad(what: str, es: str) -> ParamError:
    return ParamError(what, es)


def _check_spread(name: str, v: float) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
        raise _bad(f"fuzzy spread {name} must be a number, not {v!r}",
                   f"la dispersión difusa {name} debe ser un número, no {v!r}")
    v = float(v)
    if not (math.isfinite(v) and v > 0):
        raise _bad(f"fuzzy spread {name} must be a positive number, not {v}",
                   f"la dispersión difusa {name} debe ser un número positivo, no {v}")
    check_spread_bound(f"fuzzy spread {name}", v)
    return v


def _bounded(s: float) -> float:
    """A spread a refit may produce: at least MIN_SPREAD, at most MAX_SPREAD (eq. 10 read literally, as
    --rules paper does, would otherwise grow it without bound)."""
    return min(max(s, MIN_SPREAD), MAX_SPREAD)


def _check_center(c: float) -> float:
    if isinstance(c, bool) or not isinstance(c, (int, float, np.floating, np.integer)):
        raise _bad(f"centre must be a number, not {c!r}", f"el centro debe ser un número, no {c!r}")
    c = float(c)
    if not math.isfinite(c):
        raise _bad(f"centre must be finite, not {c}", f"el centro debe ser finito, no {c}")
    return c


class _Fuzzy:
    """What every membership function shares; subclasses give `_half`, `_half_integral`, `_half_moments`."""

    center: float
    streak: int
    prior: float

    # --- per kind -----------------------------------------------------------------------------
    def spreads(self) -> tuple[float, float]:  # pragma: no cover - abstract
        raise NotImplementedError

    def _half(self, side: int, dist):  # pragma: no cover - abstract
        raise NotImplementedError

    def _half_integral(self, side: int, dist: float) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def _half_moments(self, side: int) -> tuple[float, float, float]:  # pragma: no cover - abstract
        raise NotImplementedError

    def _reach(self, side: int) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def refit(self, center: float, spread: Callable[[float], float], **state: Any) -> "_Fuzzy":
        """A copy with this centre and every spread s replaced by spread(s) (eqs. 8-9 or eq. 11)."""
        raise NotImplementedError  # pragma: no cover

    # --- shared -----------------------------------------------------------------------------------
    @property
    def dispersion(self) -> float:
        """Mean of the left and right spreads (centre-to-extreme distances)."""
        lo, hi = self.spreads()
        return 0.5 * (lo + hi)

    def side_spread(self, direction: int) -> float:
        """The spread on the side of a move: alpha_R (or right extreme) for +1, alpha_L for -1."""
        lo, hi = self.spreads()
        return hi if direction > 0 else lo

    def density(self, x):
        """Membership mu(x) in [0, 1], mu(centre) = 1 (eq. 6); vectorised over arrays."""
        c = self.center
        if isinstance(x, np.ndarray) or isinstance(x, (list, tuple)):
            x = np.asarray(x, dtype=float)
            d = x - c
            with np.errstate(invalid="ignore"):
                out = np.where(d <= 0, self._half(-1, np.abs(np.minimum(d, 0.0))),
                               self._half(1, np.maximum(d, 0.0)))
            return out
        d = float(x) - c
        return float(self._half(-1, -d)) if d <= 0 else float(self._half(1, d))

    @property
    def sup(self) -> float:
        """Supremum M of a membership function: 1, at the centre."""
        return 1.0

    def support(self) -> tuple[float, float]:
        """Where mu > 0 (or >= e^-TAIL, TAIL = 18, for the unbounded shapes), on the real line."""
        return self.center - self._reach(-1), self.center + self._reach(1)

    def mass(self, lo: float = 0.0, hi: float = 1.0) -> float:
        """Integral of mu over [lo, hi] (analytic), the normaliser of mu read as a density."""
        c = self.center
        m = 0.0
        if lo < c:
            m += self._half_integral(-1, c - lo) - (self._half_integral(-1, c - hi) if hi < c else 0.0)
        if hi > c:
            m += self._half_integral(1, hi - c) - (self._half_integral(1, lo - c) if lo > c else 0.0)
        return m

    def mean_sigma(self) -> tuple[float, float]:
        """Mean and standard deviation of mu read as a density on the real line (analytic moments)."""
        l0, l1, l2 = self._half_moments(-1)
        r0, r1, r2 = self._half_moments(1)
        m0 = l0 + r0
        m1 = (r1 - l1) / m0
        var = max((l2 + r2) / m0 - m1 * m1, 0.0)
        return self.center + m1, math.sqrt(var)

    def with_state(self, **state: Any) -> "_Fuzzy":
        return replace(self, **state)


def _lr_half(shape: Shape, spread: float, dist):
    return shape(dist / spread)


@dataclass(frozen=True)
class FuzzyLR(_Fuzzy):
    """L-R fuzzy number f(x; a, alpha_L, alpha_R)_LR (eq. 6): L((a-x)/alpha_L) left of a, R((x-a)/alpha_R) right."""

    center: float
    alpha_l: float
    alpha_r: float
    left: Shape = Shape.LINEAR
    right: Shape = Shape.LINEAR
    streak: int = 0
    prior: float = 0.0
    approvals: int = 0
    steps: tuple[float, ...] | None = None
    last_level: int | None = None
    kind: str = field(default="fuzzy-lr", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _check_center(self.center))
        object.__setattr__(self, "alpha_l", _check_spread("alpha_L", self.alpha_l))
        object.__setattr__(self, "alpha_r", _check_spread("alpha_R", self.alpha_r))
        object.__setattr__(self, "left", Shape(self.left))
        object.__setattr__(self, "right", Shape(self.right))
        init_state(self, self.dispersion)

    def spreads(self) -> tuple[float, float]:
        return self.alpha_l, self.alpha_r

    def _half(self, side: int, dist):
        return self.right(dist / self.alpha_r) if side > 0 else self.left(dist / self.alpha_l)

    def _half_integral(self, side: int, dist: float) -> float:
        s, sh = (self.alpha_r, self.right) if side > 0 else (self.alpha_l, self.left)
        return s * sh.integral(max(dist, 0.0) / s)

    def _half_moments(self, side: int) -> tuple[float, float, float]:
        s, sh = (self.alpha_r, self.right) if side > 0 else (self.alpha_l, self.left)
        m0, m1, m2 = sh.moments
        return s * m0, s * s * m1, s ** 3 * m2

    def _reach(self, side: int) -> float:
        return self.alpha_r * self.right.reach if side > 0 else self.alpha_l * self.left.reach

    def refit(self, center: float, spread: Callable[[float], float], **state: Any) -> "FuzzyLR":
        return replace(self, center=center, alpha_l=_bounded(spread(self.alpha_l)),
                       alpha_r=_bounded(spread(self.alpha_r)), **state)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "center": self.center, "alpha_l": self.alpha_l, "alpha_r": self.alpha_r,
                "left": self.left.value, "right": self.right.value, **state_dict(self)}


@dataclass(frozen=True)
class Triangular(_Fuzzy):
    """Triangle with apex at `center` and feet `left` below and `right` above it (the dispersions)."""

    center: float
    left: float
    right: float
    streak: int = 0
    prior: float = 0.0
    approvals: int = 0
    steps: tuple[float, ...] | None = None
    last_level: int | None = None
    kind: str = field(default="triangular", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _check_center(self.center))
        object.__setattr__(self, "left", _check_spread("left", self.left))
        object.__setattr__(self, "right", _check_spread("right", self.right))
        init_state(self, self.dispersion)

    def spreads(self) -> tuple[float, float]:
        return self.left, self.right

    def _half(self, side: int, dist):
        return Shape.LINEAR(dist / (self.right if side > 0 else self.left))

    def _half_integral(self, side: int, dist: float) -> float:
        s = self.right if side > 0 else self.left
        return s * Shape.LINEAR.integral(max(dist, 0.0) / s)

    def _half_moments(self, side: int) -> tuple[float, float, float]:
        s = self.right if side > 0 else self.left
        return s / 2.0, s * s / 6.0, s ** 3 / 12.0

    def _reach(self, side: int) -> float:
        return self.right if side > 0 else self.left

    def refit(self, center: float, spread: Callable[[float], float], **state: Any) -> "Triangular":
        return replace(self, center=center, left=_bounded(spread(self.left)),
                       right=_bounded(spread(self.right)), **state)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "center": self.center, "left": self.left, "right": self.right,
                **state_dict(self)}


@dataclass(frozen=True)
class Trapezoidal(_Fuzzy):
    """Trapezoid: mu = 1 on [center - core_left, center + core_right], falling linearly to 0 at
    center - left and center + right (left, right: the centre-to-extreme dispersions; core < spread)."""

    center: float
    left: float
    right: float
    core_left: float
    core_right: float
    streak: int = 0
    prior: float = 0.0
    approvals: int = 0
    steps: tuple[float, ...] | None = None
    last_level: int | None = None
    kind: str = field(default="trapezoidal", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "center", _check_center(self.center))
        object.__setattr__(self, "left", _check_spread("left", self.left))
        object.__setattr__(self, "right", _check_spread("right", self.right))
        for name in ("core_left", "core_right"):
            v = float(getattr(self, name))
            spread = self.left if name == "core_left" else self.right
            if not (math.isfinite(v) and 0.0 <= v < spread):
                raise _bad(f"trapezoid {name} must be in [0, spread), not {v}",
                           f"el {name} del trapecio debe estar en [0, dispersión), no {v}")
            object.__setattr__(self, name, v)
        init_state(self, self.dispersion)

    def spreads(self) -> tuple[float, float]:
        return self.left, self.right

    def _sides(self, side: int) -> tuple[float, float]:
        return (self.right, self.core_right) if side > 0 else (self.left, self.core_left)

    def _half(self, side: int, dist):
        s, c = self._sides(side)
        r = (s - dist) / (s - c)
        if isinstance(r, np.ndarray):
            return np.clip(r, 0.0, 1.0)
        return min(1.0, max(0.0, float(r)))

    def _half_integral(self, side: int, dist: float) -> float:
        s, c = self._sides(side)
        u = min(max(dist, 0.0), s)
        if u <= c:
            return u
        return c + ((s - c) ** 2 - (s - u) ** 2) / (2.0 * (s - c))

    def _half_moments(self, side: int) -> tuple[float, float, float]:
        s, c = self._sides(side)
        w = s - c
        m0 = c + w / 2.0
        m1 = c * c / 2.0 + (s * (s * s - c * c) / 2.0 - (s ** 3 - c ** 3) / 3.0) / w
        m2 = c ** 3 / 3.0 + (s * (s ** 3 - c ** 3) / 3.0 - (s ** 4 - c ** 4) / 4.0) / w
        return m0, m1, m2

    def _reach(self, side: int) -> float:
        return self.right if side > 0 else self.left

    def refit(self, center: float, spread: Callable[[float], float], **state: Any) -> "Trapezoidal":
        left, right = _bounded(spread(self.left)), _bounded(spread(self.right))
        return replace(self, center=center, left=left, right=right, core_left=self.core_left * left / self.left,
                       core_right=self.core_right * right / self.right, **state)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "center": self.center, "left": self.left, "right": self.right,
                "core_left": self.core_left, "core_right": self.core_right,
                **state_dict(self)}
