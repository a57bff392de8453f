"""The contextual lexer: per parser state, the first of its terminals (in Lark's order) that matches.

Each state's scanner is made on first use from its cached spec; its alternations are compiled,
per first character, from branches all scanners share (dispatch.py), when a match needs them.
"""
from __future__ import annotations

from typing import Callable, Iterator

from fbcli.language.dispatch import Dispatch


class Token(str):
    """A matched word: the text, its terminal `type` and where it starts and ends in the input."""

    def __new__(cls, type_: str, value: str, start_pos: int, end_pos: int) -> "Token":
        tok = super().__new__(cls, value)
        tok.type = type_
        tok.value = value
        tok.start_pos = start_pos
        tok.end_pos = end_pos
        return tok

    def __repr__(self) -> str:
        return f"Token({self.type!r}, {self.value!r})"


class UnexpectedInput(Exception):
    """The input leaves the grammar at `pos`."""

    pos: int


class UnexpectedCharacters(UnexpectedInput):
    """No terminal of the current state matches at `pos_in_stream`."""

    def __init__(self, text: str, pos: int):
        super().__init__(f"no terminal matches at {pos}: {text[pos:pos + 20]!r}")
        self.pos = self.pos_in_stream = pos


class UnexpectedToken(UnexpectedInput):
    """`token` is not one the parser accepts in its state; `expected` are the terminals it does."""

    def __init__(self, token: Token, expected: set[str]):
        super().__init__(f"unexpected {token.type} {str(token)!r} at {token.start_pos}")
        self.token = token
        self.expected = expected
        self.pos = token.start_pos


class Scanner:
    """One state's terminals: alternations of (?P<TERMINAL>...) groups, tried in turn.

    Each alternation is tried through its first-character dispatch (dispatch.py: only the
    branches that may start with the character at `pos`; the same first match). `unless` maps a
    regex terminal to alternations of the plain words it also matches: a token whose whole text
    is one of them takes that word's type (Lark's keyword embedding). Nothing is compiled until
    a match needs it.
    """

    __slots__ = ("_unless", "_dispatch")

    def __init__(self, dispatch: list[Dispatch], unless: dict[str, list[Dispatch]]):
        self._dispatch = dispatch
        self._unless = unless

    @property
    def _mres(self) -> list:
        """The whole alternations, compiled (what the dispatch must agree with)."""
        return [d.whole for d in self._dispatch]

    def match(self, text: str, pos: int) -> tuple[str, str] | None:
        ch = text[pos]
        for d in self._dispatch:
            try:
                mre = d.by_char[ch]
            except KeyError:
                mre = d.pattern(ch)
            if mre is not None:
                m = mre.match(text, pos)
                if m:
                    return m.group(0), m.lastgroup
        return None

    def retype(self, type_: str, value: str) -> str:
        for d in self._unless.get(type_, ()):
            m = d.whole.fullmatch(value)
            if m:
                return m.lastgroup
        return type_


class ContextualLexer:
    """Tokens of `text`, each scanned with the scanner of the parser's state when it is asked for."""

    def __init__(self, state_scanner: list[int], make_scanner: Callable[[int], Scanner], ignore: frozenset[str]):
        self._state_scanner = state_scanner
        self._make = make_scanner
        self._scanners: dict[int, Scanner] = {}
        self._ignore = ignore

    def scanner(self, state: int) -> Scanner:
        i = self._state_scanner[state]
        s = self._scanners.get(i)
        if s is None:
            s = self._scanners[i] = self._make(i)
        return s

    def lex(self, text: str, position: Callable[[], int]) -> Iterator[Token]:
        pos, end, ignore = 0, len(text), self._ignore
        while pos < end:
            scanner = self.scanner(position())
            res = scanner.match(text, pos)
            if res is None:
                raise UnexpectedCharacters(text, pos)
            value, type_ = res
            start, pos = pos, pos + len(value)
            if type_ in ignore:
                continue
            yield Token(scanner.retype(type_, value), value, start, pos)
