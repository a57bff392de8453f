"""Safety of the readings layer (issue 20, review): a reading acts without asking, so where a reading
could be wrong it must not act; the fallback may ask "did you mean …?" instead. Each test here
failed before its mend."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.language import ParseError, Parser
from fbcli.language.intent import Amount, Correction
from fbcli.language.summary import summary
from fallback_shared import assert_asks, assert_never_acts, assert_same


@pytest.fixture(scope="module")
def parser():
    return Parser()


# 1. a question tag after a repair marker is the repair's target, not a tag
@pytest.mark.parametrize("text", ["left, sorry, right?", "left, wait, right?", "left, oops, right?",
                                  "more to the left, sorry, right?", "left, I mean, right?"])
def test_a_tag_after_a_repair_marker_is_the_repair(parser, text):
    assert parser.parse(text).direction == 1


@pytest.mark.parametrize("text", ["left, um, right?", "go left, er, right?"])
def test_a_tag_after_a_hesitation_does_not_act(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is not None and e.value.candidate.intent.direction == 1    # "right?" asked


def test_a_tag_after_a_request_is_still_left_out(parser):
    assert parser.parse("more to the left, right?").direction == -1


# 2. an amount word hedges a request; alone or with courtesy it says nothing to act on
@pytest.mark.parametrize("text", ["thanks a bunch", "plenty", "plenty, thanks", "mazo, por favor", "¿mazo?", "mazo",
                                  "un huevo", "una pila", "cantidad", "un mundo", "a heap", "just a tick", "a tick",
                                  "el mazo"])
def test_an_amount_word_alone_does_not_act(parser, text):
    assert_never_acts(parser, text)


@pytest.mark.parametrize("typed,meant", [("move it left a bunch", "move it left a lot"), ("a bunch more", "a lot more"),
                                         ("súbelo mazo", "súbelo mucho"), ("mazo más", "mucho más")])
def test_an_amount_word_after_a_request_word_is_its_hedge(parser, typed, meant):
    assert_same(parser, typed, meant)


# 3. an unknown clause at an edge may retract or change the request
@pytest.mark.parametrize("text", [
    "move it left, jk", "move it left, nvm", "move it left, nevermind", "move it left, kidding", "move it left, sike",
    "move it left, psych", "move it left, disregard", "move it left, just kidding", "jk, move it left",
    "put it on the shelf, jk", "muévelo a la izquierda, mentira", "muévelo a la izquierda, mentiras",
    "muévelo a la izquierda, nanai", "muévelo a la izquierda, naranjas", "pon el cubo en la mesa, broma",
    "pon el cubo en la mesa, es broma", "Sponge, put it in the box", "Red, put it on the shelf",
    "put it on the shelf, halfway", "put the cube on the shelf, Kwame", "zorp, move it a little to the left",
])
def test_an_unknown_or_retracting_clause_does_not_act(parser, text):
    assert_never_acts(parser, text)


@pytest.mark.parametrize("typed,meant", [("Robbie, a bit more to the left", "a bit more to the left"),
                                         ("Kwame, put the cube on the shelf", "put the cube on the shelf")])
def test_a_capitalised_name_first_is_still_left_out(parser, typed, meant):
    assert_same(parser, typed, meant)


# 4. ambiguous turns round
@pytest.mark.parametrize("text", ["reverse it", "reverse", "se te fue", "two far left", "move it two far left",
                                  "to far left"])
def test_ambiguous_turns_do_not_act(parser, text):
    assert_never_acts(parser, text)


def test_reverse_the_direction_still_turns_round(parser):
    assert parser.parse("reverse the direction").reverse


# 5. the summary of "the other way"
def test_the_summary_of_the_other_way_says_reversed(parser):
    assert "the last correction reversed" in summary(parser.parse("the other way"))
    assert "la última corrección al revés" in summary(parser.parse("al revés"))
    assert "as the last one" not in summary(parser.parse("the other way"))


# 6. the same distance back
def test_the_other_way_keeps_the_previous_amount():
    last = Correction("position", "x", -1, None, Amount(2.0, "cm"))
    got = Correction(None, None, None, None, elliptical=True, reverse=True).resolved(last)
    assert (got.direction, got.amount) == (1, Amount(2.0, "cm"))


def _session(tmp_path):
    from fbcli.dialogue import Session
    from taskdb import TaskDB, load_library
    robot = FakeRobot()
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot, user="ana")
    return s, robot, db


def test_the_session_moves_the_same_distance_back(tmp_path):
    s, robot, db = _session(tmp_path)
    try:
        x_start = s.handle("put the cube in the middle of the table").to_json()["robot"]["object_position"][0]
        x_left = s.handle("2 cm to the left").to_json()["robot"]["object_position"][0]
        t = s.handle("the other way")
        assert t.ok, t.message
        x_back = t.to_json()["robot"]["object_position"][0]
        assert abs((x_back - x_left) - (x_start - x_left)) < 0.003
    finally:
        robot.close()
        db.close()


def test_corrections_in_context_on_the_fake_robot(tmp_path):
    s, robot, db = _session(tmp_path)
    try:
        s.handle("put the cube in the middle of the table")
        x0 = s.handle("a little more to the left").to_json()["robot"]["object_position"][0]
        t = s.handle("left, sorry, right?")
        assert t.ok and t.intent.direction == 1 and t.to_json()["robot"]["object_position"][0] > x0
        x1 = t.to_json()["robot"]["object_position"][0]
        t = s.handle("left, um, right?")                          # asked, not acted
        assert s.pending is not None and s.pending.intent.direction == 1 and t.to_json()["robot"] is None
        t = s.handle("yes")
        assert t.ok and t.to_json()["robot"]["object_position"][0] > x1
        x1 = t.to_json()["robot"]["object_position"][0]
        for text in ("plenty", "move it left, jk", "se te fue", "reverse it"):
            t = s.handle(text)
            moved = t.to_json()["robot"]
            assert moved is None or moved["object_position"][0] == x1, text
            if s.pending is not None:
                s.handle("no")
    finally:
        robot.close()
        db.close()


# 7. "the other way" with nothing to turn round
@pytest.mark.parametrize("text,lang,words", [("the other way", "en", "other way from what"),
                                             ("al revés", "es", "al revés de qué")])
def test_the_other_way_first_has_its_own_message(tmp_path, text, lang, words):
    s, robot, db = _session(tmp_path)
    try:
        t = s.handle(text)
        assert not t.ok and words in t.message.lower() and "more of what" not in t.message.lower()
    finally:
        robot.close()
        db.close()


@pytest.mark.parametrize("said", ["thanks a lot", "a lot, thanks", "thanks a ton", "thanks so much", "thanks very much",
                                  "muchas gracias", "gracias, mucho", "mil gracias"])
def test_a_thanks_is_never_a_bare_correction(parser, said):
    """"thanks a lot" / «muchas gracias» hold an amount word the grammar reads as a bare elliptical
    correction (repeat the last one by a lot): refused, with what to say instead; nothing acts."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None or not getattr(e.value.candidate.intent, "elliptical", False)


@pytest.mark.parametrize("said", ["a bit more, thanks", "thanks, a lot more", "gracias, mucho más", "a lot"])
def test_a_correction_said_with_thanks_still_is_one(parser, said):
    assert parser.parse(said).kind == "correction"


@pytest.mark.parametrize("said", ["a lot thanks", "very much thank you", "mucho gracias", "a lot cheers"])
def test_the_grammar_takes_no_thanks_after_a_bare_amount(parser, said):
    """The grammar's own rule (bare_amount: no courtesy trailer after it), with no reading at all."""
    with pytest.raises(ParseError):
        parser.parse_exact(said)
    assert parser.parse_exact(said.replace("thank you", "please").replace("cheers", "please")
                              .replace("thanks", "please").replace("gracias", "por favor")).elliptical


@pytest.mark.parametrize("said", ["a lot, much appreciated", "much appreciated, a lot", "un poco, te lo agradezco"])
def test_any_thanks_left_out_is_judged_as_the_grammar_s_trailer(parser, said):
    """A thanks phrase the readings leave out at an edge comes back as the grammar's trailer, so a
    bare amount beside it is no correction ('much appreciated' was read as 'a lot' and acted)."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None or not getattr(e.value.candidate.intent, "elliptical", False)


@pytest.mark.parametrize("said", ["not far enough, thanks", "keep going, thanks", "almost there, thanks", "2 cm, thanks",
                                  "again, thanks", "otra vez, gracias", "thanks, keep going"])
def test_an_elliptical_correction_that_says_more_keeps_its_thanks(parser, said):
    """Only a bare amount word is refused beside a thanks: these say what to do (more of the same)."""
    assert parser.parse(said).elliptical


@pytest.mark.parametrize("said", ["move it left, jk", "put it on the shelf, just kidding", "pon el cubo en la mesa, es broma"])
def test_a_retraction_is_not_asked_about_either(parser, said):
    """Taken back: nothing acts, and no "did you mean" invites a yes to what was taken back."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None


@pytest.mark.parametrize("said", ["doan move it lef", "doan move it left", "dinnae move it left", "neva go left",
                                  "dun push so hard"])
def test_a_varietys_negation_is_never_dropped_into_a_proposal(parser, said):
    """The search would drop "doan" as an unknown word and ask "move it left?", the opposite of what
    was said: a variety's spelling of a negation (lexicon.RESPELLINGS) stops the proposal."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None


# Review of session 8's first landings: a thanks in the other language, a thanks word the tables
# disagreed on, and the "is a thanks" refusal on a reading turned down for another reason.
@pytest.mark.parametrize("said", ["a lot, gracias", "mucho, thanks", "un montón, thanks", "un huevo, thanks",
                                  "much obliged, a lot", "a lot, much obliged", "gracias, a lot", "thanks, mucho"])
def test_a_thanks_in_either_language_is_never_offered_as_a_correction(parser, said):
    """The fallback added the "more" itself ("a lot more gracias"), and its check looked for a
    comparative in that text: a yes repeated the last correction. A thanks is never a correction."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None
    assert "is a thanks" in e.value.message("en") and "es un agradecimiento" in e.value.message("es")


@pytest.mark.parametrize("said", ["a lot more, gracias", "mucho más, thanks", "un poco más, thanks", "a bit more, gracias"])
def test_a_comparative_of_the_users_own_keeps_its_thanks_in_either_language(parser, said):
    assert parser.parse(said).elliptical


@pytest.fixture
def session(tmp_path):
    """A session on the fake robot after "a bit to the left", and the cube's x then."""
    s, robot, db = _session(tmp_path)
    try:
        s.handle("put the cube in the middle of the table")
        yield s, s.handle("a bit to the left").to_json()["robot"]["object_position"][0]
    finally:
        robot.close()
        db.close()


@pytest.mark.parametrize("said", ["a lot, gracias", "mucho, thanks"])
def test_a_mixed_language_thanks_then_yes_moves_nothing(session, said):
    s, x = session
    t = s.handle(said)
    assert not t.ok and s.pending is None and ("is a thanks" in t.message or "agradecimiento" in t.message)
    moved = s.handle("yes").to_json()["robot"]
    assert moved is None or moved["object_position"][0] == x


@pytest.mark.parametrize("said", ["pon la música, no, a la izquierda, gracias", "play some music, no, left, thanks"])
def test_a_reading_refused_for_another_reason_is_no_thanks(parser, said):
    """Only a text that without its thanks is a bare amount is refused as a thanks."""
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert "is a thanks" not in e.value.message("en") and "agradecimiento" not in e.value.message("es")


def test_one_thanks_table():
    """edges.THANKS owns the thanks words: the parser's checks use it, and every spelling of the
    grammar's thanks terminals (`_thanks`) is in it."""
    from fbcli.language import edges, parser as parser_module
    from fbcli.language.tokens import fold
    assert not hasattr(parser_module, "_COURTESY")
    assert parser_module.THANKS is edges.THANKS
    assert {"obliged", "appreciated", "ta", "agradezco"} <= edges.THANKS
    grammar = open("grammars/spanish_english.lark", encoding="utf-8").read()
    rule = next(line for line in grammar.splitlines() if line.startswith("_thanks:"))
    for terminal in rule.split(":", 1)[1].replace("|", " ").split():
        spelling = next(line for line in grammar.splitlines() if line.startswith(terminal + ":"))
        word = spelling.split('"')[1]
        assert fold(word) in edges.THANKS or word == "you", terminal


# Negations and questions that acted (review): "no undo" is no undo, "a lot?" is asked back, and an
# approval set apart before a thanks approves as it does without the comma.
@pytest.mark.parametrize("said", ["no undo", "no undo that", "No undo please"])
def test_no_undo_with_no_mark_is_not_an_undo(parser, said):
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert e.value.candidate is None and "do not undo" in e.value.message("en")
    assert "deshaz" in e.value.message("es")


@pytest.mark.parametrize("said", ["no, undo", "undo", "undo?", "no deshaz", "¿deshacer?"])
def test_an_undo_set_apart_or_asked_still_undoes(parser, said):
    """Chosen: "undo?" undoes (someone who types it means it; the undo is itself a step to correct)."""
    intent = parser.parse(said)
    assert intent.kind == "meta" and intent.action == "undo"


@pytest.mark.parametrize("said,asked", [("a lot?", "a lot more"), ("mucho?", "mucho más"), ("¿mucho?", "mucho más"),
                                        ("a bit?", "a bit more"), ("a lot, right?", "a lot more"),
                                        ("un montón?", "un montón más")])
def test_an_amount_alone_asked_as_a_question_is_asked_back(parser, said, asked):
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    c = e.value.candidate
    assert c is not None and c.text == asked and c.intent == parser.parse_exact(said.strip("¿?").split(",")[0])


@pytest.mark.parametrize("said", ["a bit more?", "more?", "2 cm?", "left?", "the other way?", "a lot"])
def test_a_request_asked_as_a_question_still_acts(parser, said):
    assert parser.parse(said).kind == "correction"


def test_an_asked_amount_moves_only_after_a_yes(session):
    s, x = session
    t = s.handle("a lot?")
    assert s.pending is not None and s.pending.text == "a lot more" and t.to_json()["robot"] is None
    t = s.handle("yes")
    assert t.ok and t.to_json()["robot"]["object_position"][0] < x


@pytest.mark.parametrize("said,lang", [("ok, thanks a lot", "en"), ("okay thanks a lot", "en"),
                                       ("perfect, thanks a lot", "en"), ("vale, muchas gracias", "es")])
def test_an_approval_with_thanks_approves_with_or_without_a_comma(parser, said, lang):
    intent = parser.parse(said)
    assert intent.kind == "approval" and intent.lang == lang


@pytest.mark.parametrize("said", ["thanks a lot", "ok, a lot, thanks"])
def test_a_thanks_with_no_approval_before_it_is_still_refused(parser, said):
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    assert "is a thanks" in e.value.message("en")


# The word-table fold (session 8) changed three asked-about candidates; each kept on purpose
# (docs/language.md, "one owner per word table"): pinned here.
@pytest.mark.parametrize("typed,asked", [
    # «una jartá» is «muchísimo» (level 5) in the readings and the writers' sets; the search's own copy
    # had said «un montón» (4): the two now agree
    ("mué velo una jarta a la izquierda", "muévelo muchísimo a la izquierda"),
    # Jamaican "weh" (typed "weigh") is "away": refused before, now asked as what it means
    ("move di ting weigh from me", "move away from me"),
    # the same intent (level 4) asked in the grammar's own words, not the hedge word "bunch"
    ("move it a bunch lef", "move it a lot left"),
])
def test_the_folds_changed_candidates_are_pinned(parser, typed, asked):
    assert_asks(parser, typed, asked)


def test_the_large_amount_words_take_no_parameter():
    """lexicon.amount_words had a `large` flag never passed as False (which gave an empty set)."""
    import inspect
    from fbcli.language import lexicon
    assert not inspect.signature(lexicon.amount_words).parameters
    assert {"mazo", "plenty"} <= lexicon.amount_words()


# Session 8 review: a doubting tag ("meh?", "is it?") or a tag after a complaint is no tag to drop
@pytest.mark.parametrize("said", ["it's too far left meh?", "it's too far left, is it?", "move it left meh?",
                                  "it's too far left, is it"])
def test_a_doubting_tag_is_not_left_out(parser, said):
    assert_never_acts(parser, said)


def test_a_meh_after_a_request_is_still_left_out(parser):
    assert parser.parse("move it left, meh").direction == -1


# Session 8 review: a signed axis and a number of the other sign disagree: no direction is read
@pytest.mark.parametrize("said", ["move it +x -2 cm", "move it -x +2 cm", "mueve en el eje x positivo -2 cm"])
def test_conflicting_signs_are_not_acted_on(parser, said):
    assert_never_acts(parser, said)


def test_agreeing_signs_still_act(parser):
    assert parser.parse("move it -x -2 cm").direction == -1 and parser.parse("move it +x 2 cm").direction == 1


# Session 8 review: "X but not too X" limits X; saying the second half alone would do the opposite
@pytest.mark.parametrize("said", ["faster but not too fast", "move it left but not so far",
                                  "más rápido pero no tan rápido"])
def test_a_limit_after_a_request_gets_no_say_x_then_y_advice(parser, said):
    with pytest.raises(ParseError) as e:
        parser.parse(said)
    msg = e.value.message("en") + e.value.message("es")
    assert "then" not in msg and "luego" not in msg and ("how much" in msg or "cuánto" in msg)

# session 8's held-out writers (mended after the score): a question, a place as the object, a state as a name
@pytest.mark.parametrize("text", ["¿El martillo está en el estante?", "Is the hammer on the shelf?",
                                  "is the cube in the box?", "¿está el cubo en la caja?", "are the pliers on the table?",
                                  "the hammer is on the shelf?", "¿los alicates están en la mesa?", "is it too fast?"])
def test_a_question_about_where_something_is_is_neither_done_nor_asked(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None and "question" in e.value.message("en")


@pytest.mark.parametrize("text,task", [("can you put the hammer on the shelf?", "store"),
                                       ("¿puedes poner el cubo en la caja?", "store"),
                                       ("could you move it left?", None), ("¿me pasas el destornillador?", "give")])
def test_a_polite_request_question_still_works(parser, text, task):
    assert getattr(parser.parse(text), "task", None) == task


@pytest.mark.parametrize("text,place", [("Mueve la mesa para allá", "mesa"), ("move the table to the left", "table"),
                                        ("push the shelf away", "shelf"), ("mueve la caja a la izquierda", "caja"),
                                        ("move the box left", "box")])
def test_a_place_as_the_object_is_refused_not_asked(parser, text, place):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None and f"'{place}' is a place" in e.value.message("en")


@pytest.mark.parametrize("text", ["I'm knackered", "I'm tired", "I am hungry", "I'm exhausted", "soy cansada",
                                  "I am Tired", "soy cansado", "I'm starving"])
def test_a_state_is_no_name(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None and "I am Ana" in e.value.message("en")


@pytest.mark.parametrize("text,name", [("I am Ana", "Ana"), ("I'm O'Brien", "O'Brien"), ("I am Ana María", "Ana María"),
                                       ("soy Pedro", "Pedro"), ("I am eve", "eve"), ("soy ana maría", "ana maría"),
                                       ("I'm Ted", "Ted"), ("I am ted", "ted")])
def test_a_name_is_still_a_name(parser, text, name):
    assert parser.parse(text).arg == name


@pytest.mark.parametrize("text", ["¿está bien así?", "¿así está bien?"])
def test_an_approval_asked_is_still_an_approval(parser, text):
    assert parser.parse(text).kind == "approval"


def test_a_state_is_not_offered_as_a_name(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("estoy cansado")
    assert e.value.suggestion is None and "soy cansado" not in e.value.message("en")


@pytest.mark.parametrize("text", ["mate, Is the hammer on the shelf", "could you Is the hammer on the shelf",
                                  "Is the hammer on the shelf, Kwame", "tío, ¿El martillo está en el estante",
                                  "¿El martillo está en el estante, ¿vale?", "Pepito, ¿El martillo está en el estante"])
def test_a_question_wrapped_or_unmarked_is_still_no_request(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None

# Session 8 review: the fallback's hedge words take the grammar's level (one table, not two)
@pytest.mark.parametrize("word", ["touch", "tad", "smidge", "smidgen", "fraction", "hair", "little", "bit"])
def test_the_fallback_hedges_at_the_grammars_level(parser, word):
    from fbcli.language import slots
    grammar = parser.parse_exact(f"a {word} to the left").level
    assert grammar == (1 if word in slots._TINY else 2 if word in slots._SMALL else None)


@pytest.mark.parametrize("word", ["poquito", "pelín", "pizca", "poco", "tantito"])
def test_the_fallback_hedges_at_the_grammars_level_es(parser, word):
    from fbcli.language import slots
    grammar = parser.parse_exact(f"{'una' if word == 'pizca' else 'un'} {word} a la izquierda").level
    assert grammar == (1 if word in slots._TINY else 2 if word in slots._SMALL else None)
