"""The session core with the real parser, learning core and SQLite task database, on the
kinematic FakeRobot; the tests where the physics is the point run on the PyBullet robot too."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from fbcli.messages import say
from fbcli.robot import Robot
from fbcli.robot.port import RobotPort
from taskdb import TaskDB, load_library

BOTH = pytest.mark.parametrize("robot", ["fake", pytest.param("pybullet", marks=pytest.mark.physical)],
                               indirect=True)


@pytest.fixture(params=["fake"])
def robot(request):
    r = Robot(seed=0) if request.param == "pybullet" else FakeRobot()
    yield r
    r.close()


@pytest.fixture
def make_session(tmp_path, robot):
    dbs = []

    def make(user="ana", seed=3, family=None, rules="adaptive", path=None, shared_priors=True):
        db = TaskDB.open(str(path or tmp_path / "taskdb.sqlite3"))
        dbs.append(db)
        return Session(db=db, library=load_library(), rng=np.random.default_rng(seed),
                       robot_factory=lambda: robot, user=user, family=family, rules=rules,
                       shared_priors=shared_priors)

    yield make
    for db in dbs:
        db.close()


def _pos(turn):
    return turn.to_json()["robot"]["object_position"]


@BOTH
def test_both_robots_honour_the_port(robot):
    assert isinstance(robot, RobotPort)


@BOTH
def test_command_samples_places_and_reports_the_physical_object(make_session):
    s = make_session()
    t = s.handle("put the cube in the middle of the table")
    assert t.ok, t.message
    j = t.to_json()
    assert j["task"] == {"name": "store", "args": {"object": "cube", "place": "table", "region": "middle"}}
    assert set(j["parameters"]) >= {"place.x", "place.y", "place.z", "speed", "force"}
    px = j["parameters"]["place.x"]
    assert 0.0 <= px["value"] <= 1.0
    # the object is held at the sampled place: its x is where place.x says
    assert abs(_pos(t)[0] - px["world"]) < 0.01


@BOTH
def test_position_correction_moves_now_and_narrows_the_function(make_session):
    s = make_session()
    t0 = s.handle("put the cube in the middle of the table")
    x0 = _pos(t0)[0]
    before = t0.to_json()["parameters"]["place.x"]
    t1 = s.handle("a little more to the left")
    assert t1.ok, t1.message
    after = t1.to_json()["parameters"]["place.x"]
    assert after["value"] < before["value"]
    assert after["center"] == pytest.approx(after["value"])
    assert after["dispersion"] < before["dispersion"]
    x1 = _pos(t1)[0]
    assert x1 < x0 - 0.005
    assert abs(x1 - after["world"]) < 0.01
    events = s.db.history("ana", "store")
    assert [e.kind for e in events][:1] == ["position"]


def test_ellipsis_repeats_the_last_correction_at_its_own_level(make_session):
    s = make_session()
    s.handle("put the cube in the middle of the table")
    s.handle("a little more to the left")
    t = s.handle("much more")
    assert t.ok, t.message
    assert t.intent.axis == "x" and t.intent.direction == -1 and t.intent.level == 4
    assert t.intent.elliptical is False


def test_ellipsis_with_nothing_before_asks_and_changes_nothing(make_session):
    s = make_session()
    s.handle("put the cube in the middle of the table")
    n = len(s.db.history("ana", None, limit=1000))
    t = s.handle("much more")
    assert not t.ok and "more of what" in t.message.lower()
    assert len(s.db.history("ana", None, limit=1000)) == n
    es = s.handle("mucho más")
    assert not es.ok and "más de qué" in es.message.lower()


def test_correction_before_any_task_is_explained(make_session):
    s = make_session()
    t = s.handle("more to the left")
    assert not t.ok and "no task" in t.message.lower()
    t = s.handle("más a la izquierda")
    assert not t.ok and "ninguna tarea" in t.message.lower()


def test_what_a_user_taught_is_used_next_time_and_not_by_others(make_session):
    s = make_session(user="ana")
    s.handle("put the cube in the middle of the table")
    s.handle("much more to the right")
    taught = s.run.models["place.x"].to_dict()
    assert s.handle("OK").ok
    again = make_session(user="ana", seed=99)
    t = again.handle("put the cube in the middle of the table")
    assert again.run.models["place.x"].center == pytest.approx(s.run.models["place.x"].center)
    assert t.ok
    # the approved value is used as taught, and the message says so
    assert t.to_json()["parameters"]["place.x"]["use"] == "taught"
    assert t.to_json()["parameters"]["place.x"]["value"] == pytest.approx(s.run.models["place.x"].center)
    assert "as you taught me" in t.message
    other = make_session(user="bob", shared_priors=False)     # the library's default, not ana's
    other.handle("put the cube in the middle of the table")
    assert other.run.models["place.x"].to_dict() != taught
    assert other.run.models["place.x"].center == pytest.approx(0.5, abs=1e-9)
    assert other.run.sources["place.x"] == "default"


def test_a_newcomer_starts_from_what_the_lab_taught_and_then_their_own_wins(make_session):
    for user in ("ana", "bea", "carl"):          # three operators teach the same place, each on their own
        s = make_session(user=user, shared_priors=False)
        s.handle("put the cube in the middle of the table")
        s.handle("much more to the right")
        assert s.handle("OK").ok
    taught = [make_session(user=u).db.learned(u, "store", s.run.args_key, "place.x") for u in ("ana", "bea", "carl")]
    new = make_session(user="dan", seed=11)
    t = new.handle("put the cube in the middle of the table")
    j = t.to_json()["parameters"]["place.x"]
    assert t.ok and j["source"] == "lab" and j["use"] == "taught"
    assert j["center"] == pytest.approx(np.mean([m["center"] for m in taught]), abs=0.02)
    assert "starting from what 3 other operators taught" in t.message
    assert new.handle("a little more to the left").ok            # dan's own teaching from now on
    new.handle("OK")
    mine = new.db.learned("dan", "store", new.run.args_key, "place.x")
    again = make_session(user="dan", seed=12)
    t2 = again.handle("put the cube in the middle of the table")
    assert t2.to_json()["parameters"]["place.x"]["source"] == "learned"
    assert t2.to_json()["parameters"]["place.x"]["center"] == pytest.approx(mine["center"], abs=1e-6)
    off = make_session(user="eve", shared_priors=False)
    assert off.handle("put the cube in the middle of the table").to_json()["parameters"]["place.x"]["source"] \
        == "default"
    es = make_session(user="fer")
    assert "enseñaron otros 4 operadores" in es.handle("coloca el cubo en el centro de la mesa").message


@BOTH
def test_accuracy_feedback_changes_speed_not_the_place(make_session):
    s = make_session()
    t0 = s.handle("put the cube in the middle of the table")
    sp0 = t0.to_json()["parameters"]["speed"]["value"]
    x0 = _pos(t0)[0]
    t = s.handle("more slowly")
    assert t.ok, t.message
    p = t.to_json()["parameters"]
    assert list(p) == ["speed"] and p["speed"]["value"] < sp0
    assert abs(_pos(t)[0] - x0) < 0.002


def test_undo_restores_the_model_before(make_session):
    s = make_session()
    s.handle("put the cube in the middle of the table")
    m0 = s.run.models["place.x"].to_dict()
    s.handle("much more to the right")
    t = s.handle("undo")
    assert t.ok, t.message
    assert s.run.models["place.x"].to_dict() == m0


def test_an_amount_in_the_wrong_unit_changes_nothing(make_session):
    s = make_session()
    s.handle("put the cube in the middle of the table")
    m0 = {k: v.to_dict() for k, v in s.run.models.items()}
    t = s.handle("20 % to the left")
    assert not t.ok
    assert {k: v.to_dict() for k, v in s.run.models.items()} == m0


@pytest.mark.parametrize("line, lang", [("9" * 400 + " mm to the right", "en"), ("9" * 400 + " % faster", "en"),
                                        ("9" * 400 + " cm a la izquierda", "es")])
def test_an_amount_no_number_can_hold_is_refused_clearly_and_changes_nothing(make_session, line, lang):
    s = make_session()
    s.handle("put the cube in the middle of the table")
    m0, v0 = {k: v.to_dict() for k, v in s.run.models.items()}, dict(s.run.values)
    t = s.handle(line)
    assert not t.ok and t.message == say("amount_too_large", lang) and "inf" not in t.message
    assert {k: v.to_dict() for k, v in s.run.models.items()} == m0 and s.run.values == v0
    assert s.db.history(s.user, limit=5) == []


def test_spanish_session_answers_in_spanish(make_session):
    s = make_session()
    t = s.handle("coloca el cubo en el centro de la mesa")
    assert t.ok and t.lang == "es" and "vale" in t.message
    t = s.handle("un poco más a la derecha")
    assert t.ok and "He movido" in t.message


def test_messages_name_parameters_in_the_users_language_and_the_json_keeps_the_ids(make_session):
    s = make_session()
    s.handle("coloca el cubo en el centro de la mesa")
    t = s.handle("un poco más a la derecha")
    assert t.message.startswith("He movido la x del lugar ") and "place.x" not in t.message
    assert list(t.to_json()["parameters"]) == ["place.x"]
    t = s.handle("más despacio")
    assert t.message.startswith("La velocidad queda en ") and list(t.to_json()["parameters"]) == ["speed"]
    t = s.handle("2 cm más")                             # elliptical: more slowly, by 2 cm
    assert not t.ok and "«cm» no vale para la velocidad" in t.message
    t = s.handle("con más fuerza")
    assert t.message.startswith("La fuerza queda en ") and list(t.to_json()["parameters"]) == ["force"]
    t = s.handle("deshaz")
    assert "fuerza" in t.message and "force" not in t.message
    t = s.handle("2 cm higher")
    assert t.message.startswith("Moved place z ") and list(t.to_json()["parameters"]) == ["place.z"]
    t = s.handle("faster")
    assert t.message.startswith("Speed now ")


def test_undo_of_a_model_switch_restores_the_family(make_session):
    s = make_session()
    s.handle("put the cube at the left end of the table")
    s.handle("much more to the right")
    assert s.handle("use the beta model").ok
    assert all(m.kind == "beta" for m in s.run.models.values())
    t = s.handle("undo")
    assert t.ok and "before it" in t.message
    assert all(m.kind == "fuzzy-lr" for m in s.run.models.values())
    t = s.handle("undo")
    assert t.ok and "much more to the right" in t.message
    assert s.run.models["place.x"].center == pytest.approx(0.15)
    assert s.run.models["place.x"].kind == "fuzzy-lr"


@BOTH
def test_move_it_to_a_place_carries_the_current_object(make_session):
    s = make_session()
    assert s.handle("put the cube in the middle of the table").ok
    t = s.handle("move it to the box")
    assert t.ok, t.message
    j = t.to_json()
    assert j["intent"]["kind"] == "command" and j["intent"]["object"] == "cube"
    assert j["task"] == {"name": "store", "args": {"object": "cube", "place": "box", "region": None}}
    t = s.handle("muévelo al estante")
    assert t.ok and t.to_json()["task"]["args"] == {"object": "cube", "place": "shelf", "region": None}
    assert s.handle("move it to the left").to_json()["intent"]["kind"] == "correction"


def test_move_it_with_nothing_to_move_explains_and_changes_nothing(make_session):
    s = make_session()
    t = s.handle("move it to the box")
    assert not t.ok and t.message and s.run is None


def test_a_user_is_the_same_in_any_case_and_keeps_the_name_first_typed(make_session, tmp_path):
    s = make_session(user="Ana María")
    s.handle("put the cube in the middle of the table")
    s.handle("much more to the right")
    assert s.handle("OK").ok
    centre = s.run.models["place.x"].center
    other = make_session(user="bob")
    t = other.handle("soy ana maría")
    assert t.ok and t.message == "Hola, Ana María. Usaré lo que me enseñaste."
    assert other.user == "Ana María" and other.db.users() == ["Ana María", "bob"]
    t = other.handle("soy ana maria")                          # accents aside too (taskdb/names.py)
    assert t.message == "Hola, Ana María. Usaré lo que me enseñaste." and other.db.users() == ["Ana María", "bob"]
    other.handle("put the cube in the middle of the table")
    assert other.run.models["place.x"].center == pytest.approx(centre)
    again = make_session(user="ANA MARÍA")
    assert again.user == "Ana María"
    t = again.handle("I am Bob")
    assert t.message == "Hello, bob. You have not taught me anything yet."


def test_spanish_messages_name_the_task_in_spanish(make_session):
    s = make_session()
    s.handle("pulsa el botón")
    t = s.handle("un poco más a la izquierda")
    assert not t.ok and "«pulsar»" in t.message and "press" not in t.message, t.message


def test_the_lab_prior_works_the_same_on_both_backends(make_session, db_target):
    """A newcomer's first model pooled from other users: SQLite and PostgreSQL alike."""
    for user in ("ana", "bea", "carl"):
        s = make_session(user=user, path=db_target, shared_priors=False)
        s.handle("put the hammer on the shelf")
        s.handle("a little more to the right")
        assert s.handle("OK").ok
    want = s.db.others_learned("dan", "store", s.run.args_key, "place.x")
    assert len(want) == 3 and all(m["approvals"] == 1 for m in want)
    new = make_session(user="dan", path=db_target, seed=8)
    t = new.handle("put the hammer on the shelf")
    j = t.to_json()["parameters"]["place.x"]
    assert j["source"] == "lab" and j["use"] == "taught"
    assert j["center"] == pytest.approx(np.mean([m["center"] for m in want]), abs=0.01)
    assert new.db.others_learned("ana", "store", new.run.args_key, "place.x") and \
        len(new.db.others_learned("ana", "store", new.run.args_key, "place.x")) == 2


def test_learned_steps_are_shown_exported_imported_and_reset(make_session, tmp_path):
    from fbcli.render import param_line, Style
    s = make_session(user="ana")
    s.handle("put the cube in the middle of the table")
    for _ in range(3):                                   # the same word again: its step was too short
        assert s.handle("a little more to the left").ok
    t = s.handle("show parameters")
    px = next(c for c in t.changes if c.name == "place.x")
    assert px.after.steps is not None and px.after.steps[1] > 0.5
    assert "steps " in param_line(px, Style()) and "steps" in t.to_json()["parameters"]["place.x"]
    s.handle("OK")
    doc = s.db.export_user("ana")
    other = TaskDB.open(str(tmp_path / "other.sqlite3"))
    try:
        other.import_data(doc)
        got = other.learned("ana", "store", s.run.args_key, "place.x")
        assert got["steps"] == list(px.after.steps) or got["steps"] == pytest.approx(list(px.after.steps))
    finally:
        other.close()
    s.handle("put the cube in the middle of the table")
    assert s.handle("reset").ok
    assert s.db.learned("ana", "store", s.run.args_key, "place.x") is None


def test_reset_forgets_only_the_current_task_key_and_restores_that_regions_default(make_session):
    """Issue 16 item 2: reset restored this end after the far end was taught (the object had been moved
    there) and erased what was taught for other objects and places of the same task."""
    s = make_session(user="ana", shared_priors=False)
    s.handle("put the hammer on the shelf")
    s.handle("a little more to the left")
    assert s.handle("OK").ok
    hammer_key = s.run.args_key
    hammer = s.db.learned("ana", "store", hammer_key, "place.x")
    t = s.handle("put the screwdriver at the other end of the table")
    first = t.to_json()["parameters"]["place.x"]["center"]
    s.handle("much more to the right")
    t = s.handle("reset")
    assert t.ok
    assert s.run.models["place.x"].center == pytest.approx(first)            # that region's default
    assert s.db.learned("ana", "store", hammer_key, "place.x") == hammer      # the hammer is kept
    assert s.db.learned("ana", "store", s.run.args_key, "place.x") is None


def test_a_newcomers_plan_reads_the_labs_models_once_per_task_key(make_session, monkeypatch):
    """Shared priors: one read for every parameter of the task (not one per parameter), same result."""
    s = make_session(user="ana", shared_priors=False)
    s.handle("put the cube in the middle of the table")
    s.handle("much more to the right")
    assert s.handle("OK").ok
    new = make_session(user="bob")
    calls = []
    real = new.db.others_learned_all
    monkeypatch.setattr(new.db, "others_learned_all", lambda *a: calls.append(a) or real(*a))
    monkeypatch.setattr(new.db, "others_learned", lambda *a: pytest.fail("one read per parameter"))
    t = new.handle("put the cube in the middle of the table")
    assert t.ok and len(calls) == 1 and new.run.sources["place.x"] == "lab"
    assert len(new.run.values) > 1                                # several parameters, one read


def test_a_correction_at_the_edge_already_says_so_and_not_moved_by_zero(make_session):
    """At the shelf's edge, '50 cm to the left' moved nothing, and the answer read 'Moved place x by
    +0.0 cm … That is the edge'; now it says the arm is at the edge already (and where it stays)."""
    s = make_session()
    assert s.handle("put the screwdriver on the shelf").ok
    first = s.handle("10 m to the left")
    assert first.ok and first.message.startswith("Moved place x by -") and "That is the edge of the shelf" in first.message
    again = s.handle("50 cm to the left")        # nothing to move: refused, nothing learned (tests/test_place_limits.py)
    assert not again.ok and again.message == (
        "The screwdriver is at the edge of the shelf already (place x +0.600 m): it cannot go further that way. "
        "Nothing moved and nothing was learned.")
    assert "+0.0 cm" not in again.message and "That is the edge" not in again.message
    es = s.handle("mucho más a la izquierda")
    assert es.message.startswith("Ya está el destornillador en el borde de la estantería (la x del lugar en +0,600 m):")


def test_after_undo_the_screen_says_what_to_do_next(make_session):
    """After 'undo' nothing said what one could do next (a correction and OK both end with it):
    in the feedback window it is to keep, correct or undo again; after the run, a new command."""
    from fbcli.render import Style, render_turn
    s = make_session()
    assert s.handle("put the cube on the shelf").ok and s.handle("more to the left").ok
    in_window = render_turn(s.handle("undo"), Style(plots="none"))
    assert in_window[-1] == "Say OK to keep this, correct me again, or undo."
    assert s.handle("OK").ok
    done = render_turn(s.handle("undo"), Style(plots="none"))
    assert done[-1] == "What next? Give me a new command, or say 'repeat'."
