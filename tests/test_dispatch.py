"""The lexer's first-character dispatch (fbcli/language/dispatch.py) finds what the whole alternation finds."""
from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fbcli.language import Parser
from fbcli.language.dispatch import Dispatch, first_char, split_alternation
from fbcli.language.lexer import Scanner

ODD = ["K", "ſ", "İ", "ı", "É", "é", "Ñ", "ß", "ﬁ", "µ", "-", "--", " ", "\t", "2.5", "3,5", "%", "'", "_",
       "Ω", "à", "Á", "ü", "\u00a0", "ｍ", "٣", "x", "Zz"]


@pytest.fixture(scope="module")
def scanners():
    p = Parser()
    lexer = p._grammar._lexer
    specs = sorted(set(lexer._state_scanner))
    return [(lexer.scanner(_state_of(lexer, i))) for i in specs], sorted(p.vocabulary())


def _state_of(lexer, scanner_index):
    return lexer._state_scanner.index(scanner_index)


def _whole(scanner: Scanner, text: str, pos: int):
    for mre in scanner._mres:
        m = mre.match(text, pos)
        if m:
            return m.group(0), m.lastgroup
    return None


def test_split_and_first_character():
    assert split_alternation("(?P<A>a|b)|(?P<B>[|)]x)|(?P<C>\\|)") == ["(?P<A>a|b)", "(?P<B>[|)]x)", "(?P<C>\\|)"]
    assert split_alternation("(?P<A>a") is None and split_alternation("a)b") is None
    assert first_char("(?P<A>(?i:put))") == "(?i:p)"
    assert first_char("(?P<A>(?:(?i:más)|(?i:mas))(?!\\w))") == "(?:(?i:m)|(?i:m))"
    assert first_char("(?P<N>\\d+(?:[.,]\\d+)?)") == "\\d"
    assert first_char("(?P<W>[\\s-]+)") == "[\\s-]"
    for unknown in ("(?P<A>a?b)", "(?P<A>(?<=x)b)", "(?P<A>.b)", "(?P<A>(?:a)*b)", "(?P<A>\\pLb)", ""):
        assert first_char(unknown) is None


def test_dispatch_keeps_the_order_and_only_what_may_start_here():
    d = Dispatch.of(re.compile("(?P<LONG>(?i:ab)c)|(?P<A>(?i:a))|(?P<X>x)|(?P<ANY>.)"), re.compile)
    assert d.pattern("A").pattern == "(?P<LONG>(?i:ab)c)|(?P<A>(?i:a))|(?P<ANY>.)"
    assert d.pattern("x").pattern == "(?P<X>x)|(?P<ANY>.)"
    assert d.pattern("q").pattern == "(?P<ANY>.)"
    assert Dispatch.of(re.compile("(?P<A>a)"), re.compile).pattern("b") is None
    assert Dispatch.of(re.compile("a|b"), re.compile).pattern("q").pattern == "a|b"    # not branches: the whole


def test_every_scanner_matches_every_word_as_the_whole_alternation(scanners):
    """Every state's scanner, at the start of every spelling of the grammar (and odd characters):
    the token (text and terminal) is the one the whole alternation finds."""
    found, words = scanners
    texts = words + [w.upper() + " x" for w in words[::7]] + [w.capitalize() + "s" for w in words[::5]] + ODD
    checked = 0
    for scanner in found:
        assert all(len(d.branches) > 1 or d.branches[0].startswith("(?P<") for d in scanner._dispatch)
        for text in texts:
            assert scanner.match(text, 0) == _whole(scanner, text, 0), (text, scanner)
            checked += 1
    assert checked > 100_000


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.data())
def test_random_text_at_random_positions(scanners, data):
    found, words = scanners
    scanner = data.draw(st.sampled_from(found))
    text = data.draw(st.one_of(st.text(min_size=1, max_size=12),
                               st.lists(st.sampled_from(words + ODD), min_size=1, max_size=3).map(" ".join)))
    pos = data.draw(st.integers(0, len(text) - 1))
    assert scanner.match(text, pos) == _whole(scanner, text, pos)
