"""The kinematic FakeRobot the session tests use: it keeps RobotPort's promises exactly."""
from __future__ import annotations

import math

import pytest
from fake_robot import TCP_SPEED, FakeRobot

from fbcli.errors import RobotError
from fbcli.robot import Program, layout
from fbcli.robot.port import RobotPort

STORE = Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force\nMOVE place(place.x, place.y, place.z) speed\n"
                      "WAIT\nOPEN\nDEPART 0.10 speed")
VALUES = {"place.x": 0.1, "place.y": 0.0, "place.z": 0.02, "speed": 0.5, "force": 10.0}


def test_it_is_a_robot_port():
    assert isinstance(FakeRobot(), RobotPort)


def test_the_place_is_reached_exactly_and_the_object_rests_there_when_let_go():
    r = FakeRobot()
    steps = r.start(STORE, {"object": "cube", "place": "table"}, VALUES)
    assert [s.ok for s in steps] == [True] * 5 and steps[-1].op == "WAIT" and r.waiting and r.holding
    half = layout.OBJECTS["cube"].height / 2
    assert r.object_position("cube") == pytest.approx((0.1, 0.0, layout.TABLE_TOP + 0.02 + half))
    r.move_held({"place.x": 0.2})
    assert r.object_position("cube")[0] == pytest.approx(0.2)
    r.finish()
    assert not r.waiting and r.object_position("cube") == pytest.approx((0.2, 0.0, layout.TABLE_TOP + half))


def test_a_step_lasts_its_path_over_the_speed():
    r = FakeRobot()
    r.start(Program.parse("DEPART 0.10 speed"), {}, {"speed": 0.25})
    x, y, z = layout.HOME_TCP
    slow = r.start(Program.parse("APPROACH 0.10 speed"), {}, {"speed": 0.25})[0]
    fast = r.start(Program.parse("DEPART 0.10 speed"), {}, {"speed": 1.0})[0]
    assert slow.sim_time == pytest.approx(0.10 / (0.25 * TCP_SPEED))
    assert fast.sim_time == pytest.approx(slow.sim_time / 4)
    assert fast.pose[:3] == pytest.approx((x, y, z + 0.10))


def test_a_press_reads_the_commanded_force():
    r = FakeRobot()
    steps = r.start(Program.parse("MOVE above(button) speed\nPRESS force speed"), {"object": "button"},
                    {"speed": 0.5, "force": 12.5})
    assert steps[-1].force == 12.5 and math.isfinite(steps[-1].sim_time)


def test_it_refuses_what_the_real_robot_refuses():
    r = FakeRobot()
    with pytest.raises(RobotError):
        r.check_place("table", {"place.x": 2.0})
    with pytest.raises(RobotError):
        r.start(STORE, {"object": "anvil", "place": "table"}, VALUES)
    with pytest.raises(RobotError):
        r.start(STORE, {"object": "cube", "place": "table"}, dict(VALUES, speed=3.0))
    with pytest.raises(RobotError):
        layout.place("moon")
