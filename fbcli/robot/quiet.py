"""Keep PyBullet's banner ("pybullet build time ...") off fds 1 and 2."""
from __future__ import annotations

import contextlib
import functools
import os
import sys
from typing import Iterator


class Silencer:
    """Points file descriptors 1 and 2 at /dev/null (`on`) and back (`off`), as often as asked:
    /dev/null and the copies of the real fds are opened once, here, so each switch is two dup2
    calls; `close` gives the fds back and closes the copies."""

    def __init__(self) -> None:
        self._devnull = os.open(os.devnull, os.O_WRONLY)
        self._saved: list[tuple[int, int]] = []
        for fd in (1, 2):
            try:
                self._saved.append((fd, os.dup(fd)))
            except OSError:
                continue
        self._silenced = False

    def on(self) -> None:
        """Silence fds 1 and 2 (what Python buffered for them is written out first)."""
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (AttributeError, ValueError, OSError):
                pass
        for fd, _ in self._saved:
            os.dup2(self._devnull, fd)
        self._silenced = True

    def off(self) -> None:
        """Give fds 1 and 2 back."""
        if self._silenced:
            for fd, copy in self._saved:
                os.dup2(copy, fd)
            self._silenced = False

    def close(self) -> None:
        self.off()
        for _, copy in self._saved:
            os.close(copy)
        self._saved = []
        os.close(self._devnull)


@contextlib.contextmanager
def silenced_fds() -> Iterator[None]:
    """Point file descriptors 1 and 2 at /dev/null for the duration of the block."""
    fds = Silencer()
    try:
        fds.on()
        yield
    finally:
        fds.close()


def quiet(method):
    """Run `method` with fds 1 and 2 silenced: PyBullet's C code prints warnings straight to
    them, which would break the one-JSON-object-a-line output of the front end."""
    @functools.wraps(method)
    def wrapper(*args, **kwargs):
        with silenced_fds():
            return method(*args, **kwargs)
    return wrapper


def import_pybullet():
    """Import pybullet and its BulletClient quietly; returns (pybullet module, BulletClient class)."""
    if "pybullet" in sys.modules and "pybullet_utils.bullet_client" in sys.modules:
        from pybullet_utils import bullet_client     # lazy: loaded already, a lookup
        return sys.modules["pybullet"], bullet_client.BulletClient
    with silenced_fds():
        import pybullet                      # lazy: ~0.1 s and a banner; only when a robot is built
        from pybullet_utils import bullet_client
    return pybullet, bullet_client.BulletClient


def connect(mode: int):
    """A new BulletClient in `mode` (DIRECT or GUI), connected quietly."""
    _, BulletClient = import_pybullet()
    with silenced_fds():
        return BulletClient(connection_mode=mode)


def quiet_steps(method):
    """`quiet` for a generator method (fbcli/robot/steps.py): fds 1 and 2 are silenced while its
    code runs, and given back at each of its pauses (the front end's turn may print). One Silencer
    for the whole call: a pause and its resume cost four dup2 calls, nothing opened or closed."""
    @functools.wraps(method)
    def wrapper(*args, **kwargs):
        steps = method(*args, **kwargs)
        resume = steps.send
        arg = None
        fds = Silencer()
        try:
            while True:
                fds.on()
                try:
                    resume(arg)
                except StopIteration as done:
                    return done.value
                finally:
                    fds.off()
                try:
                    yield
                except BaseException as exc:  # noqa: BLE001 - raised where the call paused, quietly too
                    resume, arg = steps.throw, exc
                else:
                    resume, arg = steps.send, None
        finally:
            fds.close()
    return wrapper
