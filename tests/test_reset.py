"""reset, reset all and undo of either (fbcli/meta.py over TaskDB.reset / undo), on the kinematic
FakeRobot: the physics is not the point; what is forgotten, what is said and what comes back is."""
from __future__ import annotations

import numpy as np
import pytest
from fake_robot import FakeRobot

from fbcli import meta
from fbcli.dialogue import Session
from taskdb import TaskDB, load_library

SHELF = "put the hammer on the shelf"
FAR = "put the screwdriver at the other end of the table"


@pytest.fixture
def make_session(tmp_path):
    made = []

    def make(user="ana", lang="auto", shared_priors=False):
        db, robot = TaskDB.open(str(tmp_path / "taskdb.sqlite3")), FakeRobot()
        made.append((db, robot))
        return Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot,
                       user=user, lang=lang, shared_priors=shared_priors)

    yield make
    for db, robot in made:
        robot.close()
        db.close()


def _teach(s, command, *corrections, ok=True):
    assert s.handle(command).ok
    for c in corrections:
        assert s.handle(c).ok
    if ok:
        assert s.handle("OK").ok


def test_reset_says_which_task_object_and_place_it_forgot_in_both_languages(make_session):
    s = make_session()
    _teach(s, FAR, "much more to the right", ok=False)
    t = s.handle("reset")
    assert t.ok and t.message == ("Forgot what you taught me to put the screwdriver at the other end of the "
                                  "table: place x is back to its default.")
    assert [c.name for c in t.changes] == ["place.x"]             # only what was not at its default
    t = s.handle("reinicia")                                        # nothing left to forget: said so
    assert t.ok and t.message == ("No hay nada que reiniciar: todavía no me has enseñado nada para colocar "
                                  "el destornillador en el otro extremo de la mesa; ya usa los valores iniciales.")
    _teach(s, "pon el martillo en la estantería", "un poco más a la izquierda", "más despacio", ok=False)
    t = s.handle("reinicia")
    assert t.message == ("He olvidado lo que me enseñaste para colocar el martillo en la estantería: la x del "
                         "lugar y la velocidad vuelven a sus valores iniciales.")
    assert {c.name for c in t.changes} == {"place.x", "speed"}


def test_undo_takes_back_a_reset_and_the_models_come_back(make_session):
    s = make_session()
    _teach(s, SHELF, "a little more to the left", "more slowly")
    taught = dict(s.run.models)
    learned = s.db.parameters("ana")
    assert s.handle("reset").ok and s.db.parameters("ana") == {}
    t = s.handle("undo")
    assert t.ok and t.message == "Undid 'reset': what you taught me to put the hammer on the shelf is back."
    assert s.db.parameters("ana") == learned
    assert {n: m.to_dict() for n, m in s.run.models.items()} == {n: m.to_dict() for n, m in taught.items()}
    assert {c.name for c in t.changes} == set(taught)              # the approval had touched them all
    kinds = [e.kind for e in s.db.history("ana", limit=len(learned) * 2)]
    assert kinds == ["undo"] * len(learned) + ["reset"] * len(learned)
    assert len({e.batch for e in s.db.history("ana", limit=len(learned))}) == 1    # one event each way
    t = s.handle("deshaz")                                         # and on, past the reset: the OK
    assert t.ok and t.message.startswith("He deshecho «OK»")


def test_reset_all_forgets_every_task_and_one_undo_brings_them_all_back(make_session):
    s = make_session()
    _teach(s, SHELF, "a little more to the left")
    _teach(s, "pick up the cube", "faster")
    _teach(s, "press the button", "harder")
    learned = s.db.parameters("ana")
    n = len(learned)
    bob = make_session(user="bob")
    _teach(bob, SHELF, "much more to the right")
    bobs = bob.db.parameters("bob")
    assert meta.reset_all_question(s, "en") == (f"Forget everything you taught me, ana — {n} learned parameters "
                                                "of 3 tasks (store, pick and press)? (yes / no)")
    t = s.handle("reset all")
    assert t.ok and t.message == (f"Forgot everything you taught me, ana: {n} learned parameters of 3 tasks "
                                  "(store, pick and press) are back to their defaults.")
    assert s.db.parameters("ana") == {} and bob.db.parameters("bob") == bobs    # one user's only
    assert meta.reset_all_question(s, "en") is None                   # nothing left: nothing to ask
    assert len({e.batch for e in s.db.history("ana", limit=n)}) == 1
    assert s.handle("put the cube in the box").ok                      # a task reset all did not touch
    t = s.handle("undo")                                              # from there: all three back
    assert t.ok and t.message == (f"Undid 'reset all': what you taught me is back ({n} learned parameters of "
                                  "3 tasks: store, pick and press).")
    assert s.db.parameters("ana") == learned
    assert len({e.batch for e in s.db.history("ana", limit=n)}) == 1
    assert s.db.replay("ana") == learned


def test_reset_all_and_its_undo_need_no_task_in_hand_and_speak_spanish(make_session):
    s = make_session()
    _teach(s, SHELF, "a little more to the left")
    learned = s.db.parameters("ana")
    fresh = make_session()                                            # a new process: nothing in hand
    assert fresh.run is None
    assert fresh.handle("reset").ok is False                         # one task's reset needs one
    t = fresh.handle("reinicia todo")
    assert t.ok and t.message == (f"He olvidado todo lo que me enseñaste, ana: {len(learned)} parámetros "
                                  "aprendidos de 1 tarea (guardar) vuelven a sus valores iniciales.")
    assert meta.reset_all_question(fresh, "es") is None
    t = fresh.handle("deshaz")
    assert t.ok and t.message == (f"He deshecho «reinicia todo»: lo que me enseñaste ha vuelto ({len(learned)} "
                                  "parámetros aprendidos de 1 tarea: guardar).")
    assert fresh.db.parameters("ana") == learned
    assert fresh.handle("reinicia todo").ok
    assert fresh.handle("borra todo").message == ("No hay nada que reiniciar, ana: todavía no me has "
                                                 "enseñado nada.")
    fresh.handle("deshaz")
    assert fresh.db.parameters("ana") == learned


def test_reset_all_counts_one_parameter_and_one_task_in_the_singular(make_session):
    s = make_session()
    _teach(s, "pick up the cube", "faster", ok=False)
    assert meta.reset_all_question(s, "en") == ("Forget everything you taught me, ana — 1 learned parameter "
                                                "(pick)? (yes / no)")
    assert meta.reset_all_question(s, "es") == ("¿Olvido todo lo que me enseñaste, ana: 1 parámetro aprendido "
                                                "(coger)? (sí / no)")
    assert s.handle("reset all").message == ("Forgot everything you taught me, ana: 1 learned parameter (pick) "
                                             "is back to its default.")


def test_the_shared_prior_note_counts_other_operators_in_both_languages(make_session):
    for user in ("bob", "eve"):
        _teach(make_session(user=user), SHELF, "a little more to the left")
    one = make_session(user="ana", shared_priors=True)
    # two others taught it: plural; a database where one did: singular
    t = one.handle(SHELF)
    assert "(starting from what 2 other operators taught:" in t.message
    es = make_session(user="ana", lang="es", shared_priors=True)
    assert "(empiezo por lo que enseñaron otros 2 operadores:" in es.handle(SHELF).message
    es.handle("I am eve")
    es.handle("reset all")
    assert "(empiezo por lo que enseñó otro operador:" in make_session(user="zoe", lang="es", shared_priors=True) \
        .handle(SHELF).message
    assert "(starting from what 1 other operator taught:" in make_session(user="zoe", shared_priors=True) \
        .handle(SHELF).message


def test_piped_and_json_runs_reset_all_without_asking(make_session):
    import io
    import json

    from fbcli.modes import json as json_mode
    from fbcli.modes import text
    from fbcli.render import Style
    s = make_session()
    _teach(s, SHELF, "a little more to the left")
    out = io.StringIO()
    assert json_mode.run(s, ["reset all", "undo"], out) == 0
    first, second = (json.loads(x) for x in out.getvalue().splitlines())
    assert first["ok"] and first["message"].startswith("Forgot everything you taught me")
    assert second["ok"] and second["message"].startswith("Undid 'reset all'") and s.db.parameters("ana")
    out = io.StringIO()
    assert text.run(s, ["reset all"], out, Style(width=80)) == 0
    assert "Forget everything" not in out.getvalue() and "Forgot everything" in out.getvalue()
    assert s.db.parameters("ana") == {}


@pytest.mark.parametrize("text, arg", [
    ("reset", None), ("reset it", None), ("start over", None), ("reinicia", None), ("empieza de cero", None),
    ("reset all", "all"), ("reset everything", "all"), ("reset all my tasks", "all"), ("forget everything", "all"),
    ("reinicia todo", "all"), ("borra todo", "all"), ("olvida todo", "all"), ("reinicia todas las tareas", "all")])
def test_reset_and_reset_all_in_both_languages(text, arg):
    from fbcli.language import Parser
    intent = Parser().parse(text)
    assert (intent.kind, intent.action, intent.arg) == ("meta", "reset", arg)


def test_reset_with_no_task_in_hand_says_what_reset_does_not_that_there_is_nothing_to_correct(make_session):
    """It said "There is no task to correct yet": reset is no correction, and `reset all` needs no task."""
    s = make_session()
    t = s.handle("reset")
    assert not t.ok and "correct" not in t.message and "'reset all' forgets everything" in t.message
    t = s.handle("reinicia")
    assert not t.ok and "corregir" not in t.message and "«reinicia todo» olvida todo" in t.message
    assert s.db.history("ana", None, limit=10) == []
