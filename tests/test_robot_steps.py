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
