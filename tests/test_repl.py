"""The interactive front end through prompt_toolkit's pipe input, and once in a real pseudo-terminal."""
import os
import sys

import numpy as np
import pexpect
import pytest
from fake_robot import FakeRobot
from prompt_toolkit.application import create_app_session
from prompt_toolkit.document import Document
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput
from rich.console import Console

from fbcli import repl
from fbcli.dialogue import Session
from fbcli.language import Parser
from taskdb import TaskDB, load_library


def _completions(text):
    c = repl.GrammarCompleter(Parser())
    return [x.text for x in c.get_completions(Document(text), None)]


def test_completion_follows_the_grammar_in_both_languages():
    assert "left" in _completions("a little more to the l")
    assert "izquierda" in _completions("un poco más a la iz")
    assert "screwdriver" in _completions("put the scr")


def test_interactive_session_through_pipe_input(tmp_path):
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    robot = FakeRobot()                  # the front end is the point here, not the physics
    session = Session(db=db, library=load_library(), rng=np.random.default_rng(1),
                      robot_factory=lambda: robot, user="pipe")
    console = Console(file=open(os.devnull, "w"), width=80, no_color=True, record=True)
    try:
        with create_pipe_input() as inp:
            inp.send_text("put the cube in the middle of the table\r")
            inp.send_text("a little more to the left\r")
            inp.send_text("OK\r")
            inp.send_text("\x04")      # Ctrl-D
            with create_app_session(input=inp, output=DummyOutput()):
                assert repl.run(session, {"ascii": False}, input=inp, output=DummyOutput(),
                                console=console) == 0
        text = console.export_text()
        assert "Task: store" in text and "place.x" in text and "I will remember that" in text
        assert [e.kind for e in db.history("pipe", "store", limit=50)].count("position") == 1
    finally:
        robot.close()
        db.close()


@pytest.mark.physical
@pytest.mark.skipif(not sys.stdin, reason="needs a pty")
def test_real_pseudo_terminal(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=str(tmp_path / "db.sqlite3"), XDG_DATA_HOME=str(tmp_path / "d"),
               XDG_CONFIG_HOME=str(tmp_path / "c"), XDG_CACHE_HOME=str(tmp_path / "k"), NO_COLOR="1",
               TERM="xterm")
    child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--seed", "3", "--user", "tty"], env=env,
                          cwd=str(tmp_path), encoding="utf-8", timeout=60, dimensions=(40, 100))
    try:
        child.expect("fbcli>")
        child.sendline("put the cube in the middle of the table")
        child.expect("correct me")
        child.expect("fbcli>")
        child.sendline("help")
        child.expect("Corrections")
        child.expect("fbcli>")
        child.sendcontrol("d")
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0
