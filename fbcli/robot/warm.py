"""Build the robot in a background thread while the operator reads the prompt.

`Warm(factory)` is a robot factory for `Session`: `start()` begins building (importing PyBullet,
the scene, the home pose) in a daemon thread; calling it returns that robot, waiting for the build
if it is still going, or builds one now if it was never started. Nothing here imports pybullet.
"""
from __future__ import annotations

import threading
from typing import Any, Callable


class Warm:
    """A factory whose one product may be made ahead of time, in a background thread."""

    def __init__(self, factory: Callable[[], Any]):
        self._factory = factory
        self._thread: threading.Thread | None = None
        self._value: Any = None
        self._error: BaseException | None = None
        self._taken = False

    def start(self) -> "Warm":
        """Begin building now, in the background (once)."""
        if self._thread is None:
            self._thread = threading.Thread(target=self._build, name="fbcli-warm-robot", daemon=True)
            self._thread.start()
        return self

    def _build(self) -> None:
        try:
            self._value = self._factory()
        except BaseException as e:      # raised to whoever asks for the robot (a RobotError: a message)
            self._error = e

    def wait(self) -> None:
        """Block until a build started ahead has ended (at once when none was started)."""
        if self._thread is not None:
            self._thread.join()

    def __call__(self) -> Any:
        """The robot: the one built ahead if there is one, else a new one."""
        if self._thread is None or self._taken:
            return self._factory()
        self._thread.join()
        self._taken = True
        if self._error is not None:
            raise self._error
        return self._value

    def close(self) -> None:
        """Close a robot built ahead that nobody asked for."""
        if self._thread is not None and not self._taken:
            self._thread.join()
            self._taken = True
            if self._value is not None:
                self._value.close()
