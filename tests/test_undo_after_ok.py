"""Undo after the feedback window closed (after OK: the object let go, the arm moved away) takes
back what was learned and says plainly that the arm did not move back; it moves nothing. It said
only "the task's parameters are back to what they were before it", and a user waited for the arm
to pick the object up again. Inside the window, undo still moves the held object back."""
from __future__ import annotations

import pytest

from fbcli.dialogue import Session

STAYS_EN = "The arm did not move back: the pliers stay where they are."
STAYS_ES = "El brazo no ha vuelto atrás: los alicates se quedan donde están."


@pytest.fixture
def session(fake_session):
    return fake_session()


def _world(s: Session):
    return s.robot.object_position("pliers"), s.robot.waiting, s.robot.holding


@pytest.mark.parametrize("undo,stays", [("undo", STAYS_EN), ("deshaz", STAYS_ES)])
def test_undo_after_ok_restores_the_parameters_says_the_arm_stays_and_moves_nothing(session, undo, stays):
    assert session.handle("put the pliers on the shelf").ok
    assert session.handle("a little more to the left").ok
    corrected = {n: m.to_dict() for n, m in session.run.models.items()}
    assert session.handle("OK").ok
    world = _world(session)
    t = session.handle(undo)
    assert t.ok and t.message.endswith(stays) and not t.steps
    assert ("parameters are back" if undo == "undo" else "los parámetros de la tarea vuelven") in t.message
    assert {n: m.to_dict() for n, m in session.run.models.items()} == corrected      # as before the OK
    assert _world(session) == world and not session.robot.waiting
    t = session.handle(undo)                                 # the correction: learned, not moved, back
    assert t.ok and t.message.endswith(stays) and not t.steps and _world(session) == world
    assert "repeat" in t.next or "repite" in t.next          # what to do to run it again


def test_undo_inside_the_window_moves_the_held_object_back_and_says_nothing_of_the_arm(session):
    assert session.handle("put the pliers on the shelf").ok
    before = session.robot.object_position("pliers")
    assert session.handle("a little more to the left").ok
    t = session.handle("undo")
    assert t.ok and t.steps and "did not move back" not in t.message
    assert session.robot.object_position("pliers") == pytest.approx(before, abs=1e-6)


def test_without_an_object_it_says_only_that_the_arm_did_not_move_back(session):
    assert session.handle("press the button").ok
    assert session.handle("OK").ok
    t = session.handle("undo")
    assert t.ok and t.message.endswith("before it. The arm did not move back.")


def test_undoing_a_speed_correction_after_ok_is_not_about_the_arm(session):
    assert session.handle("put the pliers on the shelf").ok
    assert session.handle("more slowly").ok
    assert session.handle("OK").ok
    assert session.handle("undo").message.endswith("did not move back: the pliers stay where they are.")
    t = session.handle("undo")                                # the speed: nothing moved to take back
    assert t.ok and t.message.startswith("Undid 'more slowly'") and "move back" not in t.message
