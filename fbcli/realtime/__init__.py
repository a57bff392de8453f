"""`fbcli --realtime`: correct the robot while it moves (issue 8; docs/realtime.md).

Piped input runs a deterministic timeline (`@T text` lines, piped.py); on a terminal the
simulation runs against the wall clock while the prompt stays live (prompt.py).
"""
from __future__ import annotations

import sys
from typing import IO

from fbcli.errors import FbcliError
from fbcli.realtime import piped
from fbcli.sanitise import visible


def run(session, opts: dict, args, stdin: IO[str], stdout: IO[str]) -> int:
    """Front end of `--realtime`: interactive on a terminal, else the piped timeline."""
    lang = opts.get("lang") if opts.get("lang") in ("en", "es") else "en"
    interactive = stdin.isatty() and stdout.isatty() and not getattr(args, "json", False)
    try:
        robot = session.robot            # built now: its clock drives everything that follows
        robot.set_realtime(getattr(args, "rate", 1.0))
    except FbcliError as e:
        print(f"fbcli: {visible(e.message(lang))}", file=sys.stderr)
        return 2
    if interactive:
        from fbcli.realtime import prompt     # lazy: prompt_toolkit, for a terminal only
        return prompt.run(session, robot, opts)
    return piped.run(session, robot, stdin, stdout, json_mode=bool(getattr(args, "json", False)),
                     strict=bool(getattr(args, "strict", False)), ascii=bool(opts.get("ascii", False)),
                     plots=opts.get("plots"), verbose=bool(opts.get("verbose", False)))
