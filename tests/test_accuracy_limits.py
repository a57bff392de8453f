"""A speed or force correction at its range's limit already: refused, in the user's language, and
nothing changes (it logged a feedback from 40.0 N to 40.0 N, which the next undo then took back)."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from taskdb import TaskDB, load_library


@pytest.fixture
def session(tmp_path):
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    robot = FakeRobot()
    yield Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: robot,
                  user="ana")
    db.close()


def _to_the_limit(s: Session, text: str, name: str) -> None:
    for _ in range(30):
        t = s.handle(text)
        if not t.ok:
            return
    pytest.fail(f"{name} never reached its limit")


def _state(s: Session):
    return (len(s.db.history("ana", None, limit=500)), dict(s.run.values),
            {n: m.to_dict() for n, m in s.run.models.items()}, s.db.parameters("ana"))


def test_much_harder_at_the_highest_force_changes_nothing(session):
    assert session.handle("press the button").ok
    _to_the_limit(session, "much harder", "force")
    assert session.run.world("force") == pytest.approx(40.0)
    before = _state(session)
    t = session.handle("much harder")
    assert not t.ok and t.to_json()["parameters"] == {}
    assert t.message == "Force is at its highest already (40.0 N): nothing changed and nothing was learned."
    t = session.handle("un poco más fuerte")
    assert t.message == "La fuerza ya está al máximo (40,0 N): no ha cambiado nada ni se ha aprendido nada."
    assert _state(session) == before
    assert session.handle("undo").message.startswith("Undid 'much harder'")    # a real change, not a no-op
    assert session.run.world("force") < 40.0


def test_slower_at_the_lowest_speed_is_refused_and_faster_is_not(session):
    assert session.handle("give me the cube").ok
    _to_the_limit(session, "much more slowly", "speed")
    lowest = session.run.values["speed"]
    before = _state(session)
    t = session.handle("mucho más despacio")
    assert not t.ok and t.message.startswith("La velocidad ya está al mínimo (")
    assert _state(session) == before
    t = session.handle("a little faster")
    assert t.ok and session.run.values["speed"] > lowest
