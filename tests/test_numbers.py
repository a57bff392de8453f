"""Amounts as typed (fbcli/language/numbers.py): a sign with a direction word is refused, each
language's thousands separator and decimal mark are read as that language writes them (a form it
does not write is asked about), numbers no amount can be are refused, a zero amount changes nothing,
and full-width letters are folded (NFKC) before the grammar reads them."""
from __future__ import annotations

import pytest
from fake_session import parser, session  # noqa: F401

from fbcli.language.errors import ParseError


@pytest.mark.parametrize("text, lang", [("-2 cm to the left", "en"), ("−2 cm a la izquierda", "es"),
                                        ("- 2 cm to the right", "en"), ("-0 cm to the left", "en"),
                                        ("move it -5 mm higher", "en"), ("-2 cm", "en")])
def test_a_signed_amount_is_refused_asking_for_amount_and_direction(parser, text, lang):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.lang == lang and e.value.candidate is None
    assert "without a sign and the direction" in e.value.message("en")
    assert "sin signo y la dirección" in e.value.message("es")


@pytest.mark.parametrize("text, value, unit, lang", [
    ("1,000 mm to the right", 1000, "mm", "en"), ("1.000 mm a la derecha", 1000, "mm", "es"),
    ("1,000,000 mm to the right", 1000000, "mm", "en"), ("1.000,5 mm más a la derecha", 1000.5, "mm", "es"),
    ("1,000.5 mm to the right", 1000.5, "mm", "en"), ("2,5 cm a la izquierda", 2.5, "cm", "es"),
    ("move it 1.5 cm to the left", 1.5, "cm", "en"), ("0.125 m to the left", 0.125, "m", "en"),
    ("2,5 cm", 2.5, "cm", "en"), ("1.5 cm", 1.5, "cm", "en"), ("1,000,000 mm", 1000000, "mm", "en"),
    ("un centímetro y medio a la izquierda", 1.5, "cm", "es"), ("20 % faster", 20, "%", "en"),
])
def test_numbers_are_read_as_their_language_writes_them(parser, text, value, unit, lang):
    intent = parser.parse(text)
    assert intent.lang == lang and intent.amount.to_json() == {"value": value, "unit": unit}


@pytest.mark.parametrize("text, said, meant", [("1,5 cm to the left", "1.5 cm to the left", 1.5),
                                               ("1.5 cm a la izquierda", "1,5 cm a la izquierda", 1.5),
                                               ("0,500 m to the left", "0.5 m to the left", 0.5)])
def test_the_other_languages_decimal_mark_is_asked_about_never_taken(parser, text, said, meant):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate.text == said and e.value.candidate.intent.amount.value == meant


@pytest.mark.parametrize("text, readings", [("1.000 mm to the right", "1 or 1000"),
                                            ("1,000 mm a la derecha", "1 or 1000"), ("1.000 mm", "1 or 1000"),
                                            ("1,000 mm", "1 or 1000")])
def test_a_number_its_language_does_not_settle_is_asked_which(parser, text, readings):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert readings in e.value.message("en") and e.value.candidate is None


@pytest.mark.parametrize("text", ["NaN cm to the left", "1e309 cm to the left", "inf cm to the left",
                                  "infinito cm a la izquierda", "1.2.3 cm to the left"])
def test_numbers_no_amount_can_be_are_refused_with_a_message(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert "nothing was done" in e.value.message("en") and e.value.candidate is None


def test_a_number_too_long_for_a_float_changes_nothing(session):
    assert session.handle("give me the cube").ok
    values = dict(session.run.values)
    t = session.handle("1" + "0" * 400 + " mm to the right")
    assert not t.ok and "too large" in t.message and session.run.values == values


@pytest.mark.parametrize("text, said", [
    ("0 cm to the left", "An amount of 0 asks for no change"), ("0,0 mm más a la izquierda", "Una cantidad de 0"),
    ("0 % faster", "An amount of 0 asks for no change"), ("0.0 cm", "An amount of 0 asks for no change")])
def test_a_zero_amount_changes_nothing_and_says_so_in_the_users_language(session, text, said):
    assert session.handle("put the pliers in the middle of the table").ok
    assert session.handle("a little more to the left").ok        # "0.0 cm" alone: the last one by 0
    models = {n: m.to_dict() for n, m in session.run.models.items()}
    values, events = dict(session.run.values), len(session.db.history("ana", None, limit=100))
    t = session.handle(text)
    assert not t.ok and t.message.startswith(said) and t.to_json()["parameters"] == {}
    assert {n: m.to_dict() for n, m in session.run.models.items()} == models and session.run.values == values
    assert len(session.db.history("ana", None, limit=100)) == events


def test_full_width_letters_are_folded_and_ok_approves(parser, session):
    assert parser.parse("ＯＫ").kind == "approval"
    assert parser.parse("２ｃｍ to the left").amount.to_json() == {"value": 2, "unit": "cm"}
    assert session.handle("give me the cube").ok
    t = session.handle("ＯＫ")
    assert t.ok and t.to_json()["parameters"] and session.run.phase == "done"


def test_only_width_and_font_forms_are_folded():
    from fbcli.language.normalise import folded
    assert folded("ＯＫ？ ２ｃｍ 𝐎𝐊\u3000") == "OK? 2cm OK "
    assert folded("nº 2 … ﬁ") == "nº 2 … ﬁ"           # «nº» must not read "no", nor "…" three dots


@pytest.mark.parametrize("text, name, lang", [("I am Nan", "Nan", "en"), ("soy Nan", "Nan", "es"),
                                              ("me llamo Nan", "Nan", "es"), ("I am Inf", "Inf", "en")])
def test_a_user_called_nan_is_set_not_refused_as_an_amount(parser, text, name, lang):
    """NaN and inf are refused only where an amount stands (before a unit): a name is a name."""
    assert parser.parse(text).to_json() == {"kind": "meta", "action": "set_user", "arg": name, "lang": lang}


@pytest.mark.parametrize("text", ["a bit to the left - 2 cm", "more to the left – 2 cm", "a bit to the left — 2 cm"])
def test_a_spaced_dash_after_words_is_punctuation_not_a_sign(parser, text):
    intent = parser.parse(text).to_json()
    assert intent["axis"] == "x" and intent["direction"] == -1 and intent["amount"] == {"value": 2, "unit": "cm"}


def test_a_sign_refusal_quotes_the_sign_as_typed(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("more to the left –2 cm")
    assert "'more to the left –2 cm'" in e.value.message("en")
