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


class Dispatch:
    """One compiled alternation, and per first character the alternation of the branches that
    may start with it (None: none may)."""

    __slots__ = ("whole", "by_char", "_branches", "_compile", "_flags")

    def __init__(self, compiled: Any, compile_: Any):
        self.whole = compiled
        self._compile = compile_
        self._flags = compiled.flags
        self.by_char: dict[str, Any] = {}
        branches = split_alternation(compiled.pattern)
        if branches is None or "|".join(branches) != compiled.pattern or \
                not all(b.startswith("(?P<") for b in branches):
            self._branches = None
            return
        tests: dict[str, Any] = {}
        self._branches = []
        for b in branches:
            src = first_char(b)
            if src is not None and src not in tests:
                try:
                    tests[src] = compile_(src, self._flags)
                except Exception:  # noqa: BLE001 - a test the compiler refuses: keep the branch always
                    tests[src] = None
            self._branches.append((b, tests.get(src) if src is not None else None))

    def pattern(self, ch: str):
        """The alternation to try at a position holding `ch` (None: no branch may match there)."""
        if self._branches is None or len(self.by_char) >= MAX_CHARS:
            return self.whole
        kept = [b for b, test in self._branches if test is None or test.fullmatch(ch)]
        if len(kept) == len(self._branches):
            mre = self.whole
        else:
            mre = self._compile("|".join(kept), self._flags) if kept else None
        self.by_char[ch] = mre
        return mre
