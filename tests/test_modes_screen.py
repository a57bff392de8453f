"""Small points of the screen (issue 16 item 8 and the Spanish audit), each shown on its own:
the fuzzy plots' y axis, `fbcli parse` at a terminal, suggestions under NO_COLOR, a failed step
and the piped real-time lines in Spanish, saying when a change of user lets go."""
from __future__ import annotations

import os
import re
import sys
from types import SimpleNamespace

import numpy as np
import pexpect
import pytest
from cache_home import shared_cache_home
from fake_robot import FakeRobot

from fbcli.dialogue import Session
from fbcli.messages import robot_failed
from fbcli.modes.common import turn_lines
from fbcli.render import Style
from taskdb import TaskDB, load_library


@pytest.fixture
def session(tmp_path):
    db, robot = TaskDB.open(str(tmp_path / "t.sqlite3")), FakeRobot()
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(2), robot_factory=lambda: robot,
                user="ana", shared_priors=False)
    yield s
    robot.close()
    db.close()


def test_every_fuzzy_plot_tops_at_one(session):
    """A membership function peaks at 1: the y-axis top is 1.00 on every plot (it was 0.94/0.97/0.99)."""
    tops = []
    for line in ("put the cube in the middle of the table", "a little more to the left", "much more slowly",
                 "harder", "OK", "pick up the hammer", "faster", "press the button", "not so hard",
                 "show parameters"):
        turn = session.handle(line)
        assert turn.ok, turn.message
        text = "\n".join(turn_lines(session, turn, Style(width=100, plots="all")))
        tops += re.findall(r"(\d+\.\d\d) ┤", text)
    assert len(tops) >= 15 and set(tops) == {"1.00"}


def test_a_failed_step_is_said_in_the_operators_language():
    step = SimpleNamespace(error="the gripper closed without holding the cube", op="CLOSE force")
    assert robot_failed(step, "es") == "El robot no ha podido hacerlo: la pinza se cerró sin sujetar el cubo"
    assert robot_failed(step, "en") == "The robot could not do that: the gripper closed without holding the cube"
    assert robot_failed(SimpleNamespace(error=None, op="WAIT"), "es") == "El robot no ha podido hacerlo: esperar"
    assert robot_failed(SimpleNamespace(error=None, op="WAIT"), "en") == "The robot could not do that: WAIT"


def test_a_new_user_says_it_let_go_of_what_was_held(session):
    assert session.handle("pick up the cube").ok
    t = session.handle("I am Bob")
    assert t.message.startswith("(Let go of the cube without learning from it.) Hello, Bob.")
    assert session.handle("coge el martillo").ok
    assert session.handle("soy Ana").message.startswith("(He soltado el martillo sin aprender nada.) Hola, ana.")


def test_suggestions_are_underlined_with_no_color(monkeypatch):
    from prompt_toolkit.history import InMemoryHistory
    from prompt_toolkit.output import DummyOutput

    from fbcli.modes.repl import make_prompt
    monkeypatch.setenv("NO_COLOR", "1")
    p = make_prompt(lambda: None, output=DummyOutput(), history=InMemoryHistory())
    assert p.style.get_attrs_for_style_str("class:auto-suggestion").underline
    monkeypatch.delenv("NO_COLOR")
    assert make_prompt(lambda: None, output=DummyOutput(), history=InMemoryHistory()).style is None


def test_fbcli_parse_at_a_terminal_says_what_to_type(tmp_path):
    """It waited for input without a word; now it says what to type first (on stderr)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(XDG_CACHE_HOME=shared_cache_home(), NO_COLOR="1", TERM="xterm")
    child = pexpect.spawn(sys.executable, ["-m", "fbcli", "parse"], env=env, cwd=str(tmp_path),
                          encoding="utf-8", timeout=120, dimensions=(24, 100))
    try:
        child.expect("one a line")
        child.sendline("a little more to the left")
        child.expect("correction · position")
        child.sendeof()
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0


@pytest.mark.physical
def test_piped_realtime_speaks_spanish_and_keeps_what_was_taught(run_fbcli):
    """Timed lines in Spanish: the failed step, the timing lines and the stop that keeps a
    correction said during the run are all Spanish; --plots none is honoured there too."""
    r = run_fbcli("--realtime", "--rate", "1000", "--seed", "1", "--plots", "none",
                  input="coloca el cubo en la estantería\n@2 más despacio\n@4 para\n")
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "El robot no ha podido hacerlo: parado por el operador" in out
    assert "a los 2,000 s (simulados): articulación más rápida" in out
    assert "Me quedo con lo que me enseñaste durante esta ejecución (más despacio)" in out
    assert "0.00 └" not in out and "stopped" not in out and " at " not in out
    assert max(len(x) for x in out.splitlines()) <= 80


def test_the_realtime_toolbar_speaks_the_operators_language():
    from fbcli.realtime.prompt import status_text
    robot = SimpleNamespace(control=SimpleNamespace(op="MOVE place", progress=0.5), sim_time=3.0)
    assert status_text(robot, "más despacio", "es").endswith("· oído: más despacio")
    assert status_text(robot, "more slowly").endswith("· heard: more slowly")
    assert "[##########..........]  50%" in status_text(robot)


def test_show_history_rows_are_spanish_in_a_spanish_session(session):
    for line in ("coloca el destornillador en el otro extremo de la mesa", "un poco más a la izquierda",
                 "más despacio", "vale", "reinicia"):
        assert session.handle(line).ok
    t = session.handle("muestra el historial")
    assert t.message == "Historial:"
    head, *rows = t.table
    assert head[:3] == ("cuándo", "objeto/lugar", "parám.")
    words = " ".join(" ".join(r) for r in rows).replace("\xa0", " ")       # turn.TABLE_KEEP: one unit
    for es in ("destornillador→mesa (otro extremo)", "posición", "magnitud", "aprobación", "reiniciado"):
        assert es in words, es
    for en in ("screwdriver", "position", "accuracy", "approval", "reset ", "far end"):
        assert en not in words, en


@pytest.mark.parametrize("lang,line,said", [
    ("en", "put the hammer at the other end of the table", "Task: put the hammer at the other end of the table"),
    ("es", "coloca el martillo en el otro extremo de la mesa",
     "Tarea: colocar el martillo en el otro extremo de la mesa"),
    ("en", "give me the pliers", "Task: give you the pliers"),
    ("es", "pulsa el botón", "Tarea: pulsar el botón"),
])
def test_the_task_line_says_the_task_in_words_and_only_verbose_adds_its_ids(session, lang, line, said):
    """It said "Task: store  object=hammer place=table region=far_end": ids a newcomer has to decode."""
    t = session.handle(line)
    assert t.ok
    shown = turn_lines(session, t, Style(width=100, plots="none"))
    assert said in shown and not any("=" in x or "far_end" in x for x in shown)
    verbose = turn_lines(session, t, Style(width=160, plots="none", verbose=True))
    ids = " ".join(f"{k}={v}" for k, v in t.task["args"].items() if v)
    if lang == "en":
        assert f"{said}  ({t.task['name']} {ids})" in verbose
    else:                                       # a Spanish screen shows no internal name (test_spanish_names)
        assert said in verbose and ids not in " ".join(verbose)
    assert t.to_json()["task"]["name"] in ("store", "give", "press")        # the JSON keeps the ids


@pytest.mark.parametrize("width", [80, 50])       # 45: the widest instruction, indented
def test_a_spanish_program_listing_fits_and_never_breaks_an_instruction(session, width):
    """--verbose printed «MOVE place(place.x, place.y, place.z) speed  # ir al lugar (…); velocidad»
    101 columns wide at 80, and `muestra el programa` broke that instruction over two lines; now the
    gloss goes on comment lines under its instruction when beside it does not fit."""
    from fbcli.robot.program import Program
    t = session.handle("coloca el cubo en la caja")
    shown = turn_lines(session, t, Style(width=width, plots="none", verbose=True))
    listing = turn_lines(session, session.handle("muestra el programa"), Style(width=width, plots="none"))
    code = Program.parse(t.program_text).to_text().splitlines()
    for lines, indent in ((shown, "  "), (listing, "")):
        assert all(len(x) <= width for x in lines), [x for x in lines if len(x) > width]
        assert all(indent + c in lines for c in code)              # each instruction whole, on its own line
    body = listing[listing.index("Programa:") + 1:]
    assert Program.parse("\n".join(body)).to_text() == Program.parse(t.program_text).to_text()   # still a program
    assert any(x.startswith("  # ir al lugar (lugar.x,") for x in body)


@pytest.mark.parametrize("width", [80, 44])
def test_show_progress_is_laid_out_to_the_width_it_is_shown_in(session, width):
    """`show progress` was drawn 76 columns wide and then word-wrapped: at 44 its tables' rows and
    its plots' axes broke apart. Now the report is laid out at the screen's width: a table too wide
    goes in column groups, each led by the run number; a plot is as wide as the screen."""
    for line in ("put the cube in the box", "a little more to the left", "OK", "put the cube in the box",
                 "more slowly", "OK"):
        assert session.handle(line).ok
    t = session.handle("show progress")
    assert t.ok and t.message == "Progress of ana:"
    shown = turn_lines(session, t, Style(width=width, plots="none"))
    assert all(len(x) <= width for x in shown), [x for x in shown if len(x) > width]
    axes = [x for x in shown if "└" in x]
    assert len(axes) == 2 and all(set(x.strip()) <= {"└", "─"} for x in axes)      # each axis one line
    heads = [x.split() for x in shown if x.startswith("#")]
    assert heads and all(h[0] == "#" for h in heads)
    cells = " ".join(" ".join(h) for h in heads)
    for name in ("corr.", "place.x", "speed", "force", "OK", "undone", "reset"):
        assert name in cells                                   # no column lost
    if width == 44:
        assert len(heads) > 2                                  # the wide tables in groups
    ascii_ = turn_lines(session, t, Style(width=width, ascii=True, plots="none"))
    assert any("+-" in x for x in ascii_) and all(len(x) <= width for x in ascii_)
