"""A tool in the gripper is never let fall by the next command (Robot.start, Program.carried):
a command that takes it again carries it on; any other one puts it back where it was picked up,
and says so. On the real PyBullet arm, in both languages, and through `fbcli --json`."""
from __future__ import annotations

import json

import pytest
from test_room import BOTH, session  # noqa: F401  (session: the fixture, on the PyBullet or the kinematic arm)

from fbcli.robot import Program, layout

PHYSICAL = pytest.mark.parametrize("session", [pytest.param("pybullet", marks=pytest.mark.physical)],
                                   indirect=True)
TAKE = ("OPEN", "MOVE grasp(object) speed", "CLOSE force")
STORE = Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force\nMOVE place(place.x, place.y, place.z) speed\n"
                      "WAIT\nOPEN\nDEPART 0.10 speed")


def _ops(turn) -> list[str]:
    return [s.op for s in turn.steps]


def _lowest(turn, obj_z0: float) -> float:
    """The lowest the task object was seen during the turn's steps (its frame's z)."""
    return min([s.object_position[2] for s in turn.steps if s.object_position is not None] + [obj_z0])


# -- the program (pure) ------------------------------------------------------------------------
def test_a_program_that_takes_the_held_object_is_carried_on_without_its_taking_steps():
    carried = STORE.carried("hammer", {"object": "hammer"})
    assert carried is not None and carried.to_text() == \
        "MOVE place(place.x, place.y, place.z) speed\nWAIT\nOPEN\nDEPART 0.1 speed\n"
    assert STORE.carried("cube", {"object": "hammer"}) is None          # it takes another object
    assert Program.parse("MOVE above(button) speed\nPRESS force speed\nWAIT").carried("hammer", {}) is None
    assert Program.parse("HOME speed").carried("hammer", {"object": "hammer"}) is None
    assert Program.parse("MOVE grasp(object) speed\nWAIT").carried("hammer", {"object": "hammer"}) is None   # no CLOSE
    pick = Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force\nDEPART 0.15 speed\nWAIT")
    assert pick.carried("hammer", {"object": "hammer"}) is None        # taken to no place: picked again


def test_a_program_uses_the_gripper_when_it_opens_closes_grasps_or_presses():
    assert STORE.uses_gripper() and Program.parse("MOVE above(button) speed\nPRESS force speed").uses_gripper()
    assert not Program.parse("HOME speed").uses_gripper()
    assert not Program.parse("MOVE above(button) speed\nDEPART 0.1 speed").uses_gripper()


# -- carried on ----------------------------------------------------------------------------------
@BOTH
@pytest.mark.parametrize("pick, then, note, where", [
    ("pick up the hammer", "put it on the shelf",
     "(I was holding the hammer already, so I kept hold of it.) Holding the hammer on the shelf", "shelf"),
    ("pick up the hammer", "give it to me",
     "(I was holding the hammer already, so I kept hold of it.) Holding the hammer at the hand-over point", "operator"),
    ("coge el martillo", "ponlo en la estantería",
     "(Ya tenía el martillo en la mano, así que no lo he soltado.) Sostengo el martillo en la estantería", "shelf"),
    ("coge el martillo", "dámelo",
     "(Ya tenía el martillo en la mano, así que no lo he soltado.) Sostengo el martillo en el punto de entrega",
     "operator")])
def test_a_store_or_give_of_the_tool_held_carries_it_straight_there(session, pick, then, note, where):
    """`pick up the hammer` held it 15 cm up; `put it on the shelf` began with OPEN: the hammer fell
    onto the table (z 0.884 -> 0.734 m) and was grasped again, and nothing said it was let go."""
    robot = session.robot
    first = session.handle(pick)
    assert first.ok and robot.held == "hammer"
    held_z = robot.object_position("hammer")[2]
    assert held_z > layout.TABLE_TOP + 0.14
    t = session.handle(then)
    assert t.ok, t.message
    assert t.message.startswith(note)
    assert not set(TAKE) & set(_ops(t))
    assert _ops(t) == ["MOVE place(place.x, place.y, place.z) speed", "WAIT"]
    assert _lowest(t, held_z) > layout.TABLE_TOP + 0.10           # never dropped to the table on the way
    assert robot.waiting and robot.held == "hammer"
    x, y, _ = robot.object_position("hammer")
    (x0, x1), (y0, y1) = layout.PLACES[where].support
    assert x0 <= x <= x1 and y0 <= y <= y1
    ok = session.handle("OK" if pick.startswith("pick") else "vale")
    assert ok.ok and [s.op for s in ok.steps] == ["OPEN", "DEPART 0.1 speed"] and robot.held is None


@BOTH
def test_a_store_window_then_give_of_the_same_tool_carries_it_on_from_the_place(session):
    robot = session.robot
    assert session.handle("put the hammer on the shelf").ok and robot.waiting
    t = session.handle("give it to me")
    assert t.ok and t.message.startswith("(I was holding the hammer already, so I kept hold of it.) Holding")
    assert "Let go" not in t.message and _ops(t) == ["MOVE place(place.x, place.y, place.z) speed", "WAIT"]
    assert session.run.task == "give" and robot.held == "hammer"
    x, y, _ = robot.object_position("hammer")
    (x0, x1), (y0, y1) = layout.PLACES["operator"].support
    assert x0 <= x <= x1 and y0 <= y <= y1


@BOTH
def test_going_home_carries_the_tool_held_along(session):
    """HOME only moves the arm: the tool stays in the gripper (nothing is said to be let go)."""
    robot = session.robot
    assert session.handle("pick up the hammer").ok
    t = session.handle("go home")
    assert t.ok and t.message == "Back at the rest pose." and robot.held == "hammer"
    assert _ops(t) == ["HOME speed"]
    t = session.handle("put it on the shelf")                     # carried on from home
    assert t.ok and t.message.startswith("(I was holding the hammer already") and robot.held == "hammer"


# -- put back ------------------------------------------------------------------------------------
@BOTH
@pytest.mark.parametrize("pick, again, note", [
    ("pick up the hammer", "repeat", "(Put the hammer back where I picked it up.) Holding up the hammer"),
    ("coge el martillo", "coge el martillo", "(He dejado el martillo donde lo cogí.) Sostengo el martillo en alto")])
def test_picking_up_the_tool_held_again_does_the_pick_again_from_where_it_lay(session, pick, again, note):
    """A pick teaches its speed and force by doing it: done again, the tool is put back and picked
    up again (not lifted 15 cm higher), and it ends as high as the first time."""
    robot = session.robot
    assert session.handle(pick).ok
    first = robot.object_position("hammer")
    t = session.handle(again)
    assert t.ok and t.message.startswith(note)
    assert _ops(t) == ["MOVE grasp(object) speed", "OPEN", "DEPART 0.1 speed", *TAKE, "DEPART 0.15 speed", "WAIT"]
    assert robot.object_position("hammer") == pytest.approx(first, abs=0.005)


@BOTH
@pytest.mark.parametrize("pick, approve, then, note", [
    ("pick up the hammer", None, "put the cube in the box", "(Put the hammer back where I picked it up.) Holding the cube"),
    ("pick up the hammer", "OK", "press the button", "(Put the hammer back where I picked it up.) Pressed"),
    ("coge el martillo", None, "pon el cubo en la caja", "(He dejado el martillo donde lo cogí.) Sostengo el cubo"),
    ("coge el martillo", "vale", "dame el destornillador",
     "(He dejado el martillo donde lo cogí.) Sostengo el destornillador")])
def test_a_command_on_another_object_puts_the_held_tool_back_where_it_was_picked_up(
        session, pick, approve, then, note):
    """While the hammer is held up (in its window, or after its OK), a command on something else
    first lowers it onto the spot it was picked from, lets go and moves away, and says so."""
    robot = session.robot
    start = robot.object_position("hammer")
    assert session.handle(pick).ok and robot.held == "hammer"
    if approve:
        assert session.handle(approve).ok and robot.held == "hammer"
    t = session.handle(then)
    assert t.ok, t.message
    assert t.message.startswith(note)
    assert _ops(t)[:3] == ["MOVE grasp(object) speed", "OPEN", "DEPART 0.1 speed"]
    assert all(s.ok for s in t.steps)
    assert robot.held != "hammer"
    assert robot.object_position("hammer") == pytest.approx(start, abs=0.005)   # back where it lay, at rest


@PHYSICAL
def test_the_tool_put_back_lies_still_where_it_was_and_nothing_else_moved(session):
    robot = session.robot
    before = {o: robot.object_position(o) for o in layout.OBJECTS}
    assert session.handle("pick up the hammer").ok
    assert session.handle("put the cube in the box").ok
    for o in ("screwdriver", "wrench", "pliers", "hammer"):
        assert robot.object_position(o) == pytest.approx(before[o], abs=0.005), o
    z = robot.object_position("hammer")[2]
    robot.motion.step(240)                                        # a second later: it lies still
    assert robot.object_position("hammer")[2] == pytest.approx(z, abs=5e-4)


def test_the_reviewers_json_session_keeps_the_hammer_in_the_gripper(run_fbcli):
    """The command the reviewer ran: the second line's steps have no OPEN and the hammer never
    falls to the table (it did: z 0.884 -> 0.734 m, then it was grasped again)."""
    r = run_fbcli("--json", "--seed", "2", "do", "pick up the hammer", "put it on the shelf")
    assert r.returncode == 0, r.stderr
    pick, store = (json.loads(line) for line in r.stdout.splitlines())
    held_z = pick["robot"]["object_position"][2]
    assert held_z == pytest.approx(0.884, abs=0.005)
    ops = [s["op"] for s in store["robot"]["steps"]]
    assert "OPEN" not in ops and "CLOSE force" not in ops
    assert min(s["object_position"][2] for s in store["robot"]["steps"]) > 0.80
    assert store["message"].startswith("(I was holding the hammer already, so I kept hold of it.)")


# -- a refusal changes nothing ------------------------------------------------------------------
@BOTH
def test_a_refused_command_on_the_tool_held_keeps_its_window_and_says_nothing_was_kept(session):
    """'put it in the box' with the box full is refused: the pick's window stays open (OK still
    approves the pick) and the answer does not say the hammer was kept hold of (nothing happened)."""
    for cmd in ("put the wrench in the box", "OK", "put the pliers in the box", "OK", "pick up the hammer"):
        assert session.handle(cmd).ok, cmd
    t = session.handle("put it in the box")
    assert not t.ok and t.message.startswith("There is no free room for the hammer in the box."), t.message
    assert "kept hold" not in t.message and not t.steps
    assert session.run.task == "pick" and session.run.phase == "window" and session.robot.held == "hammer"
    ok = session.handle("OK")
    assert ok.ok and ok.message.startswith("Good"), ok.message
    assert ok.changes                                           # the pick's speed and force were learned


# -- Spanish agreement --------------------------------------------------------------------------
@BOTH
@pytest.mark.parametrize("then, note", [
    ("ponla en la estantería", "(Ya tenía la llave inglesa en la mano, así que no la he soltado.) Sostengo"),
    ("pon el cubo en la caja", "(He dejado la llave inglesa donde la cogí.) Sostengo el cubo")])
def test_the_notes_on_a_feminine_tool_held_say_la_not_lo(session, then, note):
    assert session.handle("coge la llave").ok and session.robot.held == "wrench"
    t = session.handle(then)
    assert t.ok and t.message.startswith(note), t.message
