"""Stochastic model: the beta distribution (eqs. 1-4), and the solution of eqs. (11)-(12) for alpha, beta."""
from __future__ import annotations

import math
from functools import cached_property, lru_cache
from dataclasses import dataclass, field, replace
from typing import Any, Callable

import numpy as np

from fbcli.errors import ParamError
from fbcli.params.shapes import TAIL
from fbcli.params.state import init_state, state_dict

#: alpha + beta never exceeds this (sigma >= ~1.6e-5 at the mean 0.5, ~12 halvings of the initial
#: 0.109): keeps log-gamma differences accurate to ~1e-6 and every number finite.
NU_MAX = 1e9
#: alpha, beta >= 1 (integer or real): the density stays bounded, so the sampler's M is finite.
AB_MIN = 1.0
#: Half-width of the integer search window around the real alpha + beta.
WINDOW = 64


def mean_of(a: float, b: float) -> float:
    """Eq. (3): mean = alpha / (alpha + beta)."""
    return a / (a + b)


def sigma_of(a: float, b: float) -> float:
    """Eq. (4): sigma = sqrt(alpha beta / ((alpha + beta)^2 (alpha + beta + 1)))."""
    s = a + b
    return math.sqrt(a * b / (s * s * (s + 1.0)))


def dsigma_dalpha(a: float, b: float) -> float:
    """Analytic d sigma / d alpha of eq. (4) at fixed beta (used by eq. 10):
    sigma / 2 * (1/alpha - 2/(alpha+beta) - 1/(alpha+beta+1))."""
    s = a + b
    return 0.5 * sigma_of(a, b) * (1.0 / a - 2.0 / s - 1.0 / (s + 1.0))


def log_norm(a: float, b: float) -> float:
    """log of g(alpha+beta) / (g(alpha) g(beta)) in eq. (1), g the gamma function of eq. (2), via log-gamma."""
    return math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)


def sigma_max(m: float) -> float:
    """Largest sigma a beta with mean m can have with alpha, beta >= 1."""
    nu = max(AB_MIN / m, AB_MIN / (1.0 - m))
    return math.sqrt(m * (1.0 - m) / (nu + 1.0))


@lru_cache(maxsize=256)
def mean_range(s: float) -> tuple[float, float]:
    """The means a beta with alpha, beta >= 1 can have with sigma s: [m, 1 - m], sigma_max(m) = s."""
    if s <= 0.0:
        return 0.0, 1.0
    if sigma_max(0.5) < s:
        return 0.5, 0.5
    far, _ = bisect(lambda m: sigma_max(m) >= s, 0.5, 1e-12, 80)
    return far, 1.0 - far


def bisect(holds: Callable[[float], bool], inside: float, outside: float, steps: int) -> tuple[float, float]:
    """The boundary of where `holds` is true, between `inside` (true) and `outside` (false), after `steps`
    halvings: the last (inside, outside) pair."""
    for _ in range(steps):
        mid = 0.5 * (inside + outside)
        if holds(mid):
            inside = mid
        else:
            outside = mid
    return inside, outside


def _feasible(m: float, s: float) -> tuple[float, float]:
    """(m, s) moved to the nearest pair reachable with alpha, beta >= 1 and alpha + beta <= NU_MAX.

    sigma is kept when it can be; at the domain's edges eq. (12) has no solution (the mean of a
    beta with alpha, beta >= 1 lies strictly inside), so the mean stops as close to the edge as
    that sigma allows.
    """
    s_top = sigma_of(1.0, 1.0)  # the uniform: the widest beta allowed
    s = min(max(s, 0.0), s_top * (1 - 1e-12))
    lo_m = 1.0 / NU_MAX
    m = min(max(m, lo_m), 1.0 - lo_m)
    s_floor = math.sqrt(m * (1.0 - m) / (NU_MAX + 1.0))
    s = max(s, s_floor)
    if s <= sigma_max(m):
        return m, s
    lo, hi = mean_range(s)              # the m closest to the requested one with sigma_max(m) = s
    return (lo if m < 0.5 else hi), s


def solve_real(m: float, s: float) -> tuple[float, float]:
    """Exact solution of eq. (12) (mean = m) and eq. (11) (sigma = s): nu = m(1-m)/s^2 - 1, alpha = m nu."""
    m, s = _feasible(m, s)
    nu = min(m * (1.0 - m) / (s * s) - 1.0, NU_MAX)
    a, b = m * nu, (1.0 - m) * nu
    return max(a, AB_MIN), max(b, AB_MIN)


def solve_integer(m: float, s: float, s_min: float = 0.0,
                  accept: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None) -> tuple[int, int] | None:
    """Integer alpha, beta >= 1 approximately solving eqs. (11)-(12), as the paper's real-time method.

    Search: every n = alpha + beta within WINDOW of the real solution's, alpha in {floor, ceil}(m n);
    pick the least ((mean - m)/s)^2 + ((sigma - s)/s)^2 among those with sigma >= s_min (if any).
    `accept(means, sigmas)` is a hard constraint (a boolean mask); None when no candidate meets it.
    """
    m, s = _feasible(m, s)
    nu = m * (1.0 - m) / (s * s) - 1.0
    n0 = int(round(nu))
    n = np.arange(max(2, n0 - WINDOW), max(2, min(n0 + WINDOW, int(NU_MAX))) + 1, dtype=float)
    a = np.concatenate([np.floor(m * n), np.ceil(m * n)])
    n = np.concatenate([n, n])
    a = np.clip(a, 1.0, n - 1.0)
    b = n - a
    means = a / n
    sig = np.sqrt(a * b / (n * n * (n + 1.0)))
    err = ((means - m) / s) ** 2 + ((sig - s) / s) ** 2
    if s_min > 0.0:
        ok = sig >= s_min
        if ok.any():
            err = np.where(ok, err, np.inf)
    if accept is not None:
        ok = accept(means, sig)
        if not ok.any():
            return None
        err = np.where(ok, err, np.inf)
    i = int(np.argmin(err))
    return int(a[i]), int(b[i])


def _check_finite(m: float, s: float) -> None:
    if not (isinstance(m, (int, float, np.floating, np.integer)) and isinstance(s, (int, float, np.floating, np.integer))
            and math.isfinite(m) and math.isfinite(s)):
        raise ParamError(f"a beta needs a finite mean and sigma, not ({m!r}, {s!r})",
                         f"una beta necesita media y sigma finitas, no ({m!r}, {s!r})")


@dataclass(frozen=True)
class Beta:
    """Beta distribution f(x) = g(alpha+beta)/(g(alpha)g(beta)) x^(alpha-1) (1-x)^(beta-1) (eq. 1).

    `integer`: alpha, beta kept integers (the paper); else real (the exact solution of eqs. 11-12).
    `streak`, `prior`: learning state of the adaptive rules (see feedback.py).
    """

    alpha: float
    beta: float
    integer: bool = True
    streak: int = 0
    prior: float = 0.0
    approvals: int = 0
    steps: tuple[float, ...] | None = None
    last_level: int | None = None
    kind: str = field(default="beta", init=False)

    def __post_init__(self) -> None:
        if any(isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer))
               for v in (self.alpha, self.beta)) or not (isinstance(self.integer, (bool, np.bool_)) or self.integer in (0, 1)):
            raise ParamError(f"beta needs numbers alpha, beta and a boolean integer, not "
                             f"({self.alpha!r}, {self.beta!r}, {self.integer!r})",
                             f"la beta necesita números alfa, beta y un booleano integer, no "
                             f"({self.alpha!r}, {self.beta!r}, {self.integer!r})")
        a, b = float(self.alpha), float(self.beta)
        if not (math.isfinite(a) and math.isfinite(b) and a >= AB_MIN and b >= AB_MIN and a + b <= NU_MAX * 1.0001):
            raise ParamError(f"beta needs 1 <= alpha, beta and alpha + beta <= {NU_MAX:g}, not ({a}, {b})",
                             f"la beta necesita 1 <= alfa, beta y alfa + beta <= {NU_MAX:g}, no ({a}, {b})")
        if self.integer and not (a.is_integer() and b.is_integer()):
            raise ParamError(f"integer beta needs integer alpha, beta, not ({a}, {b})",
                             f"la beta entera necesita alfa y beta enteros, no ({a}, {b})")
        object.__setattr__(self, "alpha", int(a) if self.integer else a)
        object.__setattr__(self, "beta", int(b) if self.integer else b)
        object.__setattr__(self, "integer", bool(self.integer))
        init_state(self, self.dispersion)

    @classmethod
    def fit(cls, m: float, s: float, integer: bool = True, s_min: float = 0.0, **state: Any) -> "Beta":
        """The beta with mean m (eq. 12) and sigma s (eq. 11), exactly (real) or approximately (integer)."""
        _check_finite(m, s)
        if integer:
            a, b = solve_integer(m, s, s_min)
        else:
            a, b = solve_real(m, s)
        return cls(a, b, integer, **state)

    @property
    def center(self) -> float:
        """The mean, eq. (3)."""
        return mean_of(self.alpha, self.beta)

    @property
    def dispersion(self) -> float:
        """The standard deviation sigma_f, eq. (4)."""
        return sigma_of(self.alpha, self.beta)

    def spreads(self) -> tuple[float, float]:
        s = self.dispersion
        return s, s

    def side_spread(self, direction: int) -> float:
        return self.dispersion

    def dsigma_dalpha(self) -> float:
        """d sigma / d alpha at this (alpha, beta)."""
        return dsigma_dalpha(self.alpha, self.beta)

    @property
    def mode(self) -> float:
        """(alpha - 1) / (alpha + beta - 2); 0.5 for the uniform."""
        a1, b1 = self.alpha - 1.0, self.beta - 1.0
        return 0.5 if a1 + b1 == 0.0 else a1 / (a1 + b1)

    @cached_property
    def _lognorm(self) -> float:
        return log_norm(self.alpha, self.beta)

    def _logpdf(self, x: float) -> float:
        if not (0.0 <= x <= 1.0):
            return -math.inf
        a, b = self.alpha, self.beta
        la = 0.0 if a == 1.0 else ((a - 1.0) * math.log(x) if x > 0.0 else -math.inf)
        lb = 0.0 if b == 1.0 else ((b - 1.0) * math.log1p(-x) if x < 1.0 else -math.inf)
        return self._lognorm + la + lb

    def density(self, x):
        """pdf f(x) of eq. (1), computed in logs with log-gamma; 0 outside [0, 1]; vectorised."""
        if not isinstance(x, (np.ndarray, list, tuple)):
            return math.exp(self._logpdf(float(x)))
        x = np.asarray(x, dtype=float)
        a, b = self.alpha, self.beta
        inside = (x >= 0.0) & (x <= 1.0)
        xc = np.clip(x, 0.0, 1.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            la = np.zeros_like(xc) if a == 1.0 else (a - 1.0) * np.log(xc)
            lb = np.zeros_like(xc) if b == 1.0 else (b - 1.0) * np.log1p(-xc)
            out = np.exp(self._lognorm + la + lb)
        return np.where(inside, out, 0.0)

    @cached_property
    def sup(self) -> float:
        """Supremum M of f: its value at the mode, (a-1)^(a-1) (b-1)^(b-1) / (a+b-2)^(a+b-2) times the
        constant of eq. (1), in logs (0 log 0 = 0), so it stays right when the mode rounds to an edge."""
        a1, b1 = self.alpha - 1.0, self.beta - 1.0
        t = a1 + b1
        la = a1 * math.log(a1 / t) if a1 > 0.0 else 0.0
        lb = b1 * math.log(b1 / t) if b1 > 0.0 else 0.0
        return math.exp(self._lognorm + la + lb)

    @cached_property
    def _support(self) -> tuple[float, float]:
        return _support(self.alpha, self.beta, self.mode, TAIL)

    def support(self) -> tuple[float, float]:
        """Where f >= M e^-TAIL (found by bisection): f is log-concave for alpha, beta >= 1, so this is an
        interval and the mass outside it is about that of a normal beyond +-6 sigma (~1e-8)."""
        return self._support

    def mass(self, lo: float = 0.0, hi: float = 1.0) -> float:
        """Integral of f over [lo, hi]: 1 when it holds the support, else numeric (off the hot path)."""
        s0, s1 = self.support()
        lo, hi = max(lo, s0), min(hi, s1)
        if lo <= s0 and hi >= s1:
            return 1.0
        if hi <= lo:
            return 0.0
        x = np.linspace(lo, hi, 4097)
        y = self.density(x)
        return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2.0)

    def mean_sigma(self) -> tuple[float, float]:
        return self.center, self.dispersion

    def refit(self, center: float, spread: Callable[[float], float], s_min: float = 0.0, **state: Any) -> "Beta":
        """The beta with mean `center` and sigma spread(sigma) (eqs. 11-12), in this model's mode."""
        st = {k: getattr(self, k) for k in ("streak", "prior", "approvals", "steps", "last_level")}
        st.update(state)
        return Beta.fit(center, spread(self.dispersion), self.integer, s_min, **st)

    def with_state(self, **state: Any) -> "Beta":
        return replace(self, **state)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "alpha": self.alpha, "beta": self.beta, "integer": self.integer,
                **state_dict(self)}


def _support(a: float, b: float, mode: float, tail: float) -> tuple[float, float]:
    def logf(x: float) -> float:
        la = 0.0 if a == 1.0 else ((a - 1.0) * math.log(x) if x > 0.0 else -math.inf)
        lb = 0.0 if b == 1.0 else ((b - 1.0) * math.log1p(-x) if x < 1.0 else -math.inf)
        return la + lb

    a1, b1 = a - 1.0, b - 1.0
    top = (a1 * math.log(a1 / (a1 + b1)) if a1 > 0 else 0.0) + (b1 * math.log(b1 / (a1 + b1)) if b1 > 0 else 0.0) - tail

    def edge(inside: float, outside: float) -> float:
        if logf(outside) >= top:
            return outside
        return bisect(lambda x: logf(x) >= top, inside, outside, 60)[1]

    return edge(mode, 0.0), edge(mode, 1.0)
