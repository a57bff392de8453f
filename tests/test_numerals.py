"""Spanish numbers for a person have a decimal comma, English ones a decimal point; what a program
reads (JSON, the program's code, the database) keeps the point (fbcli/numerals.py)."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest

from fbcli.messages import say
from fbcli.numerals import in_words, localised, number, number_list
from fbcli.plots import series_plot
from fbcli.render import Style, render_turn
from fbcli.report import build, render_html, render_text

POINT = re.compile(r"\d\.\d")


def test_a_number_has_the_languages_decimal_sign():
    assert number(0.244, "+.3f", "es") == "+0,244" and number(0.244, "+.3f", "en") == "+0.244"
    assert number(20.8, ".1f", "es") == "20,8" and number(3, "d", "es") == "3"
    assert number_list((0.85, 0.225), ".3f", "es") == "0,850; 0,225"
    assert number_list((0.85, 0.225), ".3f", "en") == "0.850, 0.225"


def test_someone_elses_text_gets_decimal_commas_between_digits_only():
    assert in_words("ninguna postura llega a (0.300, -0.200, 0.050) m.", "es") == \
        "ninguna postura llega a (0,300; -0,200; 0,050) m."
    assert in_words("(0.300, 0.200) m", "en") == "(0.300, 0.200) m"
    assert in_words("parado. Luego, 3 cosas", "es") == "parado. Luego, 3 cosas"


def test_a_sentences_numbers_are_localised_but_its_counts_are_not():
    f = localised({"center": 0.5, "n": 3, "np": np.float64(0.25), "word": "x", "flag": True}, "es")
    assert f"{f['center']:.3f} {f['n']} {f['np']:.2f} {f['word']} {f['flag']}" == "0,500 3 0,25 x True"
    assert say("pressed", "es", force=12.25) == "He pulsado el botón con 12,2 N; corrígeme o di vale."
    assert say("pressed", "en", force=12.25) == "Pressed the button with 12.2 N — correct me, or say OK."


@pytest.fixture
def session(fake_session):
    return fake_session(seed=3, lang="es", shared_priors=True)


SPANISH = ("coloca el martillo en el otro extremo de la mesa", "un poco más a la izquierda", "más despacio",
           "vale", "deshaz", "muestra los parámetros", "muestra el historial")


def test_a_spanish_screen_has_decimal_commas_and_its_json_numbers(session):
    """It wrote «+0.244 m», «20.8 %» in Spanish prose and rows; the Turn JSON's values stay numbers."""
    seen = 0
    for line in SPANISH:
        t = session.handle(line)
        assert t.ok, t.message
        shown = render_turn(t, Style(width=100, plots="all", verbose=True))
        prose = [x for x in shown if "#" not in x]            # a program listing line is code
        assert not [x for x in prose if POINT.search(x)], line
        seen += sum(bool(re.search(r"\d,\d", x)) for x in shown)
        j = json.loads(json.dumps(t.to_json()))
        for p in j["parameters"].values():
            assert isinstance(p["value"], float) and isinstance(p["world"], float)
    assert seen > 20


def test_the_spanish_report_has_decimal_commas_and_its_json_does_not(session):
    for line in SPANISH[:4] + ("coloca el martillo en el otro extremo de la mesa", "vale"):
        session.handle(line)
    doc = build(session.db)
    text = "\n".join(render_text(doc, width=100, lang="es"))
    assert not POINT.search(text.split("\n", 1)[1]) and re.search(r"\d,\d{3}±\d,\d{3}", text)
    assert POINT.search("\n".join(render_text(doc, width=100, lang="en")))
    html = render_html(doc, lang="es")
    shown = re.sub(r"<(script|style).*?</\1>|<[^>]*>", " ", html, flags=re.S)       # what a reader sees
    assert not POINT.search(shown.split("informe de fbcli", 1)[1]) and re.search(r"\d,\d", shown)
    assert isinstance(doc["executions"][0]["params"]["place.x"]["center"], float)


def test_a_plots_axis_has_the_languages_decimal_sign():
    assert "   0,50 ┤" in series_plot([("a", [0.5, 0.25])], lang="es")[0]
    assert "   0.50 ┤" in series_plot([("a", [0.5, 0.25])])[0]
