"""A position correction into the place's surface or past its edge (the arm's workspace there):
as far as the place goes, said as such; at the limit already, a refusal that moves nothing and
learns nothing (it said "Moved place z by +0.0 cm", logged a feedback that changed nothing, and
undo then took back that no-op). On the kinematic robot and on the PyBullet one."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from fbcli.robot import Robot
from taskdb import TaskDB, load_library

BOTH = pytest.mark.parametrize("session", ["fake", pytest.param("pybullet", marks=pytest.mark.physical)],
                               indirect=True)


@pytest.fixture
def session(tmp_path, request):
    robot = Robot(seed=0) if request.param == "pybullet" else FakeRobot()
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    yield Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: robot,
                  user="ana")
    db.close()
    robot.close()


def _refused_and_unchanged(s: Session, text: str) -> str:
    events, values = len(s.db.history("ana", None, limit=100)), dict(s.run.values)
    models = {n: m.to_dict() for n, m in s.run.models.items()}
    held = s.robot.object_position(s.run.args["object"])
    t = s.handle(text)
    assert not t.ok and t.to_json()["parameters"] == {}
    assert len(s.db.history("ana", None, limit=100)) == events and s.run.values == values
    assert {n: m.to_dict() for n, m in s.run.models.items()} == models
    assert s.robot.object_position(s.run.args["object"]) == pytest.approx(held, abs=1e-4) and s.robot.waiting
    return t.message


@BOTH
def test_a_correction_into_the_table_stops_at_it_and_then_is_refused(session):
    assert session.handle("put the cube on the table").ok
    t = session.handle("10 cm lower")
    assert t.ok and t.message.endswith("That is as low as the cube goes above the table: I stopped there.")
    assert session.run.world("place.z") == pytest.approx(0.005)
    assert _refused_and_unchanged(session, "much lower") == (
        "The cube is as low as it goes above the table already (+0.005 m). Nothing moved and nothing was learned.")
    assert _refused_and_unchanged(session, "un poco más abajo") == (
        "Ya está el cubo lo más bajo posible sobre la mesa (+0,005 m). No se ha movido nada ni se ha aprendido nada.")
    assert session.handle("undo").message.startswith("Undid '10 cm lower'")     # not a no-op after it


@BOTH
def test_a_correction_past_the_places_edge_stops_there_and_then_is_refused(session):
    assert session.handle("give me the cube").ok
    t = session.handle("1 m to the right")
    assert t.ok and t.message.endswith("That is the edge of the hand-over point: I stopped there.")
    assert _refused_and_unchanged(session, "a little more to the right") == (
        "The cube is at the edge of the hand-over point already (place x +0.150 m): it cannot go further that "
        "way. Nothing moved and nothing was learned.")
    assert _refused_and_unchanged(session, "1 m más a la derecha") == (
        "Ya está el cubo en el borde del punto de entrega (la x del lugar en +0,150 m): no puede ir más allá. "
        "No se ha movido nada ni se ha aprendido nada.")
    t = session.handle("1 m higher")
    assert t.ok and t.message.endswith("That is as high as I hold the cube above the hand-over point: I stopped there.")
    assert session.handle("much lower").ok              # the other way is free
