"""`--json`: one Turn JSON object per input line, flushed at once (a coprocess can drive fbcli)."""
from __future__ import annotations

from typing import IO, Iterable

from fbcli.modes.common import clear_turn, safe_handle
from fbcli.render import can_encode
from fbcli.sanitise import finite_or_null, json_text


def run(session, lines: Iterable[str], stdout: IO[str], *, strict: bool = False) -> int:
    """One Turn JSON line per input line; 1 if --strict stopped at a turn that is not ok (as text mode)."""
    escape = not can_encode(stdout)          # \u escapes where the output cannot take UTF-8
    for line in lines:
        turn = clear_turn(session, line) or safe_handle(session, line)
        stdout.write(json_text(finite_or_null(turn.to_json()), ensure_ascii=escape) + "\n")
        stdout.flush()
        if turn.quit:
            break
        if strict and not turn.ok:
            return 1
    return 0
