"""Close spellings: the one rule for "did you mean …?" on a misspelt word and the fallback's spelling step.

A word is close to a spelling of the grammar when difflib's ratio reaches `CUTOFF`, or
`SHORT_CUTOFF` for words of up to four letters (one letter off a short word is often another
word: "clear" is not "closer", "lef" is "left"). Words under three letters and numbers have none.
A typing slip adds or drops a letter or two, not a syllable: a spelling whose length differs from
the word's by more than `MAX_LENGTH_GAP` (or a quarter of the word, if more) is not close
(«almorzaste» is not "almost", though difflib's ratio is 0.75).
"""
from __future__ import annotations

import difflib
import re

CUTOFF = 0.75
SHORT_CUTOFF = 0.85
SHORT = 4
MIN_LETTERS = 3
MAX_LENGTH_GAP = 2
COST = 1.2              # × (1 - ratio): what a close misspelling costs in the fallback's search
_NUMBER = re.compile(r"\d+(?:[.,]\d+)?$")


def close(word: str, spellings, n: int = 4) -> list[tuple[str, float]]:
    """Up to `n` (spelling, ratio) of `spellings` close to `word` (lower case), closest first."""
    low = word.lower()
    if len(low) < MIN_LETTERS or _NUMBER.match(low):
        return []
    cutoff = CUTOFF if len(low) > SHORT else SHORT_CUTOFF
    out = []
    gap = max(MAX_LENGTH_GAP, len(low) // 4)
    for s in difflib.get_close_matches(low, spellings, n=n, cutoff=cutoff):
        if s != low and abs(len(s) - len(low)) <= gap:
            out.append((s, difflib.SequenceMatcher(None, low, s).ratio()))
    return out


def cost(ratio: float) -> float:
    """The fallback's cost of reading a word as a spelling this close to it."""
    return COST * (1.0 - ratio)


def distance(typed: str, fixed: str) -> float:
    """What reading `typed` as `fixed` (the same utterance with misspelt words put right) costs."""
    a, b = typed.lower().split(), fixed.lower().split()
    total = 0.0
    for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, a, b, autojunk=False).get_opcodes():
        if tag != "equal":
            total += cost(difflib.SequenceMatcher(None, " ".join(a[i1:i2]), " ".join(b[j1:j2])).ratio())
    return total
