"""Joint paths along straight TCP segments, solved one IK waypoint at a time.

A `Path` through a list of (position, orientation) points has one segment per point; each
segment has a waypoint every WAYPOINT metres, solved warm from the previous one. Waypoints
are solved on demand (`segment(i)`) or one at a time (`advance()`), so the segments after the
first can be planned between simulated steps while an earlier one is being executed.
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np

from fbcli.errors import RobotError

WAYPOINT = 0.04           # m between IK waypoints


def slerp(q0, q1, u: float) -> tuple[float, ...]:
    """Spherical interpolation between unit quaternions (x, y, z, w)."""
    a, b = np.array(q0, float), np.array(q1, float)
    d = float(a @ b)
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        r = a + u * (b - a)
    else:
        th = math.acos(d)
        r = (math.sin((1 - u) * th) * a + math.sin(u * th) * b) / math.sin(th)
    return tuple(r / np.linalg.norm(r))


def unreachable(target) -> RobotError:
    x, y, z = (float(v) for v in target)
    return RobotError(f"no arm pose reaches ({x:.3f}, {y:.3f}, {z:.3f}) m",
                      f"ninguna postura del brazo alcanza ({x:.3f}, {y:.3f}, {z:.3f}) m")


class Path:
    """Joint waypoints from q0 (TCP at p0, orn0) through `points`, one segment per point.

    `solve(pos, orn, seed, warm)` is the IK (None when unreachable). An unreachable waypoint
    is raised as RobotError by `segment(i)` for the first segment that needs it."""

    def __init__(self, solve: Callable, q0, p0, orn0, points):
        self.segments: list[list[np.ndarray]] = []
        self.count = len(points)
        self.error: RobotError | None = None
        self._solve = solve
        self._todo = self._waypoints(np.array(q0, float), p0, orn0, list(points))

    def _waypoints(self, q, cur, cur_o, points):
        for pt, o in points:
            a, b = np.array(cur, float), np.array(pt, float)
            n = max(1, math.ceil(float(np.linalg.norm(b - a)) / WAYPOINT))
            seg = [q]
            for k in range(1, n + 1):
                u = k / n
                target = a + (b - a) * u
                q = self._solve(tuple(target), slerp(cur_o, o, u), q, k > 1)
                if q is None:
                    raise unreachable(target)
                seg.append(q)
                if k < n:
                    yield
            self.segments.append(seg)
            cur, cur_o = pt, o
            yield

    @property
    def done(self) -> bool:
        return self.error is not None or len(self.segments) == self.count

    def advance(self) -> None:
        """Solve one more waypoint (an unreachable one is kept for `segment` to raise)."""
        if self.done:
            return
        try:
            next(self._todo)
        except RobotError as e:
            self.error = e

    def segment(self, i: int) -> list[np.ndarray]:
        """Segment i's joint waypoints (its start pose first), solving what is still missing."""
        if not 0 <= i < self.count:
            raise IndexError(i)
        while len(self.segments) <= i:
            if self.error is not None:
                raise self.error
            self.advance()
        return self.segments[i]
