"""The one confirm mechanism (fbcli/confirm.py): propose, ask, then yes acts / no drops / else goes on."""
from __future__ import annotations

import json

import numpy as np
import pytest
from fake_robot import FakeRobot
from repl_driver import run_repl

from fbcli import confirm
from fbcli.dialogue import Session
from fbcli.language import Parser
from fbcli.render import render_turn
from taskdb import TaskDB, load_library

MISSPELT = "a litle more to the left"            # one word off: the fallback proposes the sentence
PROPOSED = "a little more to the left"


@pytest.fixture(scope="module")
def parser():
    return Parser()


@pytest.fixture
def session(tmp_path, parser):
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    robot = FakeRobot()                 # the dialogue is the point here, not the physics
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot,
                user="ana", parser=parser)
    yield s
    robot.close()
    db.close()


@pytest.mark.parametrize("text,answer", [
    ("yes", "yes"), ("Yes!", "yes"), ("", "yes"), ("  ", "yes"), ("sí", "yes"), ("si", "yes"),
    ("exactly", "yes"), ("Exacto.", "yes"), ("ok", "yes"), ("vale", "yes"), ("eso es", "yes"),
    ("no", "no"), ("No thanks", "no"), ("no, gracias", "no"), ("nope", "no"),
    ("right", None), ("more to the left", None), ("no tan rápido", None), ("yes more", None),
    ("...", None), ("?!", None), ("\ufffd(", None), ("«»", None)])
def test_reply_tells_answers_from_utterances(text, answer):
    assert confirm.reply(text) == answer


def test_proposal_json_and_question_in_both_languages(parser):
    p = confirm.Proposal(PROPOSED, parser.parse(PROPOSED), "paraphrase", distance=0.0909)
    assert p.understood_as() == {"text": PROPOSED, "intent": parser.parse(PROPOSED).to_json(),
                                 "distance": 0.091}
    assert confirm.question(p, "en") == "Did you mean 'a little more to the left'? (yes / no)"
    assert confirm.question(p, "es") == "¿Querías decir «a little more to the left»? (sí / no)"
    v = confirm.Proposal(PROPOSED, p.intent, "voice", heard="a little more to the lift", confidence=0.61)
    assert v.turn_keys()["voice"] == {"heard": "a little more to the lift", "confidence": 0.61,
                                      "outcome": "confirm"}
    with pytest.raises(ValueError):
        confirm.Proposal(PROPOSED, p.intent, "guess")


def _start(session):
    t = session.handle("put the cube in the middle of the table")
    assert t.ok
    return session.run.values["place.x"]


def test_nothing_moves_before_yes_and_yes_acts_on_the_proposal(session):
    x0 = _start(session)
    asked = session.handle(MISSPELT)
    assert not asked.ok and asked.asks and not asked.steps and not asked.changes
    assert asked.message == "Did you mean 'a little more to the left'? (yes / no)"
    js = asked.to_json()
    assert js["understood_as"]["text"] == PROPOSED and js["understood_as"]["intent"]["direction"] == -1
    assert js["intent"] is None and session.pending is not None
    assert session.run.values["place.x"] == x0                       # nothing moved
    assert all(e.kind != "position" for e in session.db.history("ana", "store", limit=10))
    done = session.handle("yes")
    assert done.ok and done.input == "yes" and done.intent.direction == -1 and done.intent.level == 2
    assert session.run.values["place.x"] < x0 and session.pending is None
    assert "understood_as" not in done.to_json()
    ev = [e for e in session.db.history("ana", "store", limit=10) if e.kind == "position"]
    assert len(ev) == 1 and ev[0].utterance == PROPOSED             # the sentence acted on is logged


def test_no_drops_it_in_the_operators_language(session):
    x0 = _start(session)
    assert session.handle("más a la izquerda").asks
    t = session.handle("no")
    assert t.ok and t.message == "Descartado." and session.pending is None
    assert session.run.values["place.x"] == x0
    assert session.handle("no").ok is False                         # no proposal now: "no" is just text


def test_a_line_of_mere_symbols_does_not_confirm_and_nothing_moves(session):
    _start(session)
    assert session.handle(MISSPELT).asks
    before = dict(session.run.values)
    t = session.handle("\ufffd(")                   # invalid UTF-8, as the reader replaces it
    assert not t.ok and session.pending is None and session.run.values == before


def test_anything_else_drops_it_and_is_handled_as_usual(session):
    x0 = _start(session)
    assert session.handle(MISSPELT).asks
    t = session.handle("much more to the right")
    assert t.ok and t.intent.direction == 1 and session.pending is None
    assert session.run.values["place.x"] > x0
    assert session.handle("yes").intent.kind == "approval"           # nothing pending: "yes" approves


def test_enter_confirms_in_the_repl(session):
    x0 = _start(session)
    code, text = run_repl(session, MISSPELT + "\r"
                          "\r"                  # Enter alone: yes
                          "\r"                  # nothing pending: an empty line does nothing
                          "\x04")
    assert code == 0
    assert "? Did you mean 'a little more to the left'? (yes / no)" in text
    assert "Moved place x" in text
    assert session.run.values["place.x"] < x0


def test_render_shows_a_question_not_an_error(session):
    _start(session)
    lines = render_turn(session.handle(MISSPELT))
    assert lines == ["? Did you mean 'a little more to the left'? (yes / no)"]


@pytest.mark.physical
def test_piped_script_answers_yes(run_fbcli):
    r = run_fbcli("--seed", "1", input="put the cube in the middle of the table\n" + MISSPELT + "\nyes\nOK\n")
    assert r.returncode == 0 and "Traceback" not in r.stderr
    assert "? Did you mean 'a little more to the left'? (yes / no)" in r.stdout
    after = r.stdout.split("› yes", 1)[1]
    assert "Moved place x" in after and "I will remember that" in after


@pytest.mark.physical
def test_json_mode_carries_understood_as_while_pending(run_fbcli):
    r = run_fbcli("--json", "--seed", "1",
                  input="put the cube in the middle of the table\n" + MISSPELT + "\nsí\n" + MISSPELT + "\nno\n")
    turns = [json.loads(ln) for ln in r.stdout.splitlines()]
    assert [t["ok"] for t in turns] == [True, False, True, False, True]
    assert turns[1]["understood_as"]["text"] == PROPOSED and turns[1]["robot"] is None
    assert turns[2]["intent"]["kind"] == "correction" and turns[2]["parameters"]["place.x"]
    assert "understood_as" not in turns[2]
    assert turns[4]["message"] == "Dropped." and turns[4]["parameters"] == {}


@pytest.mark.slow
def test_parse_json_adds_understood_as(run_fbcli):
    r = run_fbcli("parse", "--json", MISSPELT, "what is the weather")
    a, b = (json.loads(ln) for ln in r.stdout.splitlines())
    assert a["ok"] is False and a["understood_as"]["text"] == PROPOSED
    assert a["understood_as"]["intent"]["level"] == 2 and a["understood_as"]["distance"] > 0
    assert b["ok"] is False and "understood_as" not in b


# ------------------------------------------------------------------ the misspelling did-you-mean
SPELT = "much slowr"                    # a misspelt word the search alone does not settle
SPELT_FIXED = "much slower"


def test_a_misspelling_suggestion_is_a_proposal_too(parser):
    """Today's did-you-mean for an unknown word is offered through the same confirm state: the
    error's candidate is the suggestion (when the nearest-sentence search found none)."""
    from fbcli.language import ParseError
    assert parser._fallback().nearest(SPELT) is None            # the spelling step alone decides here
    with pytest.raises(ParseError) as e:
        parser.parse(SPELT)
    assert e.value.suggestion == SPELT_FIXED
    c = e.value.candidate
    assert c is not None and c.text == SPELT_FIXED and parser.parse_exact(SPELT_FIXED) == c.intent
    assert 0 < c.distance < 0.5


@pytest.mark.parametrize("answer", ["yes", "sí", "exactly", "Exacto."])
def test_yes_after_a_misspelling_takes_the_suggestion(session, answer):
    _start(session)
    before = dict(session.run.values)
    asked = session.handle(SPELT)
    assert session.run.values == before                          # nothing changes before the answer
    assert asked.asks and asked.message == f"Did you mean '{SPELT_FIXED}'? (yes / no)"
    assert asked.to_json()["understood_as"]["text"] == SPELT_FIXED
    done = session.handle(answer)
    assert done.ok and done.intent.axis == "speed" and done.intent.direction == -1
    assert "nothing waiting" not in done.message
    changed = {k for k in before if session.run.values[k] != before[k]}
    assert changed and all(k.startswith("speed") for k in changed), changed


def test_enter_after_a_misspelling_in_the_repl_and_clear_is_not_closer(session, parser):
    from fbcli.language import ParseError
    with pytest.raises(ParseError) as e:
        parser.parse("clear")
    assert e.value.suggestion is None and e.value.candidate is None    # not "Did you mean 'closer'?"
    _start(session)
    code, text = run_repl(session, "clear\r" "lef\r"
                          "\r"                  # Enter: yes
                          "\x04")
    assert code == 0
    assert "closer" not in text and "nothing waiting" not in text
    assert "? Did you mean 'left'? (yes / no)" in text and "Moved place x" in text


@pytest.mark.physical
def test_piped_and_json_yes_after_a_misspelling(run_fbcli):
    script = "put the cube in the middle of the table\nlef\nyes\nclear\n" + SPELT + "\nsí\n"
    r = run_fbcli("--seed", "1", input=script)
    assert r.returncode == 0 and "Traceback" not in r.stderr
    assert "nothing waiting" not in r.stdout and "closer" not in r.stdout
    after = r.stdout.split("› lef", 1)[1]
    assert "? Did you mean 'left'? (yes / no)" in after and "Moved place x" in after.split("› yes", 1)[1]
    assert f"? Did you mean '{SPELT_FIXED}'? (yes / no)" in r.stdout
    j = run_fbcli("--json", "--seed", "1", input=script)
    turns = [json.loads(ln) for ln in j.stdout.splitlines()]
    assert [t["input"] for t in turns] == script.split("\n")[:-1]
    assert turns[1]["understood_as"]["text"] == "left" and turns[2]["ok"] and turns[2]["intent"]["axis"] == "x"
    assert "understood_as" not in turns[3] and "closer" not in turns[3]["message"]
    assert turns[4]["understood_as"]["text"] == SPELT_FIXED and turns[5]["ok"]
    assert turns[5]["intent"]["axis"] == "speed" and "nothing waiting" not in turns[5]["message"]
