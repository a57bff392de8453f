"""Keep PyBullet's banner ("pybullet build time ...") off fds 1 and 2."""
from __future__ import annotations

import contextlib
import functools
import os
import sys
from typing import Iterator


@contextlib.contextmanager
def silenced_fds() -> Iterator[None]:
    """Point file descriptors 1 and 2 at /dev/null for the duration of the block."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (AttributeError, ValueError, OSError):
            pass
    saved: list[tuple[int, int]] = []
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in (1, 2):
            try:
                saved.append((fd, os.dup(fd)))
            except OSError:
                continue
            os.dup2(devnull, fd)
        yield
    finally:
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)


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
    code runs, and given back at each of its pauses (the front end's turn may print)."""
    @functools.wraps(method)
    def wrapper(*args, **kwargs):
        steps = method(*args, **kwargs)
        resume = steps.send
        arg = None
        while True:
            try:
                with silenced_fds():
                    resume(arg)
            except StopIteration as done:
                return done.value
            try:
                yield
            except BaseException as exc:  # noqa: BLE001 - raised where the call paused, quietly too
                resume, arg = steps.throw, exc
            else:
                resume, arg = steps.send, None
    return wrapper
