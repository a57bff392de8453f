"""Session 7's general classes of how people talk (docs/language.md, "Session 7: classes"): each one
understood exactly in both languages, each guarded where it could turn a meaning around, and none
of them ever turns an out-of-domain request into an act. A test here fails when its class breaks."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.language import ParseError, Parser
from fbcli.language.intent import Correction, intent_from_json
from fallback_shared import assert_never_acts, assert_same


@pytest.fixture(scope="module")
def parser():
    return Parser()


# ---------------------------------------------------------------- "the other way", «al revés»
@pytest.mark.parametrize("text", [
    "the other way", "other way", "the other way now", "no, the other way", "nope, other way", "go the other way",
    "go back the other way", "the opposite way", "in the opposite direction", "the other direction",
    "reverse direction", "the other way round", "you're going the wrong way", "try the other way",
    "al revés", "no, al revés", "para el otro lado", "pa'l otro lado", "no, pa'l otro lado", "hacia el otro lado",
    "en sentido contrario", "en la otra dirección", "muévelo al revés", "vas al revés", "al contrario",
])
def test_the_other_way_is_an_ellipsis_turned_round(parser, text):
    c = parser.parse(text)
    assert isinstance(c, Correction) and c.elliptical and c.reverse and c.direction is None
    assert c.to_json()["reverse"] is True


def test_reverse_is_an_added_key_present_only_when_true(parser):
    assert "reverse" not in parser.parse("a bit more to the left").to_json()
    assert "reverse" not in parser.parse("much more").to_json()
    j = parser.parse("al revés").to_json()
    assert intent_from_json(j) == parser.parse("al revés")


def test_the_other_way_turns_the_last_corrections_direction():
    last = Correction("position", "x", -1, 2)
    got = Correction(None, None, None, None, elliptical=True, reverse=True).resolved(last)
    assert (got.axis, got.direction, got.level, got.elliptical, got.reverse) == ("x", 1, 2, False, False)
    assert Correction(None, None, None, 4, elliptical=True).resolved(last).direction == -1   # "much more": same way


def test_the_session_moves_the_other_way(tmp_path):
    from fbcli.dialogue import Session
    from taskdb import TaskDB, load_library
    robot = FakeRobot()
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    try:
        s = Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot,
                    user="ana")
        s.handle("put the cube in the middle of the table")
        left = s.handle("a little more to the left")
        x0 = left.to_json()["robot"]["object_position"][0]
        t = s.handle("no, the other way")
        assert t.ok, t.message
        assert (t.intent.axis, t.intent.direction, t.intent.level) == ("x", 1, 2)
        assert t.to_json()["robot"]["object_position"][0] > x0
        assert s.handle("al revés").intent.direction == -1          # and back again
    finally:
        robot.close()
        db.close()


# ---------------------------------------------------------------- a question tag is no direction
@pytest.mark.parametrize("typed,meant", [
    ("a touch more, right?", "a touch more"),               # not "a touch more to the right"
    ("a bit more, right?", "a bit more"),
    ("more to the left, right?", "more to the left"),
    ("faster, no?", "faster"),
    ("un poco más, ¿verdad?", "un poco más"),
    ("más a la izquierda, ¿no?", "más a la izquierda"),
    ("put the cube on the shelf, ok?", "put the cube on the shelf"),
])
def test_a_question_tag_after_a_request_is_left_out(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_a_direction_said_as_a_question_or_without_its_mark_stays_one(parser):
    assert parser.parse("right?").direction == 1                 # alone: the direction asked about
    with pytest.raises(ParseError) as e:
        parser.parse("more to the left, right")                  # no question mark: perhaps a repair
    assert e.value.candidate is None or e.value.candidate.intent.direction in (None, 1)


# ---------------------------------------------------------------- unknown names and vocatives at an edge
# Only one capitalised word at the start, before a rest that does not say "it" / «lo» (review of
# issue 20: a clause at the end may retract or change the request: tests/test_readings_safety.py)
@pytest.mark.parametrize("typed,meant", [
    ("Robbie, a bit more to the left", "a bit more to the left"),        # a name
    ("Zorblat! much slower", "much slower"),
    ("Kwame, put the cube on the shelf", "put the cube on the shelf"),
])
def test_an_unknown_word_set_apart_at_an_edge_is_left_out(parser, typed, meant):
    assert_same(parser, typed, meant)


@pytest.mark.parametrize("text", [
    "never, put the cube on the shelf",        # a negation or refusal no list has is never left out
    "nunca, pon el cubo en la mesa",
    "nuh, faster",                             # Jamaican "not"
    "nel, más rápido",                         # Mexican «no»
    "put the cube on the shelf, tomorrow",     # a time that is not now
    "put the cube on the shelf, sideways",     # a manner the grammar has no word for
    "move it left, diagonally",
    "more to the left, lfet",                  # a misspelt word of the grammar: not a name
    "Robbie more to the left",                 # not set apart by punctuation
    "Robbie, Zorblat",                         # nothing left
    # no longer left out (review of issue 20): at the end, in lower case, two words, or before "it"
    "a bit more to the left, Robbie.", "put the cube on the shelf, Kwame", "más a la derecha, ho",
    "pon el martillo en la estantería, carallo", "púchica, muchísimo más a la derecha",
    "pura vida, así está bien", "zorp, move it a little to the left", "a bit more to the left, blicket",
    "más a la izquierda, zorp", "zorp, wonderful",
])
def test_an_edge_word_that_says_something_is_never_left_out(parser, text):
    assert_never_acts(parser, text)


# ---------------------------------------------------------------- «quedó muy …»: a complaint, «quedó muy bien»: an approval
@pytest.mark.parametrize("typed,meant", [
    ("quedó muy a la izquierda", "demasiado a la izquierda"),
    ("quedó demasiado lejos", "demasiado lejos"),
    ("ha quedado muy alto", "demasiado alto"),
    ("quedó un poco bajo", "está un poco bajo"),
])
def test_quedo_with_a_direction_is_a_complaint(parser, typed, meant):
    assert_same(parser, typed, meant)


@pytest.mark.parametrize("text", ["quedó", "ya quedó", "así quedó", "quedó muy bien", "perfecto, ya quedó",
                                  "ya quedó, gracias"])
def test_quedo_alone_or_well_is_still_an_approval(parser, text):
    assert parser.parse(text).kind == "approval"


# ---------------------------------------------------------------- spoken and written variants (variants.py)
@pytest.mark.parametrize("typed,meant", [
    # Spanish elisions: a final s or d, the -ado participle, «pa'», «'tá», «mu'»
    ("má' a la derecha", "más a la derecha"),
    ("mucho má' abajo", "mucho más abajo"),
    ("un poco má' pa'l fondo", "un poco más al fondo"),
    ("má' pa'rriba", "más arriba"),
    ("te ha' pasao pa' la izquierda", "te has pasado a la izquierda"),
    ("'tá demasiao alto", "está demasiado alto"),
    ("otra ve'", "otra vez"),
    ("ya 'tá", "ya está"),
    # dictation homophones and word boundaries
    ("to the write a little", "to the right a little"),
    ("a tiny bit more two the left", "a tiny bit more to the left"),
    ("that was two fast", "that was too fast"),
    ("a little hire", "a little higher"),
    ("little slow her", "a little slower"),
    ("close her to me", "closer to me"),
    ("move the screw driver to the left end of the table", "move the screwdriver to the left end of the table"),
    ("abit lower", "a bit lower"),
    ("alot faster", "a lot faster"),
    # English g-dropping and the machine as "her"
    ("you're goin' too fast", "you're going too fast"),
    ("slow 'er down", "slow it down"),
    # a dropped copula, at a clause's start only
    ("it too high", "it's too high"),
    ("you going too fast", "you're going too fast"),
    ("it way too close to me", "it's way too close to me"),
    # a learner's comparatives and prepositions
    ("more at left", "more to the left"),
    ("a little more at right please", "a little more to the right"),
    ("More right side please.", "more right"),
    ("more near of me", "nearer to me"),
    ("more slow", "slower"),
    # everyday and regional amount words, one level each (docs/language.md)
    ("bring it up some", "bring it up a bit"),
    ("mazo más a la izquierda", "mucho más a la izquierda"),
    ("súbelo mazo", "súbelo mucho"),
    ("burda más rápido", "mucho más rápido"),
    ("una jartá pa' la izquierda", "muchísimo a la izquierda"),
    ("push it to the right plenty", "push it to the right a lot"),
    # expletives as intensifiers
    ("you're going too dang fast", "you're going too fast"),
    ("press the bloody button", "press the button"),
    ("pulsa el pinche botón", "pulsa el botón"),
])
def test_spoken_and_written_variants_are_the_grammars_words(parser, typed, meant):
    assert_same(parser, typed, meant)


@pytest.mark.parametrize("text", [
    "nudge it a teeny bit",              # "it a" inside a request is no dropped copula
    "give it a wee shove to the right",
    "bring it up some more sugar",       # "some" only as the last word
    "two more centimetres to the left",  # "two" the number stays a number
])
def test_variants_leave_requests_that_do_not_need_them(parser, text):
    from fbcli.language.tokens import tokenise
    r = parser._readings()
    toks = tokenise(text)
    got = r.variants.rework(toks, "en")
    assert "it's" not in got and "too" not in got and ("some" in got) == ("some" in toks)


@pytest.mark.parametrize("text", ["no, más a la derecha", "don't go so fast", "never two fast", "nuh so fast"])
def test_variants_never_touch_a_negation(parser, text):
    from fbcli.language.tokens import fold, tokenise
    r = parser._readings()
    toks = tokenise(text)
    negs = {"no", "don't", "never", "nuh", "not"}          # "nuh so" becomes "not so": still a negation
    assert len([t for t in toks if fold(t) in negs]) == len([t for t in r.variants.rework(toks, None) if fold(t) in negs])


def test_an_amount_word_after_a_determiner_is_a_noun(parser):
    """«el mazo» is a mallet (Spain), not «mucho»: no amount word is read after a determiner."""
    from fbcli.language.tokens import tokenise
    assert "mazo" in parser._readings().variants.rework(tokenise("pon el mazo en la cajita"), "es")
    assert "mucho" in parser._readings().variants.rework(tokenise("súbelo mazo"), "es")


def test_a_name_that_starts_in_lower_case_is_no_name(parser):
    """"och, I'm knackered, Kwame": the comma blanked would make the user "knackered Kwame"."""
    with pytest.raises(ParseError) as e:
        parser.parse("och, I'm knackered, Kwame")
    assert e.value.candidate is None or e.value.candidate.intent.kind != "meta"


# ---------------------------------------------------------------- regional, trade and jargon verbs; stops; meta words
@pytest.mark.parametrize("typed,meant", [
    ("stow the hammer on the shelf", "put the hammer on the shelf"),
    ("park the cube at the far end of the table", "put the cube at the far end of the table"),
    ("keep the screwdriver on the shelf", "put the screwdriver on the shelf"),   # Indian, West African English
    ("ubícalo en la mesa", "ponlo en la mesa"),
    ("acomoda el cubo en la caja", "pon el cubo en la caja"),
    ("pilla la llave inglesa", "coge la llave inglesa"),                       # Spain
    ("trinca el destornillador", "coge el destornillador"),                    # Andalusia
    ("snag the wrench", "grab the wrench"),
    ("actuate the button", "press the button"),                                # a roboticist's words
    ("mash that button", "press the button"),                                  # Southern US
    ("apachá el botón", "pulsa el botón"),                                     # Central America, voseo
    ("aplasta el botón", "pulsa el botón"),
    ("jog it left", "move it left"),
    ("translate it toward me", "move it toward me"),
    ("strafe left a bit", "left a bit"),
    ("hold up", "stop"), ("whoa", "stop"), ("hold your horses", "stop"),       # stops (never "hold it up")
    ("cancel the last thing", "undo"), ("revert the last correction", "undo"), ("cancela lo último", "deshaz"),
    ("set user to Priya", "I am Priya"),
    ("run that job again", "repeat"),
    ("return to the home pose", "go home"),
    ("that'll work", "ok"), ("that will work", "ok"),
    ("pulsa el botón ese", "pulsa el botón"),                                  # a demonstrative after the noun
    ("press this button", "press the button"),
    ("bring cube to the table", "bring the cube to the table"),               # a learner's bare noun
])
def test_more_verbs_stops_and_meta_words(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_hold_up_stops_and_hold_it_up_lifts(parser):
    assert parser.parse("hold up").to_json()["action"] == "stop"
    assert parser.parse("hold it up").to_json()["axis"] == "z"


# ---------------------------------------------------------------- contractions spelt out; "but" after an approval
@pytest.mark.parametrize("typed,meant", [
    ("it is good", "it's good"), ("OK, it is fine.", "it's fine"), ("do not squeeze it so hard", "don't squeeze it so hard"),
    ("it is too fast", "it's too fast"),
    ("perfect, but a tad slower", "a tad slower"),       # after an approval, what follows "but" is asked
    ("ok but slower", "slower"),
    ("bien, pero más despacio", "más despacio"),
])
def test_contractions_and_but_after_an_approval(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_but_after_a_command_is_never_read_as_the_request_alone(parser):
    """"put it on the shelf, but slowly": "but" adds to the command; the readings never act on "slowly"."""
    assert all(r.text.split()[0] != "slowly" for r in parser._readings().read("put it on the shelf, but slowly"))


@pytest.mark.parametrize("typed,meant", [
    ("nuh so fast", "not so fast"),          # a variety's negation stays a negation
    ("a tiny tiny bit to the left", "a tiny bit to the left"),   # a small word said twice stays small
    ("un poquito poquito más", "un poquito más"),
])
def test_dialect_negations_and_words_said_twice(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_no_tan_stays_spanish(parser):
    assert parser.parse("no tan rápido").lang == "es"


@pytest.mark.parametrize("typed,meant", [
    ("lo has dejado demasiado lejos", "está demasiado lejos"),       # the complaint's subject: what you did with it
    ("lo dejaste muy a la izquierda", "está muy a la izquierda"),
    ("lo has puesto un poco alto", "está un poco alto"),
])
def test_a_complaint_about_where_you_left_it(parser, typed, meant):
    assert_same(parser, typed, meant)


# ---------------------------------------------------------------- an overshoot with no direction: back the other way
@pytest.mark.parametrize("text,level", [
    ("you overshot", 3), ("overshot it", 3), ("you've overshot it", 3),    # like a complaint: level 3
    ("te pasaste", 3), ("te pasaste, mae", 3), ("te has pasado", 3), ("te pasaste de largo", 3),
    ("te pasaste un poco", 2), ("te has pasado mucho", 4),               # the hedge's level
    ("not so much", 2), ("not that much", 2), ("no tanto", 2),            # like "not so X": level 2
])
def test_an_overshoot_without_a_direction_turns_the_last_correction_round(parser, text, level):
    c = parser.parse(text)
    assert isinstance(c, Correction) and c.elliptical and c.reverse and c.level == level
    got = c.resolved(Correction("position", "x", -1, 4))
    assert (got.axis, got.direction, got.level) == ("x", 1, level)


def test_an_overshoot_with_a_direction_keeps_it(parser):
    assert parser.parse("you overshot it to the left").direction == 1
    assert parser.parse("te pasaste a la izquierda").direction == 1
    assert parser.parse("not so much force").axis == "force"
