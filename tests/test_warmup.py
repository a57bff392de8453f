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
