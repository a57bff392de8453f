"""A line's answer as a motion the front end advances, one simulated step at a time.

The Session's paths that move the arm (a command, OK, a re-placement, undo, stop or quit in the
feedback window, a change of user) are generators: where the arm must move they yield a `Move`
(the robot call: start, finish or move_held) and are sent its StepResults back; they return the
Turn. Two drivers:

* `drive` runs one to its Turn, each Move at once: `Session.handle` / `act` (every front end but
  the real-time one);
* `Motion` (`Session.begin`) runs it for the real-time front end, which calls `advance()` once
  per simulated step, all in its own thread. A robot call is itself a generator over its control
  periods (`Move.steps`: the robot's `<method>_steps`, fbcli/robot/steps.py) that pauses at the
  end of each period while the front end listens; `advance()` resumes it to its next pause. Between
  two advances the robot call and the Session's path are suspended generators, not running code:
  the front end applies what was said meanwhile (fbcli/realtime/live.py) with neither on its stack
  and nothing to synchronise, then advances again. When the robot call returns, the Session's
  path goes on to its next Move or to its Turn.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Generator

Steps = Generator["Move", Any, Any]     # a Session path: yields Moves, is sent their StepResults, returns a Turn


@dataclass(frozen=True)
class Move:
    """A robot call that moves the arm: `getattr(robot, method)(*args)`, its StepResults sent back."""

    robot: Any
    method: str
    args: tuple = ()

    def __call__(self) -> list:
        return list(getattr(self.robot, self.method)(*self.args))

    def steps(self) -> Generator[None, None, list]:
        """The call a control period at a time: `<method>_steps(*args)`, pausing between two
        periods; a robot without it (the tests' kinematic one) runs the call at once."""
        stepwise = getattr(self.robot, self.method + "_steps", None)
        if stepwise is None:
            return self()
        return list((yield from stepwise(*self.args)))


def drive(steps: Steps):
    """Run a Session path to its Turn, each Move at once; what a Move raises is raised into the path."""
    try:
        move = next(steps)
        while True:
            try:
                result = move()
            except BaseException as exc:  # noqa: BLE001 - handed to the path, which catches what it handles
                move = steps.throw(exc)
            else:
                move = steps.send(result)
    except StopIteration as done:
        return done.value


class Motion:
    """A Session path advanced one simulated step at a time by the front end (see the module doc).

    `advance()`: True while more is to come; False once `turn` holds the path's Turn. `run(between)`
    advances to the end, `between()` after each advance. What the path raises is raised by them."""

    def __init__(self, steps: Steps):
        self._steps: Steps | None = steps
        self.turn = None
        self._move: Move | None = None                     # the next robot call, not started yet
        self._call: Generator[None, None, list] | None = None   # the robot call in progress, paused
        self._send: Callable[[None], None] | None = None   # its send, bound once (advance runs a period)

    def advance(self) -> bool:
        """Run to the end of the next simulated step (between robot calls: the Session's code up
        to its next Move or its Turn)."""
        if self._steps is None:
            return False
        if self._call is None:
            if self._move is None:
                self._go_on(lambda: next(self._steps))
                if self._steps is None:
                    return False
            self._call, self._move = self._move.steps(), None
            self._send = self._call.send
        self._resume(self._send, None)
        return self._steps is not None

    def run(self, between: Callable[[], None]):
        """advance() to the end, `between()` after each step; the Turn. What `between()` raises is
        raised inside the motion where it stands (in the robot call, at the pause it came after), so
        the robot's and the Session's code unwind as they do for any error there."""
        while self.advance():
            try:
                between()
            except BaseException as exc:  # noqa: BLE001 - raised where the motion stands
                self._fail(exc)
        return self.turn

    def _resume(self, resume, arg) -> None:
        """Resume the robot call to its next pause (`resume(arg)`: its send or throw); when it
        returns (or raises), its StepResults (or its error) go into the Session's path."""
        try:
            resume(arg)
        except StopIteration as done:
            self._call = self._send = None
            self._go_on(lambda: self._steps.send(done.value))
        except BaseException as exc:  # noqa: BLE001 - raised into the Session's path, which catches what it handles
            self._call = self._send = None
            self._go_on(lambda: self._steps.throw(exc))

    def _fail(self, exc: BaseException) -> None:
        if self._call is not None:
            self._resume(self._call.throw, exc)              # raised in the robot call, at its pause
        elif self._steps is not None:
            self._go_on(lambda: self._steps.throw(exc))
        else:
            raise exc

    def _go_on(self, resume) -> None:
        """Resume the Session's path: its next Move is kept for the next advance, its Turn ends it."""
        try:
            self._move = resume()
        except StopIteration as done:
            self.turn, self._steps, self._move = done.value, None, None
        except BaseException:
            self._steps, self._move = None, None
            raise
