"""Piped scripts (one utterance a line) and one-shot `-c` lines, answered as text."""
from __future__ import annotations

from typing import IO, Iterable

from fbcli.messages import say
from fbcli.modes.common import answer, clear_lang, echo, is_clear, write_lines
from fbcli.render import Style
from fbcli.wrap import fit


def run(session, lines: Iterable[str], stdout: IO[str], style: Style, *, strict: bool = False) -> int:
    """Echo each utterance after a prompt marker and print its rendering; 1 if --strict stopped it."""
    for line in lines:
        if is_clear(line):                 # only a terminal has a screen to clear
            lang = session.language("es" if clear_lang(line) == "es" else None)
            write_lines(stdout, [*echo(line, style), *fit(["  " + say("clear_piped", lang)], style.width), ""],
                        style)
            continue
        turn = answer(session, line, style, stdout)
        if turn.quit:
            break
        if strict and not turn.ok:
            return 1
    return 0
