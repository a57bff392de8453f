"""fbcli/robot/steps.py and quiet.quiet_steps: a robot call as a generator over its control periods."""
import os

import pytest

from fbcli.robot.quiet import quiet_steps
from fbcli.robot.steps import at_once


def _fd1_is_devnull() -> bool:
    return os.path.samestat(os.fstat(1), os.stat(os.devnull))


def test_at_once_runs_through_the_pauses_to_the_result():
    seen = []

    def call():
        for k in range(3):
            seen.append(k)
            yield
        return "done"
    assert at_once(call()) == "done" and seen == [0, 1, 2]


def test_quiet_steps_silences_the_calls_code_and_gives_the_fds_back_at_each_pause(capfd):
    if _fd1_is_devnull():
        pytest.skip("fd 1 is /dev/null already")
    inside = []

    @quiet_steps
    def call():
        for _ in range(2):
            inside.append(_fd1_is_devnull())
            yield
        return 7
    steps = call()
    outside = []
    try:
        while True:
            next(steps)
            outside.append(_fd1_is_devnull())      # the front end's turn: it may print
    except StopIteration as done:
        assert done.value == 7
    assert inside == [True, True] and outside == [False, False]


def test_what_is_thrown_in_at_a_pause_is_raised_in_the_call_where_it_paused():
    unwound = []

    @quiet_steps
    def call():
        try:
            yield
            yield
        except KeyError:
            unwound.append(_fd1_is_devnull())
            return "caught"
    steps = call()
    next(steps)
    with pytest.raises(StopIteration) as done:
        steps.throw(KeyError("halt"))
    assert done.value.value == "caught" and unwound == [True]


def test_a_pause_opens_and_closes_no_file_descriptors(monkeypatch):
    """quiet_steps copies fds 1 and 2 (and opens /dev/null) once a call, not at every resume: a call
    of 200 pauses dups as often as one of 2 (the switches at its pauses are dup2s only)."""
    opened = []
    real_dup, real_open = os.dup, os.open
    monkeypatch.setattr(os, "dup", lambda fd: opened.append(fd) or real_dup(fd))
    monkeypatch.setattr(os, "open", lambda *a, **k: opened.append(a[0]) or real_open(*a, **k))

    def pauses(n):
        @quiet_steps
        def call():
            for _ in range(n):
                yield
            return n
        opened.clear()
        for _ in call():
            pass
        return len(opened)
    assert pauses(200) == pauses(2) <= 3


@pytest.mark.physical
def test_a_live_call_makes_no_generator_a_period():
    """While a front end listens, the loops that go a control period at a time pause in place
    (Motion.tick) instead of making a `periods()` generator each period."""
    from fbcli.robot import Program, Robot
    from fbcli.robot.motion import Motion
    made = []
    with Robot(0) as r:
        r.control.on_step = lambda: None
        periods = Motion.periods
        r.motion.periods = lambda n=1: made.append(n) or periods(r.motion, n)
        n0 = r.motion.steps
        for _ in r.start_steps(Program.parse("OPEN\nMOVE grasp(object) 1.0\nCLOSE 10\nHOME 1.0"),
                               {"object": "cube"}, {}):
            pass
        stepped = r.motion.steps - n0
    assert stepped > 500 and len(made) < 20
