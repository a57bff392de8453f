"""`--realtime`: the arm moves while you talk — the piped timeline or the live prompt (fbcli/realtime)."""
from __future__ import annotations

from typing import IO


def run(session, opts: dict, args, stdin: IO[str], stdout: IO[str]) -> int:
    from fbcli import realtime
    return realtime.run(session, opts, args, stdin, stdout)
