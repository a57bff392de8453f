"""The one way the tests run the REPL (fbcli/modes/repl.py) in-process: keys typed at once through
prompt_toolkit's pipe input, no terminal, what it printed recorded."""
from __future__ import annotations

import os
import threading

from prompt_toolkit.application import create_app_session
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput
from rich.console import Console

from fbcli.modes import repl


def run_repl(session, keys: str, opts: dict | None = None, *, width: int = 80, **kw) -> tuple[int, str]:
    """repl.run(session, opts, **kw) (`session`: a Session or a repl.Deferred; `opts` default
    {"ascii": False}; kw: notes, at_prompt) with `keys` typed ("\\r" ends a line, "\\x04" is Ctrl-D):
    (its exit code, what it printed, `width` columns wide)."""
    with open(os.devnull, "w") as sink, create_pipe_input() as inp:
        console = Console(file=sink, width=width, no_color=True, record=True)
        inp.send_text(keys)
        with create_app_session(input=inp, output=DummyOutput()):
            code = repl.run(session, {"ascii": False} if opts is None else opts, input=inp, output=DummyOutput(),
                            console=console, **kw)
    return code, console.export_text()


def run_repl_guarded(*args, timeout: float = 120, **kw) -> tuple[int, str]:
    """run_repl(*args, **kw) in a thread of its own, failing (not blocking the run) when it has
    not ended after `timeout` seconds: for the tests of what used to hang."""
    ran: list = []
    runner = threading.Thread(target=lambda: ran.append(run_repl(*args, **kw)), daemon=True)
    runner.start()
    runner.join(timeout)
    assert not runner.is_alive(), f"the REPL has not ended after {timeout} s"
    return ran[0]
