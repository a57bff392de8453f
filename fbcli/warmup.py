"""What the REPL warms in the background once the prompt is up, so the first turns cost what later ones do.

The robot is built ahead by fbcli/robot/warm.py. The parser compiles a lexer state's alternations
on their first use: with the grammar cache (format 3) a first parse of one of COMMON's sentences
costs a median 0.8 ms (p95 5.5 ms, the slowest ~12 ms, ~60-100 ms for all of COMMON), once warmed
0.03 ms (docs/benchmarks.md, bench/warmup.py). `warm_parser` parses COMMON once in a daemon thread,
after the robot's build and only while the REPL waits at its prompt. Measured with and without,
alternated: the first position correction answers ~10 ms sooner (of ~140 ms; in all 8 batch x
pause comparisons), the first speed correction ~3 ms; the first command is the same within the noise.
Nothing here imports pybullet.
"""
from __future__ import annotations

import threading
import time
from typing import Callable

BUSY_POLL = 0.05        # s between looks at whether the arm still moves

# The commonest turns of both languages: commands, corrections of each kind, approval, control.
COMMON = (
    "put the cube in the middle of the table", "put the screwdriver on the shelf", "put the hammer in the box",
    "give me the wrench", "pick up the pliers", "press the button", "go home",
    "a little more to the left", "a bit more to the right", "much more to the left", "further", "a little closer",
    "slightly higher", "a bit lower", "more slowly", "not so slowly", "a little faster", "much more slowly",
    "harder", "more gently", "OK", "yes", "stop", "undo", "help", "show program",
    "pon el cubo en el centro de la mesa", "dame la llave inglesa", "un poco más a la izquierda",
    "más a la derecha", "más lejos", "más cerca", "más arriba", "más abajo", "más despacio", "no tan despacio",
    "más rápido", "vale", "sí", "para",
)


def warm_parser(parser, after: Callable[[], object] | None = None,
                busy: Callable[[], bool] | None = None) -> threading.Thread:
    """Start a daemon thread that waits for `after()` (e.g. the robot's background build), then
    warms `parser` on COMMON (Parser.warm), one sentence at a time, pausing while `busy()` (the
    REPL handling a line or the arm moving: the line would otherwise share the GIL with the
    warm-up). Returns the thread."""
    def run() -> None:
        try:
            if after is not None:
                after()
            for text in COMMON:
                while busy is not None and busy():
                    time.sleep(BUSY_POLL)
                parser.warm([text])
        except Exception:       # a warm-up is an optimisation: a failure here changes nothing
            pass
    t = threading.Thread(target=run, name="fbcli-warm-parser", daemon=True)
    t.start()
    return t
