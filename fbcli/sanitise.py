"""Text that came from outside, made safe to print: control characters shown, never sent to the terminal.

Input lines, user names, utterances read back from the database or an import file, heard speech
and file names can hold ESC sequences (clear the screen, retitle the window, fake a prompt),
BEL, backspaces, carriage returns or bidirectional overrides. `visible` replaces each with a
printable spelling, so what is shown is what was given and the terminal does nothing it was
not told to by fbcli itself.
"""
from __future__ import annotations

import json
import math
import re

# C0 controls (but tab and newline, kept by `visible(..., lines=True)`), DEL, C1 controls, and the
# format characters that reorder or hide text (bidi embeddings/overrides/isolates, LRM/RLM, ALM,
# zero-width joiners and spaces, line/paragraph separators, BOM).
_UNSAFE = re.compile(r"[\x00-\x1f\x7f-\x9f\u061c\u200b-\u200f\u2028-\u202e\u2060-\u2069\ufeff\ufff9-\ufffb]")
_UNSAFE_BUT_LINES = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u061c\u200b-\u200f\u2028-\u202e\u2060-\u2069"
                               r"\ufeff\ufff9-\ufffb]")


def _spell(m: re.Match) -> str:
    c = ord(m.group(0))
    if c < 0x20:
        return "^" + chr(c + 0x40)          # caret notation, as `cat -v` shows it: ESC -> ^[, BEL -> ^G
    if c == 0x7f:
        return "^?"
    return f"<U+{c:04X}>"


def visible(text: object, *, lines: bool = False) -> str:
    """`text` with every control or reordering character spelt out (ESC as ^[, U+202E as <U+202E>).

    With `lines`, newlines and tabs stay (a block of fbcli's own lines around outside text).
    """
    s = text if isinstance(text, str) else str(text)
    return (_UNSAFE_BUT_LINES if lines else _UNSAFE).sub(_spell, s)


def has_unsafe(text: str) -> bool:
    """Whether `visible` would change `text` (for checks and tests)."""
    return _UNSAFE.search(text) is not None


# Characters JSON leaves raw (json.dumps escapes only C0, quote and backslash): DEL, C1 and the
# reordering ones above. Inside a JSON string a \uXXXX escape is the same text, so a Turn JSON or
# an export shown on a terminal cannot drive it, and a program reading it gets the same data.
_JSON_RAW = re.compile(r"[\x7f-\x9f\u061c\u200b-\u200f\u2028-\u202e\u2060-\u2069\ufeff\ufff9-\ufffb]")


class NotFiniteError(ValueError):
    """A document to be written holds NaN or an infinity (not JSON; never stored or printed)."""


def finite_or_null(obj):
    """`obj` (JSON-able) with every NaN or infinite float replaced by None (for a Turn JSON line)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite_or_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite_or_null(v) for v in obj]
    return obj


def json_text(obj, *, ensure_ascii: bool = False, indent: int | None = None) -> str:
    """`obj` as strict JSON (NotFiniteError for NaN or an infinity), with DEL, C1 and reordering
    characters written as \\u escapes."""
    try:
        text = json.dumps(obj, ensure_ascii=ensure_ascii, indent=indent, allow_nan=False)
    except ValueError as exc:
        if "compliant" in str(exc):          # json's "Out of range float values are not JSON compliant"
            raise NotFiniteError(str(exc)) from None
        raise
    return text if ensure_ascii else _JSON_RAW.sub(lambda m: f"\\u{ord(m.group(0)):04x}", text)
