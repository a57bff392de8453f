"""The simulated PA-10 (real PyBullet, DIRECT): kinematics, tasks end to end, corrections, determinism."""
import math
import re
import subprocess
import sys

import numpy as np
import pytest

from fbcli.errors import RobotError
from fbcli.robot import Program, Robot, StepResult
from fbcli.robot import arm, layout
from fbcli.robot.motion import DOWN
from test_robot_program import SEEDS

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

PLACE_TOL = 0.01


@pytest.fixture(scope="module")
def robot():
    """Shared by the tests that leave the tools where they are (or do not care)."""
    r = Robot(seed=1)
    yield r
    r.close()


@pytest.fixture
def fresh():
    """A new scene, for tests that move tools around."""
    r = Robot(seed=2)
    yield r
    r.close()


def _mid(r, place, **over):
    e = r.extent(place)
    v = {"place.x": sum(e["x"]) / 2, "place.y": sum(e["y"]) / 2, "place.z": e["z"][0] + 0.01,
         "speed": 0.8, "force": 12.0}
    v.update(over)
    return v


def _resting_error(r, obj, v):
    x, y, _ = r.object_position(obj)
    return math.hypot(x - v["place.x"], y - v["place.y"])


# -- the arm ------------------------------------------------------------------

def test_zero_pose_puts_the_flange_1317_mm_above_the_base(robot):
    pos, _ = robot.kin.fk([0.0] * 7, link=arm.FLANGE_JOINT)
    assert pos[2] - layout.ROBOT_BASE[2] == pytest.approx(1.317, abs=1e-4)
    assert math.hypot(pos[0] - layout.ROBOT_BASE[0], pos[1] - layout.ROBOT_BASE[1]) < 1e-6


def test_urdf_has_the_pa10_numbers(robot):
    p, body = robot.p, robot.scene.robot
    for j, spec in zip(arm.ARM, arm.JOINTS):
        info = p.getJointInfo(body, j)
        assert info[1].decode() == spec.name
        assert info[8] == pytest.approx(-spec.limit) and info[9] == pytest.approx(spec.limit)
        assert info[11] == pytest.approx(spec.velocity)
        dyn = p.getDynamicsInfo(body, j)
        assert dyn[0] == pytest.approx(spec.mass)
        side = spec.mass * (3 * spec.radius ** 2 + spec.length ** 2) / 12
        assert dyn[2] == pytest.approx((side, side, spec.mass * spec.radius ** 2 / 2), rel=1e-3)


def test_ik_reaches_200_random_targets_over_the_table_within_1_mm(robot):
    rng = np.random.default_rng(7)
    kin, pl = robot.kin, layout.PLACES["table"]
    seed = robot.motion.q_cmd
    for _ in range(200):
        target = (rng.uniform(*pl.x), rng.uniform(*pl.y), layout.TABLE_TOP + rng.uniform(0.02, 0.30))
        sol = kin.solve(target, DOWN, seed, rng)
        assert sol is not None, target
        pos, _ = kin.fk(sol.q)
        assert math.dist(pos, target) < 1e-3
        assert all(lo - 1e-9 <= q <= hi + 1e-9 for q, lo, hi in zip(sol.q, arm.LOWER, arm.UPPER))


@pytest.mark.parametrize("place", sorted(layout.PLACES))
def test_every_point_of_every_extent_is_reachable_pointing_down(robot, place):
    e = robot.extent(place)
    assert set(e) == {"x", "y", "z"} and all(lo < hi for lo, hi in e.values())
    for x in np.linspace(*e["x"], 4):
        for y in np.linspace(*e["y"], 3):
            for z in np.linspace(*e["z"], 3):
                robot.check_place(place, {"place.x": x, "place.y": y, "place.z": z})


def test_random_moves_never_leave_the_joint_limits():
    r = Robot(seed=3)
    rng = np.random.default_rng(3)
    prog = Program.parse("MOVE place(place.x, place.y, place.z) speed / DEPART 0.05 speed")
    for _ in range(4):
        place = str(rng.choice(["table", "shelf", "box", "operator"]))
        e = r.extent(place)
        v = {f"place.{a}": rng.uniform(*e[a]) for a in "xyz"} | {"speed": rng.uniform(0.3, 1.0)}
        assert all(s.ok for s in r.start(prog, {"place": place}, v))
    lo, hi = np.array(arm.LOWER), np.array(arm.UPPER)
    qs = np.array([q for _, q in r.trajectory()])
    assert len(qs) > 100
    assert np.all(qs >= lo - 1e-3) and np.all(qs <= hi + 1e-3)
    r.close()


# -- the seed tasks end to end --------------------------------------------------

def _at(r, place, u, w, **over):
    e = r.extent(place)
    return _mid(r, place, **{"place.x": e["x"][0] + u * (e["x"][1] - e["x"][0]),
                             "place.y": e["y"][0] + w * (e["y"][1] - e["y"][0])}, **over)


@pytest.mark.parametrize("obj,place,u,w", [("screwdriver", "shelf", 0.8, 0.5), ("hammer", "table", 0.3, 0.7),
                                           ("cube", "box", 0.5, 0.5), ("wrench", "table", 1.0, 0.0),
                                           ("pliers", "shelf", 0.0, 1.0)])
def test_store_rests_the_object_within_1_cm_of_the_place(fresh, obj, place, u, w):
    robot = fresh
    v = _at(robot, place, u, w)
    res = robot.start(Program.parse(SEEDS["store"]), {"object": obj, "place": place}, v)
    assert [s.op.split()[0] for s in res] == ["OPEN", "MOVE", "CLOSE", "MOVE", "WAIT"]
    assert all(s.ok for s in res) and robot.waiting and robot.holding
    res = robot.finish()
    assert [s.op.split()[0] for s in res] == ["OPEN", "DEPART"] and all(s.ok for s in res)
    assert not robot.waiting and not robot.holding
    assert _resting_error(robot, obj, v) < PLACE_TOL
    pl = layout.PLACES[place]
    assert robot.object_position(obj)[2] == pytest.approx(pl.surface + layout.OBJECTS[obj].height / 2, abs=0.005)
    assert res[0].object_position == pytest.approx(robot.object_position(obj), abs=1e-3)


def test_pick_holds_the_object_up_in_the_air(fresh):
    robot = fresh
    res = robot.start(Program.parse(SEEDS["pick"]), {"object": "screwdriver", "place": None}, {"speed": 0.8, "force": 10})
    assert all(s.ok for s in res) and robot.holding
    assert res[-2].object_position[2] > layout.TABLE_TOP + 0.10
    assert robot.finish() == []
    res = robot.start(Program.parse(SEEDS["home"]), {}, {"speed": 0.8})
    assert res[0].ok and robot.holding      # carried home
    v = _mid(robot, "table", **{"place.x": 0.30})
    res = robot.start(Program.parse(SEEDS["store"]), {"object": "screwdriver", "place": "table"}, v)
    robot.finish()
    assert _resting_error(robot, "screwdriver", v) < PLACE_TOL


def test_give_holds_the_object_in_the_hand_over_zone(fresh):
    robot = fresh
    v = _mid(robot, "operator")
    res = robot.start(Program.parse(SEEDS["give"]), {"object": "cube", "place": "operator"}, v)
    assert all(s.ok for s in res) and robot.holding
    x, y, z = robot.object_position("cube")
    assert math.hypot(x - v["place.x"], y - v["place.y"]) < PLACE_TOL
    assert z - layout.OBJECTS["cube"].height / 2 == pytest.approx(layout.TABLE_TOP + v["place.z"], abs=PLACE_TOL)
    res = robot.finish()
    assert all(s.ok for s in res) and not robot.holding
    assert robot.object_position("cube")[2] < z      # let go: it dropped onto the table's near edge


def test_press_reports_the_wrist_force_and_lower_force_reads_lower(robot):
    forces = []
    for f in (4.0, 12.0, 30.0):
        res = robot.start(Program.parse(SEEDS["press"]), {}, {"speed": 0.5, "force": f})
        press = [s for s in res if s.op.startswith("PRESS")][0]
        assert press.ok and press.force is not None
        forces.append(press.force)
        assert robot.finish()[0].ok
    assert forces[0] < forces[1] < forces[2]
    assert forces[2] == pytest.approx(30.0, rel=0.25)


def test_slower_speed_takes_longer_simulated_time(robot):
    prog = Program.parse("HOME speed / MOVE above(button) speed / HOME speed")
    times = []
    for s in (1.0, 0.3):
        res = robot.start(prog, {}, {"speed": s})
        times.append(res[1].sim_time)
    assert times[1] > 2.5 * times[0]


# -- corrections ---------------------------------------------------------------

def test_replace_while_held_moves_the_object_and_it_ends_there(fresh):
    robot = fresh
    v = _mid(robot, "table", **{"place.x": 0.1})
    robot.start(Program.parse(SEEDS["store"]), {"object": "wrench", "place": "table"}, v)
    v2 = dict(v, **{"place.x": 0.25, "place.y": 0.0})
    res = robot.move_held(v2)
    assert res and all(s.ok for s in res) and robot.waiting and robot.holding
    robot.finish()
    assert _resting_error(robot, "wrench", v2) < PLACE_TOL


def test_replace_after_let_go_grasps_again_and_carries_it(fresh):
    robot = fresh
    v = _mid(robot, "shelf")
    robot.start(Program.parse(SEEDS["store"]), {"object": "pliers", "place": "shelf"}, v)
    robot.finish()
    v2 = dict(v, **{"place.x": v["place.x"] - 0.06})
    res = robot.move_held(v2)
    assert [s.op.split()[0] for s in res] == ["OPEN", "MOVE", "CLOSE", "MOVE", "WAIT"]
    assert robot.waiting and robot.holding
    robot.set_values({"speed": 0.4})
    robot.finish()
    assert _resting_error(robot, "pliers", v2) < PLACE_TOL


def test_unreachable_place_is_refused_before_anything_moves():
    r = Robot(seed=5)
    before = {o: r.object_position(o) for o in layout.OBJECTS}
    t0, q0 = r.sim_time, r.motion.joints()
    for bad in ({"place.x": 1.6}, {"place.y": -1.2}, {"place.z": 0.9}):
        v = _mid(r, "table", **bad)
        with pytest.raises(RobotError) as e:
            r.start(Program.parse(SEEDS["store"]), {"object": "cube", "place": "table"}, v)
        assert e.value.message("es") != e.value.message("en")
        with pytest.raises(RobotError):
            r.check_place("table", v)
    assert r.sim_time == t0 and r.motion.joints() == q0
    assert {o: r.object_position(o) for o in layout.OBJECTS} == before
    # a refused correction leaves the held object where it was
    v = _mid(r, "table")
    r.start(Program.parse(SEEDS["store"]), {"object": "cube", "place": "table"}, v)
    held = r.object_position("cube")
    with pytest.raises(RobotError):
        r.move_held({"place.x": 2.0})
    assert r.object_position("cube") == held and r.waiting
    r.close()


def test_an_object_out_of_reach_is_refused_before_anything_moves():
    """A tool knocked off the table onto the floor: the arm went for it, moved part of the way and
    stopped with "no arm pose reaches (-0.000, -0.412, 1.120) m". Now the grasp is checked with the
    place, before anything moves, and the answer says where the tool lies."""
    import numpy as np
    from fbcli.dialogue import Session
    from taskdb import TaskDB, load_library
    r = Robot(seed=5)
    r.p.resetBasePositionAndOrientation(r.scene.objects["cube"], (0.0, -0.45, 0.02), (0, 0, 0, 1))
    r.motion.step(48)
    rng = r.rng.bit_generator.state
    t0, q0, before = r.sim_time, r.motion.joints(), {o: r.object_position(o) for o in layout.OBJECTS}
    for task, args in (("store", {"object": "cube", "place": "shelf"}), ("give", {"object": "cube", "place": "operator"}),
                       ("pick", {"object": "cube"})):
        v = _mid(r, args.get("place") or "table")
        with pytest.raises(RobotError) as e:
            r.start(Program.parse(SEEDS[task]), args, v)
        assert e.value.message("en").startswith("The cube lies where the arm cannot reach it, at (0.000, -0.450) m, ")
        assert e.value.message("es").startswith("El cubo está donde el brazo no llega, en (0,000; -0,450) m, ")
    assert r.sim_time == t0 and r.motion.joints() == q0 and not r.waiting
    assert {o: r.object_position(o) for o in layout.OBJECTS} == before
    assert r.rng.bit_generator.state == rng          # the check draws from a generator of its own
    db = TaskDB.open(":memory:")
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: r, user="ana")
    t = s.handle("put the cube on the shelf")
    assert not t.ok and t.message.endswith("above the floor. Nothing moved and nothing was learned.")
    assert not s.handle("pon el cubo en la estantería").ok
    assert r.motion.joints() == q0 and db.history("ana", None, limit=10) == []


def test_a_spanish_robot_refusal_has_decimal_commas_on_the_screen_and_in_the_json():
    """The reviewer's repro: the pliers knocked to (0, -0.45) and «pon los alicates en el centro de
    la mesa» answered «en (0.000, -0.450) m, a 0.012 m» beside a screen of «+0,600 m». Every
    RobotError's Spanish wording now reads with decimal commas (errors.RobotError.message)."""
    import json
    import numpy as np
    from fbcli.dialogue import Session
    from fbcli.robot.plan import unreachable
    from taskdb import TaskDB, load_library
    r = Robot(seed=5)
    r.p.resetBasePositionAndOrientation(r.scene.objects["pliers"], (0.0, -0.45, 0.02), (0, 0, 0, 1))
    r.motion.step(48)
    db = TaskDB.open(":memory:")
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: r, user="ana")
    t = s.handle("pon los alicates en el centro de la mesa")
    assert not t.ok and "Los alicates están donde el brazo no llega, en (0,000; -0,450) m, a 0," in t.message
    assert not re.search(r"\d\.\d", t.message), t.message
    assert json.loads(json.dumps(t.to_json()))["message"] == t.message
    en = s.handle("put the pliers in the middle of the table")
    assert not en.ok and "at (0.000, -0.450) m, 0.0" in en.message
    # the place's and the planner's refusals, which say("unreachable", why=…) quotes
    with pytest.raises(RobotError) as e:
        r.check_place("table", _mid(r, "table", **{"place.x": 1.6}))
    assert "(1,600; " in e.value.message("es") and "(1.600, " in e.value.message("en")
    assert unreachable((0.3, -0.2, 0.05)).message("es") == "ninguna postura del brazo alcanza (0,300; -0,200; 0,050) m"
    # a program error quotes program text: its numbers keep their points
    with pytest.raises(RobotError) as e:
        Program.parse("MOVE place(0.5, x)")
    assert "0.5" in e.value.message("es")
    db.close()
    r.close()


def test_a_refused_unreachable_object_does_not_let_go_of_the_held_tool():
    """The reviewer's repro: the hammer held on the shelf, the cube knocked out of reach, then
    "put the cube in the box": the refusal said "Nothing moved" while the arm had let the hammer
    drop. The grasp is now checked before the feedback window is closed: the hammer stays held."""
    import numpy as np
    from fbcli.dialogue import Session
    from taskdb import TaskDB, load_library
    r = Robot(seed=5)
    db = TaskDB.open(":memory:")
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: r, user="ana")
    assert s.handle("put the hammer on the shelf").ok and r.waiting
    r.p.resetBasePositionAndOrientation(r.scene.objects["cube"], (0.0, -0.45, 0.02), (0, 0, 0, 1))
    r.motion.step(48)
    hammer, q0 = r.object_position("hammer"), r.motion.joints()
    for line in ("put the cube in the box", "pon el cubo en la caja"):
        t = s.handle(line)
        assert not t.ok and t.steps == ()
        assert "Let go" not in t.message and "Nothing moved and nothing was learned." in t.message \
            or "No se ha movido nada" in t.message
    assert r.waiting and r.motion.joints() == q0
    assert max(abs(a - b) for a, b in zip(r.object_position("hammer"), hammer)) < 1e-3
    assert s.run is not None and s.run.phase == "window"        # "OK" still learns the hammer's place
    db.close()
    r.close()


def test_bad_values_and_names_are_robot_errors(robot):
    with pytest.raises(RobotError):
        robot.start(Program.parse(SEEDS["home"]), {}, {"speed": 50})      # percent, not a fraction
    with pytest.raises(RobotError):
        robot.start(Program.parse(SEEDS["store"]), {"object": "banana", "place": "table"}, _mid(robot, "table"))
    with pytest.raises(RobotError):
        robot.extent("moon")
    with pytest.raises(RobotError):
        robot.object_position("banana")


# -- determinism and output ----------------------------------------------------

def test_same_seed_same_trajectory_twice():
    def run():
        r = Robot(seed=11)
        v = _mid(r, "table")
        res = r.start(Program.parse(SEEDS["store"]), {"object": "screwdriver", "place": "table"}, v) + r.finish()
        out = (r.trajectory(), [s.to_json() for s in res], r.object_position("screwdriver"))
        r.close()
        return out
    a, b = run(), run()
    assert len(a[0]) > 100
    assert a == b


def test_step_result_json():
    s = StepResult("OPEN", True, 0.25, (0.0, 0.1, 0.9, 1.0, 0.0, 0.0, 0.0), (0.1, 0.2, 0.73), None, None)
    j = s.to_json()
    assert j["op"] == "OPEN" and j["ok"] is True and j["sim_time"] == 0.25 and j["object_position"] == [0.1, 0.2, 0.73]


def test_the_pybullet_banner_and_warnings_never_reach_output():
    code = ("from fbcli.robot import Robot, Program\n"
            "r = Robot(0)\nr.start(Program.parse('HOME speed'), {}, {'speed': 1.0})\n"
            "r.start(Program.parse('OPEN / MOVE grasp(object) speed / CLOSE force / MOVE place(place.x, place.y, "
            "place.z) speed / WAIT / OPEN / DEPART 0.1 speed'), {'object': 'cube', 'place': 'box'}, "
            "{'speed': 1.0, 'force': 5.0})\nr.move_held({'place.x': -0.7})\nr.finish()\nr.close()\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout == "" and out.stderr == ""


def test_gui_without_a_display_is_a_clean_error(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    if not sys.platform.startswith("linux"):
        pytest.skip("the DISPLAY check is for Linux")
    with pytest.raises(RobotError):
        Robot(0, gui=True)


def test_non_numeric_values_are_robot_errors(robot):
    with pytest.raises(RobotError):
        robot.check_place("table", {"place.x": "left"})
    with pytest.raises(RobotError):
        robot.set_values({"speed": None})


def test_close_grasps_by_friction_squeezing_with_the_force(fresh):
    r = fresh
    prog = Program.parse("OPEN / MOVE grasp(object) speed / CLOSE force")
    r.start(prog, {"object": "pliers"}, {"speed": 1.0, "force": 8.0})
    assert r.holding and r.p.getNumConstraints() == 0          # no fixed joint: friction
    normal = [sum(c[9] for c in r.p.getContactPoints(bodyA=r.scene.robot, bodyB=r.scene.objects["pliers"],
                                                      linkIndexA=f)) for f in arm.FINGERS]
    assert all(n == pytest.approx(8.0, rel=0.3) for n in normal)


@pytest.mark.parametrize("obj", ["screwdriver", "wrench", "cube"])
def test_close_touches_slowly_so_a_square_tool_does_not_roll_and_the_grasp_is_seen_in_time(obj):
    """Fingers meeting a tool at full closing speed (0.1 m/s) rolled the screwdriver about its long
    axis under a 15 N squeeze (0.35 rad; the wrench 0.18, the cube 0.2), pushing the fingers apart,
    so they never stood still and CLOSE ran to its 1 s limit (20 of the sweep's 80 runs)."""
    r = Robot(seed=1)
    try:
        res = r.start(Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force"), {"object": obj, "place": "table"},
                      {"speed": 1.0, "force": 40.0})
        close = res[-1]
        assert close.ok and r.holding, close
        assert close.sim_time < 0.6                     # contact seen: well before the 1 s limit
        _, orn = r.p.getBasePositionAndOrientation(r.scene.objects[obj])
        assert abs(r.p.getEulerFromQuaternion(orn)[1]) < 0.05      # not rolled about its long axis
        gap = arm.OPEN_GAP - sum(r.motion.finger_positions())
        assert abs(gap - layout.OBJECTS[obj].width) < 1e-3          # the fingers on its faces
    finally:
        r.close()


def test_realtime_pacing_does_not_change_the_simulation():
    prog = Program.parse("MOVE above(button) speed / HOME speed")
    runs = []
    for rate in (None, 200.0):
        r = Robot(seed=4)
        r.set_realtime(rate)
        runs.append(([x.to_json() for x in r.start(prog, {}, {"speed": 1.0})], r.trajectory()))
        with pytest.raises(RobotError):
            r.set_realtime(0)
        r.close()
    assert runs[0] == runs[1]


def test_a_grasp_checked_again_with_nothing_moved_is_not_solved_again(fresh, monkeypatch):
    """The Session checks a command's grasps, then start() checks them again before anything moves:
    the second check of the same object, lying where it did, from the same arm pose, reuses the
    first one's answer (the check is a pure function of those: its IK restarts draw from a
    generator of their own). Once the object or the arm has moved, it is solved again."""
    robot = fresh
    solves = []
    real = robot.kin.solve
    monkeypatch.setattr(robot.kin, "solve", lambda *a, **k: solves.append(a[0]) or real(*a, **k))
    robot.check_grasp("cube")
    first = len(solves)
    assert first == 2                                   # above it, and the grasp pose
    robot.check_grasp("cube")
    assert len(solves) == first
    robot.check_grasp("hammer")                         # another object: solved
    assert len(solves) == 2 * first
    robot.p.resetBasePositionAndOrientation(robot.scene.objects["cube"], (0.1, 0.0, layout.TABLE_TOP + 0.02),
                                            (0, 0, 0, 1))
    robot.check_grasp("cube")                           # it moved: solved again
    assert len(solves) == 3 * first
    res = robot.start(Program.parse(SEEDS["pick"]), {"object": "cube", "place": None}, {"speed": 0.8, "force": 10})
    assert all(s.ok for s in res) and robot.holding
    assert len(solves) > 3 * first + 2                  # its grasp checked already; the moves solve theirs
