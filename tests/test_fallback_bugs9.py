"""Session 9's known fallback bugs (issue 20), each pinned by a test that fails without its fix."""
from __future__ import annotations

import re

import pytest

from fbcli.language import ParseError, Parser
from fbcli.language.vocab import lang_of


@pytest.fixture(scope="module")
def parser():
    return Parser()


def _refused(parser, text) -> ParseError:
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    return e.value


# --- a mistake: an undo's reason, any other request's take-back -------------------------------------

@pytest.mark.parametrize("text", ["undo, I made a mistake", "undo that, my mistake", "undo, my bad",
                                  "deshaz, me equivoqué", "deshazlo, error mío"])
def test_a_mistake_is_the_reason_for_an_undo(parser, text):
    intent = parser.parse(text)
    assert intent.kind == "meta" and intent.action == "undo"


@pytest.mark.parametrize("text", ["move it left, my mistake", "move it left, sorry, my mistake",
                                  "more to the left, my bad", "put the hammer on the shelf, my mistake",
                                  "move it lef, my mistake", "más a la izquierda, me equivoqué",
                                  "pon el martillo en el estante, error mío"])
def test_a_request_then_a_mistake_is_taken_back_never_acted_on_nor_asked(parser, text):
    err = _refused(parser, text)
    assert err.candidate is None, (text, err.candidate and err.candidate.text)


# --- "X, scratch that, Y" reads Y exactly as Y would be read ----------------------------------------

@pytest.mark.parametrize("text,alone", [
    ("move it left, scratch that, move it right", "move it right"),
    ("faster, scratch that, a tad slower", "a tad slower"),
    ("put the hammer on the shelf, scratch that, put it in the box", "put it in the box"),
    ("más a la izquierda, borra eso, a la derecha", "a la derecha"),
    ("move it left, strike that, right", "right"),
])
def test_scratch_that_acts_on_what_follows_when_it_parses(parser, text, alone):
    assert parser.parse(text) == parser.parse(alone)


@pytest.mark.parametrize("text,alone", [
    ("faster, scratch that, slowr", "slowr"),
    ("move it left, scratch that, move it a smidgeon to the rigth", "move it a smidgeon to the rigth"),
])
def test_scratch_that_asks_what_follows_as_it_would_be_asked(parser, text, alone):
    got, want = _refused(parser, text).candidate, _refused(parser, alone).candidate
    assert got is not None and want is not None
    assert (got.text, got.intent) == (want.text, want.intent)


def test_scratch_that_with_nothing_after_still_takes_back(parser):
    assert _refused(parser, "move it left, scratch that").candidate is None


# --- Spanish proposals are well-spelt Spanish -------------------------------------------------------

@pytest.mark.parametrize("text,asked", [
    ("mas a la izqierda", "más a la izquierda"),
    ("un poquito mas a la derecah", "un poquito más a la derecha"),
    ("mas despasio", "más despacio"),
    ("esta muy alto vale", "está muy alto"),
    ("está un poquito too far pa' la derecha", "está un poquito demasiado para la derecha"),
])
def test_spanish_proposals_are_spelt_as_spanish(parser, text, asked):
    c = _refused(parser, text).candidate
    assert c is not None and c.text == asked
    assert parser.parse_exact(c.text) == c.intent


# --- a Spanish speaker's refusal is answered in Spanish, with no English in it ------------------------

@pytest.mark.parametrize("text", ["estoy cansado", "tengo hambre", "¿hablas quechua?", "vamos a comer",
                                  "¿has visto el partido?", "dale like a mi foto", "suelta"])
def test_a_spanish_refusal_is_in_spanish(parser, text):
    err = _refused(parser, text)
    assert err.lang == "es", text


def test_no_spanish_fallback_message_holds_english(parser):
    """Every Spanish row of the tables and out-of-domain lists the parser refuses: the answer is in
    Spanish, and neither the refusal (outside what it quotes of the user) nor the proposal holds a word
    that is only English."""
    import paraphrase_table as pt
    vocab = parser._vocab
    english = {s for s, ts in vocab.by_spelling.items()
               if ts and all(lang_of(t) == "en" for t in ts)} - {
        s for s, ts in vocab.by_spelling.items() if any(lang_of(t) in ("es", None) for t in ts)}
    bad = []
    for text in [r.text for r in pt.ood() if r.lang == "es"] + [r.text for r in pt.rows() if r.lang == "es"]:
        try:
            parser.parse(text)
            continue
        except ParseError as e:
            said = e.candidate.text if e.candidate is not None else re.sub(r"«[^»]*»", " ", e.message("es"))
            words = set(re.findall(r"[\w']+", said.lower())) & english
            if words:
                bad.append((text, said, sorted(words)))
    assert not bad, bad[:10]


# --- "let go": the domain has no open-the-gripper task; say what to say ------------------------------

@pytest.mark.parametrize("text,lang", [("let go", "en"), ("let go of the hammer", "en"), ("release it", "en"),
                                       ("open the gripper, please", "en"), ("suéltalo", "es"), ("suelta", "es"),
                                       ("abre la pinza por favor", "es")])
def test_let_go_says_what_to_say(parser, text, lang):
    err = _refused(parser, text)
    assert err.candidate is None and err.lang == lang
    message = err.message(lang)
    assert ("put it on the table" in message) if lang == "en" else ("ponlo en la mesa" in message)
    for said in (["put it on the table", "stop"] if lang == "en" else ["ponlo en la mesa", "para"]):
        parser.parse(said)                   # what it tells the user to say is understood


@pytest.mark.parametrize("text", ["let go of the past", "open the door", "release the kraken", "let's go home"])
def test_let_go_hint_only_for_letting_go_of_a_thing(parser, text):
    try:
        parser.parse(text)
    except ParseError as e:
        assert "gripper" not in e.message("en")
