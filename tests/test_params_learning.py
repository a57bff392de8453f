"""The learning issue's promises: accuracy feedback never the wrong way and bounded, quiet once taught,
learned hedge steps, the pooled lab prior, and the small defects (each reproduced)."""
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from fbcli.errors import ParamError
from fbcli.params import (Beta, FuzzyLR, ParamSpec, Shape, Trapezoidal, Triangular, accuracy_feedback,
                          approve, model_from_dict, new_model, position_feedback)
from fbcli.params.beta import sigma_max
from fbcli.params.choose import SAMPLED, TAUGHT, value_to_use
from fbcli.params.pool import pool
from fbcli.params.rules import spread_cap, step_bounds

SPEED = ParamSpec("speed", 5.0, 100.0, "%", constants=(0.125, 0.25, 0.5, 1.0, 2.0), floor=0.01)
FORCE = ParamSpec("force", 2.0, 40.0, "N", constants=(0.125, 0.25, 0.5, 1.0, 2.0), floor=0.01)
PLACE = ParamSpec("place.x", 0.0, 0.8, "m", floor=0.005)
NARROW = ParamSpec("speed", 5.0, 100.0, "%", floor=0.01, domain=(0.2, 0.7))
EDGES = [0.0, 1e-9, 0.01, 0.3, 1 / 3, 0.5, 0.99, 1 - 1e-9, 1.0]


def family_models(c: float):
    c = min(max(c, 0.0), 1.0)
    return [new_model("fuzzy", c), Triangular(c, 0.2, 0.1), Trapezoidal(c, 0.2, 0.3, 0.05, 0.1),
            FuzzyLR(c, 0.1, 0.3, Shape.GAUSSIAN, Shape.EXPONENTIAL),
            Beta.fit(c, 0.109), Beta.fit(c, 0.109, integer=False)]


def check_step(m, u, value, d, spec):
    """One accuracy update keeps every promise of the default rules."""
    n = u.model
    assert d * (u.value - value) >= 0                         # the value used moves the asked way
    assert d * (n.center - m.center) >= -1e-12                 # so does the centre (or it holds)
    for s in n.spreads():
        assert math.isfinite(s) and 0 < s <= max(spread_cap(m, spec), max(m.spreads())) * (1 + 1e-9)
    if n.kind == "beta":
        assert n.dispersion <= sigma_max(n.center) * (1 + 1e-9)
        assert not (n.alpha == 1 and n.beta == 1) or (m.alpha == 1 and m.beta == 1)   # never flat by itself
        s0, s1 = m.dispersion, n.dispersion
        cap = min(spread_cap(m, spec), sigma_max(n.center))
        if d > 0:
            assert s1 >= min(s0, cap) * (1 - 1e-6) or s1 >= spec.floor * (1 - 1e-6) and s0 > cap
        else:
            assert s1 <= s0 * (1 + 1e-6) or s1 <= spec.floor * (1 + 1e-6) * 1.2
    json.dumps(n.to_dict(), allow_nan=False)                   # never a non-finite number
    assert model_from_dict(n.to_dict()) == n


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(EDGES) | st.floats(0.0, 1.0), st.sampled_from(EDGES) | st.floats(0.0, 1.0),
       st.sampled_from([1, -1]), st.integers(1, 5), st.sampled_from([SPEED, FORCE, NARROW]))
def test_accuracy_feedback_never_goes_the_wrong_way(c, v, d, level, spec):
    for m in family_models(c):
        value = spec.clip(v)[0]
        check_step(m, accuracy_feedback(m, spec, value, d, level), value, d, spec)


@pytest.mark.slow
@settings(max_examples=12, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from([0, 1, 4]), st.sampled_from([0.01, 0.3, 0.5, 0.99]))
def test_a_thousand_accuracy_corrections_keep_every_promise(seed, which, c):
    rng = np.random.default_rng(seed)
    m = family_models(c)[which] if which != 4 else Beta.fit(c, 0.109)
    value = m.center
    for _ in range(1000):
        d, level = int(rng.choice([1, -1])), int(rng.integers(1, 6))
        if rng.random() < 0.3:                                  # runs of the same word, as operators do
            for _ in range(int(rng.integers(2, 8))):
                u = accuracy_feedback(m, SPEED, value, d, level)
                check_step(m, u, value, d, SPEED)
                m, value = u.model, u.value
        u = accuracy_feedback(m, SPEED, value, d, level)
        check_step(m, u, value, d, SPEED)
        m, value = u.model, u.value
        if rng.random() < 0.1:
            m = approve(m, SPEED, value).model


@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_the_issues_accuracy_reports_are_fixed(family):
    speed = new_model(family, 0.3)
    slower = accuracy_feedback(speed, SPEED, speed.center, -1, 3)
    assert slower.model.center <= speed.center and slower.value < speed.center     # "more slowly"
    care = accuracy_feedback(speed, FORCE, speed.center, -1, 3)
    assert care.model.center <= speed.center                                         # "with more care"
    m, v = new_model(family, 0.5), 0.5
    for _ in range(8):                                                               # "faster" x 8
        u = accuracy_feedback(m, SPEED, v, 1, 3)
        assert u.model.center >= m.center and not (m.kind == "beta" and u.model.alpha == u.model.beta == 1)
        m, v = u.model, u.value
    m, v = new_model(family, 0.3), 0.3
    for _ in range(3200):                                                            # "much harder" x 3200
        u = accuracy_feedback(m, FORCE, v, 1, 4)
        m, v = u.model, u.value
    assert max(m.spreads()) <= spread_cap(new_model(family, 0.3), FORCE) * (1 + 1e-9)
    json.dumps(m.to_dict(), allow_nan=False)


def test_paper_rules_keep_the_literal_eq10_and_stay_finite():
    m = new_model("fuzzy", 0.3)
    for _ in range(3200):
        m = accuracy_feedback(m, FORCE, m.center, 1, 4, rules="paper").model
    assert all(math.isfinite(s) for s in m.spreads())
    json.dumps(m.to_dict(), allow_nan=False)
    near_third = Beta.fit(1 / 3, 0.1, integer=False)           # literal d sigma / d alpha ~ 0 here
    lit = accuracy_feedback(near_third, SPEED, 1 / 3, -1, 4, rules="paper").model
    ours = accuracy_feedback(near_third, SPEED, 1 / 3, -1, 4).model
    assert abs(lit.dispersion - near_third.dispersion) < 0.02 * near_third.dispersion
    assert ours.dispersion < 0.9 * near_third.dispersion       # the concentration form narrows


# ---------------------------------------------------------------- quiet once taught

@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_a_taught_parameter_is_used_at_its_centre_until_corrected(family):
    rng = np.random.default_rng(3)
    m = new_model(family, 0.4)
    assert value_to_use(m, PLACE, rng).use == SAMPLED
    taught = approve(m, PLACE, 0.43).model
    assert taught.approvals == 1
    for _ in range(20):
        assert value_to_use(taught, PLACE, rng) == (pytest.approx(taught.center), TAUGHT)
    assert value_to_use(taught, PLACE, rng, rules="paper").use == SAMPLED     # the paper samples always
    corrected = position_feedback(taught, PLACE, 0.43, 1, 2).model
    assert corrected.approvals == 0 and value_to_use(corrected, PLACE, rng).use == SAMPLED
    assert approve(approve(m, PLACE, 0.4).model, PLACE, 0.4).model.approvals == 2


def test_sampling_stays_inside_the_spec_domain():
    rng = np.random.default_rng(0)
    wide = new_model("fuzzy", 0.5)
    assert all(0.2 <= value_to_use(wide, NARROW, rng).value <= 0.7 for _ in range(300))


# ---------------------------------------------------------------- learned steps

def test_learned_steps_grow_on_repeats_shrink_on_reversals_and_stay_monotone():
    m, v = new_model("fuzzy", 0.2), 0.2
    for _ in range(6):                                 # "a little more to the right" again and again
        u = position_feedback(m, PLACE, v, 1, 2)
        m, v = u.model, u.value
    c = PLACE.constants
    assert m.steps[1] > c[1] and m.steps[0] == c[0] and m.steps[2] == c[2]
    for d in (-1, 1, -1, 1, -1, 1, -1, 1, -1, 1):      # overshoot after overshoot at level 3
        m = position_feedback(m, PLACE, 0.5, d, 3).model
    assert m.steps[2] < c[2]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from([1, -1]), st.integers(1, 5), st.booleans()), min_size=1, max_size=200))
def test_learned_steps_are_bounded_and_level_four_always_moves_more_than_three(events):
    m, v = new_model("beta", 0.5), 0.5
    bounds = step_bounds(PLACE.constants)
    for d, level, ok in events:
        u = approve(m, PLACE, v) if ok else position_feedback(m, PLACE, v, d, level)
        m, v = u.model, u.value
        steps = m.steps or PLACE.constants
        assert all(lo * (1 - 1e-12) <= s <= hi * (1 + 1e-12) for s, (lo, hi) in zip(steps, bounds))
        assert all(a < b for a, b in zip(steps, steps[1:]))
        moves = [abs(position_feedback(m, PLACE, 0.5, 1, lv).delta) for lv in range(1, 6)]
        assert all(a < b for a, b in zip(moves, moves[1:]))


def test_paper_rules_never_learn_steps():
    m, v = new_model("fuzzy", 0.2), 0.2
    for _ in range(5):
        u = position_feedback(m, PLACE, v, 1, 2, rules="paper")
        m, v = u.model, u.value
    assert m.steps is None


# ---------------------------------------------------------------- the lab's pooled prior

@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_pooled_prior_starts_where_the_lab_taught(family):
    taught = [approve(new_model("fuzzy", c), PLACE, c).model for c in (0.80, 0.82, 0.79)]
    default = new_model(family, 0.85)
    model, n = pool(taught, PLACE, family, default)
    assert n == 3 and model.kind == default.kind
    assert model.center == pytest.approx(np.mean([0.80, 0.82, 0.79]), abs=0.01)
    assert PLACE.floor <= model.dispersion <= default.dispersion and model.approvals == 1
    apart = [approve(new_model(family, c), PLACE, c).model for c in (0.2, 0.8)]
    wide, _ = pool(apart, PLACE, family, default)
    assert wide.approvals == 0 and wide.dispersion > model.dispersion       # disagreement: explore
    assert pool([], PLACE, family, default) is None
    half = [position_feedback(taught[0], PLACE, 0.8, 1, 1).model] + taught[1:]
    assert pool(half, PLACE, family, default)[0].approvals == 0              # not all of them taught


# ---------------------------------------------------------------- the small defects

@pytest.mark.parametrize("m, s", [(float("nan"), 0.1), (0.5, float("nan")), (float("inf"), 0.1), (0.5, None)])
def test_beta_fit_refuses_what_is_not_a_number(m, s):
    with pytest.raises(ParamError):
        Beta.fit(m, s)


@pytest.mark.parametrize("bad", [
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0.2, "alpha_r": 0.2, "prior": -5},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": -0.5, "alpha_r": 0.2},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0, "alpha_r": 0.2},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 1e300, "alpha_r": 0.2},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0.2, "alpha_r": 0.2, "extra": 1},
    {"kind": "beta", "center": 0.5, "alpha_l": 0.2, "alpha_r": 0.2},
    {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0.2, "alpha_r": 0.2, "left": "exotic"},
    {"kind": "fuzzy-lr", "center": 7.0, "alpha_l": 0.2, "alpha_r": 0.2},
    {"kind": "fuzzy-lr", "center": "0.5", "alpha_l": 0.2, "alpha_r": 0.2},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": True, "streak": 0.5},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": True, "approvals": -1},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": True, "steps": [1, 2, 3, 4]},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": True, "steps": [1, 3, 2, 4, 5]},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": True, "last_level": 9},
    {"kind": "beta", "alpha": 10, "beta": 10, "integer": "yes"},
    {"kind": "triangular", "center": 0.5, "left": True, "right": 0.1},
])
def test_model_from_dict_refuses_hostile_models(bad):
    with pytest.raises(ParamError) as e:
        model_from_dict(bad)
    assert e.value.message("en") and e.value.message("es") != e.value.message("en")


def test_new_state_round_trips_and_old_dicts_stay_as_they_were():
    old = {"kind": "fuzzy-lr", "center": 0.5, "alpha_l": 0.225, "alpha_r": 0.225, "left": "linear",
           "right": "linear", "streak": 0, "prior": 0.225}
    assert model_from_dict(old).to_dict() == old
    m = position_feedback(approve(model_from_dict(old), PLACE, 0.5).model, PLACE, 0.5, 1, 2).model
    m = position_feedback(m, PLACE, 0.6, 1, 2).model
    d = json.loads(json.dumps(m.to_dict()))
    assert "steps" in d and d["last_level"] == 2 and model_from_dict(d) == m
