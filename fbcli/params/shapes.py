"""Shape functions L, R of L-R fuzzy numbers (eq. 6): L(0) = 1, non-increasing on [0, inf)."""
from __future__ import annotations

import math
from enum import Enum

import numpy as np

#: The sampler's interval stops where a function falls below M e^-TAIL: 18 is +-6 sigma for a Gaussian
#: (mass left out 2e-9), for e^-t a mass of 1.5e-8.
TAIL = 18.0


class Shape(str, Enum):
    """The four shapes: linear max(0, 1-t) (the triangular case), quadratic max(0, 1-t^2), e^-t, e^-t^2."""

    LINEAR = "linear"
    QUADRATIC = "quadratic"
    EXPONENTIAL = "exponential"
    GAUSSIAN = "gaussian"

    def __call__(self, t):
        """L(t) for t >= 0 (scalar or array)."""
        if isinstance(t, np.ndarray):
            if self is Shape.LINEAR:
                return np.maximum(0.0, 1.0 - t)
            if self is Shape.QUADRATIC:
                return np.maximum(0.0, 1.0 - t * t)
            if self is Shape.EXPONENTIAL:
                return np.exp(-t)
            return np.exp(-t * t)
        t = float(t)
        if self is Shape.LINEAR:
            return max(0.0, 1.0 - t)
        if self is Shape.QUADRATIC:
            return max(0.0, 1.0 - t * t)
        if self is Shape.EXPONENTIAL:
            return math.exp(-t)
        return math.exp(-t * t)

    @property
    def reach(self) -> float:
        """t beyond which L(t) = 0 (or < e^-TAIL): the support in units of the spread."""
        return {Shape.LINEAR: 1.0, Shape.QUADRATIC: 1.0, Shape.EXPONENTIAL: TAIL,
                Shape.GAUSSIAN: math.sqrt(TAIL)}[self]

    def integral(self, u: float) -> float:
        """Integral of L(t) dt over [0, u], u >= 0 (analytic)."""
        if self is Shape.LINEAR:
            u = min(u, 1.0)
            return u - u * u / 2.0
        if self is Shape.QUADRATIC:
            u = min(u, 1.0)
            return u - u ** 3 / 3.0
        if self is Shape.EXPONENTIAL:
            return -math.expm1(-u)
        return math.sqrt(math.pi) / 2.0 * math.erf(u)

    @property
    def moments(self) -> tuple[float, float, float]:
        """(m0, m1, m2): integrals of L(t), t L(t), t^2 L(t) over [0, inf)."""
        sp = math.sqrt(math.pi)
        return {Shape.LINEAR: (0.5, 1.0 / 6.0, 1.0 / 12.0), Shape.QUADRATIC: (2.0 / 3.0, 0.25, 2.0 / 15.0),
                Shape.EXPONENTIAL: (1.0, 1.0, 2.0), Shape.GAUSSIAN: (sp / 2.0, 0.5, sp / 4.0)}[self]

    @property
    def sigma_per_spread(self) -> float:
        """Standard deviation of the symmetric membership of unit spread, read as a density."""
        m0, _, m2 = self.moments
        return math.sqrt(m2 / m0)
