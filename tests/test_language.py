"""fbcli.language with the real grammar: the utterance table, errors in both languages, fuzzing."""
from __future__ import annotations

import json
import os
import unicodedata
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cache_home import shared_cache_home
from fbcli.errors import FbcliError
from fbcli.language import ParseError, Parser
from fbcli.language.intent import intent_from_json

DATA = Path(__file__).parent / "data" / "utterances.tsv"


def _rows(path: Path) -> list[tuple[str, dict]]:
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            utterance, expected = line.split("\t")
            rows.append((utterance, json.loads(expected)))
    return rows


ROWS = _rows(DATA) + _rows(DATA.with_name("utterances_more.tsv"))   # the examples, then session 5's pins


@pytest.fixture(scope="session")
def parser() -> Parser:
    return Parser(cache_dir=os.path.join(shared_cache_home(), "fbcli"))    # the run's tables, read


def _subset(expected, actual) -> bool:
    if isinstance(expected, dict):
        return isinstance(actual, dict) and all(k in actual and _subset(v, actual[k]) for k, v in expected.items())
    return expected == actual


def test_table_is_big_and_varied():
    assert len(ROWS) >= 300
    langs = {e["lang"] for _, e in ROWS}
    kinds = {e["kind"] for _, e in ROWS}
    assert langs == {"en", "es"} and kinds == {"command", "correction", "approval", "meta"}


@pytest.mark.parametrize("utterance,expected", ROWS, ids=[f"{i}:{u}" for i, (u, _) in enumerate(ROWS)])
def test_utterance_table(parser, utterance, expected):
    got = parser.parse(utterance).to_json()
    assert _subset(expected, got), got
    assert intent_from_json(got).to_json() == got     # the JSON round-trips exactly


def test_decomposed_accents_parse_like_composed(parser):
    nfd = unicodedata.normalize("NFD", "más rápido")
    assert nfd != "más rápido"
    assert parser.parse(nfd) == parser.parse("más rápido")


def test_set_user_keeps_the_users_casing(parser):
    assert parser.parse("soy McEnroe").arg == "McEnroe"
    assert parser.parse("I am ANA").arg == "ANA"
    assert parser.parse("soy  maría   JOSÉ").arg == "maría JOSÉ"        # one space between the words


@pytest.mark.parametrize("utterance,understood,word", [
    ("I am Ana go home", "I am Ana", "go"),                 # a command is never part of a name
    ("soy Ana pon el cubo en la caja", "soy Ana", "pon"),
    ("I'm Ana undo", "I'm Ana", "undo"),
    ("soy Ana María más despacio", "soy Ana María", "más"),
    ("soy María de", "soy María", "de"),                    # a particle only inside a name
    ("soy Ana de por favor", "soy Ana", "de"),
    ("soy Ana María José Luis", "soy Ana María José", "Luis"),   # three words at most
])
def test_set_user_refuses_what_is_not_a_name(parser, utterance, understood, word):
    with pytest.raises(ParseError) as e:
        parser.parse(utterance)
    assert (e.value.understood, e.value.word) == (understood, word)


@pytest.mark.parametrize("utterance, understood, word", [
    ("much more softly slightly", "much more softly", "slightly"),        # two hedges
    ("a little more to the left a bit", "a little more to the left a", "bit"),   # "a" may start "a centimetre"
    ("slightly a the left", "slightly a", "the"),                        # Spanish "a" + English "the"
])
def test_one_hedge_at_most_and_no_half_spanish_preposition(parser, utterance, understood, word):
    """Paths no speaker means: refused typed, and (the same grammar) never heard by the recogniser."""
    with pytest.raises(ParseError) as e:
        parser.parse(utterance)
    assert f"'{understood}' but not '{word}'" in e.value.message_en


def test_a_hedge_with_an_amount_is_still_an_amount(parser):
    it = parser.parse("a little more to the left by 2 cm").to_json()
    assert it["axis"] == "x" and it["direction"] == -1 and it["amount"] == {"value": 2, "unit": "cm"}


def test_lang_is_the_majority_of_the_words(parser):
    assert parser.parse("more a la izquierda").lang == "es"          # more vs la, izquierda ("a" is both)
    assert parser.parse("much more a la izquierda").lang == "en"     # a tie: the first marked word decides
    assert parser.parse("ok").lang == "en"                              # no marked word
    assert parser.parse("vale").lang == "es"


def test_words_glued_together_are_not_split(parser):
    # the grammar never splits "ala" into "a" + "la" (the readings read «ala» before a direction or a
    # place as «a la»: «ala izquierda»; not before anything else)
    with pytest.raises(ParseError) as e:
        parser.parse("ala abajo")
    assert e.value.word == "ala"
    with pytest.raises(ParseError) as e:
        parser.parse("more to the lefty")
    assert e.value.word == "lefty" and e.value.understood == "more to the"


# ------------------------------------------------------------------ errors
def test_error_says_how_far_and_what_may_follow_en(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("much more to the sideways")
    err = e.value
    assert err.understood == "much more to the" and err.word == "sideways" and err.lang == "en"
    assert err.expected == ["left", "right"]
    assert err.message("en") == "I understood 'much more to the' but not 'sideways'; after it I expect: left, right"
    assert err.message("es").startswith("Entendí «much more to the» pero no «sideways»")


def test_error_in_spanish_with_did_you_mean(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("un poco más a la izquerda")
    err = e.value
    assert err.lang == "es" and err.word == "izquerda"
    assert "izquierda" in err.expected and "left" not in err.expected
    assert err.suggestion == "un poco más a la izquierda"
    assert err.message("es").startswith("Entendí «un poco más a la» pero no «izquerda»; después espero: ")
    assert err.message("es").endswith("¿Querías decir «un poco más a la izquierda»?")
    assert parser.parse(err.suggestion).axis == "x"


def test_did_you_mean_english(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("a little more to the lef")
    assert e.value.suggestion == "a little more to the left"
    assert e.value.message("en").endswith("Did you mean 'a little more to the left'?")


def test_did_you_mean_fixes_two_words(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("pick up the hamer plese")
    assert e.value.suggestion == "pick up the hammer please"


def test_unfinished_utterance(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("much more to the")
    err = e.value
    assert err.word == "" and err.understood == "much more to the" and err.expected == ["left", "right"]
    assert "stops there" in err.message("en") and "se acaba" in err.message("es")


def test_refuses_more_than_500_characters(parser):
    long_text = "más a la izquierda " * 30
    with pytest.raises(ParseError) as e:
        parser.parse(long_text)
    assert "500" in e.value.message("en") and "500" in e.value.message("es")
    assert e.value.lang == "es"
    assert parser.parse("a little more to the left").level == 2


def test_empty_and_punctuation_only(parser):
    for text in ("", "   ", "¿?!", "..."):
        with pytest.raises(ParseError) as e:
            parser.parse(text)
        assert "nothing" in e.value.message("en").lower()


def test_parse_error_is_the_projects_error(parser):
    with pytest.raises(FbcliError):
        parser.parse("sideways")
    from fbcli.errors import ParseError as LayerError
    assert issubclass(ParseError, LayerError)


# ------------------------------------------------------------------ completion, vocabulary
def test_expected_next(parser):
    assert parser.expected_next("much more to the ") == ["left", "right"]
    assert parser.expected_next("much more to the le") == ["left"]
    assert "izquierda" in parser.expected_next("más a la ")
    assert parser.expected_next("sideways ") == []
    first = parser.expected_next("")
    assert {"more", "más", "store", "pon", "ok", "vale"} <= set(first)
    assert "please" not in first                                   # fillers are not suggested


def test_vocabulary_has_both_languages_and_all_spellings(parser):
    vocab = parser.vocabulary()
    assert {"left", "izquierda", "más", "mas", "estantería", "estanteria", "botón"} <= vocab
    assert all(w == w.lower() for w in vocab)


@pytest.mark.slow
def test_strict_build_has_no_conflicts_or_collisions(cold_parser):
    # Lark raises on any LALR conflict or terminal collision (conftest.py: Parser(strict=True)).
    # The cache's own behaviour (written, reused, rebuilt, unwritable): tests/test_grammar_cache.py
    assert cold_parser.parse("más a la izquierda").axis == "x"



def test_every_rule_that_makes_a_value_has_its_builder_method():
    """An alternative left without its -> alias (`a | b -> alias` aliases b only) reduces to its rule's
    name; build.py must have a method for every such name, or the parse fails with an AttributeError
    at that sentence ("not so close" did, in session 5, until the alternatives were grouped)."""
    from lark import Lark
    from fbcli.language.build import IntentBuilder
    from fbcli.language.grammar import grammar_text
    rules = Lark(grammar_text(), parser="lalr").rules
    names = {str(r.alias or r.origin.name) for r in rules if not r.options.expand1}
    assert {n for n in names if not n.startswith("_") and not hasattr(IntentBuilder, n)} == set()


# ------------------------------------------------------------------ fuzzing
WORDS = sorted({"more", "to", "the", "left", "más", "a", "la", "izquierda", "un", "poco",
                                     "not", "so", "cm", "5", "2,5", "%", "store", "the", "cube", "soy", "I", "am"})


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=80))
def test_fuzz_any_text_raises_only_parse_error(parser, text):
    try:
        parser.parse(text)
    except ParseError as e:
        assert isinstance(e.message("en"), str) and isinstance(e.message("es"), str)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(WORDS), max_size=8).map(" ".join))
def test_fuzz_word_salad_raises_only_parse_error(parser, text):
    try:
        intent = parser.parse(text)
        assert intent.to_json()["lang"] in ("en", "es")
    except ParseError as e:
        assert e.suggestion is None or parser.parse(e.suggestion) is not None


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=60))
def test_fuzz_expected_next_never_raises(parser, prefix):
    words = parser.expected_next(prefix)
    assert isinstance(words, list) and all(isinstance(w, str) and w for w in words)


def test_a_spelling_a_syllable_away_is_not_a_misspelling():
    """A typing slip adds or drops a letter or two: «almorzaste» is not "almost" (difflib's ratio is
    0.75, the cutoff), so «¿ya almorzaste?» after a vocative is refused, not asked as "almost"."""
    from fbcli.language import ParseError, Parser, spelling
    assert spelling.close("almorzaste", ["almost"]) == []
    assert [s for s, _ in spelling.close("lefft", ["left"])] == ["left"]
    p = Parser()
    for text in ("almorzaste", "tío, ¿ya almorzaste?"):
        with pytest.raises(ParseError) as e:
            p.parse(text)
        assert getattr(e.value, "proposal", None) is None and "almost" not in str(e.value.suggestion or "")
