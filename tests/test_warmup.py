"""The background warm-up of the REPL's parser (fbcli/warmup.py, Parser.warm)."""
import threading

from fbcli.language.parser import Parser
from fbcli.warmup import COMMON, warm_parser


def test_warm_compiles_the_scanners_a_sentence_needs_and_changes_no_result():
    cold, warmed = Parser(), Parser()
    assert warmed.warm(["not so slowly"]) > 0
    assert warmed.warm(["not so slowly"]) == 0                  # nothing left to compile for it
    n = warmed._grammar.compiled_scanners
    assert warmed.parse("not so slowly") == cold.parse("not so slowly")
    assert warmed._grammar.compiled_scanners == n               # the parse itself compiled nothing


def test_warm_skips_what_does_not_parse():
    p = Parser()
    assert p.warm(["xyzzy plugh", "", "a little faster"]) > 0     # no error; what parses is warmed
    assert type(p.parse("OK")).__name__ == "Approval"      # and the parser works as before


def test_every_common_sentence_is_in_the_grammar():
    p = Parser()
    for text in COMMON:
        p.parse_exact(text)                                     # raises ParseError otherwise


def test_the_parser_warms_only_after_the_robot_is_built():
    p = Parser()
    built = threading.Event()
    before = p._grammar.compiled_scanners
    t = warm_parser(p, after=built.wait)
    assert t.daemon and t.is_alive()
    assert p._grammar.compiled_scanners == before               # still waiting for `after`
    built.set()
    t.join()
    assert p._grammar.compiled_scanners > before
    assert p.warm(COMMON) == 0                                   # all of COMMON is ready


def test_the_warm_up_pauses_while_the_arm_moves():
    p = Parser()
    moving = threading.Event()
    moving.set()
    looked = threading.Event()

    def busy():
        looked.set()
        return moving.is_set()
    before = p._grammar.compiled_scanners
    t = warm_parser(p, busy=busy)
    looked.wait()
    assert p._grammar.compiled_scanners == before               # nothing compiled while busy
    moving.clear()
    t.join()
    assert p.warm(COMMON) == 0


def test_the_repl_says_when_it_waits_for_a_line_and_the_warm_up_waits_for_that(tmp_path):
    """repl.run sets `at_prompt` only while it waits at the prompt; make_session's warm-up compiles
    nothing while it is clear (a first command typed at once does not share the GIL with it)."""
    import time

    import numpy as np
    from fake_robot import FakeRobot
    from repl_driver import run_repl

    from fbcli.dialogue import Session
    from fbcli.frontend import make_session
    from taskdb import TaskDB, load_library

    at_prompt = threading.Event()
    db, robot = TaskDB.open(str(tmp_path / "t.sqlite3")), FakeRobot()
    session = Session(db=db, library=load_library(), rng=np.random.default_rng(1), robot_factory=lambda: robot,
                      user="pipe")
    seen = []
    handle = session.handle
    session.handle = lambda text, *parsed: (seen.append(at_prompt.is_set()), handle(text, *parsed))[1]
    try:
        assert run_repl(session, "help\rshow\r\x04", {}, at_prompt=at_prompt)[0] == 0
    finally:
        robot.close()
        db.close()
    assert seen == [False, False, False] and not at_prompt.is_set()     # help, show, Ctrl-D's quit

    waiting = threading.Event()
    s = make_session({"db": str(tmp_path / "w.sqlite3"), "seed": 1, "gui": False, "user": "w", "family": None,
                      "rules": "adaptive", "lang": "en"}, warm=True, at_prompt=waiting)
    try:
        s.robot                                         # the background build is done: the warm-up may start
        before = s.parser._grammar.compiled_scanners
        time.sleep(0.3)
        assert s.parser._grammar.compiled_scanners == before      # not at the prompt: nothing compiled
        waiting.set()
        for _ in range(600):                            # the warm-up's own thread compiles now
            if s.parser._grammar.compiled_scanners > before:
                break
            time.sleep(0.05)
        assert s.parser._grammar.compiled_scanners > before
    finally:
        s.close()
        s.db.close()
