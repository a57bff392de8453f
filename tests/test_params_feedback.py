"""Position feedback (III.C.1), accuracy feedback (III.C.2, eq. 10), approval; paper vs adaptive rules."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from fbcli.errors import ParamError
from fbcli.params import (Beta, FuzzyLR, ParamSpec, Shape, Trapezoidal, Triangular, accuracy_feedback,
                          approve, model_from_dict, new_model, position_feedback)
from fbcli.params.rules import GAIN_BETA, GAIN_FUZZY, KAPPA, STEP_GAIN

PLACE = ParamSpec("place.x", 0.10, 0.90, "m")            # 0.8 m of table
SPEED = ParamSpec("speed", 5.0, 100.0, "%")
FORCE = ParamSpec("force", 2.0, 40.0, "N", shrink="sqrt")
C = PLACE.constants


def all_models():
    return [new_model("fuzzy"), new_model("beta"), new_model("beta", integer=False),
            Triangular(0.5, 0.1, 0.3), Trapezoidal(0.5, 0.2, 0.3, 0.05, 0.1),
            FuzzyLR(0.5, 0.1, 0.2, Shape.GAUSSIAN, Shape.EXPONENTIAL)]


@pytest.mark.parametrize("level", [1, 2, 3, 4, 5])
def test_paper_position_move_is_c_times_sigma_and_sigma_halves(level):
    b = new_model("beta", integer=False)
    u = position_feedback(b, PLACE, 0.5, -1, level, rules="paper")
    assert u.delta == pytest.approx(-C[level - 1] * b.dispersion) and u.value == 0.5 + u.delta
    assert u.model.center == pytest.approx(u.value) and u.model.dispersion == pytest.approx(b.dispersion / 2)
    assert not u.clipped and u.model.integer is False


def test_paper_integer_beta_approximates_eqs_11_12():
    b = new_model("beta")
    u = position_feedback(b, PLACE, 0.5, -1, 4, rules="paper")
    assert isinstance(u.model.alpha, int) and isinstance(u.model.beta, int)
    assert abs(u.model.center - u.value) < 0.1 * b.dispersion
    assert u.model.dispersion == pytest.approx(b.dispersion / 2, rel=0.1)


def test_lr_moves_by_the_spread_on_the_side_of_the_move():
    m = FuzzyLR(0.5, 0.1, 0.3)
    assert position_feedback(m, PLACE, 0.5, 1, 3, rules="paper").delta == pytest.approx(0.3)
    assert position_feedback(m, PLACE, 0.5, -1, 3, rules="paper").delta == pytest.approx(-0.1)
    u = position_feedback(m, PLACE, 0.5, 1, 2, rules="paper")
    assert (u.model.center, u.model.alpha_l, u.model.alpha_r) == pytest.approx((0.65, 0.05, 0.15))
    assert (u.model.left, u.model.right) == (m.left, m.right)


def test_triangle_and_trapezoid_move_by_centre_to_extreme():
    t = Triangular(0.5, 0.1, 0.3)
    assert position_feedback(t, PLACE, 0.4, -1, 3, rules="paper").delta == pytest.approx(-0.1)
    z = Trapezoidal(0.5, 0.2, 0.3, 0.05, 0.1)
    u = position_feedback(z, PLACE, 0.5, 1, 3, rules="paper")
    assert u.delta == pytest.approx(0.3)
    assert (u.model.left, u.model.right, u.model.core_left, u.model.core_right) == pytest.approx((0.1, 0.15, 0.025, 0.05))


def test_sqrt_is_eqs_7_to_9_in_world_units():
    f = FuzzyLR(0.5, 0.4, 0.2)          # 15.2 N and 7.6 N of force
    u = position_feedback(f, FORCE, 0.5, 1, 1, rules="paper")
    assert u.model.alpha_l * FORCE.span == pytest.approx(math.sqrt(0.4 * FORCE.span))
    assert u.model.alpha_r * FORCE.span == pytest.approx(math.sqrt(0.2 * FORCE.span))
    tiny = FuzzyLR(0.5, 0.02, 0.02)     # 0.76 N: sqrt would widen it, so it holds
    assert position_feedback(tiny, FORCE, 0.5, 1, 1, rules="paper").model.alpha_l == pytest.approx(0.02)
    b = new_model("beta", integer=False)
    ub = position_feedback(b, FORCE, 0.5, 1, 1, rules="paper")
    assert ub.model.dispersion * FORCE.span == pytest.approx(math.sqrt(b.dispersion * FORCE.span), rel=1e-6)
    with pytest.raises(ParamError):     # a table in metres: every dispersion < 1 m would widen
        ParamSpec("place.x", 0.1, 0.9, "m", shrink="sqrt")


@pytest.mark.parametrize("amount,world", [((3, "cm"), 0.03), ((25, "mm"), 0.025), ((0.1, "m"), 0.1)])
def test_quantitative_move_is_exactly_that_world_distance(amount, world):
    for m in all_models():
        u = position_feedback(m, PLACE, 0.5, -1, None, amount=amount)
        assert PLACE.to_world(0.5) - PLACE.to_world(u.value) == pytest.approx(world, abs=1e-12)
        assert u.model.dispersion < m.dispersion


def test_percent_amount_is_relative_to_the_current_world_value():
    u = accuracy_feedback(new_model("fuzzy"), SPEED, 0.5, 1, None, amount=(20, "%"))
    w = SPEED.to_world(0.5)
    assert SPEED.to_world(u.value) == pytest.approx(w * 1.2)


def test_length_amount_on_a_speed_is_an_error():
    with pytest.raises(ParamError) as e:
        accuracy_feedback(new_model("beta"), SPEED, 0.5, 1, None, amount=(3, "cm"))
    assert "speed" in e.value.message("en") and e.value.message("es") != e.value.message("en")
    with pytest.raises(ParamError):
        position_feedback(new_model("beta"), PLACE, 0.5, 1, None, amount=(3, "inch"))


@pytest.mark.parametrize("rules", ["paper", "adaptive"])
def test_a_move_past_the_edge_stops_there(rules):
    for m in all_models():
        u = position_feedback(m, PLACE, 0.95, 1, 5, rules=rules)
        assert u.value == 1.0 and u.clipped and u.delta == pytest.approx(0.05)
        assert 0 < u.model.center <= 1.0 and math.isfinite(u.model.dispersion)
        d = position_feedback(m, PLACE, 0.0, -1, 3, rules=rules)
        assert d.value == 0.0 and d.clipped and d.delta == 0.0


def test_narrow_domain_is_respected():
    spec = ParamSpec("place.z", 0.005, 0.10, "m", domain=(0.1, 0.9))
    assert position_feedback(new_model("fuzzy"), spec, 0.85, 1, 5).value == 0.9


@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_paper_rules_freeze_a_well_taught_parameter_adaptive_does_not(family):
    # the complaint: after ten halvings "much more to the left" moves ~1/1000 of the first time
    moves = {}
    for rules in ("paper", "adaptive"):
        m, v = new_model(family), 0.5
        first = abs(position_feedback(m, PLACE, 0.8, -1, 4, rules=rules).delta)
        for i in range(10):
            u = position_feedback(m, PLACE, v, 1 if i % 2 else -1, 1, rules=rules)
            m, v = u.model, u.value
        m = approve(m, PLACE, v, rules=rules).model
        last = position_feedback(m, PLACE, 0.8, -1, 4, rules=rules)
        assert not last.clipped
        moves[rules] = abs(last.delta) / first
    assert moves["paper"] < 2e-3
    assert moves["adaptive"] == pytest.approx(1.0)


def test_adaptive_floor_holds_and_paper_falls_through_it():
    for m0 in all_models():
        m, v = m0, 0.5
        for i in range(30):
            u = position_feedback(m, PLACE, v, 1 if i % 2 else -1, 2)
            m, v = u.model, u.value
            assert min(m.spreads()) >= PLACE.floor * (1 - 1e-9)
        p = m0
        for i in range(30):
            p = position_feedback(p, PLACE, 0.5, 1 if i % 2 else -1, 2, rules="paper").model
        assert p.dispersion < PLACE.floor / 10


def test_rewidening_on_repeated_same_direction():
    m = new_model("fuzzy")
    u1 = position_feedback(m, PLACE, 0.5, 1, 2)
    u2 = position_feedback(u1.model, PLACE, u1.value, 1, 2)
    p2 = position_feedback(u1.model, PLACE, u1.value, 1, 2, rules="paper")
    # widened by k for the move; the repeat also says level 2's step was short (learned c_2 x STEP_GAIN);
    # the default rules move a fuzzy number by c_i KAPPA alpha, the paper's by c_i alpha
    assert u2.delta == pytest.approx(2 * STEP_GAIN * KAPPA * p2.delta)
    assert u2.model.dispersion == pytest.approx(u1.model.dispersion)  # holds instead of halving
    assert u2.model.streak == 2 and p2.model.dispersion == pytest.approx(u1.model.dispersion / 2)
    r = position_feedback(u2.model, PLACE, u2.value, -1, 2)  # a reversal brackets the target: shrink
    assert r.model.streak == -1 and r.model.dispersion == pytest.approx(u2.model.dispersion / 2)


def test_big_correction_after_approval_rewidens_to_the_prior():
    m, v = new_model("beta"), 0.5
    for d in (1, -1, 1, -1):
        u = position_feedback(m, PLACE, v, d, 2)
        m, v = u.model, u.value
    m = approve(m, PLACE, v).model
    assert m.streak == 0 and m.dispersion < 0.02
    big = position_feedback(m, PLACE, v, -1, 5)
    assert big.delta == pytest.approx(-C[4] * m.prior, rel=1e-9)
    small = position_feedback(m, PLACE, v, -1, 2)
    assert m.steps[1] < C[1]                 # three reversals at level 2: its step was learned shorter
    assert abs(small.delta) == pytest.approx(m.steps[1] * m.dispersion)


@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_accuracy_feedback_moves_the_centre_not_the_robot_and_follows_eq_10(family):
    m = new_model(family, integer=False) if family == "beta" else new_model(family)
    up = accuracy_feedback(m, SPEED, 0.5, 1, 3, rules="paper")
    down = accuracy_feedback(m, SPEED, 0.5, -1, 3, rules="paper")
    assert up.delta == pytest.approx(m.dispersion) and up.model.center == pytest.approx(up.value)
    assert down.delta == pytest.approx(-m.dispersion)
    assert up.model.dispersion > m.dispersion > down.model.dispersion
    if family == "beta":
        step = GAIN_BETA * C[2] * abs(m.dsigma_dalpha())
        assert up.model.dispersion == pytest.approx(m.dispersion + step, rel=1e-9)
        assert down.model.dispersion == pytest.approx(m.dispersion - step, rel=1e-9)
        assert step == pytest.approx(C[2] * m.dispersion / 4)
    else:
        assert up.model.dispersion == pytest.approx(m.dispersion * (1 + GAIN_FUZZY))


def test_eq10_step_shrinks_relative_to_sigma_as_a_beta_firms_up():
    wide, narrow = Beta(10.0, 10.0, False), Beta(200.0, 200.0, False)
    rel = [(accuracy_feedback(b, SPEED, 0.5, 1, 3).model.dispersion / b.dispersion) - 1 for b in (wide, narrow)]
    assert rel[0] > rel[1] > 0


@pytest.mark.parametrize("rules", ["paper", "adaptive"])
def test_approval_centres_on_the_value_and_shrinks(rules):
    for m in all_models():
        u = approve(m, PLACE, 0.42, rules=rules)
        assert u.value == 0.42 and u.delta == 0.0 and u.model.streak == 0
        assert u.model.center == pytest.approx(0.42, abs=0.1 * m.dispersion)
        assert u.model.dispersion < m.dispersion
        assert approve(m, PLACE, 0.42, rules=rules, reinforce=False).model == m


@pytest.mark.parametrize("call", [
    lambda m: position_feedback(m, PLACE, 0.5, 0, 3), lambda m: position_feedback(m, PLACE, 0.5, 1, 6),
    lambda m: position_feedback(m, PLACE, float("nan"), 1, 3), lambda m: position_feedback(m, PLACE, 0.5, 1, 3, rules="x"),
    lambda m: accuracy_feedback(m, SPEED, 0.5, 1, None), lambda m: approve(m, PLACE, float("inf")),
    lambda m: position_feedback(m, PLACE, 0.5, 1, None, amount=(-3, "cm")),
])
def test_bad_arguments_raise_param_error(call):
    with pytest.raises(ParamError) as e:
        call(new_model("beta"))
    assert e.value.message("es")


def test_numpy_scalars_are_values():
    u = position_feedback(new_model("fuzzy"), PLACE, np.float32(0.25), 1, 3, rules="paper")
    assert u.value == pytest.approx(0.475) and isinstance(u.value, float)


def test_feedback_is_deterministic_and_pure():
    m = new_model("beta")
    before = m.to_dict()
    a = position_feedback(m, PLACE, 0.31, 1, 2)
    b = position_feedback(m, PLACE, 0.31, 1, 2)
    assert a == b and m.to_dict() == before


def test_spec_round_trip_and_world_map():
    for s in (PLACE, SPEED, FORCE, ParamSpec("place.z", 0.005, 0.10, "m", floor=0.02, domain=(0.1, 0.8))):
        assert ParamSpec.from_dict(s.to_dict()) == s
        assert s.from_world(s.to_world(0.3)) == pytest.approx(0.3)
    lib = ParamSpec.from_dict({"world": [2, 40], "unit": "N", "constants": [1, 2, 3, 4, 5], "shrink": "halve",
                               "floor": 0.01, "family": "fuzzy", "center": 0.5, "dispersion": None})
    assert (lib.world_lo, lib.world_hi, lib.constants) == (2, 40, (1, 2, 3, 4, 5))
    for bad in ({"world": [1, 1]}, {"world": [0, 1], "constants": [3, 2, 1, 4, 5]}, {"world": [0, 1], "floor": 0.7},
                {"world": [0, 1], "shrink": "cube"}, {"world": [0, 1], "domain": [0.5, 0.2]}, {}):
        with pytest.raises(ParamError):
            ParamSpec.from_dict(bad)


# ---------------------------------------------------------------- property tests of the invariants

@st.composite
def any_model(draw):
    c = draw(st.floats(0.0, 1.0))
    which = draw(st.sampled_from(["lr", "tri", "trap", "beta_i", "beta_r"]))
    s = draw(st.floats(1e-10, 30.0))
    if which == "lr":
        return FuzzyLR(c, s, draw(st.floats(1e-10, 30.0)), draw(st.sampled_from(list(Shape))),
                       draw(st.sampled_from(list(Shape))), streak=draw(st.integers(-4, 4)))
    if which == "tri":
        return Triangular(c, s, draw(st.floats(1e-10, 30.0)))
    if which == "trap":
        return Trapezoidal(c, s, s * 2, s * 0.5, s)
    return Beta.fit(c, min(s, 0.3), integer=which == "beta_i", streak=draw(st.integers(-4, 4)))


EVENTS = st.lists(st.tuples(st.sampled_from(["pos", "acc", "ok"]), st.sampled_from([1, -1]), st.integers(1, 5)),
                  min_size=1, max_size=25)


@settings(max_examples=60, deadline=None)
@given(any_model(), st.floats(0.0, 1.0), EVENTS, st.sampled_from(["paper", "adaptive"]), st.booleans())
def test_no_sequence_of_feedback_breaks_an_invariant(m, v, events, rules, sqrt):
    spec = FORCE if sqrt else PLACE
    for kind, d, level in events:
        if kind == "pos":
            u = position_feedback(m, spec, v, d, level, rules=rules)
        elif kind == "acc":
            u = accuracy_feedback(m, spec, v, d, level, rules=rules)
        else:
            u = approve(m, spec, v, rules=rules)
        assert 0.0 <= u.value <= 1.0 and math.isfinite(u.delta)
        if kind != "ok":
            assert u.delta == 0.0 or math.copysign(1, u.delta) == d
            assert u.clipped or u.delta != 0.0
        m, v = u.model, u.value
        assert all(math.isfinite(s) and s > 0 for s in m.spreads()) and math.isfinite(m.center)
        if rules == "adaptive":
            assert min(m.spreads()) >= spec.floor * (1 - 1e-9)
        if m.kind == "beta" and m.integer:
            assert isinstance(m.alpha, int) and isinstance(m.beta, int) and m.alpha >= 1 and m.beta >= 1
        assert np.all(np.isfinite(m.density(np.linspace(0, 1, 11))))
        assert model_from_dict(m.to_dict()) == m


@settings(max_examples=60, deadline=None)
@given(any_model(), st.floats(0.2, 0.8), st.sampled_from([1, -1]), st.sampled_from(["paper", "adaptive"]))
def test_delta_grows_with_the_level(m, v, d, rules):
    sizes = [abs(position_feedback(m, PLACE, v, d, lv, rules=rules).delta) for lv in range(1, 6)]
    clipped = [position_feedback(m, PLACE, v, d, lv, rules=rules).clipped for lv in range(1, 6)]
    for a, b, cb in zip(sizes, sizes[1:], clipped[1:]):
        assert b > a or (cb and b == a) or b == pytest.approx(a, abs=1e-300)
