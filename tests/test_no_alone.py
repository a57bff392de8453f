"""A "no" with no question asked: it said "I understood 'no' but it stops there; after it I expect:
not, that's, undo" (and 'nope' listed the grammar's first words). Now it says what a no can mean
there — while the arm holds the object, what to say instead — and changes nothing."""
from __future__ import annotations

import pytest



@pytest.fixture
def session(fake_session):
    return fake_session()


def test_no_before_any_task_says_no_question_is_waiting(session):
    t = session.handle("no")
    assert not t.ok and t.message.startswith("There is no question waiting for a yes or no.")
    t = session.handle("no gracias")
    assert not t.ok and t.message.startswith("No hay ninguna pregunta esperando un sí o un no.")


@pytest.mark.parametrize("text,start", [("no", "No? Tell me what to change"), ("nope", "No? Tell me what to change"),
                                        ("no gracias", "¿No? Dime qué cambio")])
def test_no_while_holding_says_what_to_say_instead_and_changes_nothing(session, text, start):
    assert session.handle("put the cube in the box").ok
    values, events = dict(session.run.values), len(session.db.history("ana", None, limit=50))
    t = session.handle(text)
    assert not t.ok and t.message.startswith(start) and ("undo" in t.message or "deshaz" in t.message)
    assert session.run.values == values and len(session.db.history("ana", None, limit=50)) == events
    assert session.robot.waiting


def test_a_no_that_answers_a_question_still_drops_it(session):
    t = session.handle("put the cube in the box")
    assert t.ok
    asked = session.handle("more to the lfet")
    assert asked.asks and session.pending is not None
    t = session.handle("no")
    assert t.ok and t.message in ("Dropped.", "Descartado.") and session.pending is None
