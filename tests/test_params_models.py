"""Models: memberships (eq. 6), beta (eqs. 1-4), eqs. 11-12 solvers, serialisation, conversion."""
import json
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import stats

from fbcli.errors import ParamError
from fbcli.params import (Beta, FuzzyLR, Shape, Trapezoidal, Triangular, convert, model_from_dict,
                          new_model)
from fbcli.params.beta import NU_MAX, dsigma_dalpha, sigma_of, solve_integer, solve_real
from fbcli.params.convert import RHO
from fbcli.params.feedback import position_feedback
from fbcli.params.spec import ParamSpec

SHAPES = st.sampled_from(list(Shape))
CENTRES = st.floats(0.0, 1.0)
SPREADS = st.floats(1e-9, 50.0)


@st.composite
def fuzzy_models(draw):
    kind = draw(st.sampled_from(["fuzzy-lr", "triangular", "trapezoidal"]))
    c, l, r = draw(CENTRES), draw(SPREADS), draw(SPREADS)
    if kind == "fuzzy-lr":
        return FuzzyLR(c, l, r, draw(SHAPES), draw(SHAPES), streak=draw(st.integers(-5, 5)))
    if kind == "triangular":
        return Triangular(c, l, r)
    return Trapezoidal(c, l, r, l * draw(st.floats(0, 0.99)), r * draw(st.floats(0, 0.99)))


@st.composite
def betas(draw):
    integer = draw(st.booleans())
    if integer:
        a = draw(st.integers(1, 5_000_000))
        b = draw(st.integers(1, 5_000_000))
    else:
        a = draw(st.floats(1.0, 5e6))
        b = draw(st.floats(1.0, 5e6))
    return Beta(a, b, integer)


@settings(max_examples=60, deadline=None)
@given(fuzzy_models(), st.lists(st.floats(-3, 4), min_size=1, max_size=20))
def test_membership_in_unit_interval_and_one_at_centre(m, xs):
    mu = m.density(np.array(xs))
    assert np.all((mu >= 0) & (mu <= 1)) and not np.any(np.isnan(mu))
    assert m.density(m.center) == 1.0
    assert [m.density(x) for x in xs] == pytest.approx(list(mu))


@settings(max_examples=40, deadline=None)
@given(fuzzy_models())
def test_membership_non_increasing_away_from_centre(m):
    d = np.linspace(0, 3 * max(m.spreads()), 200)
    for side in (-1, 1):
        mu = m.density(m.center + side * d)
        assert np.all(np.diff(mu) <= 1e-12)


@settings(max_examples=40, deadline=None)
@given(fuzzy_models())
def test_membership_mass_and_moments_match_numeric_integration(m):
    lo, hi = m.support()
    x = np.linspace(lo, hi, 200_001)
    y = m.density(x)
    area = np.trapezoid(y, x)
    assert m.mass(-1e9, 1e9) == pytest.approx(area, rel=1e-4, abs=1e-12)
    mean, sigma = m.mean_sigma()
    assert mean == pytest.approx(np.trapezoid(x * y, x) / area, rel=1e-3, abs=1e-3 * (hi - lo))
    var = np.trapezoid((x - mean) ** 2 * y, x) / area
    assert sigma == pytest.approx(math.sqrt(var), rel=1e-2, abs=1e-9)
    a, b = m.center - 0.3 * (m.center - lo), m.center + 0.6 * (hi - m.center)
    xs = np.linspace(a, b, 100_001)
    assert m.mass(a, b) == pytest.approx(np.trapezoid(m.density(xs), xs), rel=1e-4, abs=1e-12)


def test_shapes_are_the_papers():
    t = np.array([0.0, 0.5, 1.0, 2.0])
    assert list(Shape.LINEAR(t)) == [1.0, 0.5, 0.0, 0.0]
    assert list(Shape.QUADRATIC(t)) == [1.0, 0.75, 0.0, 0.0]
    assert Shape.EXPONENTIAL(t) == pytest.approx(np.exp(-t))
    assert Shape.GAUSSIAN(t) == pytest.approx(np.exp(-t * t))


def test_asymmetric_fig4_trapezoid():
    # "preferably to the left or in the middle": full membership from 0 to 0.5, zero beyond 0.75
    m = Trapezoidal(0.25, 0.5, 0.5, 0.25, 0.25)
    assert m.density(0.0) == 1.0 and m.density(0.5) == 1.0 and m.density(0.8) == 0.0
    assert m.density(0.625) == pytest.approx(0.5)
    assert m.dispersion == 0.5


@settings(max_examples=60, deadline=None)
@given(betas())
def test_beta_pdf_matches_scipy_and_is_finite(m):
    x = np.linspace(0, 1, 101)
    f = m.density(x)
    assert np.all(np.isfinite(f)) and np.all(f >= 0)
    ref = stats.beta.pdf(x, m.alpha, m.beta)
    assert f == pytest.approx(ref, rel=1e-6, abs=1e-300 + 1e-9 * np.max(ref))
    assert m.center == pytest.approx(stats.beta.mean(m.alpha, m.beta), rel=1e-12)
    a, b = Fraction(m.alpha), Fraction(m.beta)      # eq. (4) exactly (scipy's std fails at 1e6)
    assert m.dispersion == pytest.approx(math.sqrt(a * b / ((a + b) ** 2 * (a + b + 1))), rel=1e-9)
    assert math.isfinite(m.sup) and m.sup >= max(f.max(), 1e-300) * (1 - 1e-9)


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 400), st.integers(1, 400))
def test_beta_density_integrates_to_one(a, b):
    m = Beta(a, b)
    lo, hi = m.support()
    x = np.linspace(lo, hi, 100_001)
    assert np.trapezoid(m.density(x), x) == pytest.approx(1.0, abs=2e-4)


def test_beta_defaults_are_the_papers():
    m = new_model("beta")
    assert (m.alpha, m.beta, m.integer) == (10, 10, True)
    assert m.dispersion == pytest.approx(math.sqrt(100 / (400 * 21)))
    off = new_model("beta", center=0.3)
    assert off.integer and off.center == pytest.approx(0.3, abs=0.01)
    assert off.dispersion == pytest.approx(m.dispersion, rel=0.05)
    real = new_model("beta", center=0.3, integer=False)
    assert real.center == pytest.approx(0.3) and real.dispersion == pytest.approx(m.dispersion)


def test_fuzzy_default_is_table_one_and_comparable_to_the_beta():
    f, b = new_model("fuzzy"), new_model("beta")
    assert f.kind == "fuzzy-lr" and f.alpha_l == f.alpha_r == 0.225 and f.left == f.right == Shape.LINEAR
    assert f.mean_sigma()[1] == pytest.approx(0.225 / math.sqrt(6))
    assert abs(f.mean_sigma()[1] / b.dispersion - 1) < 0.2
    g = new_model("fuzzy", shape=Shape.GAUSSIAN)
    assert g.mean_sigma()[1] == pytest.approx(f.mean_sigma()[1])


@settings(max_examples=80, deadline=None)
@given(st.floats(0.001, 0.999), st.floats(1e-4, 0.3))
def test_real_solution_of_eqs_11_12_is_exact_where_feasible(m, s):
    a, b = solve_real(m, s)
    assert a >= 1 and b >= 1 and a + b <= NU_MAX * 1.0001
    mm, ss = a / (a + b), sigma_of(a, b)
    nu = m * (1 - m) / s ** 2 - 1
    if 1 / m <= nu and 1 / (1 - m) <= nu and nu <= NU_MAX:
        assert mm == pytest.approx(m, rel=1e-9) and ss == pytest.approx(s, rel=1e-9)
    else:  # infeasible: sigma kept (if possible), the mean pulled inside
        assert ss <= max(s, sigma_of(1, 1)) * (1 + 1e-9)


@settings(max_examples=80, deadline=None)
@given(st.floats(0.02, 0.98), st.floats(1e-4, 0.2))
def test_integer_solution_error_is_bounded(m, s):
    a, b = solve_integer(m, s)
    assert isinstance(a, int) and isinstance(b, int) and a >= 1 and b >= 1
    ra, rb = solve_real(m, s)
    m2, s2 = ra / (ra + rb), sigma_of(ra, rb)   # the feasible target
    n = a + b
    err = ((a / n - m2) / s2) ** 2 + ((sigma_of(a, b) - s2) / s2) ** 2
    # no worse than rounding the real solution (the search includes it) ...
    n0 = max(2, round(ra + rb))
    a0 = min(max(round(m2 * n0), 1), n0 - 1)
    naive = ((a0 / n0 - m2) / s2) ** 2 + ((sigma_of(a0, n0 - a0) - s2) / s2) ** 2
    assert err <= naive + 1e-12
    # ... and so, when alpha + beta >= 20, within a third of sigma of the mean and 30 % on sigma
    if ra + rb >= 20:
        assert abs(a / n - m2) <= s2 / 3 and abs(sigma_of(a, b) / s2 - 1) <= 0.3


@settings(max_examples=60, deadline=None)
@given(st.floats(1.0, 1e5), st.floats(1.0, 1e5))
def test_dsigma_dalpha_against_finite_differences(a, b):
    h = 1e-6 * a
    fd = (sigma_of(a + h, b) - sigma_of(a - h, b)) / (2 * h) if a - h >= 0 else None
    assert dsigma_dalpha(a, b) == pytest.approx(fd, rel=1e-4, abs=1e-14)


@settings(max_examples=60, deadline=None)
@given(st.one_of(fuzzy_models(), betas()))
def test_serialisation_round_trips_through_json(m):
    d = json.loads(json.dumps(m.to_dict()))
    assert d["kind"] == m.kind
    back = model_from_dict(d)
    assert back == m and back.to_dict() == m.to_dict()


@settings(max_examples=60, deadline=None)
@given(st.floats(0.05, 0.95), st.floats(0.005, 0.15), SHAPES)
def test_family_conversion_round_trips(c, s, shape):
    b = Beta.fit(c, s, integer=False)
    f = convert(b, "fuzzy", shape=shape)
    assert f.kind == "fuzzy-lr" and f.center == pytest.approx(b.center)
    assert RHO * f.mean_sigma()[1] == pytest.approx(b.dispersion, rel=1e-9)
    back = convert(f, "beta", integer=False)
    assert back.center == pytest.approx(b.center, rel=1e-9) and back.dispersion == pytest.approx(b.dispersion, rel=1e-6)
    again = convert(back, "fuzzy", shape=shape)
    assert again.alpha_l == pytest.approx(f.alpha_l, rel=1e-6)
    assert convert(b, "beta") is b and convert(f, "fuzzy") is f


def test_conversion_maps_default_to_default_and_a_round_trip_keeps_the_move():
    """Item 5 of the learning issue: a round trip through the other family left alpha at 0.267, so
    'much more' moved 2.45 times as far; now each default converts to the other and back."""
    f0, b0 = new_model("fuzzy"), new_model("beta")
    assert convert(f0, "beta", integer=False).dispersion == pytest.approx(b0.dispersion, rel=1e-9)
    assert convert(b0, "fuzzy").alpha_l == pytest.approx(f0.alpha_l, rel=1e-9)
    back = convert(convert(f0, "beta"), "fuzzy")          # integer beta: within its rounding
    assert back.alpha_l == pytest.approx(0.225, rel=0.02)
    spec = ParamSpec("place.x", 0.0, 0.8, "m")
    far = position_feedback(back, spec, 0.5, 1, 4).delta
    assert far == pytest.approx(position_feedback(f0, spec, 0.5, 1, 4).delta, rel=0.02)


def test_conversion_keeps_learning_state():
    b = Beta(30, 12, streak=-2)
    f = convert(b, "fuzzy")
    assert f.streak == -2 and f.prior == pytest.approx(b.prior * math.sqrt(6) / RHO)
    assert convert(f, "beta").streak == -2


@pytest.mark.parametrize("bad", [
    {"kind": "gaussian"}, {"kind": "beta", "alpha": 0.5, "beta": 3}, {"kind": "beta", "alpha": 2.5, "beta": 3},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0, "alpha_r": 0.1}, {"kind": "fuzzy-lr", "center": 0.5},
    {"kind": "triangular", "center": float("nan"), "left": 0.1, "right": 0.1},
    {"kind": "trapezoidal", "center": 0.5, "left": 0.1, "right": 0.1, "core_left": 0.2, "core_right": 0},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0.1, "alpha_r": 0.1, "left": "cubic"}, "beta", None,
])
def test_bad_dicts_raise_param_error_in_both_languages(bad):
    with pytest.raises(ParamError) as e:
        model_from_dict(bad)
    assert e.value.message("en") and e.value.message("es")


def test_new_model_rejects_unknown_family_and_bad_arguments():
    for args in (("gaussian",), ("beta", 1.5), ("fuzzy", 0.5, -1.0)):
        with pytest.raises(ParamError):
            new_model(*args)
