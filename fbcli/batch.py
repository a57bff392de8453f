"""Piped front ends: a script of utterances, one a line, answered as text or as Turn JSON."""
from __future__ import annotations

import os
import traceback
from typing import IO

from fbcli.render import Style, can_encode, render_turn, to_ascii
from fbcli.sanitise import finite_or_null, json_text, visible
from fbcli.turn import Turn


def script_lines(stream: IO[str]):
    """The utterances of a script: stripped, blank lines and `#` comments skipped."""
    for raw in iter(stream.readline, ""):
        line = raw.strip()
        if line and not line.startswith("#"):
            yield line


def safe_handle(session, line: str, intent=None) -> Turn:
    """session.handle(line) — or session.act(intent, line) when the front end has parsed `line`
    already — with a last net: an internal failure becomes an error turn, not a traceback."""
    try:
        return session.handle(line) if intent is None else session.act(intent, line)
    except Exception as exc:  # noqa: BLE001 - the front end's duty is to never show a traceback
        if os.environ.get("FBCLI_DEBUG"):
            traceback.print_exc()
        msg = f"internal error: {type(exc).__name__}: {exc}"
        return Turn(input=line, ok=False, message=msg, error=msg)


def run_text(session, stdin: IO[str], stdout: IO[str], *, strict: bool = False, ascii: bool = False) -> int:
    """Echo each utterance after a prompt marker and print its rendering."""
    width = int(os.environ.get("COLUMNS", "80") or 80)
    style = Style(width=width, ascii=ascii)
    marker = ">" if ascii else "›"
    for line in script_lines(stdin):
        turn = safe_handle(session, line)
        lines = [f"{marker} {visible(line)}", *render_turn(turn, style)]
        for out in lines:
            stdout.write((to_ascii(out) if ascii else out) + "\n")
        stdout.write("\n")
        stdout.flush()
        if turn.quit:
            break
        if strict and not turn.ok:
            return 1
    return 0


def run_json(session, stdin: IO[str], stdout: IO[str]) -> int:
    """One Turn JSON object per input line, flushed at once (a coprocess can drive fbcli)."""
    escape = not can_encode(stdout)          # \u escapes where the output cannot take UTF-8
    for line in script_lines(stdin):
        turn = safe_handle(session, line)
        stdout.write(json_text(finite_or_null(turn.to_json()), ensure_ascii=escape) + "\n")
        stdout.flush()
        if turn.quit:
            break
    return 0
