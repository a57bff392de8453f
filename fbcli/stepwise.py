"""A line's answer as a motion the front end advances, one simulated step at a time.

The Session's paths that move the arm (a command, OK, a re-placement, undo, stop or quit in the
feedback window, a change of user) are generators: where the arm must move they yield a `Move`
(the robot call: start, finish or move_held) and are sent its StepResults back; they return the
Turn. Two drivers:

* `drive` runs one to its Turn, each Move at once: `Session.handle` / `act` (every front end but
  the real-time one);
* `Motion` (`Session.begin`) runs it for the real-time front end, which calls `advance()` once
  per simulated step. The robot call runs on a stepping thread that hands control back after
  every step (at `Control.between_steps`, where `apply_queued` is the hand-over) and waits for the
  next `advance()`; the two threads never run at once. Between two advances only the front end is
  running: it applies what was said meanwhile (fbcli/realtime/live.py), then advances again. When
  the robot call returns, the Session's generator goes on in the front end's thread, to its next
  Move or to its Turn. Neither the Session's code nor Robot.start's is on the front end's stack
  while it applies a correction.
"""
from __future__ import annotations

import threading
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
    advances to the end, `between()` after each advance. What the path raises is raised by them.
    Used by one front-end thread."""

    def __init__(self, steps: Steps):
        self._steps: Steps | None = steps
        self.turn = None
        self._move: Move | None = None         # the next robot call, not started yet
        self._thread: threading.Thread | None = None
        # the baton, one way each: a Lock released by one thread wakes the other's acquire (C-level
        # locks, not Semaphores: a hand-over per simulated step; never released twice in a row)
        self._to_robot, self._to_front = threading.Lock(), threading.Lock()
        self._to_robot.acquire()
        self._to_front.acquire()
        self._returned = False
        self._result: Any = None
        self._error: BaseException | None = None
        self._inject: BaseException | None = None

    def advance(self) -> bool:
        """Run to the end of the next simulated step (between robot calls: the Session's code up
        to its next Move or its Turn)."""
        if self._steps is None:
            return False
        if self._thread is not None:
            self._resume_robot()
        else:
            self._go_on(lambda: self._move if self._move is not None else next(self._steps))
            if self._steps is not None:
                self._thread = threading.Thread(target=self._run, args=(self._move,), name="fbcli-motion",
                                                daemon=True)
                self._thread.start()
                self._to_front.acquire()
                self._after_robot()
        return self._steps is not None

    def run(self, between: Callable[[], None]):
        """advance() to the end, `between()` after each step; the Turn. What `between()` raises is
        raised inside the motion where it stands (in the robot call, at the step it came after), so
        the robot's and the Session's code unwind as they do for any error there."""
        while self.advance():
            try:
                between()
            except BaseException as exc:  # noqa: BLE001 - raised where the motion stands
                self._fail(exc)
        return self.turn

    # -- the front end's side
    def _resume_robot(self, exc: BaseException | None = None) -> None:
        """Let the parked robot call take its next step (or raise `exc` there); wait until it is
        parked again or has returned."""
        self._inject = exc
        self._to_robot.release()
        self._to_front.acquire()
        self._after_robot()

    def _after_robot(self) -> None:
        """If the robot call has returned, its StepResults (or its error) go into the Session's path."""
        if not self._returned:
            return
        self._thread.join()
        self._thread, self._move, self._returned = None, None, False
        result, error, self._result, self._error = self._result, self._error, None, None
        self._go_on((lambda: self._steps.throw(error)) if error is not None else (lambda: self._steps.send(result)))

    def _fail(self, exc: BaseException) -> None:
        if self._thread is not None:
            self._resume_robot(exc)          # raised in the robot call; back through its error, if any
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

    # -- the stepping thread's side
    def _run(self, move: Move) -> None:
        """The robot call, handing over after every simulated step."""
        control = move.robot.control
        previous, control.apply_queued = control.apply_queued, self._hand_over
        try:
            self._result = move()
        except BaseException as exc:  # noqa: BLE001 - raised into the Session's path by the front end
            self._error = exc
        finally:
            control.apply_queued = previous
            self._returned = True
            self._to_front.release()

    def _hand_over(self) -> None:
        """Between two simulated steps (Control.between_steps): the front end's turn, then the next step."""
        self._to_front.release()
        self._to_robot.acquire()
        exc, self._inject = self._inject, None
        if exc is not None:
            raise exc
