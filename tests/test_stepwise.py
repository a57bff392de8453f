"""fbcli/stepwise.py: a Session path driven at once (drive) or a step at a time by the front end (Motion)."""
from __future__ import annotations

import io
import json
import threading
import traceback

import pytest

from fbcli.errors import RobotError
from fbcli.robot.control import Control
from fbcli.stepwise import Motion, Move, drive


class Walker:
    """A robot without a simulator: `walk(n)` takes n steps at once; `walk_steps(n)` is the same
    call pausing after each step, as a live robot call pauses (the listener, then a yield)."""

    def __init__(self):
        self.control = Control(on_step=lambda: None)
        self.steps = 0
        self.unwound = []
        self.threads = set()

    def walk_steps(self, n: int):
        try:
            for _ in range(n):
                self.steps += 1
                self.threads.add(threading.current_thread().name)
                self.control.on_step()
                yield
            return [self.steps]
        finally:
            self.unwound.append(self.steps)

    def walk(self, n: int) -> list[int]:
        for _ in self.walk_steps(n):
            pass
        return [self.steps]

    def fail(self) -> list:
        raise RobotError("the arm cannot reach that", "el brazo no llega ahí")


def path(robot, log):
    """A Session path: two robot calls, the code around them logged."""
    log.append(("before", threading.current_thread().name))
    a = yield Move(robot, "walk", (3,))
    log.append(("between calls", a, threading.current_thread().name))
    b = yield Move(robot, "walk", (2,))
    return ("turn", a, b)


def test_drive_runs_each_move_at_once_in_the_callers_thread():
    robot, log = Walker(), []
    assert drive(path(robot, log)) == ("turn", [3], [5])
    assert robot.threads == {threading.current_thread().name}
    assert log == [("before", "MainThread"), ("between calls", [3], "MainThread")]


def test_a_motion_is_advanced_one_step_at_a_time_and_the_front_end_runs_between_the_steps():
    robot, log, seen = Walker(), [], []

    def between():
        stack = [f.name for f in traceback.extract_stack()]
        seen.append((robot.steps, threading.current_thread().name, "walk" in stack or "path" in stack))

    m = Motion(path(robot, log))
    assert robot.steps == 0 and log == []                     # nothing runs before the first advance
    assert m.run(between) == ("turn", [3], [5]) and m.turn == ("turn", [3], [5])
    # after each step, and once after the first call returned (the path then waits for its next one)
    assert seen == [(1, "MainThread", False), (2, "MainThread", False), (3, "MainThread", False),
                    (3, "MainThread", False), (4, "MainThread", False), (5, "MainThread", False)]
    assert robot.threads == {"MainThread"}                     # the steps: in the front end's thread ...
    assert log == [("before", "MainThread"), ("between calls", [3], "MainThread")]   # ... the path, too
    assert not m.advance()


def test_what_the_front_end_raises_between_steps_is_raised_in_the_robot_call_where_it_stands():
    robot, log = Walker(), []

    def between():
        if robot.steps == 2:
            raise ValueError("the front end failed")
    with pytest.raises(ValueError, match="front end failed"):
        Motion(path(robot, log)).run(between)
    assert robot.unwound == [2]                                 # the robot's code unwound at step 2
    assert log == [("before", "MainThread")]


def test_a_robot_error_goes_into_the_session_path_at_its_move():
    robot = Walker()

    def careful():
        try:
            yield Move(robot, "fail")
        except RobotError as e:
            return e.message("es")
    assert drive(careful()) == "el brazo no llega ahí"
    assert Motion(careful()).run(lambda: None) == "el brazo no llega ahí"


def test_a_path_that_never_moves_is_done_in_one_advance():
    def still():
        return "answered"
        yield  # noqa: unreachable - a generator that does not move
    m = Motion(still())
    assert not m.advance() and m.turn == "answered"


@pytest.mark.physical
def test_a_correction_said_during_a_command_is_applied_with_neither_the_robot_nor_the_command_on_the_stack():
    """The inversion (docs/realtime.md): --realtime's controller advances the command's motion and
    applies the queued line from its own loop, not from inside Robot.start or Session's command."""
    import numpy as np

    from fbcli.dialogue import Session
    from fbcli.realtime import piped
    from fbcli.realtime.live import Live
    from fbcli.robot import Robot
    from taskdb import TaskDB, load_library

    robot = Robot(seed=0)
    s = Session(db=TaskDB.open(":memory:"), library=load_library(), rng=np.random.default_rng(0),
                robot_factory=lambda: robot, user="ana")
    stacks, stepped_in = [], set()
    real_apply, real_tick = Live.apply, Live.tick

    def apply(self, line):
        stacks.append((threading.current_thread().name, [(f.name, f.filename) for f in traceback.extract_stack()]))
        return real_apply(self, line)

    def tick(self):
        stepped_in.add(threading.current_thread().name)      # the listener runs where the step ran
        return real_tick(self)
    out = io.StringIO()
    try:
        Live.apply, Live.tick = apply, tick
        assert piped.run(s, robot, io.StringIO("put the cube in the middle of the table\n@3 much more slowly\n"),
                         out, json_mode=True) == 0
    finally:
        Live.apply, Live.tick = real_apply, real_tick
        robot.close()
        s.db.close()
    cmd, corr = (json.loads(x) for x in out.getvalue().splitlines())
    assert cmd["ok"] and corr["ok"] and corr["realtime"]["at"] == pytest.approx(3.0, abs=1e-6)
    (thread, stack), = stacks
    names = {n for n, _ in stack}
    assert thread == threading.main_thread().name and "advance" not in names and "run" in names
    assert stepped_in == {threading.main_thread().name}         # every step, too: no stepping thread
    assert not names & {"start", "start_steps", "_command", "_act", "_handle", "periods", "_pause", "step"}, names
    assert not any(f.endswith(("robot.py", "motion.py", "dialogue.py")) for _, f in stack)
