"""Issue 17's levers that change how the arm is simulated: coarse physics on free trajectories,
and a simulation that does not depend on Python's string hash seed."""
import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest

from fbcli.robot import Program, Robot
from fbcli.robot.motion import COARSE
from fbcli.robot.steps import at_once
from test_robot_program import SEEDS

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

TRAVEL = Program.parse("MOVE above(button) speed / HOME speed")


@pytest.fixture
def fresh():
    r = Robot(seed=0)
    yield r
    r.close()


def _mid(r, place):
    e = r.extent(place)
    return {f"place.{a}": sum(e[a]) / 2 for a in "xyz"} | {"speed": 1.0, "force": 10.0}


def _counted(r, run):
    """(control periods, physics steps) that `run()` took."""
    t, n = r.motion.steps, r.motion.physics_steps
    run()
    return r.motion.steps - t, r.motion.physics_steps - n


def test_a_free_trajectory_takes_one_physics_step_per_joint_target_update():
    r = Robot(seed=0)
    try:
        periods, physics = _counted(r, lambda: r.start(TRAVEL, {}, {"speed": 1.0}))
        # the trajectories coarsely, only the settle at each end period by period
        assert periods > 300 and periods / COARSE <= physics < 0.6 * periods
        # a front end listening every period (real time, Ctrl-C) gets the physics of every period
        r.control.on_step = lambda: None
        periods, physics = _counted(r, lambda: r.start(TRAVEL, {}, {"speed": 1.0}))
        assert physics == periods
    finally:
        r.close()


def test_contact_is_simulated_period_by_period():
    r = Robot(seed=0)
    try:
        seen = {}
        for name in ("close", "open", "press"):
            inner = getattr(r.motion, name)

            def wrapped(*a, _inner=inner, _name=name, **k):      # (a generator over its periods)
                t, n = r.motion.steps, r.motion.physics_steps
                out = yield from _inner(*a, **k)
                seen[_name] = (r.motion.steps - t, r.motion.physics_steps - n)
                return out
            setattr(r.motion, name, wrapped)
        res = r.start(Program.parse(SEEDS["store"]), {"object": "cube", "place": "table"}, _mid(r, "table"))
        res += r.finish()
        res += r.start(Program.parse(SEEDS["press"]), {}, {"speed": 1.0, "force": 10.0})
        assert all(s.ok for s in res), [s for s in res if not s.ok]
        assert set(seen) == {"close", "open", "press"}
        for name in ("close", "open"):
            periods, physics = seen[name]
            assert periods > 0 and physics == periods, name
        periods, physics = seen["press"]        # the push and hold; its way back up is free travel
        assert physics > 0.6 * periods
    finally:
        r.close()


def test_coarse_travel_follows_the_same_path_as_period_by_period():
    def travel(live: bool):
        r = Robot(seed=2)
        if live:
            r.control.on_step = lambda: None
        res = r.start(TRAVEL, {}, {"speed": 1.0})
        out = np.array([q for _, q in r.trajectory()]), [s.pose[:3] for s in res], r.sim_time
        r.close()
        return out
    (qa, pa, ta), (qb, pb, tb) = travel(False), travel(True)
    n = min(len(qa), len(qb))
    assert np.max(np.abs(qa[:n] - qb[:n])) < 0.01          # rad, all along the way
    for a, b in zip(pa, pb):                                # and each move ends at the same place
        assert np.linalg.norm(np.subtract(a, b)) < 1e-3
    assert abs(ta - tb) < 0.05


_RUN = """
import hashlib, sys
sys.path.insert(0, {tests!r})
from fbcli.robot import Program, Robot
from test_robot_program import SEEDS
r = Robot(0)
for task, args in (("pick", {{"object": "wrench"}}), ("give", {{"object": "cube", "place": "operator"}})):
    e = r.extent("operator")
    r.start(Program.parse(SEEDS[task]), args, {{**{{f"place.{{a}}": sum(e[a]) / 2 for a in "xyz"}},
                                               "speed": 1.0, "force": 10.0}})
    r.finish()
print(hashlib.sha256(repr((r.trajectory(), r.object_position("wrench"))).encode()).hexdigest())
"""


def test_the_simulation_does_not_depend_on_the_string_hash_seed():
    # which resting tools are thawed first once followed the order of a set of names (rest.py)
    code = _RUN.format(tests=os.path.dirname(os.path.abspath(__file__)))
    out = set()
    for seed in ("1", "2", "3"):
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env=dict(os.environ, PYTHONHASHSEED=seed))
        assert p.returncode == 0, p.stderr
        out.add(p.stdout.strip())
    assert len(out) == 1



def test_paced_periods_run_a_little_ahead_and_sleep_back_to_the_lead(monkeypatch):
    """The pacer lets periods run back to back until simulated time is PACE_AHEAD ahead of the wall
    clock, then sleeps until it is PACE_LEAD ahead (a wake-up late by less than PACE_LEAD + 2 DT
    makes no period late; fewer, longer sleeps): never further ahead than PACE_AHEAD plus a period,
    never behind, and a few periods a sleep."""
    from fbcli.robot import motion
    clock = [100.0]
    slept = []
    monkeypatch.setattr(motion._time, "perf_counter", lambda: clock[0])
    r = Robot(seed=0)
    try:
        r.set_realtime(1.0)
        monkeypatch.setattr(r.control, "sleep", lambda s: (slept.append(s), clock.__setitem__(0, clock[0] + s)))
        r.control.on_step = lambda: None          # live: paced every period
        r.motion.step(1)                          # anchors the pacer
        anchor, t0 = clock[0], r.sim_time
        ahead = []
        for _ in range(60):
            clock[0] += 1e-4                      # each period's work
            r.motion.step(1)
            ahead.append((r.sim_time - t0) - (clock[0] - anchor))
        after_sleep = [b for a, b in zip(ahead, ahead[1:]) if b < a]      # the periods that slept
        assert max(ahead) <= motion.PACE_AHEAD + motion.DT and min(ahead) > 0
        assert all(a == pytest.approx(motion.PACE_LEAD, abs=1e-9) for a in after_sleep) and after_sleep
        assert 60 / 4 <= len(slept) <= 60 / 2     # ~3 periods a sleep at rate 1 (20 - 8 ms of 4.2 ms each)
        assert motion.PACE_AHEAD > motion.PACE_LEAD > 0
    finally:
        r.close()


def test_a_wake_cuts_the_pacers_sleep_short():
    """A line typed while the pacer sleeps is heard at the end of the next period, not after the sleep."""
    import threading
    import time
    from fbcli.robot.control import Control
    c = Control()
    threading.Timer(0.05, c.wake).start()
    t = time.perf_counter()
    c.sleep(30.0)
    assert time.perf_counter() - t < 29.0          # woken, not slept out
    c.wake()
    c.wake()                                       # twice with nobody asleep: one sleep cut short
    c.sleep(30.0)


def test_a_descent_onto_the_table_is_coarse_high_up_and_period_by_period_near_it():
    from fbcli.robot import arm, layout
    from fbcli.robot.rest import CLEAR
    r = Robot(seed=0)
    try:
        m = r.motion
        x, y, _ = m.commanded_tcp()
        at_once(m.move_line((x, y, layout.TABLE_TOP + 0.30), 1.0))
        seen = []                              # (coarse, lowest point of the gripper) at each physics step
        inner = m._stepsim

        def stepsim():
            low = min(r.p.getAABB(r.scene.robot, link)[0][2] for link in (arm.FLANGE_JOINT, *arm.FINGERS))
            seen.append((m._coarse_now, low))
            inner()
        m._stepsim = stepsim
        at_once(m.move_line((x, y, layout.TABLE_TOP + 0.02), 1.0))
        coarse = [low for c, low in seen if c]
        fine = [low for c, low in seen if not c]
        assert len(coarse) > 0.3 * len(seen)             # most of the way down at one step per update
        assert min(coarse) > layout.TABLE_TOP + CLEAR    # never within CLEAR of the table
        assert min(fine) < layout.TABLE_TOP + CLEAR      # the last part period by period
        assert all(not c for c, low in seen[seen.index((False, min(fine))):])   # and to the end
    finally:
        r.close()


def test_a_moves_clearance_is_one_row_of_points_whose_pieces_are_numbered_across_its_intervals():
    from fbcli.robot.motion import _piece, _unclear_before
    # two waypoint intervals of 2 and 3 pieces; the point between pieces 1 and 2 is not clear
    start, unclear = _unclear_before([2, 3], [True, True, False, True, True, True])
    assert start == [0, 2, 5]
    assert unclear == [0, 0, 1, 2, 2, 2]         # pieces 1 and 2 (either side of it) are not
    assert [_piece(start, x) for x in (0.0, 0.5, 1.0, 1.5, 2.0)] == [0, 1, 2, 3, 4]


def test_the_robot_gives_the_clearance_as_the_motion_reads_it(fresh):
    from fbcli.robot import layout
    from fbcli.robot.motion import _unclear_before
    r = fresh
    m = r.motion
    x, y, _ = m.commanded_tcp()
    qs = m.line(m.q_cmd, (x, y, layout.TABLE_TOP + 0.02), m.orn)
    counts, flags = r._clear_move(qs)
    assert len(counts) == len(qs) - 1 and len(flags) == sum(counts) + 1
    assert flags[0] and not flags[-1]          # clear up here, not 2 cm over the table
    start, unclear = _unclear_before(counts, flags)
    assert start[-1] == sum(counts) and unclear[-1] == sum(not (a and b) for a, b in zip(flags, flags[1:]))


def test_the_physics_is_set_back_to_fine_once_a_move_also_when_a_halt_cuts_it_short(fresh):
    from fbcli.robot.motion import DT
    r = fresh
    m = r.motion
    calls = {"run": 0, "reset": 0}
    real_run, real_physics = m.run, m._physics

    def run(qs, speed):
        calls["run"] += 1
        return (yield from real_run(qs, speed))

    def physics(coarse):             # (the trajectory itself chooses per joint-target update)
        if sys._getframe(1).f_code.co_name != "_trajectory":
            calls["reset"] += 1
        real_physics(coarse)
    m.run, m._physics = run, physics
    assert all(s.ok for s in r.start(TRAVEL, {}, {"speed": 1.0}))
    assert calls["reset"] == calls["run"] > 0

    def cut_short():                 # a Ctrl-C in the middle of a coarse stretch
        if m._coarse_now and not r.control.halt_requested:
            r.control.halt_requested = True
            r.control.on_step = lambda: None
    m.guard = cut_short
    res = r.start(TRAVEL, {}, {"speed": 1.0})
    assert not res[0].ok and "stopped" in res[0].error
    assert not m._coarse_now and m._dt_now == DT        # the brake after the halt: at 240 Hz


def test_a_line_typed_at_the_prompt_wakes_the_pacer():
    """The --realtime prompt's worker: a typed line cuts the pacer's sleep short (else it waited for
    the sleep, up to 12 ms, before being heard)."""
    import threading
    import time
    from fbcli.realtime.prompt import Worker
    from fbcli.render import Style
    from fake_robot import FakeRobot

    class Session:            # only what Worker asks of it here
        def language(self):
            return "en"
    robot = FakeRobot()
    worker = Worker(Session(), robot, lambda text: None, Style())
    threading.Timer(0.05, worker.say, ("a little more slowly",)).start()
    t = time.perf_counter()
    robot.control.sleep(30.0)
    assert time.perf_counter() - t < 29.0 and worker.inbox.get_nowait().text == "a little more slowly"
