"""The confidence's pieces (no audio, no decoder): evidence, logistic fit, bands, risk, the three outcomes."""
from __future__ import annotations

import math

import numpy as np
import pytest

from fbcli.errors import ParseError
from fbcli.language import parse
from fbcli.voice import confidence as cm
from fbcli.voice.understand import understand


def test_edit_distance():
    assert cm.edit_distance("L EH F T".split(), "L EH F T".split()) == 0
    assert cm.edit_distance("T EH N".split(), "DH EH N".split()) == 1
    assert cm.edit_distance([], "A B".split()) == 2
    assert cm.edit_distance("A B C".split(), "A C".split()) == 1


def test_word_ratios_compare_each_word_with_the_loop_over_its_frames():
    # the loop scores -10 a frame everywhere; word 1 scores -10 a frame (as well), word 2 -30 (worse)
    phones = [(0, 9, -100.0), (10, 19, -100.0)]
    words = [(0, 9, -100.0), (10, 19, -300.0)]
    assert cm.word_ratios(words, phones, 20) == pytest.approx([0.0, -20.0])


def _cal(bands=((math.inf, 0.9, 0.97, 0.4),)):
    return cm.Calibration(mean=(0.0,) * 6, scale=(1.0,) * 6, weights=(1.0, -2.0, 0.0, 0.0, -1.0, 0.0), bias=0.0,
                          bands=bands)


def test_confidence_is_the_logistic_of_the_standardised_evidence():
    e = cm.Evidence(ratio=1.0, phone_error=0.25, word_ratio_min=0.0, frames_per_phone=8.0, uncovered=0.0,
                    log_phones=2.0)
    assert _cal().confidence(e) == pytest.approx(1 / (1 + math.exp(-(1.0 - 0.5))))
    worse = cm.Evidence(ratio=1.0, phone_error=0.9, word_ratio_min=0.0, frames_per_phone=8.0, uncovered=0.0,
                    log_phones=2.0)
    assert _cal().confidence(worse) < _cal().confidence(e)


def test_decide_three_outcomes_and_the_risky_band():
    c = _cal()
    assert c.decide(0.95, 60.0) == "act"
    assert c.decide(0.95, 60.0, risky=True) == "confirm"
    assert c.decide(0.98, 60.0, risky=True) == "act"
    assert c.decide(0.5, 60.0) == "confirm"
    assert c.decide(0.3, 60.0) == "refuse"
    never = _cal(bands=((math.inf, 1.0, 1.0, 0.4),))        # a band the calibration had too few rows for
    assert never.decide(1.0, 60.0) == "confirm" and never.decide(1.0, 60.0, risky=True) == "confirm"


def test_thresholds_follow_the_estimated_snr():
    c = _cal(bands=((12.0, 0.99, 0.995, 0.6), (math.inf, 0.8, 0.9, 0.3)))
    assert c.band(8.0) == (0.99, 0.995, 0.6)
    assert c.band(40.0) == (0.8, 0.9, 0.3)
    assert c.decide(0.9, 40.0) == "act" and c.decide(0.9, 8.0) == "confirm"
    assert c.decide(0.5, 8.0) == "refuse" and c.decide(0.5, 40.0) == "confirm"


def test_calibration_json_round_trip_and_feature_check():
    c = _cal()
    assert cm.Calibration.from_json(c.to_json()) == c
    bad = dict(c.to_json(), features=["ratio"])
    with pytest.raises(ValueError):
        cm.Calibration.from_json(bad)


def test_shipped_calibration_loads_and_has_ordered_bands():
    from fbcli.voice.calibration import CALIBRATION
    c = cm.Calibration.from_json(CALIBRATION)
    belows = [b[0] for b in c.bands]
    assert belows == sorted(belows) and math.isinf(belows[-1])
    for _, act, risky, conf in c.bands:
        assert 0.0 < conf <= act <= risky <= 1.0


def test_fit_logistic_separates_and_uses_only_what_it_is_given():
    rng = np.random.default_rng(0)
    x = np.vstack([rng.normal(2, 1, (50, 6)), rng.normal(-2, 1, (50, 6))])
    y = np.r_[np.ones(50), np.zeros(50)]
    mean, scale, w, b = cm.fit_logistic(x, y)
    cal = cm.Calibration(tuple(mean), tuple(scale), tuple(w), b, ((math.inf, 0.5, 0.5, 0.5),))
    got = [cal.confidence(cm.Evidence(*row)) >= 0.5 for row in x]
    assert sum(g == bool(t) for g, t in zip(got, y)) >= 95


@pytest.mark.parametrize("text,holding,risky", [
    ("a little more to the left", False, False),
    ("very much more to the left", False, True),          # level 5
    ("a great deal higher", False, True),
    ("three centimeters to the left", False, False),
    ("ten centimeters to the left", False, True),         # 10 cm
    ("nine centimeters to the left", False, False),
    ("twenty millimetres to the right", False, False),
    ("one metre to the left", False, True),
    ("ten percent faster", False, False),
    ("put the cube on the shelf", False, False),
    ("put the cube on the shelf", True, True),            # a new command while holding
    ("ok", True, False),
])
def test_is_risky(text, holding, risky):
    assert cm.is_risky(parse(text), holding) is risky


def _understand(heard, conf, *, act=0.9, risky_act=0.97, confirm=0.4, truncated=False, holding=False):
    cal = cm.Calibration((0.0,) * 6, (1.0,) * 6, (1.0,) + (0.0,) * 5, 0.0, ((math.inf, act, risky_act, confirm),))
    return understand(heard, conf, parse, truncated=truncated, decide=lambda c, r: cal.decide(c, 60.0, r),
                      risky=lambda i: cm.is_risky(i, holding))


def test_understand_acts_confirms_refuses():
    a = _understand("a little more to the left", 0.95)
    assert a.outcome == "act" and a.ok and a.intent.to_json()["axis"] == "x"
    c = _understand("a little more to the left", 0.6)
    assert c.outcome == "confirm" and not c.ok and c.intent is not None
    r = _understand("a little more to the left", 0.2)
    assert r.outcome == "refuse" and not r.ok and "a little more to the left" in r.error("en")
    assert "confianza" in r.error("es")
    assert c.voice_json() == {"heard": "a little more to the left", "confidence": 0.6, "outcome": "confirm"}


def test_understand_risky_needs_the_higher_band():
    assert _understand("very much more to the left", 0.95).outcome == "confirm"
    assert _understand("very much more to the left", 0.99).outcome == "act"
    assert _understand("put the cube on the shelf", 0.95, holding=True).outcome == "confirm"
    assert _understand("put the cube on the shelf", 0.95).outcome == "act"


def test_understand_refuses_what_cannot_be_acted_on_whatever_the_confidence():
    for heard, kw in (("", {}), ("a little more to the left", {"truncated": True}), ("what time is it", {})):
        u = _understand(heard, 0.999, **kw)
        assert u.outcome == "refuse" and u.intent is None and u.error("en").startswith("not understood")
    with pytest.raises(ParseError):
        parse("what time is it")


def test_a_decoded_row_today_s_parser_refuses_is_refused_in_the_figures():
    """evaluate.outcome_of (bench/voice.py, the calibration) refuses, as understand does, a row whose
    heard text the parser no longer takes (decoded rows are cached across grammar changes)."""
    from fbcli.voice import evaluate
    from fbcli.voice.decoder import default_calibration
    cal = default_calibration()
    row = {"heard": "what time is it", "evidence": [0.0, 0.0, 0.0, 8.0, 0.0, 2.0], "intent": {"kind": "approval"},
           "truncated": False, "snr_db": 99.0}
    assert evaluate.outcome_of(row, cal, parse) == "refuse"
    assert evaluate.intent_of("what time is it", parse) is None
    assert evaluate.intent_of("a little more to the left", parse)["axis"] == "x"
