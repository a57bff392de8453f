"""The paper's experiments: Tables I and II, Fig. 5, and learning with a simulated operator."""
import numpy as np
import pytest

from fbcli.params import ParamSpec, new_model, position_feedback
from fbcli.params.paper import TABLE_I, TABLE_II, fig5, replay
from fbcli.params.simulate import hedge, run_once, trial

SPEC = ParamSpec("p", 0.0, 1.0, "m")


def _sign(x):
    return (x > 0) - (x < 0)


@pytest.mark.parametrize("rules", ["paper", "adaptive"])
@pytest.mark.parametrize("table,family", [(TABLE_I, "fuzzy"), (TABLE_II, "beta")])
def test_tables_directions_and_shrinking_agree_with_the_paper(table, family, rules):
    rows = replay(table, new_model(family), SPEC, rules=rules)
    for i, r in enumerate(rows[:-1]):
        paper_move = table[i + 1].paper_p - table[i].paper_p
        if table is TABLE_II and i == 3:
            continue  # the paper's own inconsistency (see next test)
        assert _sign(r.delta) == _sign(paper_move) == r.step.direction
    if rules == "paper":
        disp = [rows[0].dispersion_before] + [r.dispersion_after for r in rows]
        assert all(b < a for a, b in zip(disp, disp[1:]))


def test_table_one_magnitudes_order_by_hedge_as_in_the_paper():
    rows = replay(TABLE_I, new_model("fuzzy"), SPEC)
    # "a little more to the left" then "much more": the paper moved 0.025 then 0.106
    assert abs(rows[2].delta) < abs(rows[3].delta)
    assert abs(rows[0].delta) == pytest.approx(0.225)   # the paper: 0.500 -> 0.725


def test_table_two_last_row_cannot_follow_from_the_rules():
    # 0.381, "a little more" (to the left) -> the paper printed 0.751: right, and further than any c_i sigma
    rows = replay(TABLE_II, new_model("beta"), SPEC)
    m = rows[2].model
    for level in range(1, 6):
        u = position_feedback(m, SPEC, 0.381, -1, level, rules="paper")
        assert u.value < 0.381 < 0.751


def test_fig5_moves_right_with_sigma_falling_by_about_one_over_k():
    models = fig5(new_model("beta"), SPEC)
    means = [m.center for m in models]
    sig = [m.dispersion for m in models]
    assert all(b > a for a, b in zip(means, means[1:]))
    assert all(b / a == pytest.approx(0.5, abs=0.03) for a, b in zip(sig, sig[1:]))
    assert all(isinstance(m.alpha, int) for m in models)


def test_simulated_operator_hedges_by_error_size():
    assert [hedge(e) for e in (0.01, 0.05, -0.1, 0.25, 0.6)] == [1, 2, 3, 4, 5]


def test_a_run_ends_within_tolerance():
    rng = np.random.default_rng(4)
    ep = run_once(new_model("beta"), SPEC, 0.83, rng, "adaptive")
    assert ep.converged and abs(ep.model.center - 0.83) <= 0.02 + 1e-9


@pytest.mark.parametrize("family", ["fuzzy", "beta"])
def test_adaptive_rules_reteach_where_the_papers_freeze(family):
    spec = ParamSpec("place.x", 0.0, 0.8, "m", floor=0.005)
    out = {}
    for rules in ("paper", "adaptive"):
        rng = np.random.default_rng(99)
        res = []
        for _ in range(15):
            t = float(rng.uniform(0.1, 0.9))
            res.append(trial(new_model(family), spec, t, t + 0.3 if t < 0.5 else t - 0.3, rng, rules, later=5))
        out[rules] = (np.median([r.first for r in res]), np.mean([r.later_right for r in res]),
                      np.median([r.reteach for r in res]))
    assert out["adaptive"][0] <= 3 and out["adaptive"][2] <= 5
    assert out["paper"][2] > 2 * out["adaptive"][2]
