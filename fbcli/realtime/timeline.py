"""Timed script lines for piped `--realtime`: `@T text` is said T simulated seconds after
the last untimed line started; untimed lines are handled one after the other as usual."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import IO, Iterable, Iterator

_TIMED = re.compile(r"@\s*(\d+(?:[.,]\d*)?|[.,]\d+)\s*s?\s+(\S.*)$")     # «@0,8»: a decimal comma too


@dataclass(frozen=True)
class Line:
    """One script line: its text, and `at` (seconds after the last untimed line) if timed."""

    index: int
    text: str
    at: float | None = None
    error: tuple[str, str] | None = None     # (English, Spanish) when an `@` line is malformed

    @property
    def timed(self) -> bool:
        return self.at is not None or self.error is not None


def parse_line(index: int, raw: str) -> Line:
    """`@0.8 much more slowly` (or «@0,8 …») -> Line(at=0.8, text="much more slowly"); other lines as they are."""
    line = raw.strip()
    if not line.startswith("@"):
        return Line(index, line)
    m = _TIMED.match(line)
    if m is None:
        return Line(index, line, error=(
            "A timed line is '@SECONDS utterance', for example '@0.8 more slowly'.",
            "Una línea con tiempo es «@SEGUNDOS frase», por ejemplo «@0,8 más despacio»."))
    return Line(index, m.group(2).strip(), at=float(m.group(1).replace(",", ".")))


def script(stream: IO[str]) -> Iterator[Line]:
    """The lines of a script, stripped; blank lines and `#` comments skipped."""
    index = 0
    for raw in iter(stream.readline, ""):
        text = raw.strip()
        if text and not text.startswith("#"):
            yield parse_line(index, text)
            index += 1


def groups(lines: Iterable[Line]) -> Iterator[tuple[Line | None, list[Line]]]:
    """(untimed line, the timed lines after it) — read up to the next untimed line, which may
    be needed by the timeline of the one before. Timed lines before any untimed one: (None, [...])."""
    head: Line | None = None
    timed: list[Line] = []
    for line in lines:
        if line.timed:
            timed.append(line)
            continue
        if head is not None or timed:
            yield head, timed
        head, timed = line, []
    if head is not None or timed:
        yield head, timed
