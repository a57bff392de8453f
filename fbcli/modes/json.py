"""`--json`: one Turn JSON object per input line, flushed at once (a coprocess can drive fbcli)."""
from __future__ import annotations

from typing import IO, Iterable

from fbcli.modes.common import safe_handle
from fbcli.render import can_encode
from fbcli.sanitise import finite_or_null, json_text


def run(session, lines: Iterable[str], stdout: IO[str]) -> int:
    escape = not can_encode(stdout)          # \u escapes where the output cannot take UTF-8
    for line in lines:
        turn = safe_handle(session, line)
        stdout.write(json_text(finite_or_null(turn.to_json()), ensure_ascii=escape) + "\n")
        stdout.flush()
        if turn.quit:
            break
    return 0
