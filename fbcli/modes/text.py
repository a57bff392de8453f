"""Piped scripts (one utterance a line) and one-shot `-c` lines, answered as text."""
from __future__ import annotations

from typing import IO, Iterable

from fbcli.modes.common import answer, clear_turn, echo, write_lines
from fbcli.render import Style
from fbcli.wrap import fit


def run(session, lines: Iterable[str], stdout: IO[str], style: Style, *, strict: bool = False) -> int:
    """Echo each utterance after a prompt marker and print its rendering; 1 if --strict stopped it."""
    for line in lines:
        cleared = clear_turn(session, line)      # only a terminal has a screen to clear
        if cleared is not None:
            write_lines(stdout, [*echo(line, style), *fit(["  " + cleared.message], style.width), ""], style)
            continue
        turn = answer(session, line, style, stdout)
        if turn.quit:
            break
        if strict and not turn.ok:
            return 1
    return 0
