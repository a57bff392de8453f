"""Fixtures for tests about the dialogue and the language, not the physics: `parser` (one per
module) and `session`, a Session over the fake robot (fake_robot.py) and a new SQLite task database.
Import both into a test module: `from fake_session import parser, session  # noqa: F401`."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from fbcli.language import Parser
from taskdb import TaskDB, load_library


def new_session(tmp_path, parser, **kw) -> Session:
    """A Session of user "ana", seed 0, on a new database under `tmp_path` (kw: Session's own)."""
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    return Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=FakeRobot,
                   user="ana", parser=parser, **kw)


@pytest.fixture(scope="module")
def parser():
    return Parser()


@pytest.fixture
def session(tmp_path, parser):
    s = new_session(tmp_path, parser)
    yield s
    s.db.close()
