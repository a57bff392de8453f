"""What every front end shares: reading lines, echoing them, handling them safely, writing output."""
from __future__ import annotations

import os
import traceback
from dataclasses import replace
from typing import IO, Callable, Iterable, Iterator

from fbcli.messages import say
from fbcli.render import Style, echo, render_turn, to_ascii
from fbcli.sanitise import visible
from fbcli.table_map import scene_view
from fbcli.turn import Turn

# Words a newcomer types that are not in the grammar but have one obvious meaning here.
ALIASES = {"?": "help", "h": "help", "exit()": "quit", "quit()": "quit"}
CLEAR_WORDS = {"clear": "en", "cls": "en", "limpia": "es", "borra la pantalla": "es"}


def script_lines(stream: IO[str]) -> Iterator[str]:
    """The utterances of a script: stripped, blank lines and `#` comments skipped."""
    for raw in iter(stream.readline, ""):
        line = raw.strip()
        if line and not line.startswith("#"):
            yield line


def given_lines(lines: Iterable[str]) -> Iterator[str]:
    """One-shot lines (`-c TEXT`), stripped, blank ones skipped."""
    for raw in lines:
        line = raw.strip()
        if line:
            yield line


def alias(text: str) -> str:
    """`?` is help, and so on (ALIASES); anything else as typed."""
    return ALIASES.get(text.strip().lower(), text)


def is_clear(text: str) -> bool:
    return text.strip().lower() in CLEAR_WORDS


def clear_lang(text: str) -> str | None:
    """The language of a clear-the-screen word ("limpia": "es"), None if it is none."""
    return CLEAR_WORDS.get(text.strip().lower())


def clear_turn(session, line: str) -> Turn | None:
    """The answer to a clear-the-screen word off the interactive prompt, where there is no screen
    to clear: ok, saying so in the word's language (or --lang); None for any other line."""
    if not is_clear(line):
        return None
    language = getattr(session, "language", None)
    lang = language("es" if clear_lang(line) == "es" else None) if callable(language) else "en"
    return Turn(input=line, ok=True, message=say("clear_piped", lang), lang=lang)


def as_typed(turn: Turn, line: str) -> Turn:
    """`turn` with `input` as the user typed `line`; an alias ("?") keeps what it stood for in
    `expanded` ("help")."""
    expanded = alias(line)
    if turn.input == line and expanded == line:
        return turn
    return replace(turn, input=line, expanded=expanded if expanded != line else turn.expanded)


def safe_handle(session, line: str, intent=None, *, parsed=None) -> Turn:
    """session.handle(line) — session.act(intent, line) when the front end has decided to act on
    `intent` (parsed from `line`); session.handle(line, parsed) when it has only parsed the line
    (`parsed`: the Intent or the ParseError of parse(alias(line)), so it is not parsed twice) —
    with a last net: an internal failure becomes an error turn, not a traceback."""
    lang = _lang(session)
    if intent is not None:
        return as_typed(_safely(line, lambda: session.act(intent, line), lang), line)
    if parsed is None:                  # handle(text) alone: what every session-like object takes
        return as_typed(_safely(line, lambda: session.handle(alias(line)), lang), line)
    return as_typed(_safely(line, lambda: session.handle(alias(line), parsed), lang), line)


def safe_advance(session, line: str, between: Callable[[], None]) -> Turn:
    """safe_handle(session, line) with the front end driving the motion: session.begin(line)
    advanced one simulated step at a time, `between()` called after each (fbcli/stepwise.py)."""
    return as_typed(_safely(line, lambda: session.begin(alias(line)).run(between), _lang(session)), line)


def _lang(session) -> str:
    """The language the session answers in before it has read the line (a session-like object
    without one: English)."""
    language = getattr(session, "language", None)
    return language() if callable(language) else "en"


def internal_error(exc: BaseException, lang: str, key: str = "internal_error") -> str:
    """What a user reads when fbcli itself failed: in `lang`, the failure named once, no traceback
    (FBCLI_DEBUG=1 prints one)."""
    if os.environ.get("FBCLI_DEBUG"):
        traceback.print_exception(exc)
    return say(key, lang, what=visible(f"{type(exc).__name__}: {exc}"))


def _safely(line: str, answer: Callable[[], Turn], lang: str = "en") -> Turn:
    try:
        return answer()
    except Exception as exc:  # noqa: BLE001 - the front end's duty is to never show a traceback
        msg = internal_error(exc, lang)
        return Turn(input=line, ok=False, message=msg, error=msg, lang=lang)


def scene_of(session, style: Style):
    """The table map's view of the session now, when plots are on (else None)."""
    if style.plots == "none":
        return None
    return scene_view(session)


def turn_lines(session, turn: Turn, style: Style) -> list[str]:
    """The rendering of one turn of `session` (with the map of its table)."""
    return render_turn(turn, style, scene=scene_of(session, style) if turn.ok else None)


def write_lines(stream: IO[str], lines: Iterable[str], style: Style) -> None:
    """The one output point of the text front ends: plain ASCII where the output needs it."""
    for out in lines:
        stream.write((to_ascii(out) if style.ascii else out) + "\n")
    stream.flush()


def answer(session, line: str, style: Style, stream: IO[str]) -> Turn:
    """Echo `line`, handle it, print its turn and a blank line; the turn."""
    turn = safe_handle(session, line)
    write_lines(stream, [*echo(line, style), *turn_lines(session, turn, style), ""], style)
    return turn
