"""Warm: the robot built in a background thread while the prompt is up (fbcli/robot/warm.py)."""
import threading

import pytest

from fbcli.errors import RobotError
from fbcli.robot import Robot
from fbcli.robot.warm import Warm


def test_the_robot_built_ahead_is_the_one_handed_out_and_built_off_the_calling_thread():
    made = []

    def factory():
        made.append(threading.current_thread())
        return Robot(seed=0)
    w = Warm(factory).start()
    r = w()
    try:
        assert made and made[0] is not threading.current_thread()
        assert r.sim_time > 0 and r.object_position("cube")          # a real, built scene
        r2 = w()                                                      # a second call builds anew
        assert r2 is not r and len(made) == 2
        r2.close()
    finally:
        r.close()


def test_never_started_builds_on_the_call_and_errors_reach_the_caller():
    calls = []
    w = Warm(lambda: calls.append(1) or "robot")
    assert w() == "robot" and calls == [1]

    def broken():
        raise RobotError("no simulation", "sin simulación")
    with pytest.raises(RobotError):
        Warm(broken).start()()


def test_close_closes_a_robot_nobody_asked_for():
    class Fake:
        closed = False

        def close(self):
            self.closed = True
    fake = Fake()
    w = Warm(lambda: fake).start()
    w.close()
    assert fake.closed
