"""The one width rule and word wrapping: every line a person sees fits the width.

Lines are wrapped at word boundaries with a hanging indent (the line's own indent plus two,
or, for a "Label:   text" line, the column where its text starts); a word longer than the
width is the only thing ever broken.
"""
from __future__ import annotations

import os
import re
import shutil
import textwrap

PIPED_WIDTH = 80
MIN_WIDTH = 30
_LABEL = re.compile(r"^(\s*[^\s:'«]{1,14}:\s+)\S")
SEPARATOR = " · "
_GLUE = "\x1f"                       # holds a " · "-separated phrase together while wrapping


def output_width(stream=None, environ=None) -> int:
    """$COLUMNS if set, else the terminal's width when `stream` is one, else 80 (piped)."""
    environ = os.environ if environ is None else environ
    raw = (environ.get("COLUMNS") or "").strip()
    if raw.isdigit() and int(raw) > 0:
        return max(MIN_WIDTH, int(raw))
    try:
        if stream is not None and stream.isatty():
            return max(MIN_WIDTH, shutil.get_terminal_size((PIPED_WIDTH, 24)).columns)
    except (AttributeError, ValueError, OSError):
        pass
    return PIPED_WIDTH


def hanging_indent(line: str) -> str:
    """The indent of a line's continuation lines."""
    m = _LABEL.match(line)
    if m and len(m.group(1)) <= 24:
        return " " * len(m.group(1))
    lead = len(line) - len(line.lstrip(" "))
    return " " * (lead + 2)


def wrap(line: str, width: int) -> list[str]:
    """`line` as lines of at most `width` characters, broken between words."""
    if len(line) <= width:
        return [line]
    lead = line[:len(line) - len(line.lstrip(" "))]
    rest = hanging_indent(line)
    if len(rest) > width // 2:
        rest = lead + "  " if len(lead) + 2 <= width // 2 else ""
    w = textwrap.TextWrapper(width=width, initial_indent=lead, subsequent_indent=rest,
                             break_on_hyphens=False, break_long_words=True, drop_whitespace=True)
    body = line.strip()
    phrases = body.split(SEPARATOR)
    if len(phrases) > 1 and all(len(p) + 2 <= width - len(rest) for p in phrases[1:]):
        head, *tail = phrases            # a list "a · b · c" breaks between its phrases
        body = head + "".join(_GLUE + "· " + p.replace(" ", _GLUE) for p in tail)   # break after a "·"
    return [ln.replace(_GLUE, " ") for ln in w.wrap(body)] or [line[:width]]


def fit(lines, width: int) -> list[str]:
    """Every line of `lines` wrapped to `width`."""
    out: list[str] = []
    for line in lines:
        out.extend(wrap(line.rstrip(), width))
    return out
