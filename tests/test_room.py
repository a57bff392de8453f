"""A tool is never let go on top of another: the room at a place (fbcli/robot/room.py), the redraw
of a place drawn where something lies (planning.free_place), a correction stopped beside what is in
its way (planning.room_to_move), on the real PyBullet scene and on the kinematic robot."""
from __future__ import annotations

import math

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli import planning
from fbcli.dialogue import Session
from fbcli.messages import shift_text
from fbcli.numerals import number
from fbcli.params import ParamSpec, model_from_dict, new_model
from fbcli.render import Style, render_turn
from fbcli.robot import Robot, layout
from fbcli.robot.room import CLEARANCE, Room, footprint, spec_box
from taskdb import TaskDB, load_library

BOTH = pytest.mark.parametrize("session", ["fake", pytest.param("pybullet", marks=pytest.mark.physical)],
                               indirect=True)
SHELF = layout.PLACES["shelf"]
FOOT = ((-0.04, 0.04), (-0.1, 0.1))         # a screwdriver's footprint with the open fingers


@pytest.fixture
def session(tmp_path, request):
    """A Session on the kinematic robot, or on the PyBullet one (param "pybullet"): `session.robot`."""
    robot = Robot(seed=0) if getattr(request, "param", "fake") == "pybullet" else FakeRobot()
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    yield Session(db=db, library=load_library(), rng=np.random.default_rng(5), robot_factory=lambda: robot,
                  user="ana")
    db.close()
    robot.close()


# -- the geometry (pure) ---------------------------------------------------------------------
def test_a_thing_blocks_the_points_where_the_footprint_would_come_within_the_clearance():
    room = Room.around("shelf", FOOT, [("cube", ((0.66, 0.70), (0.28, 0.32)))])
    ((x0, x1), (y0, y1)), = [box for _, box in room.blocked]
    assert (x0, x1) == pytest.approx((0.66 - 0.04 - CLEARANCE, 0.70 + 0.04 + CLEARANCE))
    assert (y0, y1) == pytest.approx((0.28 - 0.1 - CLEARANCE, 0.32 + 0.1 + CLEARANCE))
    assert room.occupant(0.68, 0.30) == "cube"
    assert room.occupant(x1 + 1e-4, 0.30) is None and room.occupant(x0 - 1e-4, 0.30) is None
    near = room.nearest_free(0.69, 0.30, SHELF.x, SHELF.y)
    assert near == pytest.approx((x1, 0.30), abs=1e-5) and room.occupant(*near) is None


def test_the_nearest_free_point_is_exact_and_none_when_everything_is_taken():
    things = [("a", ((0.60, 0.605), (0.2, 0.4))), ("b", ((0.72, 0.725), (0.2, 0.4)))]   # free: 0.655..0.67
    room = Room.around("shelf", FOOT, things)
    grid = [(x, y) for x in np.linspace(*SHELF.x, 161) for y in np.linspace(*SHELF.y, 13)]
    free = [p for p in grid if room.occupant(*p) is None]
    best = room.nearest_free(0.61, 0.30, SHELF.x, SHELF.y)
    assert best is not None and room.occupant(*best) is None
    assert math.dist(best, (0.61, 0.30)) <= min(math.dist(p, (0.61, 0.30)) for p in free) + 1e-5
    assert 0.655 <= best[0] <= 0.67
    full = Room.around("shelf", FOOT, things + [("c", ((0.66, 0.665), (0.2, 0.4)))])
    assert full.nearest_free(0.61, 0.30, SHELF.x, SHELF.y) is None


def test_a_move_stops_beside_the_first_thing_in_its_way():
    room = Room.around("shelf", FOOT, [("cube", ((0.66, 0.70), (0.28, 0.32))), ("wrench", ((0.62, 0.63), (0.2, 0.4)))])
    (x, y), thing = room.in_the_way((0.76, 0.30), (0.55, 0.30))
    assert thing == "cube" and y == pytest.approx(0.30) and x == pytest.approx(0.70 + 0.04 + CLEARANCE, abs=1e-5)
    assert room.occupant(x, y) is None
    assert room.in_the_way((0.76, 0.30), (0.755, 0.30)) is None           # the way is free
    assert room.in_the_way((0.68, 0.30), (0.69, 0.30)) is None            # moving off what it touches


def test_the_footprint_holds_the_open_fingers_turned_with_the_grasp():
    screwdriver = spec_box(layout.OBJECTS["screwdriver"])
    assert sum(screwdriver, ()) == pytest.approx((-0.013, 0.013, -0.1, 0.1))
    assert sum(footprint(screwdriver, 0.0), ()) == pytest.approx((-0.04, 0.04, -0.1, 0.1))
    (x0, x1), (y0, y1) = footprint(((-0.013, 0.013), (-0.013, 0.013)), math.pi / 2)
    assert (x1, y1) == pytest.approx((0.013, 0.04))          # the fingers now close along y


# -- the redraw (planning) --------------------------------------------------------------------
def _shelf_run(center: float, dispersion: float, approvals: int = 0, seed: int = 0) -> planning.TaskRun:
    lib = load_library()
    tdef = lib.task("store")
    specs, models, values, uses = {}, {}, {}, {}
    rng = np.random.default_rng(seed)
    for name, pdef in tdef.params.items():
        specs[name] = planning.build_spec(name, pdef, SHELF.extent())
        d = new_model("fuzzy", center=center if name.startswith("place.") else 0.5, dispersion=dispersion).to_dict()
        models[name] = model_from_dict({**d, "approvals": approvals})
        values[name], uses[name] = planning.value_to_use(models[name], specs[name], rng)
    return planning.TaskRun("store", {"object": "screwdriver", "place": "shelf", "region": None}, "k", None, "",
                            specs, models, values, uses=uses)


def test_a_place_drawn_where_something_lies_is_drawn_again_from_the_same_function():
    room = Room.around("shelf", FOOT, [("cube", ((0.675, 0.685), (0.2, 0.4)))])    # free: x < 0.625 m
    outcomes = {}
    for seed in range(40):
        run = _shelf_run(0.3, 0.3, seed=seed)
        first = dict(run.values)
        placement = planning.free_place(run, room, np.random.default_rng(seed), "adaptive")
        xy = (run.world("place.x"), run.world("place.y"))
        assert room.occupant(*xy) is None
        if placement is None:
            assert run.values == first
            continue
        outcomes[placement.outcome] = outcomes.get(placement.outcome, 0) + 1
        assert placement.in_the_way == "cube" and placement.outcome in ("redrawn", "nearest")
        if placement.outcome == "redrawn":                 # a draw of the same function, in its support
            assert 2 <= placement.draws <= 1 + planning.REDRAWS
            assert abs(run.values["place.x"] - 0.3) < 0.3 and run.values["place.x"] < 0.16
        again = _shelf_run(0.3, 0.3, seed=seed)             # the same seed, the same draws
        planning.free_place(again, room, np.random.default_rng(seed), "adaptive")
        assert again.values == run.values
    assert outcomes.get("redrawn", 0) > 20


def test_a_taught_or_narrow_place_that_is_taken_goes_to_the_nearest_free_point():
    room = Room.around("shelf", FOOT, [("cube", ((0.66, 0.70), (0.2, 0.4)))])
    for approvals, draws in ((1, 1), (0, 1 + planning.REDRAWS)):
        run = _shelf_run(0.5, 0.002, approvals)
        first = (run.world("place.x"), run.world("place.y"))
        placement = planning.free_place(run, room, np.random.default_rng(1), "adaptive")
        assert (placement.outcome, placement.draws) == ("nearest", draws)
        xy = (run.world("place.x"), run.world("place.y"))
        assert room.occupant(*xy) is None
        assert xy == pytest.approx(room.nearest_free(*first, SHELF.x, SHELF.y), abs=1e-9)


# -- the dialogue, on both robots ----------------------------------------------------------------
def _teach(s: Session, obj: str, x: float, y: float = 0.5) -> None:
    """Store as `s`'s operator taught it: the place of `obj` on the shelf at (x, y), normalised."""
    key = planning.args_key({"object": obj, "place": "shelf", "region": None})
    for name, c in (("place.x", x), ("place.y", y), ("place.z", 0.05)):
        model = {**new_model("fuzzy", center=c, dispersion=0.005).to_dict(), "approvals": 1}
        s.db.record(s.user, "store", key, name, "approval", None, None, c, c, None, model)


def _boxes_apart(robot, a: str, b: str) -> float:
    """How far apart the boxes (x, y) of `a` and `b` are, read from the robot (< 0: they overlap)."""
    if isinstance(robot, FakeRobot):
        (ax, ay, _), (bx, by, _) = robot.object_position(a), robot.object_position(b)
        (a0, a1), (ay0, ay1) = spec_box(layout.OBJECTS[a])
        (b0, b1), (by0, by1) = spec_box(layout.OBJECTS[b])
        return max(bx + b0 - (ax + a1), ax + a0 - (bx + b1), by + by0 - (ay + ay1), ay + ay0 - (by + by1))
    (alo, ahi), (blo, bhi) = robot.p.getAABB(robot.scene.objects[a]), robot.p.getAABB(robot.scene.objects[b])
    return max(blo[0] - ahi[0], alo[0] - bhi[0], blo[1] - ahi[1], alo[1] - bhi[1])


@BOTH
def test_a_tool_is_never_let_go_on_top_of_another(session):
    robot = session.robot
    assert session.handle("put the screwdriver on the shelf").ok
    assert session.handle("OK").ok
    sx = session.run.values["place.x"]
    _teach(session, "wrench", sx, session.run.values["place.y"])          # right where the screwdriver lies
    t = session.handle("put the wrench on the shelf")
    assert t.ok, t.message
    j = t.to_json()
    room = j["room"]
    assert {k: room[k] for k in ("in_the_way", "outcome", "draws", "taught")} == \
        {"in_the_way": "screwdriver", "outcome": "nearest", "draws": 1, "taught": ["place.x"]}
    assert room["from"][0] == pytest.approx(session.run.specs["place.x"].to_world(sx), abs=1e-6)
    assert room["to"] == pytest.approx([j["parameters"]["place.x"]["world"], j["parameters"]["place.y"]["world"]])
    assert room["from"][1] == room["to"][1]                    # only x had to move
    # what is said: the taught place was taken, and where the tool went instead; place x is not "as taught"
    shift = (room["to"][0] - room["from"][0]) * 100
    assert shift > 0
    assert f"(as you taught me: place y, place z) (The place you taught me for the wrench is taken: the " \
           f"screwdriver lies there. I took the nearest free spot instead, {shift:.1f} cm to the right " \
           f"(place x {room['to'][0]:+.3f} m).) Holding the wrench" in t.message
    # "use" keeps how each value was first chosen (a consumer checking "taught" still sees it); "moved" is added
    assert [j["parameters"][n]["use"] for n in ("place.x", "place.y", "place.z")] == ["taught", "taught", "taught"]
    assert [j["parameters"][n].get("moved") for n in ("place.x", "place.y", "place.z")] == [True, None, None]
    shown = session.handle("show parameters")                 # show says the same, and its JSON too
    assert shown.lines == (f"Not as you taught: place x. The screwdriver lies at the place you taught me for "
                           f"the wrench, so I took the nearest free spot, {shift:.1f} cm to the right "
                           f"(place x {room['to'][0]:+.3f} m).",)
    assert shown.to_json()["parameters"]["place.x"]["use"] == "taught"
    assert shown.to_json()["parameters"]["place.x"]["moved"] is True
    rows = render_turn(shown, Style(plots="none"))
    note = next(i for i, row in enumerate(rows) if row.startswith("Not as you taught: place x."))
    assert rows[note - 1].startswith("  force")                # under the rows
    used = j["parameters"]["place.x"]
    assert used["value"] != pytest.approx(sx, abs=1e-3)
    ok = session.handle("OK")
    assert ok.ok
    # what is learned is the value the robot used, and the tool lies there, beside the other
    assert ok.to_json()["parameters"]["place.x"]["value"] == pytest.approx(used["value"])
    assert robot.object_position("wrench")[0] == pytest.approx(used["world"], abs=0.01)
    assert _boxes_apart(robot, "wrench", "screwdriver") > 0.0
    assert robot.object_position("wrench")[2] == pytest.approx(
        SHELF.surface + layout.OBJECTS["wrench"].height / 2, abs=0.004)     # on the shelf, not on the screwdriver
    assert session.handle("show parameters").lines == ()      # approved: that spot is what is taught now


def test_a_taken_taught_place_is_said_in_spanish_and_show_says_it_until_the_place_moves(session):
    def es(x, fmt):                               # a Spanish sentence's numbers: decimal commas
        return number(x, fmt, "es")

    assert session.handle("pon el destornillador en la estantería").ok
    assert session.handle("vale").ok
    _teach(session, "wrench", session.run.values["place.x"], session.run.values["place.y"])
    t = session.handle("pon la llave inglesa en la estantería")
    room = t.to_json()["room"]
    shift = (room["to"][0] - room["from"][0]) * 100
    assert "(como me enseñaste: la y del lugar, la z del lugar) (El sitio que me enseñaste para la llave " \
           "inglesa está ocupado: ahí está el destornillador. En su lugar he tomado el sitio libre más " \
           f"cercano, {es(shift, '.1f')} cm a la derecha (la x del lugar en {es(room['to'][0], '+.3f')} m).) Sostengo" \
        in t.message
    assert "enseñaste: la x" not in t.message
    shown = session.handle("muestra los parámetros")
    assert shown.lines == ("No como me enseñaste: la x del lugar. En el sitio que me enseñaste para la llave "
                           "inglesa está el destornillador, así que he tomado el sitio libre más cercano, "
                           f"{es(shift, '.1f')} cm a la derecha (la x del lugar en {es(room['to'][0], '+.3f')} m).",)
    assert session.handle("un poco más a la derecha").ok
    assert session.handle("muestra los parámetros").lines == ()    # corrected: no longer that spot


def test_a_shift_is_said_along_both_axes_and_never_as_nothing():
    assert shift_text((0.60, 0.30), (0.62, 0.285), "en") == \
        "2.0 cm to the right and 1.5 cm closer (place x +0.620 m, place y +0.285 m)"
    assert shift_text((0.60, 0.30), (0.59, 0.32), "es") == \
        "1,0 cm a la izquierda y 2,0 cm más lejos (la x del lugar en +0,590 m, la y del lugar en +0,320 m)"
    assert shift_text((0.60, 0.30), (0.6001, 0.30), "en") == "less than 1 mm away"


def _lay(robot, obj: str, x: float, y: float, surface: float) -> None:
    """Put `obj` at rest at (x, y) on `surface`, in the robot's own scene."""
    z = surface + layout.OBJECTS[obj].height / 2
    if isinstance(robot, FakeRobot):
        robot._objects[obj] = (x, y, z)
        return
    robot.p.resetBasePositionAndOrientation(robot.scene.objects[obj], (x, y, z), (0, 0, 0, 1))
    robot.motion.step(24)


@BOTH
def test_no_free_room_is_said_and_changes_nothing(session):
    robot = session.robot
    for obj, x in (("wrench", 0.60), ("pliers", 0.68), ("cube", 0.76)):
        _lay(robot, obj, x, 0.30, SHELF.surface)
    before = robot.object_position("screwdriver")
    t = session.handle("put the screwdriver on the shelf")
    assert not t.ok
    assert t.message.startswith("There is no free room for the screwdriver on the shelf.")
    assert t.to_json()["room"]["outcome"] == "no_room" and t.to_json()["robot"] is None
    assert robot.object_position("screwdriver") == pytest.approx(before, abs=1e-4) and not robot.waiting
    assert session.db.history("ana", None, limit=100) == []
    es = session.handle("pon el destornillador en la estantería")
    assert not es.ok and es.message.startswith("No queda sitio libre para el destornillador en la estantería.")


@BOTH
def test_a_refusal_after_letting_go_of_a_held_tool_says_it_let_go(session):
    """The new command lets go of the tool held from the last one before it finds no room: the
    refusal must say so, not only "nothing moved"."""
    robot = session.robot
    assert session.handle("put the hammer in the box").ok and robot.waiting     # holding the hammer
    for obj, x in (("wrench", 0.60), ("pliers", 0.68), ("cube", 0.76)):
        _lay(robot, obj, x, 0.30, SHELF.surface)
    t = session.handle("put the screwdriver on the shelf")
    assert not t.ok and t.to_json()["room"]["outcome"] == "no_room"
    assert t.message.startswith("(Let go of the hammer without learning from it.) There is no free room")
    assert not robot.waiting


def test_a_robot_refusal_after_letting_go_says_it_let_go(session, monkeypatch):
    """When the robot refuses the new command only after the held tool was let go (here its start is
    made to), the answer says it let go and carries those steps, as the no-room refusals do."""
    from fbcli.errors import RobotError
    robot = session.robot
    assert session.handle("put the hammer in the box").ok and robot.waiting

    def refuse(program, args, values):
        raise RobotError("the arm cannot reach that", "el brazo no llega ahí")
    monkeypatch.setattr(robot, "start", refuse)
    t = session.handle("put the cube on the shelf")
    assert not t.ok and t.message == "(Let go of the hammer without learning from it.) the arm cannot reach that"
    assert t.steps and not robot.waiting and session.run.phase == "done"
    es = session.handle("pon el cubo en la estantería")      # nothing held now: the refusal alone
    assert not es.ok and es.message == "el brazo no llega ahí" and es.steps == ()


@BOTH
def test_a_correction_into_another_tool_stops_beside_it(session):
    robot = session.robot
    _teach(session, "screwdriver", 0.0)                  # the shelf's left end
    _teach(session, "wrench", 1.0)                       # its right end
    assert session.handle("put the screwdriver on the shelf").ok and session.handle("OK").ok
    assert session.handle("put the wrench on the shelf").ok
    t = session.handle("10 cm more to the left")         # to 0.66 m: into the screwdriver
    assert t.ok, t.message
    j = t.to_json()
    assert j["room"] == {"in_the_way": "screwdriver", "outcome": "stopped_beside"}
    assert t.message.endswith("The screwdriver is in the way: I stopped beside it.")
    x = j["parameters"]["place.x"]
    assert 0.66 < x["world"] < 0.70
    assert x["center"] == pytest.approx(x["value"])      # the function moved to where the wrench went
    assert robot.object_position("wrench")[0] == pytest.approx(x["world"], abs=0.005)
    assert _boxes_apart(robot, "wrench", "screwdriver") > 0.0
    events = len(session.db.history("ana", None, limit=100))
    t = session.handle("a little more to the left")      # no room left that way
    assert not t.ok and t.to_json()["room"]["outcome"] == "blocked"
    assert "no room to move the wrench that way" in t.message
    assert len(session.db.history("ana", None, limit=100)) == events
    es = session.handle("un poco más a la izquierda")
    assert not es.ok and "el destornillador está en medio" in es.message


@BOTH
@pytest.mark.parametrize("lang, command, correction, edge, hammer", [
    ("en", "put the cube in the middle of the table", "1 m to the left",
     "That is the edge of the table: I stopped there.", "hammer"),
    ("es", "pon el cubo en el centro de la mesa", "99999999999999999999999 cm a la izquierda",
     "Ese es el borde de la mesa: me he detenido ahí.", "martillo")])
def test_a_correction_stopped_by_the_places_edge_names_the_edge_not_a_tool_beyond_it(
        session, lang, command, correction, edge, hammer):
    """The table's left edge (-0.10 m) is where the hammer's room begins (its head ends 5 cm short
    of it, plus the open fingers and the clearance): a correction to the edge was told as stopped
    beside the hammer. The edge stopped it; the hammer is only named when it stops the object short."""
    assert session.handle(command).ok
    t = session.handle(correction)
    assert t.ok, t.message
    assert t.message.endswith(edge) and hammer not in t.message
    assert t.to_json().get("room") is None
    x = t.to_json()["parameters"]["place.x"]
    assert x["world"] == pytest.approx(layout.PLACES["table"].x[0])
    assert session.robot.object_position("cube")[0] == pytest.approx(-0.10, abs=0.005)
    assert _boxes_apart(session.robot, "cube", "hammer") > 0.0


def test_a_thing_whose_room_begins_within_a_millimetre_of_the_ways_end_does_not_stop_it():
    """The end of the way, not a thing whose room begins less than MIN_MOVE short of it, is the
    limit of a move; a thing stops a move short by more, or one that starts beside it."""
    room = Room.around("table", ((-0.05, 0.05), (-0.05, 0.05)), [("hammer", ((-0.25, -0.15), (-0.1, 0.1)))])
    assert room.blocked[0][1][0][1] == pytest.approx(-0.09)
    run = planning.TaskRun("store", {"object": "cube", "place": "table"}, "k", None, "", {}, {})
    for name, lo, hi in (("place.x", -0.10, 0.40), ("place.y", -0.15, 0.10)):
        run.specs[name] = ParamSpec(name=name, world_lo=lo, world_hi=hi, unit="m")
    x = run.specs["place.x"]
    run.values.update({"place.x": 0.5, "place.y": 0.5})                  # at (0.15, -0.025) m
    assert planning.room_to_move(run, room, "place.x", x.from_world(-0.09 - 0.0005)) is None
    stop, thing = planning.room_to_move(run, room, "place.x", x.from_world(-0.09 - 0.0015))
    assert thing == "hammer" and x.to_world(stop) == pytest.approx(-0.09, abs=1e-5)
    run.values["place.x"] = stop                                       # beside it: a tiny move into it
    stop, thing = planning.room_to_move(run, room, "place.x", x.from_world(-0.09 - 0.0005))
    assert thing == "hammer" and x.to_world(stop) == pytest.approx(-0.09, abs=1e-5)


def test_the_room_is_told_in_spanish(session):
    _teach(session, "screwdriver", 0.0)
    _teach(session, "wrench", 1.0)
    assert session.handle("pon el destornillador en la estantería").ok and session.handle("vale").ok
    assert session.handle("pon la llave inglesa en la estantería").ok
    t = session.handle("10 cm más a la izquierda")
    assert t.ok and t.message.endswith("Está en medio el destornillador: me he detenido a su lado.")
    _teach(session, "pliers", 0.3)                       # where the screwdriver and the wrench lie
    t = session.handle("pon los alicates en la estantería")
    assert t.ok and t.message.startswith("(He soltado la llave inglesa sin aprender nada.) (como me enseñaste: ")
    assert "(El sitio que me enseñaste para los alicates está ocupado: ahí está el destornillador. En su lugar " \
           "he tomado el sitio libre más cercano, " in t.message


# -- undo takes a tool back only where there is room --------------------------------------------
@BOTH
def test_undo_never_puts_a_tool_back_on_another(session):
    """Undo moved the held tool back to its old spot without looking: onto a tool laid there since.
    Now the old spot is checked as a placement is: taken, the tool goes to the nearest free spot."""
    robot = session.robot
    _teach(session, "screwdriver", 0.8)                   # held at x = 0.728 m
    assert session.handle("put the screwdriver on the shelf").ok
    old = robot.object_position("screwdriver")
    assert session.handle("5 cm more to the left").ok     # to 0.678 m
    _lay(robot, "wrench", old[0] + 0.02, old[1], SHELF.surface)   # 2 cm beside the old spot: on it
    wrench = robot.object_position("wrench")
    assert session.robot.room("shelf", "screwdriver").occupant(old[0], old[1]) == "wrench"
    t = session.handle("undo")
    assert t.ok, t.message
    j = t.to_json()
    x = j["parameters"]["place.x"]
    assert j["room"] == {"in_the_way": "wrench", "outcome": "nearest", "from": pytest.approx([old[0], old[1]], abs=2e-3),
                         "to": pytest.approx([x["world"], session.run.world("place.y")])}
    assert t.message.endswith("(The wrench lies where the screwdriver was, so I took the nearest free spot instead, "
                              f"{shift_text(j['room']['from'], j['room']['to'], 'en')}.)")
    assert "cm to the left (place x +0.6" in t.message
    assert x["center"] == pytest.approx(0.8)              # the correction is undone
    assert 0.678 < x["world"] < old[0] - 0.04             # the free spot nearest the old one, this side
    assert robot.room("shelf", "screwdriver").occupant(x["world"], old[1]) is None
    assert robot.object_position("screwdriver")[0] == pytest.approx(x["world"], abs=0.005)
    assert session.handle("OK").ok                        # let go there, beside the wrench
    assert _boxes_apart(robot, "screwdriver", "wrench") > 0.0             # without the room: touching it,
    assert robot.object_position("wrench") == pytest.approx(wrench, abs=1e-3)   # pushed 7 mm away
    assert robot.object_position("screwdriver")[2] == pytest.approx(
        SHELF.surface + layout.OBJECTS["screwdriver"].height / 2, abs=0.004)


def test_undo_with_no_room_to_go_back_says_so_and_changes_nothing(session):
    """On the kinematic robot (tools may be laid anywhere there): the wrench on the old spot, the
    pliers round the one the screwdriver is held at, so no point of the shelf is free."""
    robot = session.robot
    _teach(session, "screwdriver", 0.8)
    assert session.handle("put the screwdriver on the shelf").ok
    old = robot.object_position("screwdriver")
    assert session.handle("5 cm more to the left").ok
    here = robot.object_position("screwdriver")
    _lay(robot, "wrench", old[0], old[1], SHELF.surface)
    _lay(robot, "pliers", here[0] - 0.04, here[1], SHELF.surface)
    assert robot.room("shelf", "screwdriver").nearest_free(old[0], old[1], SHELF.x, SHELF.y) is None
    before = (session.db.undoable("ana", "store"), dict(session.run.values), dict(session.run.models))
    t = session.handle("undo")
    assert not t.ok and {k: v for k, v in t.to_json()["room"].items() if k != "from"} == \
        {"in_the_way": "wrench", "outcome": "no_room"}
    assert t.message == ("The wrench lies where the screwdriver was, and there is no free room near it. "
                         "Nothing moved and nothing was undone.")
    assert (session.db.undoable("ana", "store"), dict(session.run.values), dict(session.run.models)) == before
    assert robot.object_position("screwdriver") == pytest.approx(here)
    es = session.handle("deshaz")
    assert not es.ok and es.message == ("Donde estaba el destornillador ahora está la llave inglesa, y no queda "
                                        "sitio libre cerca. No se ha movido nada ni se ha deshecho nada.")
    _lay(robot, "pliers", 0.60, 0.10, SHELF.surface)      # taken away: the undo goes through
    assert session.handle("undo").ok and session.db.undoable("ana", "store") != before[0]


def test_the_way_back_is_checked_as_a_placement_and_a_correction_are():
    """planning.way_back: free (None), the old spot taken (the nearest free point), the way there
    meeting something (stopped beside it), no free point or no room that way (refused)."""
    run = _shelf_run(0.5, 0.002)
    run.values["place.x"] = run.specs["place.x"].from_world(0.62)
    y = run.world("place.y")
    back = lambda things, x: planning.way_back(run, Room.around("shelf", FOOT, things), "place.x",  # noqa: E731
                                               run.specs["place.x"].from_world(x))
    assert back([], 0.72) is None
    assert planning.way_back(run, Room("shelf"), "place.z", 0.9) is None
    taken = back([("wrench", ((0.735, 0.765), (y - 0.1, y + 0.1)))], 0.72)     # blocks x > 0.685
    assert (taken.in_the_way, taken.outcome) == ("wrench", "nearest") and not taken.refused
    assert run.specs["place.x"].to_world(taken.values["place.x"]) == pytest.approx(0.685, abs=1e-5)
    way = back([("cube", ((0.675, 0.685), (y - 0.02, y + 0.02)))], 0.74)       # blocks 0.625 .. 0.735
    assert (way.in_the_way, way.outcome) == ("cube", "stopped_beside")
    assert run.specs["place.x"].to_world(way.values["place.x"]) == pytest.approx(0.625, abs=1e-5)
    side = back([("cube", ((0.6705, 0.6805), (y - 0.02, y + 0.02)))], 0.74)    # blocks 0.6205 .. 0.7305
    assert (side.in_the_way, side.outcome, side.refused) == ("cube", "blocked", True)
    full = back([("wrench", ((0.60, 0.63), (0.2, 0.4))), ("pliers", ((0.70, 0.73), (0.2, 0.4)))], 0.72)
    assert (full.in_the_way, full.outcome, full.values, full.to) == ("pliers", "no_room", {}, None)


@BOTH
def test_a_tool_handed_over_is_never_dropped_onto_one_lying_below(session):
    """Let go at the hand-over point, a tool drops onto the table below: the second of two 'give me'
    fell onto the first (the pliers 1.2 cm up, 3.1 cm over the wrench). The table below is the room now."""
    robot = session.robot
    _lay(robot, "wrench", 0.0, -0.21, layout.TABLE_TOP)            # under the hand-over point
    t = session.handle("give me the pliers")
    assert t.ok, t.message
    assert t.to_json()["room"]["in_the_way"] == "wrench" and t.to_json()["room"]["outcome"] in ("redrawn", "nearest")
    assert session.handle("OK").ok                                 # let go: it drops beside the wrench
    assert _boxes_apart(robot, "pliers", "wrench") > 0.0
    assert robot.object_position("pliers")[2] == pytest.approx(
        layout.TABLE_TOP + layout.OBJECTS["pliers"].height / 2, abs=0.004)


@BOTH
def test_a_tool_held_out_passes_over_one_lying_below_and_is_dropped_beside_it(session):
    """At the hand-over the tool is held high over the table: a correction's way over a tool lying
    below is free; only where it ends, where it will drop, must be (its own box, not the fingers)."""
    robot = session.robot
    key = planning.args_key({"object": "pliers", "place": "operator", "region": None})
    for name, c in (("place.x", 0.3), ("place.y", 0.5), ("place.z", 0.5)):      # taught: x = -0.06 m
        model = {**new_model("fuzzy", center=c, dispersion=0.005).to_dict(), "approvals": 1}
        session.db.record(session.user, "give", key, name, "approval", None, None, c, c, None, model)
    assert session.handle("give me the pliers").ok
    x = robot.object_position("pliers")[0]
    _lay(robot, "wrench", x + 0.10, -0.21, layout.TABLE_TOP)              # below the way to the right
    t = session.handle("15 cm to the right")
    assert t.ok and "room" not in t.to_json(), t.message                   # not stopped beside the wrench
    assert robot.object_position("pliers")[0] == pytest.approx(x + 0.15, abs=0.005)
    assert session.handle("OK").ok
    assert _boxes_apart(robot, "pliers", "wrench") > 0.0


def test_aloft_a_taken_end_is_walked_back_from_past_what_lies_below():
    """The reviewer's repro: held out above a wrench towards a spot the cube takes, the way stopped
    before the wrench (8.5 cm short, naming what it passes over); aloft only the end matters: the
    last free point walking back from it, beside the cube, which is named."""
    things = [("wrench", ((0.04, 0.06), (-0.25, -0.17))), ("cube", ((0.13, 0.15), (-0.23, -0.19)))]
    foot = ((-0.02, 0.02), (-0.01, 0.01))
    (x, y), thing = Room.around("operator", foot, things, aloft=True).in_the_way((-0.05, -0.21), (0.14, -0.21))
    assert thing == "cube" and x == pytest.approx(0.13 - 0.02 - CLEARANCE, abs=1e-5) and y == pytest.approx(-0.21)
    (x, _), thing = Room.around("operator", foot, things).in_the_way((-0.05, -0.21), (0.14, -0.21))
    assert thing == "wrench" and x == pytest.approx(0.04 - 0.02 - CLEARANCE, abs=1e-5)     # on the table: stops first
    touching = [("wrench", ((0.04, 0.105), (-0.25, -0.17)))] + things[1:]    # the wrench's box runs on into the cube's
    (x, _), thing = Room.around("operator", foot, touching, aloft=True).in_the_way((-0.05, -0.21), (0.14, -0.21))
    assert thing == "cube" and x == pytest.approx(0.04 - 0.02 - CLEARANCE, abs=1e-5)
    assert Room.around("operator", foot, things, aloft=True).in_the_way((-0.05, -0.21), (0.09, -0.21)) is None


def test_the_least_move_is_defined_once():
    """MIN_MOVE was defined in dialogue.py and planning.py alike (a change to one would leave a
    correction and an undo disagreeing on what is too small to move): planning holds it alone."""
    import pathlib
    import fbcli
    defined = [p.name for p in pathlib.Path(fbcli.__file__).parent.rglob("*.py") if "\nMIN_MOVE = " in p.read_text()]
    assert defined == ["planning.py"]
