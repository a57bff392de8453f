"""First-character dispatch for a scanner's alternation of (?P<TERMINAL>...) branches.

A state's alternation tries its branches in order and takes the first that matches. A branch
whose first character cannot be the character at the current position cannot match there, so
leaving it out changes nothing: `Dispatch.pattern(ch)` is the alternation of only the branches
that may start with `ch`, in their order, compiled on first use. A branch whose first character
this module cannot work out (a lookaround, an optional first atom ...) is kept for every `ch`.
The parse is the same; what it saves is the regex engine trying ~500 word branches at every
word and every space of an utterance (docs/benchmarks.md, issue 20).
"""
from __future__ import annotations

from typing import Any

MAX_CHARS = 128             # distinct first characters kept per alternation; beyond: the whole one
_META = set(".^$|()*+?{}[]\\")


def _class_end(p: str, i: int) -> int:
    """The index after the character class that starts at p[i] == "["; -1 if unterminated."""
    j = i + 1
    if j < len(p) and p[j] == "^":
        j += 1
    if j < len(p) and p[j] == "]":
        j += 1
    while j < len(p):
        c = p[j]
        if c == "\\":
            j += 2
            continue
        if c == "[":                    # a nested set (regex V1) or a POSIX class: not handled
            return -1
        if c == "]":
            return j + 1
        j += 1
    return -1


def _skip(p: str, j: int) -> int | None:
    """The index after the escape or character class at p[j] (-1 if unterminated); None otherwise."""
    if p[j] == "\\":
        return j + 2
    if p[j] == "[":
        return _class_end(p, j)
    return None


def _group_end(p: str, i: int) -> int:
    """The index after the group that opens at p[i] == "("; -1 if unbalanced."""
    depth, j = 0, i
    while 0 <= j < len(p):
        k = _skip(p, j)
        if k is not None:
            j = k
            continue
        if p[j] == "(":
            depth += 1
        elif p[j] == ")":
            depth -= 1
            if depth == 0:
                return j + 1
        j += 1
    return -1


def split_alternation(p: str) -> list[str] | None:
    """`p`'s top-level alternatives (None when `p` is not plainly balanced)."""
    out, start, j = [], 0, 0
    while j < len(p):
        k = _skip(p, j)
        if k is None and p[j] == "(":
            k = _group_end(p, j)
        if k is not None:
            if k < 0:
                return None
            j = k
            continue
        if p[j] == ")":
            return None
        if p[j] == "|":
            out.append(p[start:j])
            start = j + 1
        j += 1
    out.append(p[start:])
    return out


def _may_skip(p: str, j: int) -> bool:
    """Whether the atom ending before p[j] may match nothing (followed by ?, * or {…})."""
    return j < len(p) and p[j] in "?*{"


def first_char(branch: str, icase: bool = False) -> str | None:
    """A pattern matching exactly one character, which every match of `branch` starts with;
    None when that is not worked out (then any character may start it)."""
    if not branch:
        return None
    c = branch[0]
    if c == "(":
        end = _group_end(branch, 0)
        if end < 0 or _may_skip(branch, end):
            return None
        if branch.startswith("(?P<"):
            inner = branch[branch.find(">") + 1:end - 1]
        elif branch.startswith("(?i:"):
            inner, icase = branch[4:end - 1], True
        elif branch.startswith("(?:"):
            inner = branch[3:end - 1]
        elif branch.startswith("(?"):           # lookarounds, inline flags, conditionals
            return None
        else:
            inner = branch[1:end - 1]
        alts = split_alternation(inner)
        if not alts:
            return None
        firsts = [first_char(a, icase) for a in alts]
        if any(f is None for f in firsts):
            return None
        return firsts[0] if len(firsts) == 1 else "(?:" + "|".join(firsts) + ")"
    if c == "[":
        end = _class_end(branch, 0)
        atom = branch[:end] if end > 0 else None
    elif c == "\\":
        nxt = branch[1:2]
        atom = branch[:2] if nxt and (nxt in "dwsDWS" or not nxt.isalnum()) else None
        end = 2
    elif c in _META:
        return None
    else:
        atom, end = c, 1
    if atom is None or _may_skip(branch, end):
        return None
    return f"(?i:{atom})" if icase else atom


class Pieces:
    """The branches of every scanner's alternations and their first-character tests, shared.

    A cold build `add`s each compiled alternation (its branches and tests are kept once however
    many states use them); the cache keeps `branches`, `branch_test` and `tests`; a load makes
    Pieces from them and compiles nothing until a parse asks. Each alternation of branches is
    compiled once for every scanner that needs it; a test's answer for an ASCII character was
    worked out at the build (other characters compile the test).
    """

    def __init__(self, branches: list[str], branch_test: list[int], tests: list, compile_: Any):
        self.branches = branches
        self.branch_test = branch_test
        self.tests = tests                     # [pattern, flags, the ASCII characters it matches]
        self._compile = compile_
        self._ascii: list[frozenset | None] = [None] * len(tests)
        self._test_re: dict[int, Any] = {}
        self._alternations: dict[tuple, Any] = {}
        self._branch: dict[tuple[str, int], int] = {}
        self._test: dict[tuple[str, int], int] = {}

    @property
    def compiled(self) -> int:
        """How many alternations have been compiled so far."""
        return len(self._alternations)

    # -- the build: split compiled alternations into shared branches
    def _test_of(self, src: str | None, flags: int) -> int:
        if src is None:
            return -1
        if (src, flags) not in self._test:
            try:
                test = self._compile(src, flags)
            except Exception:  # noqa: BLE001 - a test the compiler refuses: keep the branch always
                self._test[src, flags] = -1
                return -1
            self._test[src, flags] = len(self.tests)
            self.tests.append([src, flags, "".join(c for c in map(chr, range(128)) if test.fullmatch(c))])
        return self._test[src, flags]

    def add(self, compiled: Any) -> list:
        """`compiled` as [[branch index], flags]; one branch (the whole) when it does not split plainly."""
        return self.add_pattern(compiled.pattern, int(compiled.flags))

    def add_pattern(self, pattern: str, flags: int) -> list:
        """An alternation given as its pattern text and flags (see `add`), compiled by nobody here."""
        parts = split_alternation(pattern)
        if parts is None or "|".join(parts) != pattern or not all(b.startswith("(?P<") for b in parts):
            parts, tests = [pattern], [-1]
        else:
            tests = [self._test_of(first_char(b), flags) for b in parts]
        ids = []
        for b, t in zip(parts, tests):
            if (b, flags) not in self._branch:     # a test depends on the flags: other flags, another piece
                self._branch[b, flags] = len(self.branches)
                self.branches.append(b)
                self.branch_test.append(t)
            ids.append(self._branch[b, flags])
        self._ascii = [None] * len(self.tests)
        return [ids, flags]

    # -- a parse
    def may_start(self, branch: int, ch: str) -> bool:
        """Whether branch `branch` may match text that starts with the character `ch`."""
        t = self.branch_test[branch]
        if t < 0:
            return True
        if ch < "\x80":
            s = self._ascii[t]
            if s is None:
                s = self._ascii[t] = frozenset(self.tests[t][2])
            return ch in s
        r = self._test_re.get(t)
        if r is None:
            r = self._test_re[t] = self._compile(self.tests[t][0], self.tests[t][1])
        return r.fullmatch(ch) is not None

    def alternation(self, ids: tuple, flags: int) -> Any:
        """The alternation of branches `ids`, in that order, compiled on first use."""
        m = self._alternations.get((ids, flags))
        if m is None:
            m = self._alternations[ids, flags] = self._compile("|".join(self.branches[i] for i in ids), flags)
        return m


class Dispatch:
    """One alternation (branch indices into shared Pieces), and per first character the
    alternation of the branches that may start with it (None: none may), each made on first use."""

    __slots__ = ("by_char", "_pieces", "_ids", "_flags")

    def __init__(self, pieces: Pieces, ids: tuple, flags: int):
        self.by_char: dict[str, Any] = {}
        self._pieces = pieces
        self._ids = tuple(ids)
        self._flags = flags

    @classmethod
    def of(cls, compiled: Any, compile_: Any) -> "Dispatch":
        """A Dispatch of one compiled alternation with Pieces of its own."""
        pieces = Pieces([], [], [], compile_)
        ids, flags = pieces.add(compiled)
        return cls(pieces, ids, flags)

    @property
    def whole(self) -> Any:
        """The whole alternation, compiled."""
        return self._pieces.alternation(self._ids, self._flags)

    @property
    def branches(self) -> list[str]:
        return [self._pieces.branches[i] for i in self._ids]

    def pattern(self, ch: str):
        """The alternation to try at a position holding `ch` (None: no branch may match there)."""
        if len(self.by_char) >= MAX_CHARS:
            return self.whole
        p = self._pieces
        kept = tuple(i for i in self._ids if p.may_start(i, ch))
        mre = self.by_char[ch] = p.alternation(kept, self._flags) if kept else None
        return mre
