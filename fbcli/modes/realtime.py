"""`--realtime`: the arm moves while you talk — the piped timeline or the live prompt (fbcli/realtime)."""
from __future__ import annotations

from typing import IO

from fbcli import realtime


def run(session, opts: dict, args, stdin: IO[str], stdout: IO[str]) -> int:
    return realtime.run(session, opts, args, stdin, stdout)
