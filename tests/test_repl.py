"""The interactive front end through prompt_toolkit's pipe input, and once in a real pseudo-terminal."""
import os
import sys

import numpy as np
import pexpect
import pytest
from cache_home import shared_cache_home
from fake_robot import FakeRobot
from repl_driver import run_repl, run_repl_guarded
from prompt_toolkit.document import Document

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
    try:
        code, text = run_repl(session, "put the cube in the middle of the table\r"
                                       "a little more to the left\r" "OK\r" "\x04")     # Ctrl-D
        assert code == 0
        assert "Task: put the cube in the middle of the table" in text and "place.x" in text and "I will remember that" in text
        assert [e.kind for e in db.history("pipe", "store", limit=50)].count("position") == 1
    finally:
        robot.close()
        db.close()


def _env(tmp_path) -> dict:
    """A pty child's environment: its own database and XDG dirs, the shared grammar cache, no colour."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=str(tmp_path / "db.sqlite3"), XDG_DATA_HOME=str(tmp_path / "d"),
               XDG_CONFIG_HOME=str(tmp_path / "c"), XDG_CACHE_HOME=shared_cache_home(), NO_COLOR="1",
               TERM="xterm")
    return env


def _spawn(tmp_path, *args):
    return pexpect.spawn(sys.executable, ["-m", "fbcli", "--seed", "3", "--user", "tty", *args],
                         env=_env(tmp_path), cwd=str(tmp_path), encoding="utf-8", timeout=90, dimensions=(24, 80))


def _leave(child, quit_line: str | None = None) -> None:
    """`quit_line` (else Ctrl-D) says goodbye and the child ends with status 0."""
    try:
        if quit_line:
            child.sendline(quit_line)
        else:
            child.sendcontrol("d")
        child.expect("Bye.")
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0


def _help_then_goodbye(child) -> None:
    """The REPL still answers (help), then Ctrl-D says goodbye."""
    try:
        child.sendline("help")
        child.expect("Corrections")
        child.expect("fbcli>")
    except BaseException:
        child.close()
        raise
    _leave(child)


LONG = "put the screwdriver at the other end of the table"
ACCEPTED = r"\x1b\[\?2004l"                    # prompt-toolkit leaves bracketed paste: the line is taken


@pytest.mark.physical
def test_ctrl_c_during_a_command_stops_the_arm_and_nothing_is_learned(tmp_path):
    """A real SIGINT 0.15 s into the motion (of a real simulation), as the REPL handles a line."""
    import signal
    import threading

    from fbcli.modes.common import safe_handle
    from fbcli.modes.interrupt import Interrupts
    from fbcli.robot import Robot
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    robot = Robot(seed=0)
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(1), robot_factory=lambda: robot,
                user="int")
    try:
        assert safe_handle(s, "go home").ok
        threading.Timer(0.15, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        with Interrupts(lambda: s.robot_started) as guard:
            turn = safe_handle(s, LONG)
        assert guard.requested and not turn.ok
        assert turn.steps[-1].error == "stopped by the operator"
        assert robot.control.halted_at is not None and db.history("int") == []
        assert safe_handle(s, "show parameters").ok            # the session goes on
    finally:
        robot.close()
        db.close()


@pytest.mark.physical
@pytest.mark.skipif(not sys.stdin, reason="needs a pty")
def test_real_pseudo_terminal(tmp_path):
    """A command, help, Ctrl-C at the prompt (clears the line), Ctrl-D (says goodbye)."""
    child = _spawn(tmp_path)
    try:
        child.expect("fbcli>")
        child.sendline("put the cube in the middle of the table")
        child.expect("correct me")
        child.expect("fbcli>")
        child.send("put the cu")
        child.sendintr()                     # the half-typed line is dropped
        # every keystroke redraws the prompt, so a stale "fbcli>" may still be unread: let the
        # interrupt be handled and drain what was drawn before typing on (else "help" can join
        # the half-typed line when the machine is slow)
        child.expect(pexpect.TIMEOUT, timeout=1.5)
    except BaseException:
        child.close()
        raise
    _help_then_goodbye(child)


def test_interrupts_halt_the_motion_once_and_quit_on_a_second_press():
    import signal

    from fbcli.modes.interrupt import Interrupts

    class Ctl:
        on_step = None

    class Arm:
        control = Ctl()
        halts = 0

        def halt(self):
            self.halts += 1

    arm, now = Arm(), [0.0]
    guard = Interrupts(lambda: arm, clock=lambda: now[0])
    with guard:
        os.kill(os.getpid(), signal.SIGINT)
        assert guard.requested and arm.halts == 1
        arm.control.on_step()                # an instruction started after the Ctrl-C: halted too
        assert arm.halts == 2
        now[0] = 2.0
        os.kill(os.getpid(), signal.SIGINT)  # a second later: still only a stop
        now[0] = 2.5
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
    assert arm.control.on_step is None and signal.getsignal(signal.SIGINT) is signal.default_int_handler
    from fbcli.modes.interrupt import Cancelled
    with pytest.raises(Cancelled), Interrupts(lambda: None):     # no arm yet: the line is dropped
        os.kill(os.getpid(), signal.SIGINT)


def test_history_keeps_only_understood_lines_and_the_toolbar_labels_its_fields():
    from prompt_toolkit.history import InMemoryHistory
    h = repl.UnderstoodHistory(InMemoryHistory())
    h.append_string("put the cube on the shelf")
    h.keep()
    h.append_string("pur the cube")
    h.drop()
    assert h.get_strings() == ["put the cube on the shelf"]
    assert list(h.inner.load_history_strings()) == ["put the cube on the shelf"]
    assert "starting" in repl.toolbar_text(None)
    assert "arrancando" in repl.toolbar_text(None, lang="es")

    class S:
        @staticmethod
        def status():
            return {"user": "ana", "task": None, "model": None, "param": None, "value": None, "lang": None}
    assert repl.toolbar_text(S()).split("·")[0].strip() == "user: ana"

    class Busy:
        @staticmethod
        def status():
            return {"user": "ana", "task": "store", "model": "fuzzy-lr", "param": "place.x", "value": 0.925,
                    "lang": None}
    wide, narrow = repl.toolbar_text(Busy(), 100), repl.toolbar_text(Busy(), 50)
    assert wide == " user: ana · task: store · model: fuzzy-lr · value: place.x 0.925 "
    assert narrow == " ana · store · fuzzy-lr · place.x 0.925 " and len(narrow) <= 50     # the value is kept


def _pipe_session(tmp_path, user="pipe"):
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    robot = FakeRobot()
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(1), robot_factory=lambda: robot,
                user=user, shared_priors=False)
    return s, db, robot


def _run_piped_prompt(session, keys: str) -> str:
    """What the REPL printed for `keys`; it ended with status 0."""
    code, text = run_repl(session, keys)
    assert code == 0
    return text


def test_a_repl_run_leaves_the_sigint_handler_as_it_found_it(tmp_path, monkeypatch):
    """However the prompt and what it calls leave SIGINT (a prompt nested in a failed one left
    asyncio's no-op handler: the next Ctrl-C was lost), the run puts back the handler it found."""
    import signal

    def mine(signum, frame):
        raise KeyboardInterrupt
    s, db, robot = _pipe_session(tmp_path)
    parse = s.parse

    def leaky_parse(text):        # something the run calls installs a handler and never removes it
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        return parse(text)
    previous = signal.signal(signal.SIGINT, mine)
    try:
        _run_piped_prompt(s, "show parameters\r\x04")
        assert signal.getsignal(signal.SIGINT) is mine                 # a run that ends well
        monkeypatch.setattr(s, "parse", leaky_parse)
        _run_piped_prompt(s, "show parameters\r\x04")
        assert signal.getsignal(signal.SIGINT) is mine                 # and one whose callee leaked
    finally:
        signal.signal(signal.SIGINT, previous)
        robot.close()
        db.close()


def test_completion_of_a_session_that_failed_to_start_offers_nothing_and_raises_nothing():
    """The build's error raised in the completer reached prompt-toolkit's event loop: a traceback
    on the terminal, a "Press ENTER" prompt nested in the REPL's (which left SIGINT ignored)."""
    from fbcli.errors import TaskDBError

    def failed():
        raise TaskDBError("The simulation could not start.", "La simulación no pudo arrancar.")
    c = repl.GrammarCompleter(failed)
    assert list(c.get_completions(Document("put the scr"), None)) == []


def test_reset_all_at_the_prompt_asks_first_and_only_a_yes_forgets(tmp_path):
    s, db, robot = _pipe_session(tmp_path)
    try:
        for line in ("pick up the cube", "faster", "OK", "put the hammer on the shelf", "more to the left", "OK"):
            assert s.handle(line).ok
        learned = db.parameters("pipe")
        text = _run_piped_prompt(s, "reset all\rno\r" "reset all\r\r" "reinicia todo\rsí\r" "\x04")
        assert text.count("? Forget everything you taught me, pipe —") == 2
        assert text.count("Kept everything; nothing was reset.") == 2          # "no", then Enter alone
        assert "¿Olvido todo lo que me enseñaste, pipe:" in text
        assert "He olvidado todo lo que me enseñaste, pipe:" in text
        assert learned and db.parameters("pipe") == {}
        text = _run_piped_prompt(s, "undo\r" "reset all\rshow history\r" "\x04")   # an answer that is a line
        assert "Undid 'reinicia todo': what you taught me is back" in text
        assert db.parameters("pipe") == learned
        assert "Kept everything" in text and "History:" in text
    finally:
        robot.close()
        db.close()


@pytest.mark.parametrize("lang, env, first", [
    ("es", {}, "fbcli — habla con el PA-10. Prueba: pon el cubo"),
    ("auto", {"LC_ALL": "", "LC_MESSAGES": "", "LANG": "es_ES.UTF-8"}, "fbcli — habla con el PA-10"),
    ("auto", {"LC_ALL": "", "LC_MESSAGES": "", "LANG": "C.UTF-8"}, "fbcli — talk to the PA-10. Try:"),
    ("en", {"LANG": "es_ES.UTF-8"}, "fbcli — talk to the PA-10")])
def test_the_banner_and_the_goodbye_are_in_the_operators_language(tmp_path, monkeypatch, lang, env, first):
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    s, db, robot = _pipe_session(tmp_path)
    try:
        code, text = run_repl(s, "\x04", {"lang": lang}, width=200)
        assert code == 0
    finally:
        robot.close()
        db.close()
    assert text.startswith(first) and text.rstrip().endswith("Adiós." if "habla" in first else "Bye.")


class _CountingParser:
    """The session's parser, counting the lines it is asked to parse."""

    def __init__(self, inner):
        self.inner, self.parsed = inner, []

    def parse(self, text):
        self.parsed.append(text)
        return self.inner.parse(text)

    def __getattr__(self, name):
        return getattr(self.inner, name)


def test_the_prompt_parses_each_line_once(tmp_path):
    s, db, robot = _pipe_session(tmp_path)
    s.parser = _CountingParser(s.parser)
    try:
        text = _run_piped_prompt(s, "pick up the cube\rfaster\rfly to the moon\r?\rOK\rreset all\rno\r\x04")
        assert "Kept everything" in text and "Commands:" in text
        # one parse per line typed (Ctrl-D is "quit"); the confirmation's "no" is no line to parse
        assert s.parser.parsed == ["pick up the cube", "faster", "fly to the moon", "help", "OK", "reset all", "quit"]
        kinds = [e.kind for e in db.history("pipe", limit=10)]
        assert kinds.count("accuracy") == 1 and "approval" in kinds and "reset" not in kinds
    finally:
        robot.close()
        db.close()


# ------------------------------------------------------------------ real terminals, read as drawn
# A bootstrap that runs fbcli with the simulated arm moving against the wall clock (at RATE x real
# time), as a real arm would: a Ctrl-C sent while the arm moves then surely arrives mid-motion
# (the simulation alone finishes a 20 s motion in a fraction of a second). The REPL, the signals
# and the terminal are the real ones.
SLOW_ARM = ("import sys\nfrom fbcli.robot import robot\nbuild = robot.Robot.__init__\n"
            "def slow(self, *a, **k):\n    build(self, *a, **k)\n    self.set_realtime({rate})\n"
            "robot.Robot.__init__ = slow\nfrom fbcli.cli import main\nsys.exit(main())\n")


class Screen:
    """What a terminal of `cols` x `rows` shows of a child's output (pyte's emulator); pexpect
    feeds it as logfile_read."""

    def __init__(self, cols: int, rows: int):
        import pyte
        self.screen = pyte.Screen(cols, rows)
        self.stream = pyte.Stream(self.screen)

    def write(self, text: str) -> None:
        self.stream.feed(text)

    def flush(self) -> None:
        pass

    def lines(self) -> list[str]:
        return [line.rstrip() for line in self.screen.display]


def _spawn_screen(tmp_path, *args, cols=80, rows=24, rate=None):
    argv = ["-m", "fbcli"] if rate is None else ["-c", SLOW_ARM.format(rate=rate)]
    child = pexpect.spawn(sys.executable, [*argv, "--seed", "3", "--user", "tty", *args], env=_env(tmp_path),
                          cwd=str(tmp_path), encoding="utf-8", timeout=180, dimensions=(rows, cols))
    child.logfile_read = screen = Screen(cols, rows)
    screen.screen.write_process_input = child.send        # answers "where is the cursor?" (the toolbar needs it)
    return child, screen


def _wait_for(child, screen: Screen, text: str, timeout: float = 180) -> list[str]:
    """The screen once `text` is on it (prompt-toolkit redraws only the cells that change, so a
    toolbar is read from the screen, not from the stream); fails after `timeout` seconds."""
    import time
    end = time.monotonic() + timeout
    while not any(text in x for x in screen.lines()):
        if time.monotonic() > end:
            raise AssertionError(f"{text!r} was never shown: {screen.lines()}")
        try:
            child.read_nonblocking(100000, timeout=0.5)
        except pexpect.TIMEOUT:
            pass
    return screen.lines()


def _last_before_prompt(lines: list[str]) -> str:
    """The last non-blank line above the last prompt on the screen."""
    at = max(i for i, x in enumerate(lines) if x.startswith("fbcli>"))
    return next(x for x in reversed(lines[:at]) if x.strip())


@pytest.mark.physical
def test_ctrl_c_during_a_command_in_a_real_terminal_stops_it_and_the_repl_goes_on(tmp_path):
    """Issue 16 item 1: Ctrl-C while the arm moves stops it, says so, keeps the REPL (it quit with 130)."""
    child, screen = _spawn_screen(tmp_path, rate=1.0)
    try:
        child.expect("fbcli>")
        child.sendline("go home")
        child.expect("Back at the rest pose")
        child.expect("fbcli>")
        child.sendline(LONG)
        child.expect(r"moving \(Ctrl-C stops the arm\)")     # handled now, the arm in motion
        child.sendintr()
        child.expect(r"Press Ctrl-C again within a second to quit")
        child.expect(r"Stopped \(Ctrl-C\); nothing was learned from this run")
        child.expect("fbcli>")
        assert "stopped by the operator" in "\n".join(screen.lines())
        assert _last_before_prompt(screen.lines()).endswith("say 'repeat'.")
        child.expect(pexpect.TIMEOUT, timeout=1.5)           # a second Ctrl-C now would quit: let it pass
    except BaseException:
        child.close()
        raise
    _help_then_goodbye(child)
    db = TaskDB.open(str(tmp_path / "db.sqlite3"))
    try:
        assert db.history("tty") == []                      # nothing learned from the stopped run
    finally:
        db.close()


@pytest.mark.physical
def test_interactive_realtime_keeps_the_status_in_the_toolbar_and_the_answers_in_order(tmp_path):
    """Issue 16 item 6 at 100 x 40: the step in progress only in the toolbar (the last row), the
    prompt visible while the arm moves, a correction typed meanwhile answered after the command,
    plots as wide as the terminal, what to do next right above the prompt."""
    child, screen = _spawn_screen(tmp_path, "--realtime", "--rate", "2", cols=100, rows=40)
    try:
        child.expect("quit \\(Ctrl-D\\) to leave")
        child.expect("fbcli>")
        child.sendline("put the cube on the shelf")
        shown = _wait_for(child, screen, "▶ MOVE")          # the toolbar shows the motion ...
        assert shown[-1].lstrip().startswith("▶")            # ... in the last row only
        assert not any("▶" in x for x in shown[:-1])
        assert any(x.startswith("fbcli>") for x in shown[:-1])   # the prompt stays while it moves
        child.sendline("more slowly")
        _wait_for(child, screen, "heard: more slowly")
        _wait_for(child, screen, "Speed now")
        lines = _wait_for(child, screen, "idle — say a command")
        text = "\n".join(lines)
        assert text.index("Holding the cube on the shelf") < text.index("› more slowly") < text.index("Speed now")
        assert not any("▶" in x for x in lines)              # no stale status line left in the output
        assert _last_before_prompt(lines).startswith("Say OK to keep this")
        axes = [x for x in lines if "└──" in x]
        assert axes and max(len(x) for x in axes) > 60     # the plot uses the 100 columns
    except BaseException:
        child.close()
        raise
    _leave(child, "quit")


def test_a_repl_left_before_its_deferred_session_is_built_does_not_wait_for_ever(tmp_path, monkeypatch):
    """repl.run on a Deferred session without `notes`: the loop leaves (the prompt fails) while
    the session is still being built. Its last word waits for the migration notes, which nobody
    told before run's finally: it hung. Now the build's end tells them, so it ends once built."""
    import threading

    from fbcli.errors import FbcliError
    from fbcli.modes import repl as repl_mode
    failed = threading.Event()

    class FailingPrompt:
        history = None

        def prompt(self, *args):
            failed.set()
            raise FbcliError("The prompt broke.", "El prompt se rompió.")
    monkeypatch.setattr(repl_mode, "make_prompt", lambda *a, **k: FailingPrompt())
    made = []

    def build():                 # finishes only once the loop is on its way out
        failed.wait()
        made.append(_pipe_session(tmp_path))
        return made[0][0]
    try:                                        # the harness's guard: a hang fails, it does not block
        code, shown = run_repl_guarded(repl.Deferred(build), "", {"lang": "en"})
        assert code == 2 and "fbcli: The prompt broke." in shown
    finally:
        for s, db, robot in made:
            robot.close()
            db.close()


def test_interrupts_and_sigint_kept_put_back_a_sigint_handler_set_outside_python(tmp_path):
    """A SIGINT handler Python did not set (an embedding program's, a C library's: here SIG_IGN set
    through the C API behind Python's back) is put back by Interrupts and by sigint_kept, as the
    system's handler: restoring only what signal.getsignal names put Python's in its place."""
    import signal
    from ctypes import c_int, c_void_p, pythonapi

    from fbcli.modes.interrupt import Interrupts, sigint_kept
    get, put = pythonapi.PyOS_getsig, pythonapi.PyOS_setsig
    get.restype, get.argtypes = c_void_p, (c_int,)
    put.restype, put.argtypes = c_void_p, (c_int, c_void_p)
    ignore = int(signal.SIG_IGN)
    python_side, native = signal.getsignal(signal.SIGINT), get(signal.SIGINT)
    try:
        put(signal.SIGINT, ignore)                       # Python's table still names its own handler
        with Interrupts(lambda: None):
            assert signal.getsignal(signal.SIGINT) not in (python_side, signal.SIG_IGN)   # the line's own
        assert get(signal.SIGINT) == ignore
        with sigint_kept():
            signal.signal(signal.SIGINT, signal.default_int_handler)
        assert get(signal.SIGINT) == ignore
    finally:
        signal.signal(signal.SIGINT, python_side)
        put(signal.SIGINT, native)


def test_an_escape_code_typed_at_the_prompt_is_no_traceback(tmp_path, capsys):
    """ESC [ 31 m (a colour code, pasted) looks like a mouse report to prompt-toolkit, whose
    handler raised: "Unhandled exception in event loop", a traceback, "Press ENTER to continue"
    (which then ate the next line). Now it is nothing; the line goes on as typed."""
    s, db, robot = _pipe_session(tmp_path)
    try:
        code, text = run_repl_guarded(s, "\x1b[31mred\r" "\x1b[<1;2Mhelp\r" "\x1b[9;9;9;9Mshow history\r" "\x04",
                                      timeout=60)       # before: it waited at "Press ENTER" for ever
    finally:
        robot.close()
        db.close()
    out = capsys.readouterr()
    assert code == 0 and "Traceback" not in out.out + out.err + text and "Press ENTER" not in out.out + out.err
    assert "I did not understand 'red'" in text and "Commands:" in text and "History:" in text



def test_the_moving_note_is_wrapped_to_a_narrow_terminal_and_erased_whole(tmp_path):
    """At 40 columns "… starting the simulation (Ctrl-C cancels)" was one line, cut off by the
    terminal; now it is wrapped, and every line of it is erased when the answer comes."""
    import io
    import re

    from prompt_toolkit.application import create_app_session
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput
    from rich.console import Console

    from fbcli.modes import repl as repl_mode

    s, db, robot = _pipe_session(tmp_path)
    buf = io.StringIO()
    try:
        with create_pipe_input() as inp:
            console = Console(file=buf, width=40, force_terminal=True, no_color=True)
            inp.send_text("pick up the cube\r\x04")
            with create_app_session(input=inp, output=DummyOutput()):
                assert repl_mode.run(s, {"ascii": False}, input=inp, output=DummyOutput(), console=console) == 0
    finally:
        robot.close()
        db.close()
    raw = buf.getvalue()
    start = raw.index("… starting")
    end = raw.index(repl_mode.ERASE_LINE_ABOVE, start)
    note = [re.sub(r"\x1b\[[0-9;]*m", "", ln) for ln in raw[start:end].splitlines()]
    assert " ".join(ln.strip() for ln in note) == "… starting the simulation (Ctrl-C cancels)"
    assert len(note) == 2 and all(len(ln) <= 40 for ln in note), note
    assert raw[end:].startswith(repl_mode.ERASE_LINE_ABOVE * 2)
