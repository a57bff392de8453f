"""Piped scripts (one utterance a line) and one-shot `-c` lines, answered as text."""
from __future__ import annotations

from typing import IO, Iterable

from fbcli.messages import say
from fbcli.modes.common import answer, echo, is_clear, write_lines
from fbcli.render import Style


def run(session, lines: Iterable[str], stdout: IO[str], style: Style, *, strict: bool = False) -> int:
    """Echo each utterance after a prompt marker and print its rendering; 1 if --strict stopped it."""
    for line in lines:
        if is_clear(line):                 # only a terminal has a screen to clear
            write_lines(stdout, [*echo(line, style), "  " + say("clear_piped", "en"), ""], style)
            continue
        turn = answer(session, line, style, stdout)
        if turn.quit:
            break
        if strict and not turn.ok:
            return 1
    return 0
