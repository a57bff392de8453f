"""What a spoken verdict does in a session (session_voice.spoken_turn): act, ask, refuse — the real
Session, parser, learning core and SQLite database on the kinematic FakeRobot; no audio (the
recogniser's part is in test_voice_recognition.py, the whole --voice loop in test_voice_cli.py)."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from fbcli.language import parse
from fbcli.voice.session_voice import holding, silence_turn, spoken_turn
from fbcli.voice.understand import Understanding, understand
from taskdb import TaskDB, load_library


@pytest.fixture
def session(tmp_path):
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    robot = FakeRobot()
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot, user="ana")
    yield s
    robot.close()
    db.close()


def heard(text: str, outcome: str, conf: float = 0.7) -> Understanding:
    if outcome == "refuse":
        return Understanding("refuse", text, conf, None, f"not understood: '{text}' was heard with too low a "
                             f"confidence ({conf:.2f})", "no entendido")
    return Understanding(outcome, text, conf, parse(text))


def _x(turn) -> float:
    return turn.to_json()["robot"]["object_position"][0]


def _started(session):
    t = session.handle("put the screwdriver on the shelf")
    assert t.ok and holding(session)
    return t


def test_act_moves_and_carries_the_voice_object(session):
    first = _started(session)
    t = spoken_turn(session, heard("a little more to the left", "act", 0.97), "en")
    assert t.ok and t.to_json()["voice"] == {"heard": "a little more to the left", "confidence": 0.97, "outcome": "act"}
    assert _x(t) < _x(first)


def test_confirm_asks_moves_nothing_and_yes_acts(session):
    first = _started(session)
    t = spoken_turn(session, heard("a little more to the left", "confirm", 0.61), "en")
    j = t.to_json()
    assert not t.ok and j["message"] == "Did you say 'a little more to the left'? (yes / no)"
    assert j["voice"] == {"heard": "a little more to the left", "confidence": 0.61, "outcome": "confirm"}
    assert session.pending is not None and session.pending.source == "voice"
    assert not j.get("steps") and session.last_correction is None
    yes = spoken_turn(session, heard("yes", "act", 0.98), "en")         # answered by voice
    assert yes.ok and yes.to_json()["intent"]["axis"] == "x" and _x(yes) < _x(first)
    assert session.pending is None


def test_confirm_answered_by_typing_or_enter(session):
    _started(session)
    spoken_turn(session, heard("a little more to the left", "confirm"), "en")
    assert session.handle("").ok                                        # Enter is yes
    spoken_turn(session, heard("a little higher", "confirm"), "en")
    t = session.handle("no")
    assert t.message == "Dropped." and session.pending is None


def test_no_or_silence_or_an_unsure_answer_drops_it(session):
    first = _started(session)
    before = session.robot.object_position("screwdriver")
    spoken_turn(session, heard("a little more to the left", "confirm"), "en")
    assert silence_turn(session, "en").message == "Dropped." and session.pending is None
    spoken_turn(session, heard("a little more to the left", "confirm"), "en")
    t = spoken_turn(session, heard("yes", "confirm", 0.5), "en")        # a yes heard unsure is no yes
    assert session.pending is None and t.message == "Dropped." and t.to_json()["voice"]["outcome"] == "confirm"
    spoken_turn(session, heard("a little more to the left", "confirm"), "en")
    t = spoken_turn(session, heard("what", "refuse", 0.1), "en")
    assert session.pending is None and not t.ok and "Dropped." in t.message
    assert silence_turn(session, "en") is None
    assert session.last_correction is None
    assert session.robot.object_position("screwdriver") == before
    assert first.ok


def test_refuse_says_what_was_heard_and_moves_nothing(session):
    _started(session)
    t = spoken_turn(session, heard("fine fine", "refuse", 0.12), "en")
    j = t.to_json()
    assert not t.ok and "fine fine" in j["message"] and j["voice"]["outcome"] == "refuse"
    assert not j.get("steps") and session.last_correction is None


def test_a_spanish_refusal_quotes_the_confidence_with_a_decimal_comma(session):
    _started(session)
    u = understand("un poco más a la izquierda", 0.42, parse, decide=lambda c, risky: "refuse")
    assert "(0.42)" in spoken_turn(session, u, "en").message
    session.lang_pref = "es"                   # --lang es
    assert "confianza demasiado baja (0,42)" in spoken_turn(session, u, "es").message


def test_spanish_question(session):
    _started(session)
    t = spoken_turn(session, heard("a little more to the left", "confirm"), "es")
    assert t.to_json()["message"] == "¿Has dicho «a little more to the left»? (sí / no)"
