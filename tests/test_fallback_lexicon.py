"""The fallback's synonym lexicon (fbcli/language/lexicon.py) and the one normaliser of quotes."""
from __future__ import annotations

import pytest

from fbcli.language import ParseError, Parser
from fbcli.language.lexicon import FILLERS, SYNONYMS, is_verb
from fallback_shared import assert_asks, assert_asks_or_understands


@pytest.fixture(scope="module")
def parser():
    return Parser()


def test_every_synonym_stands_for_a_word_of_the_grammar(parser):
    words = parser.vocabulary()
    assert SYNONYMS and not {t for targets in SYNONYMS.values() for t in targets} - words
    assert "quickly" not in FILLERS and "slowly" not in FILLERS       # manner words are never fillers


@pytest.mark.parametrize("typed,proposed", [
    ("jog it a bit to the left", "nudge it a bit to the left"),         # verbs of moving and putting
    ("plonk the hammer on the shelf", "put the hammer on the shelf"),
    ("swing it to the left", "move it to the left"),
    ("traslada el cubo a la caja", "mueve el cubo a la caja"),
    ("can u go a bit faster", "can you go a bit faster"),              # typed shorthand
    ("xfa más despacio", "porfa más despacio"),
    ("un cachitito más arriba", "un poquito más arriba"),              # a diminutive
    ("5 mils to the left", "5 mm to the left"),
])
def test_general_near_synonyms_are_proposed(parser, typed, proposed):
    assert_asks_or_understands(parser, typed, proposed)     # "can u", «xfa»: chat spellings are readings


@pytest.mark.parametrize("text", ["plonk the kettle on the table", "steer the car left", "guide me to the station",
                                  "the brisk walk", "traslada la reunión al viernes"])
def test_a_new_synonym_does_not_map_what_is_out_of_domain(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


def test_verbs_are_the_grammars_and_the_lexicons():
    assert is_verb("move") and is_verb("muévelo") and is_verb("ponlo") and is_verb("budge")
    assert not is_verb("left") and not is_verb("zorp")


@pytest.mark.parametrize("quote", ["\u2019", "\u02bc", "\u2018"])
def test_every_rule_sees_the_one_normalisers_apostrophes(parser, quote):
    """slots.py used to map only ’ (session 5's note); any apostrophe-like mark is now "'"."""
    typed = f"I{quote}m so sorry, it needs to go very much further to the left"
    assert_asks_or_understands(parser, typed, "very much more to the left")   # now a reading: exact
