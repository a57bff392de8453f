"""Planning a move (fbcli/robot/plan.py) while it runs, on the real arm (PyBullet DIRECT)."""
import math

import numpy as np
import pytest

from fbcli.errors import RobotError
from fbcli.robot import Program, Robot, layout
from fbcli.robot.motion import DOWN
from fbcli.robot.plan import WAYPOINT, Path
from fbcli.robot.steps import at_once

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about


@pytest.fixture
def robot():
    r = Robot(seed=3)
    yield r
    r.close()


class Counting:
    """The robot's IK, counting solves: those asked for by `segment` (before the arm can go on)
    apart from those made by `advance` between simulated steps."""

    def __init__(self, motion):
        self.solve, self.on_demand, self.ahead = motion.solve, 0, 0
        self.in_segment = False

    def __call__(self, *args):
        if self.in_segment:
            self.on_demand += 1
        else:
            self.ahead += 1
        return self.solve(*args)


def _counting_paths(r, monkeypatch) -> Counting:
    count = Counting(r.motion)
    real_path, real_segment = r.motion.path, Path.segment

    def segment(self, i):
        count.in_segment = True
        try:
            return real_segment(self, i)
        finally:
            count.in_segment = False
    monkeypatch.setattr(Path, "segment", segment)
    monkeypatch.setattr(r.motion, "solve", count)
    return count


def test_a_path_solves_nothing_until_asked_then_a_waypoint_at_a_time(robot):
    m = robot.motion
    p0, orn0 = m.kin.fk(m.q_cmd)
    pts = [((p0[0], p0[1], p0[2] - 0.10), orn0), ((p0[0] + 0.12, p0[1], p0[2] - 0.10), orn0)]
    path = m.path(m.q_cmd, pts)
    assert path.segments == [] and not path.done
    path.advance()
    assert path.segments == []                       # one waypoint of the first segment's three
    first = path.segment(0)
    assert len(first) == 1 + math.ceil(0.10 / WAYPOINT) and len(path.segments) == 1
    while not path.done:
        path.advance()
    second = path.segment(1)
    assert np.array_equal(second[0], first[-1])      # each segment starts where the last one ended
    for q, (pos, _) in zip((first[-1], second[-1]), pts):
        assert math.dist(m.kin.fk(q)[0], pos) < 1e-3


def test_the_segments_after_the_first_are_planned_while_the_arm_moves(robot, monkeypatch):
    count = _counting_paths(robot, monkeypatch)
    m = robot.motion
    target = (-0.30, 0.22, layout.TABLE_TOP + 0.05)
    path = m.plan_from_above(target, DOWN)
    assert path.count >= 3
    monkeypatch.setattr(m, "plan_from_above", lambda target, orn, hop=False: path)
    at_once(m.move_from_above(target, 1.0, DOWN))
    first = len(path.segments[0]) - 1
    total = sum(len(s) - 1 for s in path.segments)
    assert count.on_demand == first                  # only the first segment held the arm up
    assert count.ahead == total - first > 0
    assert math.dist(m.kin.fk(m.q_cmd)[0], target) < 1e-3


def test_planning_ahead_leaves_the_trajectory_as_planning_up_front(monkeypatch):
    """Solving the later segments between steps does the same IK calls in the same order."""
    prog = Program.parse("MOVE above(button) speed / HOME speed")
    runs = []
    for ahead in (True, False):
        r = Robot(seed=5)
        if not ahead:     # everything solved before the arm moves, as before planning ahead existed
            real = r.motion.plan_from_above

            def upfront(target, orn, hop=False, real=real):
                path = real(target, orn, hop=hop)
                for i in range(path.count):
                    path.segment(i)
                return path
            monkeypatch.setattr(r.motion, "plan_from_above", upfront)
        runs.append(([s.to_json() for s in r.start(prog, {}, {"speed": 1.0})], r.trajectory()))
        r.close()
    assert runs[0] == runs[1]


def test_an_unreachable_waypoint_later_on_stops_the_move_before_it(robot):
    m = robot.motion
    p0, orn0 = m.kin.fk(m.q_cmd)
    pts = [((p0[0], p0[1], p0[2] + 0.03), orn0), ((p0[0], p0[1], 3.0), orn0)]   # 3 m up: out of reach
    path = m.path(m.q_cmd, pts)
    first = path.segment(0)
    while not path.done:
        path.advance()
    assert path.error is not None and len(path.segments) == 1
    with pytest.raises(RobotError, match="no arm pose reaches"):
        path.segment(1)
    assert len(first) == 2


def test_the_pacer_starts_afresh_when_the_robot_resumes_after_waiting():
    """The wall time the robot spent waiting is not caught up by running faster afterwards."""
    r = Robot(seed=6)
    r.set_realtime(1e6)
    prog = Program.parse("MOVE above(button) speed / WAIT / HOME speed")
    r.start(prog, {}, {"speed": 1.0})
    t_wait = r.sim_time
    assert r.motion._clock0 is not None and r.motion._clock0[1] < t_wait   # anchored in start()
    r.finish()
    assert r.motion._clock0 is not None and r.motion._clock0[1] > t_wait   # anchored in finish()
    r.close()


def test_the_button_sleeps_until_touched_and_press_still_reads_the_force():
    """Nothing but the arm is solved while the arm moves alone (the button's island sleeps)."""
    r = Robot(seed=7)
    r.motion.step(600)                                  # 2.5 s at rest: past Bullet's sleep delay
    r.p.setPhysicsEngineParameter(reportSolverAnalytics=1)
    islands = r.p.stepSimulation()
    r.p.setPhysicsEngineParameter(reportSolverAnalytics=0)
    assert len(islands) == 1 and islands[0]["numBodies"] == 11      # the arm's links only
    res = r.start(Program.parse("MOVE above(button) speed\nPRESS force speed"), {}, {"force": 12.0, "speed": 0.5})
    assert all(s.ok for s in res) and res[1].force == pytest.approx(12.0, rel=0.25)
    r.close()
