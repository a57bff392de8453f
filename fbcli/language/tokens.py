"""Words and punctuation of an utterance, for the readings (readings.py) that rework it before a parse."""
from __future__ import annotations

import re
import unicodedata

from fbcli.language.normalise import apostrophes

# a number with its decimals (2,5 / 2.5), a word (apostrophes inside: that's, pa'l), else one mark
_TOKEN = re.compile(r"\d+(?:[.,]\d+)+|\w+(?:'\w+)*|\.\.+|\S")


def tokenise(text: str) -> list[str]:
    """`text` (NFC, apostrophes made plain) as words and single punctuation marks ("..." is one)."""
    return _TOKEN.findall(apostrophes(text))


def is_word(tok: str) -> bool:
    return tok[:1].isalnum()


def fold(word: str) -> str:
    """Lower case without accents: how the readings' lists are matched ("Tío" = "tio")."""
    return "".join(c for c in unicodedata.normalize("NFD", word.lower()) if not unicodedata.combining(c))


def join(tokens: list[str]) -> str:
    """The tokens as one text again (marks spaced apart: the parser blanks them anyway)."""
    return " ".join(tokens)


def match_at(tokens: list[str], i: int, phrases: dict[int, set[tuple[str, ...]]]) -> int:
    """The length (in tokens) of the longest phrase of `phrases` (by length: folded word tuples)
    that starts at tokens[i]; 0 if none. Phrases are words only: a mark ends them."""
    for n in sorted(phrases, reverse=True):
        seg = tokens[i:i + n]
        if len(seg) == n and all(is_word(t) for t in seg) and tuple(fold(t) for t in seg) in phrases[n]:
            return n
    return 0


def match_before(tokens: list[str], j: int, phrases: dict[int, set[tuple[str, ...]]]) -> int:
    """The length of the longest phrase of `phrases` that ends just before tokens[j]; 0 if none."""
    for n in sorted(phrases, reverse=True):
        if j - n < 0:
            continue
        seg = tokens[j - n:j]
        if all(is_word(t) for t in seg) and tuple(fold(t) for t in seg) in phrases[n]:
            return n
    return 0


def phrase_index(phrases) -> dict[int, set[tuple[str, ...]]]:
    """Phrases ("okay so", "tío") as folded word tuples grouped by length, for match_at / match_before."""
    out: dict[int, set[tuple[str, ...]]] = {}
    for p in phrases:
        key = tuple(fold(w) for w in tokenise(p) if is_word(w))
        if key:
            out.setdefault(len(key), set()).add(key)
    return out
