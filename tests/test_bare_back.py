"""A bare "back" (Parser.while_correcting): while a task's correction window is open it is the
direction, away from the operator like "further back" and «atrás» (docs/language.md); "go back",
"back home" and a bare "back" with no window open go home. "back a bit", "back 2 cm" and «atrás»
alone are corrections in the grammar."""
from __future__ import annotations

import pytest
from fake_session import parser, session  # noqa: F401

FARTHER = {"kind": "correction", "feedback": "position", "axis": "y", "direction": 1}


def _is_farther(intent_json, level=None):
    return all(intent_json[k] == v for k, v in FARTHER.items()) and (level is None or intent_json["level"] == level)


@pytest.mark.parametrize("text, level, lang", [("back a bit", 2, "en"), ("back 2 cm", 3, "en"), ("back a lot", 4, "en"),
                                               ("atrás", 3, "es"), ("más atrás", 3, "es"), ("2 cm atrás", 3, "es"),
                                               ("further back", 3, "en"), ("move it back", 3, "en")])
def test_back_with_a_hedge_or_amount_and_atras_alone_are_corrections(parser, text, level, lang):
    intent = parser.parse(text)
    assert _is_farther(intent.to_json(), level) and intent.lang == lang


@pytest.mark.parametrize("text", ["atrás un poco", "un poco atrás"])
def test_atras_with_a_hedge_is_asked_as_the_grammars_sentence(parser, text):
    """Not read exactly: «pa'trá' un poco» (a variety's «atrás un poco») is toward the operator for
    one writer of fourteen (docs/language.md), so the hedged forms stay asked, farther."""
    with pytest.raises(Exception) as e:
        parser.parse(text)
    assert e.value.candidate.text == "un poco más atrás" or e.value.candidate.text == "más atrás un poco"
    assert _is_farther(e.value.candidate.intent.to_json(), 2)


@pytest.mark.parametrize("text", ["back", "go back", "back home", "go back home"])
def test_back_alone_still_parses_as_going_home(parser, text):
    assert parser.parse(text).to_json()["task"] == "home"


@pytest.mark.parametrize("text", ["back", "back please", "Back!", "atrás", "back a bit"])
def test_while_a_task_is_corrected_a_bare_back_moves_it_away(session, text):
    assert session.handle("put the pliers in the middle of the table").ok
    y = session.run.values["place.y"]
    t = session.handle(text)
    assert t.ok and _is_farther(t.intent.to_json()) and session.run.task == "store"
    assert session.run.values["place.y"] > y and session.run.phase == "window"


@pytest.mark.parametrize("text", ["go back", "back home"])
def test_go_back_and_back_home_go_home_even_while_correcting(session, text):
    assert session.handle("put the pliers in the middle of the table").ok
    t = session.handle(text)
    assert t.ok and session.run.task == "home"


def test_a_bare_back_with_no_window_open_goes_home(session):
    assert session.handle("put the pliers in the middle of the table").ok
    assert session.handle("OK").ok
    t = session.handle("back")
    assert t.ok and session.run.task == "home" and t.message == "Back at the rest pose."


@pytest.mark.parametrize("task", ["pick up the hammer", "press the button"])
def test_a_bare_back_in_a_pick_or_press_window_goes_home(session, task):
    """A pick or press has no place to move back (no place.y): a bare "back" keeps going home."""
    assert session.handle(task).ok and session.run.phase == "window"
    t = session.handle("back")
    assert t.ok and session.run.task == "home" and t.message == "Back at the rest pose.", t.message


@pytest.mark.parametrize("text, said", [("a bit higher", "The task 'pick up' has no place z to correct."),
                                        ("un poco más alto", "La tarea «coger» no tiene la z del lugar que corregir.")])
def test_a_correction_the_task_has_no_parameter_for_names_the_task_in_words(session, text, said):
    assert session.handle("pick up the hammer").ok
    t = session.handle(text)
    assert not t.ok and t.message == said and "'pick'" not in t.message
