"""Clauses that say the same correction twice: a complaint and its remedy ("too fast, slower",
"too high, bring it down", «es demasiado rápido, más lento»), or the remedy said twice in other
words ("lower, very very much lower"). Each clause set apart by punctuation is parsed on its own;
when every one is a correction with a direction, and all name the same feedback, axis and direction,
the utterance is that correction, at the one level or amount any of them gives (a clause with no
hedge is level 3 and says nothing about the size). Two sizes ("a bit lower, a lot lower") or two
directions ("left, right") are no agreement: nothing is read, the fallback asks.
"""
from __future__ import annotations

from typing import Callable

from fbcli.language.intent import Correction, Intent
from fbcli.language.tokens import fold, is_word, join, tokenise

NO_HEDGE = 3


# a clause that turns its request round ("not so hard", "don't squeeze so hard", «no tan rápido», "go
# easy on it", "take it easy") has its form's level (2, build.NOT_SO), not a size the speaker gave
_TURNING = frozenset(fold(w) for w in "not don't dont no never nunca easy ease calma tranquilo".split())


def _turned(clause: str) -> bool:
    return any(fold(t) in _TURNING for t in tokenise(clause))


def clauses(text: str) -> list[str]:
    """The clauses of `text` set apart by punctuation (, ; . ! ? …), each as text; marks dropped."""
    out, cur = [], []
    for t in tokenise(text):
        if is_word(t) or t in ("%", "'") or t.isdigit():
            cur.append(t)
        elif cur and t not in ("'", "-"):
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return [join(c) for c in out]


def agreed(text: str, parse: Callable[[str], Intent | None]) -> Correction | None:
    """The one correction every clause of `text` says (above), or None. `parse(clause)`: its intent
    as an exact parse (readings included), or None."""
    parts = clauses(text)
    if len(parts) < 2:
        return None
    said: list[Correction] = []
    plain: list[Correction] = []          # the clauses whose level is a size said (not a turned form's)
    for part in parts:
        intent = parse(part)
        if not isinstance(intent, Correction) or intent.elliptical or intent.reverse or intent.direction is None:
            return None
        said.append(intent)
        if not _turned(part):
            plain.append(intent)
    if len({(c.feedback, c.axis, c.direction) for c in said}) != 1 or not plain:
        return None
    sized = {(c.level, c.amount) for c in plain if c.level != NO_HEDGE or c.amount is not None}
    if len(sized) > 1:
        return None
    pick = next((c for c in plain if (c.level, c.amount) in sized), plain[0])
    langs = {c.lang for c in said}
    return pick if len(langs) == 1 else None
