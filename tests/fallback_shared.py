"""What the language tests share (fallback, readings, paraphrase classes): the candidate a failed
parse offers, and the checks that an utterance is read as a sentence of the grammar or never acted on."""
from __future__ import annotations

import pytest

from fbcli.language import ParseError


def offered(parser, text):
    """The candidate `parser.parse(text)` offers (None: refused); the parse must fail."""
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    return e.value.candidate


def assert_asks(parser, typed, proposed):
    """`typed` fails and is asked about as `proposed`, a sentence of the grammar with that intent."""
    c = offered(parser, typed)
    assert c is not None and c.text == proposed and parser.parse_exact(c.text) == c.intent
    return c


def assert_asks_or_understands(parser, typed, proposed):
    """The meaning of `proposed`: asked about, or (session 6) understood exactly by a reading of
    `typed` (fbcli/language/readings.py: repairs, frames, edge material; tests/test_readings.py)."""
    want = parser.parse_exact(proposed)
    try:
        got = parser.parse(typed)
    except ParseError as e:
        c = e.candidate
        assert c is not None and c.intent == want and parser.parse_exact(c.text) == c.intent
        return
    assert got == want


def assert_same(parser, typed, meant):
    """`typed` parses exactly, to what the in-grammar `meant` means (its lang included)."""
    assert parser.parse(typed) == parser.parse_exact(meant), typed


def assert_never_acts(parser, said):
    """`said` is never acted on: no exact intent (it may be asked about)."""
    with pytest.raises(ParseError):
        parser.parse(said)
