"""How often, and for how long, the REPL parses what is typed (issue: each line was parsed twice).

Run: .venv/bin/python bench/repl_parse.py [--cycles N]   (prints the figures for docs/benchmarks.md)

The REPL's own loop (fbcli.modes.repl.run) through prompt_toolkit's pipe input, on a real Session
(real grammar, SQLite, PyBullet robot, --seed 0), over bench/turns.py's script plus lines a user
mistypes or says out of the grammar (those cost a parse error and the "did you mean" search).
The parser is wrapped to count and time its parse calls; it is warmed on the lines first, so
what is counted is a parse's steady cost, not its first-use compilation. Runs against whatever
checkout $FBCLI_TREE names (default: this one): FBCLI_TREE=<an older checkout> measures that one.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TREE = os.environ.get("FBCLI_TREE") or os.path.dirname(HERE)     # the checkout measured (default: this one)
sys.path[:] = [TREE] + [p for p in sys.path if os.path.abspath(p or ".") != HERE] + [HERE]   # bench/turns.py
from turns import script  # noqa: E402

ASIDE = ["a little mroe to the left", "put the srewdriver at the othr end of the tabel", "fly to the moon",
         "show history", "help", "más despacio", "un poco más a la izquierda"]


class Timed:
    """A parser whose parse calls are counted and timed (s)."""

    def __init__(self, inner):
        self.inner, self.times = inner, []

    def parse(self, text):
        t = time.perf_counter()
        try:
            return self.inner.parse(text)
        finally:
            self.times.append(time.perf_counter() - t)

    def __getattr__(self, name):
        return getattr(self.inner, name)


def run(lines: list[str]) -> dict:
    import numpy as np
    from prompt_toolkit.application import create_app_session
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput
    from rich.console import Console

    from fbcli.dialogue import Session
    from fbcli.errors import FbcliError
    from fbcli.language import Parser
    from fbcli.modes import repl
    from fbcli.robot import Robot
    from taskdb import TaskDB, load_library

    parser = Parser()
    for text in lines:                      # warm: first-use compilation is not what is measured
        try:
            parser.parse(text)
        except FbcliError:
            pass
    timed = Timed(parser)
    with tempfile.TemporaryDirectory() as d:
        db = TaskDB.open(os.path.join(d, "bench.sqlite3"))
        robot = Robot(seed=0)
        session = Session(db=db, library=load_library(), rng=np.random.default_rng(0),
                          robot_factory=lambda: robot, user="bench", parser=timed)
        console = Console(file=open(os.devnull, "w"), width=100, no_color=True)
        t = time.perf_counter()
        with create_pipe_input() as inp:
            inp.send_text("".join(text + "\r" for text in lines) + "\x04")
            with create_app_session(input=inp, output=DummyOutput()):
                repl.run(session, {"lang": "en"}, input=inp, output=DummyOutput(), console=console)
        wall = time.perf_counter() - t
        robot.close()
        db.close()
    return {"lines": len(lines) + 1, "parses": len(timed.times), "parse_s": sum(timed.times), "wall_s": wall,
            "median_ms": statistics.median(timed.times) * 1e3}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cycles", type=int, default=2, help="cycles of bench/turns.py's script")
    args = ap.parse_args()
    lines = [text for _kind, text in script(args.cycles)] + ASIDE
    r = run(lines)
    import fbcli
    print(f"fbcli from {os.path.dirname(fbcli.__file__)}")
    print(f"{r['lines']} lines (Ctrl-D's quit included): {r['parses']} parses, {r['parses'] / r['lines']:.2f} per line; "
          f"parsing {r['parse_s'] * 1e3:.1f} ms in all ({r['parse_s'] * 1e3 / r['lines']:.2f} ms a line, "
          f"median parse {r['median_ms']:.3f} ms) of {r['wall_s']:.1f} s")


if __name__ == "__main__":
    main()
