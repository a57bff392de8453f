"""In-flight control of the motion in progress: re-time it, halt it, re-target it.

A `Control` hangs off the robot's `Motion`. While a front end listens (`on_step` is set: the
real-time front end's clock, which queues the lines that are due and acts on nothing, or the
REPL's Ctrl-C hook), every control period (motion.DT) ends with `on_step`, then a pause (the
robot call, a generator over its periods, yields: fbcli/robot/steps.py), where the real-time
front end applies the queued corrections through this object (fbcli/stepwise.py), then a halt
is honoured at once; `Motion.run` reads `factor` at every joint-target update and raises
`Retarget` when the move to the place was given a new target.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass, field
from typing import Callable

from fbcli.errors import RobotError

STOPPED_EN = "stopped by the operator"
STOPPED_ES = "parado por el operador"


class Halted(RobotError):
    """The operator stopped the arm: the instruction in progress and the rest are cancelled."""

    def __init__(self) -> None:
        super().__init__(STOPPED_EN, STOPPED_ES)


class Retarget(Exception):
    """Internal: unwind the trajectory in progress so the place move is planned anew."""


@dataclass(eq=False)
class Control:
    """Mutable in-flight state of one robot's motion (owned by its Motion; no global state)."""

    on_step: Callable[[], None] | None = None   # after every simulated step: the listener (queues only)
    factor: float = 1.0        # speed of the move in progress / the speed it was started with
    op: str | None = None      # text of the instruction in progress (None: the arm is idle)
    base_speed: float = 0.5    # the speed value that instruction started with
    retargetable: bool = False  # the instruction in progress is the move to the place
    progress: float = 0.0      # 0..1 along the trajectory segment in progress
    halt_requested: bool = False
    retarget_requested: bool = False
    halted_at: float | None = None   # simulated time the last halt was applied
    _wake: threading.Lock = field(default_factory=threading.Lock, repr=False)   # held: nothing to wake for

    def __post_init__(self) -> None:
        self._wake.acquire()

    @property
    def in_flight(self) -> bool:
        return self.op is not None

    def begin(self, op: str, speed: float, retargetable: bool) -> None:
        """An instruction starts: it runs at its own speed, not yet re-timed."""
        self.op, self.base_speed, self.retargetable = op, speed, retargetable
        self.factor, self.progress = 1.0, 0.0
        self.halt_requested = self.retarget_requested = False

    def end(self) -> None:
        self.op, self.retargetable, self.factor = None, False, 1.0
        self.halt_requested = self.retarget_requested = False

    def retime(self, speed: float) -> None:
        """The move in progress continues at `speed` (fraction of the velocity limits)."""
        if self.in_flight and self.base_speed > 0:
            self.factor = speed / self.base_speed

    def halt(self) -> None:
        """Stop the arm at the next simulated step (within one control period)."""
        if self.in_flight:
            self.halt_requested = True

    def retarget(self) -> None:
        """Plan the move to the place anew from where it is (the place values changed)."""
        if self.retargetable:
            self.retarget_requested = True

    def sleep(self, seconds: float) -> None:
        """The pacer's sleep (Motion._pace): `seconds`, or less when `wake()` is called meanwhile."""
        self._wake.acquire(timeout=seconds)

    def wake(self) -> None:
        """Cut the pacer's sleep short (from any thread: a line was typed while the arm moves, so the
        front end hears it at the end of the next period, not after the sleep). A wake with nobody
        asleep cuts the next sleep short instead."""
        try:
            self._wake.release()
        except RuntimeError:          # woken already, not slept since
            pass
