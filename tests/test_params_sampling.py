"""The rejection sampler of III.C: it follows the function (KS tests), its interval, its acceptance rate."""
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy import stats

from fbcli.params import (Beta, FuzzyLR, Shape, Trapezoidal, Triangular, acceptance_rate, interval,
                          new_model, sample, sample_batch)
from fbcli.params.sampling import sample_counted, sample_batch_counted

BETAS = [Beta(10, 10), Beta(2, 9), Beta(1, 1), Beta(1, 40), Beta(300, 120), Beta(3.5, 1.0, integer=False),
         Beta(40000, 60000)]
FUZZY = [FuzzyLR(0.5, 0.267, 0.267), FuzzyLR(0.3, 0.05, 0.2, Shape.QUADRATIC, Shape.GAUSSIAN),
         FuzzyLR(0.1, 0.3, 0.08, Shape.EXPONENTIAL, Shape.LINEAR), Triangular(0.9, 0.3, 0.4),
         Trapezoidal(0.25, 0.5, 0.5, 0.25, 0.25), FuzzyLR(0.7, 0.001, 0.002, Shape.GAUSSIAN, Shape.EXPONENTIAL)]


def membership_cdf(model):
    """The normalised membership's cdf on [0, 1] by numeric integration (trapezoid rule)."""
    lo, hi = interval(model)
    x = np.linspace(lo, hi, 200_001)
    y = model.density(x)
    c = np.concatenate([[0.0], np.cumsum((y[1:] + y[:-1]) / 2 * np.diff(x))])
    return lambda v: np.interp(v, x, c / c[-1])


@pytest.mark.parametrize("m", BETAS, ids=str)
def test_beta_samples_follow_scipys_cdf(m):
    rng = np.random.default_rng(7)
    scalar = np.array([sample(m, rng) for _ in range(1500)])
    batch = sample_batch(m, rng, 4000)
    for xs in (scalar, batch):
        assert stats.kstest(xs, lambda v: stats.beta.cdf(v, m.alpha, m.beta)).pvalue > 1e-3


@pytest.mark.parametrize("m", FUZZY, ids=lambda m: m.kind)
def test_fuzzy_samples_follow_the_normalised_membership(m):
    rng = np.random.default_rng(11)
    cdf = membership_cdf(m)
    scalar = np.array([sample(m, rng) for _ in range(1500)])
    batch = sample_batch(m, rng, 4000)
    for xs in (scalar, batch):
        assert np.all((xs >= 0) & (xs <= 1))
        assert stats.kstest(xs, cdf).pvalue > 1e-3


def test_whole_domain_sampling_follows_the_same_function():
    m = Beta(6, 3)
    xs = sample_batch(m, np.random.default_rng(3), 4000, whole_domain=True)
    assert stats.kstest(xs, lambda v: stats.beta.cdf(v, 6, 3)).pvalue > 1e-3


def test_a_wrong_sampler_would_be_caught():
    # the same KS check rejects the samples of a neighbouring beta: the tests above have power
    xs = sample_batch(Beta(10, 10), np.random.default_rng(5), 4000)
    assert stats.kstest(xs, lambda v: stats.beta.cdf(v, 11, 10)).pvalue < 1e-3


def test_sampling_is_deterministic_for_a_seed():
    m = new_model("beta")
    a = [sample(m, np.random.default_rng(42)) for _ in range(3)]
    assert a[0] == a[1] == a[2]
    assert np.array_equal(sample_batch(m, np.random.default_rng(1), 50), sample_batch(m, np.random.default_rng(1), 50))


def test_interval_comes_from_the_support():
    assert interval(FuzzyLR(0.5, 0.1, 0.2)) == pytest.approx((0.4, 0.7))
    assert interval(FuzzyLR(0.05, 0.1, 0.2)) == pytest.approx((0.0, 0.25))
    lo, hi = interval(FuzzyLR(0.5, 0.01, 0.01, Shape.GAUSSIAN, Shape.EXPONENTIAL))
    assert lo == pytest.approx(0.5 - 0.01 * math.sqrt(18)) and hi == pytest.approx(0.68)
    m = Beta(4000, 6000)
    lo, hi = interval(m)
    assert m.density(lo) / m.sup == pytest.approx(math.exp(-18), rel=1e-6)
    assert m.density(hi) / m.sup == pytest.approx(math.exp(-18), rel=1e-6)
    assert interval(Beta(1, 1)) == (0.0, 1.0) and interval(Beta(1, 5))[0] == 0.0


def test_acceptance_rates_quoted_in_the_issue():
    # alpha = beta = 10 (sigma 0.109): ~28 % over [0, 1]; after ten halvings of sigma, 0.03 % over
    # [0, 1] but still ~21 % over a +-6 sigma interval (ours, f >= M e^-18, is that interval)
    m = new_model("beta", integer=False)
    assert acceptance_rate(m, whole_domain=True) == pytest.approx(0.284, abs=0.005)
    narrow = Beta.fit(0.5, m.dispersion / 2 ** 10, integer=False)
    assert acceptance_rate(narrow, whole_domain=True) == pytest.approx(0.0003, rel=0.15)
    six = (0.5 - 6 * narrow.dispersion, 0.5 + 6 * narrow.dispersion)
    assert acceptance_rate(narrow, whole_domain=True, within=six) == pytest.approx(0.21, abs=0.01)
    assert acceptance_rate(narrow) == pytest.approx(0.21, abs=0.01)


def test_measured_acceptance_matches_the_formula():
    rng = np.random.default_rng(9)
    for m in (Beta(10, 10), FuzzyLR(0.3, 0.05, 0.2, Shape.QUADRATIC, Shape.GAUSSIAN)):
        for whole in (True, False):
            tries = [sample_counted(m, rng, whole_domain=whole)[1] for _ in range(3000)]
            assert 3000 / sum(tries) == pytest.approx(acceptance_rate(m, whole_domain=whole), rel=0.08)
            xs, pairs = sample_batch_counted(m, rng, 20000, whole_domain=whole)
            assert xs.size == 20000 and pairs >= 20000


def test_within_restricts_the_interval():
    xs = sample_batch(new_model("fuzzy"), np.random.default_rng(2), 500, within=(0.45, 0.6))
    assert xs.min() >= 0.45 and xs.max() <= 0.6
    assert sample(FuzzyLR(0.9, 0.01, 0.01), np.random.default_rng(0), within=(0.0, 0.5)) == 0.5


def test_importing_params_does_not_import_scipy():
    code = "import sys, fbcli.params, fbcli.params.simulate; print('scipy' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.stdout.strip() == "False", r.stderr
