"""Piped front ends (kept for importers): the code lives in fbcli/modes/text.py and json.py."""
from __future__ import annotations

from typing import IO

from fbcli.modes import json as json_mode
from fbcli.modes import text
from fbcli.modes.common import safe_handle, script_lines
from fbcli.render import Style

__all__ = ["safe_handle", "script_lines", "run_text", "run_json"]


def run_text(session, stdin: IO[str], stdout: IO[str], *, strict: bool = False, ascii: bool = False,
             style: Style | None = None) -> int:
    style = style or Style.from_env(stdout, ascii=ascii or None)
    return text.run(session, script_lines(stdin), stdout, style, strict=strict)


def run_json(session, stdin: IO[str], stdout: IO[str]) -> int:
    return json_mode.run(session, script_lines(stdin), stdout)
