"""Ctrl-C while a line is being handled: the first stops the arm within one control period
(as `stop` does) and the REPL goes on; a second within a second quits."""
from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager
from typing import Callable, Iterator

DOUBLE_PRESS_S = 1.0


class Cancelled(BaseException):
    """Ctrl-C before the arm exists (the simulation still starting): the line is dropped, nothing
    has moved. A BaseException, so no `except Exception` on the way turns it into an error turn."""


class SigintHandler:
    """SIGINT's handler as found, to be put back whatever it was: Python's own (a function,
    SIG_DFL, SIG_IGN) and the operating system's. They differ when the handler was set outside
    Python (an embedding program's, a C library's): signal.getsignal then says None, or still
    names the Python handler that one replaced, and signal.signal alone could not put it back.
    The system's is read and set with PyOS_getsig / PyOS_setsig (CPython's stable C API)."""

    def __init__(self):
        self.python = signal.getsignal(signal.SIGINT)
        self.native = _native_sigint()

    def restore(self) -> None:
        if self.python is not None:          # None: none of Python's; the system's below is the one
            signal.signal(signal.SIGINT, self.python)
        if self.native is not None:
            _native_sigint(self.native)


def _native_sigint(handler: int | None = None) -> int | None:
    """The operating system's SIGINT handler (its address, 0 for SIG_DFL); with `handler`: set to
    that. None where CPython's C API is not at hand (PyPy)."""
    try:    # lazy: loaded with the REPL's first line (prompt_toolkit loads it at its first prompt)
        from ctypes import c_int, c_void_p, pythonapi
    except ImportError:
        return None
    get, put = pythonapi.PyOS_getsig, pythonapi.PyOS_setsig
    get.restype, get.argtypes = c_void_p, (c_int,)
    put.restype, put.argtypes = c_void_p, (c_int, c_void_p)
    if handler is None:
        return get(signal.SIGINT) or 0
    put(signal.SIGINT, handler)
    return handler


@contextmanager
def sigint_kept() -> Iterator[None]:
    """The SIGINT handler (and the signal wakeup fd) as found, put back however the block ends.

    A front end's guarantee: prompt-toolkit installs asyncio's handler for each prompt and one
    nested in it (its "Press ENTER" after an error in the event loop) put back the outer one's,
    so a REPL run could leave SIGINT ignored. Only in the main thread (elsewhere there is
    nothing to keep: signals are set from the main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    handler = SigintHandler()
    wakeup = signal.set_wakeup_fd(-1)
    signal.set_wakeup_fd(wakeup)
    try:
        yield
    finally:
        handler.restore()
        try:
            signal.set_wakeup_fd(wakeup)
        except (ValueError, OSError):  # that fd is gone meanwhile: none rather than a stale one
            signal.set_wakeup_fd(-1)


class Interrupts:
    """A context manager around one `handle`: SIGINT halts `robot()`'s motion instead of
    raising, until it comes twice within DOUBLE_PRESS_S seconds (then KeyboardInterrupt).

    `robot()` gives the robot, or None while it is not built yet. A Ctrl-C between two
    instructions is honoured at the next simulated step (the control hook below).
    """

    def __init__(self, robot: Callable[[], object], clock: Callable[[], float] = time.monotonic,
                 on_first: Callable[[], None] | None = None):
        self._robot, self._clock, self._on_first = robot, clock, on_first
        self.requested = False
        self._last: float | None = None
        self._previous: SigintHandler | None = None
        self._hooked = None

    def __enter__(self) -> "Interrupts":
        self.requested = False
        if threading.current_thread() is threading.main_thread():
            self._previous = SigintHandler()
            signal.signal(signal.SIGINT, self._on_sigint)
        return self

    def __exit__(self, *exc) -> None:
        if self._previous is not None:       # whatever was there, None (set outside Python) too
            self._previous.restore()
            self._previous = None
        self._unhook()

    def again(self) -> bool:
        """Whether a Ctrl-C now is the second within DOUBLE_PRESS_S of one that stopped a line
        (the first may have ended the line already: the second comes at the prompt)."""
        return self._last is not None and self._clock() - self._last <= DOUBLE_PRESS_S

    def _on_sigint(self, signum, frame) -> None:
        now = self._clock()
        if self.again():
            raise KeyboardInterrupt
        self._last = now
        self.requested = True
        if self._robot() is None:
            raise Cancelled
        self.halt()
        if self._on_first is not None:
            self._on_first()

    def halt(self) -> None:
        """Halt the motion in progress, and any instruction that starts before this line ends."""
        robot = self._robot()
        if robot is None:
            return
        robot.halt()
        ctl = robot.control
        if self._hooked is None:
            previous = ctl.on_step

            def hook() -> None:
                if previous is not None:
                    previous()
                if self.requested:
                    robot.halt()
            ctl.on_step, self._hooked = hook, (ctl, previous)

    def _unhook(self) -> None:
        if self._hooked is not None:
            ctl, previous = self._hooked
            ctl.on_step, self._hooked = previous, None
