"""Unknown words outside the request (fbcli/language/strays.py): left out, then asked about; in a
slot of the request: refused. "zorp" / "blicket" stand for any word fbcli does not know."""
from __future__ import annotations

import pytest

from fbcli.language import ParseError, Parser, strays
from fbcli.language.fallback import STRAY_COST
from fallback_shared import assert_asks_or_understands, offered


@pytest.fixture(scope="module")
def parser():
    return Parser()


_candidate = offered


# (set apart by a comma at an edge, "zorp, move it a little to the left" is understood exactly since
# session 7: readings.py, tests/test_paraphrase_classes.py)
@pytest.mark.parametrize("typed,proposed", [
    ("zorp move it a little to the left", "move it a little to the left"),      # right before the verb
    ("zorp ponlo a la izquierda", "ponlo a la izquierda"),
    ("zorp could you move it a little to the left", "could you move it a little to the left"),
    ("make it a lot faster zorp", "make it a lot faster"),                     # a tag after the request
                                                                                # ("make it" + a correction: session 6)
    ("scoot it left a bit zorp", "scoot it left a bit"),                       # after a hedge's amount
    ("a bit more gently zorp", "a bit more gently"),                           # after an adverb
    ("zorp that's lovely", "that's lovely"),     # before a copula's contraction
])
def test_an_unknown_word_outside_the_request_is_left_out_and_asked_about(parser, typed, proposed):
    c = _candidate(parser, typed)
    assert c is not None and c.text == proposed
    assert parser.parse_exact(c.text) == c.intent and c.distance >= STRAY_COST


@pytest.mark.parametrize("text", [
    "zorp it a little to the left",            # before a pronoun: the verb's own slot
    "zorp to the left",                        # "dance to the left"
    "zorp faster", "zorp más rápido",          # "spin faster", «baila más rápido»
    "put the zorp on the shelf",               # after an article: the object
    "put it on the left zorp",                 # the noun of "the left …" ("the left burner")
    "move it to the right zorp",
    "ponlo a la izquierda del zorp",           # after a preposition
    "press zorp", "grab zorp",                 # after a verb: its object
    "can you zorp", "please zorp",             # after a subject, a modal, "please": a verb
    "move it a little zorp to the left",       # inside the request
    "slower zorp",                             # one known word of two: too little known ("faster music")
    "zorp, blicket, glorp, move it left",      # more than two
    "more sugar zorp",                         # after "more": what there should be more of
    "put it on the table zorp",                # after a noun that follows an article ("the table lamp")
    "put the cube on the shelf zorp",
])
def test_an_unknown_word_in_a_slot_of_the_request_is_refused(parser, text):
    assert _candidate(parser, text) is None


@pytest.mark.parametrize("text", [
    "turn left at the lights", "press play", "can you dance", "dance to the left", "spin faster",
    "put the kettle on", "pick up the red apple", "put it on the left burner", "walk slower",
    "gira a la izquierda en la esquina", "baila más rápido", "slow down, you're talking too fast",
    "the hammer is quite heavy, no?", "tell me a joke, mate", "cuéntame un chiste, pana",
    "uf, hace calor hoy, ¿cierto?", "faster music", "ahorita vengo, no toques nada",
])
def test_out_of_domain_with_known_words_stays_refused(parser, text):
    assert _candidate(parser, text) is None


def test_find_returns_the_spans_of_the_strays_only():
    def known(w):
        return w != "zorp"

    def verb(w):
        return w == "move"

    text = "zorp move it left"
    assert strays.find(text, known, verb, lambda w: False) == [(0, 4)]
    assert strays.without(text, strays.find(text, known, verb, lambda w: False)).split() == ["move", "it", "left"]
    assert strays.find("move zorp left", known, verb, lambda w: False) == []
    assert strays.find("move it left", known, verb, lambda w: False) == []


def test_vocatives_and_interjections_are_fillers(parser):
    """A general class in the lexicon, both languages: dropped anywhere at a filler's cost."""
    for typed, meant in (("bro a bit more to the left", "a bit more to the left"),
                         ("más a la izquierda pana", "más a la izquierda"), ("oof slower please", "slower please"),
                         ("jeez, a bit higher", "a bit higher")):
        assert_asks_or_understands(parser, typed, meant)    # at an edge they are now a reading: exact


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_PIECES = ["zorp", "blicket", ",", ".", "no", "wait", "but", "pero", "digo", "I mean", "because", "it's", "is",
           "so", "the", "a", "more", "left", "to", "slower", "please", "would you be so kind as to", "for me",
           "put", "hammer", "shelf", "on", "pon", "el", "martillo", "en", "la", "estantería", "más", "izquierda",
           "que", "se", "cae", "than", "that", "right now", "un", "poco", "mate", "pana", "too", "fast"]


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.one_of(st.sampled_from(_PIECES), st.text(max_size=6)), max_size=12))
def test_the_structural_rules_never_raise_nor_propose_what_the_grammar_rejects(parser, pieces):
    """Repairs, strays, request frames, explanations: whatever they offer is a sentence of the
    grammar with that intent (the hypothesis test of tests/test_fallback.py, with clauses)."""
    text = " ".join(pieces)
    try:
        parser.parse(text)
    except ParseError as e:
        if e.candidate is not None:
            assert parser.parse_exact(e.candidate.text) == e.candidate.intent


# session 8: a clause of its own made of words fbcli does not know as such, even when one is a close
# spelling of a word of the grammar that names nothing ("shame" ~ "same", "eish", "ang" ~ "and"), and the
# discourse particles of Philippine, Hong Kong and South African English as fillers
@pytest.mark.parametrize("typed,proposed", [
    ("That's too rough, shame", "That's too rough"),
    ("faster naman, ang bagal", "faster"),
    ("stick the cube on the right end of the table, tidy", "stick the cube on the right end of the table"),
    ("Eish, it must go a lot further back", "go a lot further back"),
    ("wait stop muna", "wait stop"),
    ("Too much left already", "Too much left"),
    ("a bit too far to the right ar", "a bit too far to the right"),
])
def test_an_aside_of_unknown_words_or_particles_is_left_out(parser, typed, proposed):
    # asked about, or (the grammar's session-8 classes: particles, obligation, "already") read exactly
    assert_asks_or_understands(parser, typed, proposed)


@pytest.mark.parametrize("text", ["play some music, shame", "more to the left, lfet", "tell me a joke, shame",
                                  "open the window, ang bagal"])
def test_an_aside_beside_no_request_or_a_misspelt_direction_is_no_licence(parser, text):
    c = _candidate(parser, text)
    assert c is None or c.intent.to_json().get("direction") in (None, -1)
