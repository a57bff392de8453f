"""A robot call as a generator over its control periods.

Everything that steps the simulation (Motion's moves, Robot's programs) is a generator: it pauses
(yields None) at the end of each control period while a front end listens (control.on_step is
set), and returns its result. `at_once` runs one through, its pauses not waited for (every
front end but the real-time one, which advances it a pause at a time: fbcli/stepwise.py).
"""
from __future__ import annotations

from typing import Any, Generator, TypeVar

T = TypeVar("T")
Steps = Generator[None, None, Any]     # pauses between control periods; returns the call's result


def at_once(steps: Generator[None, None, T]) -> T:
    """Run `steps` to its end; its return value."""
    try:
        while True:
            next(steps)
    except StopIteration as done:
        return done.value
