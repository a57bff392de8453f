"""Normalise an utterance for the grammar: width forms folded, NFC, blank punctuation, keep every character's position."""
from __future__ import annotations

import re

from fbcli.textfold import folded

MAX_CHARS = 500

# Blanked one-for-one, so positions in the normalised text are positions in the NFC input.
_BLANK = str.maketrans({c: " " for c in "¡¿!?;:\"“”„«»()[]{}…*/\\|_~^`´<>=+#@&$€£·•–—"})
_APOSTROPHES = str.maketrans({c: "'" for c in "’‘ʼ′"})
# "." and "," stay only as decimal separators (2.5 cm, 2,5 cm); "'" only inside a word (that's).
_LONE_MARKS = re.compile(r"(?<!\d)[.,]|[.,](?!\d)|(?<!\w)'|'(?!\w)")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u200b-\u200f\u2028\u2029\ufeff]")


def apostrophes(text: str) -> str:
    """`text` folded (above) with every apostrophe-like mark (’ ‘ ʼ ′) a plain "'", nothing else."""
    return folded(text).translate(_APOSTROPHES)


def normalise(text: str) -> str:
    """Fold `text` (width forms, NFC) and blank punctuation, fillers' commas and control characters.

    The result has exactly the length of ``folded(text)``: each removed
    mark becomes one space, so token positions can be quoted back from it. Case is kept (the
    grammar is case-insensitive, and a user's name keeps its casing).
    """
    s = apostrophes(text).translate(_BLANK)
    s = _CONTROL.sub(" ", s)
    return _LONE_MARKS.sub(" ", s)


def collapse(text: str) -> str:
    """Single-space `text` for quoting it back to a user."""
    return " ".join(text.split())
