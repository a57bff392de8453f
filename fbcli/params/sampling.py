"""The paper's rejection sampler (section III.C), scalar and vectorised, with an adaptive interval."""
from __future__ import annotations

import numpy as np

from fbcli.errors import ParamError

#: Give up after this many rejected pairs (never reached for a valid model: acceptance >= ~1e-3).
MAX_TRIES = 1_000_000


def interval(model, within: tuple[float, float] | None = None) -> tuple[float, float]:
    """[x_min, x_max] for III.C: the function's support (f >= M e^-18) clipped to [0, 1] (or `within`)."""
    lo, hi = model.support()
    d0, d1 = within if within is not None else (0.0, 1.0)
    lo, hi = max(lo, d0), min(hi, d1)
    if hi < lo:  # the function lives outside `within`: sample its nearest edge
        edge = d0 if model.center < d0 else d1
        return edge, edge
    return lo, hi


def _bounds(model, whole: bool, within):
    if whole:
        return (within if within is not None else (0.0, 1.0))
    return interval(model, within)


def sample(model, rng: np.random.Generator, *, whole_domain: bool = False,
           within: tuple[float, float] | None = None) -> float:
    """One value by III.C: (1) a pair (a, b) of uniforms; (2) x = x_min + (x_max - x_min) a;
    (3) accept x if M b <= f(x); (4) else go to (1). M = sup f (the mode for beta, 1 for mu)."""
    return sample_counted(model, rng, whole_domain=whole_domain, within=within)[0]


def sample_counted(model, rng: np.random.Generator, *, whole_domain: bool = False,
                   within: tuple[float, float] | None = None) -> tuple[float, int]:
    """`sample`, also returning how many pairs it drew (1 / acceptance rate on average)."""
    x_min, x_max = _bounds(model, whole_domain, within)
    if x_max <= x_min:
        return x_min, 0
    m = model.sup
    f = model.density
    width = x_max - x_min
    for tries in range(1, MAX_TRIES + 1):
        a, b = rng.random(2)                       # step 1
        x = x_min + width * a                      # step 2
        if m * b <= f(x):                          # step 3
            return float(x), tries
    raise ParamError("the sampler found no value (acceptance too low)",
                     "el muestreador no encontró ningún valor (aceptación demasiado baja)")


def sample_batch(model, rng: np.random.Generator, n: int, *, whole_domain: bool = False,
                 within: tuple[float, float] | None = None) -> np.ndarray:
    """n values by III.C, the pairs drawn in vectorised blocks (same algorithm, same distribution)."""
    return sample_batch_counted(model, rng, n, whole_domain=whole_domain, within=within)[0]


def sample_batch_counted(model, rng: np.random.Generator, n: int, *, whole_domain: bool = False,
                         within: tuple[float, float] | None = None) -> tuple[np.ndarray, int]:
    """`sample_batch`, also returning the number of pairs drawn."""
    x_min, x_max = _bounds(model, whole_domain, within)
    if n <= 0:
        return np.empty(0), 0
    if x_max <= x_min:
        return np.full(n, x_min), 0
    m = model.sup
    width = x_max - x_min
    rate = max(acceptance_rate(model, whole_domain=whole_domain, within=within), 1e-6)
    out: list[np.ndarray] = []
    got = drawn = 0
    while got < n:
        k = int(min(max((n - got) / rate * 1.1 + 16, 64), 1 << 22))
        ab = rng.random((k, 2))
        x = x_min + width * ab[:, 0]
        keep = x[m * ab[:, 1] <= model.density(x)]
        out.append(keep)
        got += keep.size
        drawn += k
        if drawn > MAX_TRIES * 64:
            raise ParamError("the sampler found too few values", "el muestreador encontró muy pocos valores")
    return np.concatenate(out)[:n], drawn


def acceptance_rate(model, *, whole_domain: bool = False, within: tuple[float, float] | None = None) -> float:
    """Expected acceptance of III.C: (integral of f over [x_min, x_max]) / (M (x_max - x_min))."""
    x_min, x_max = _bounds(model, whole_domain, within)
    if x_max <= x_min:
        return 1.0
    mass = model.mass(x_min, x_max)
    return float(mass / (model.sup * (x_max - x_min)))
