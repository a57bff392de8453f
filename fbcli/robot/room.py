"""Room at a place: where the task's object can be let go without touching what already rests there.

A `Room` is a snapshot of one place, taken from the scene (`Robot.room` reads the boxes back from
the simulation; the tests' kinematic robot builds it from its own positions). Everything here is
axis-aligned boxes in the world's x, y (metres), so it is pure and exact:

* the *footprint* of the object to be let go: its box about its frame (the point place.x, place.y
  name: the centre of its underside) joined with the open fingers that let go of it;
* each other thing resting at the place (a tool, the button) blocks the open rectangle of frame
  points where the footprint would come within CLEARANCE of its box;
* a point is free when no rectangle holds it; the free points are the place's extent less them.
"""
from __future__ import annotations

import math
from typing import Iterable

from fbcli.robot import arm, layout

CLEARANCE = 0.01        # m kept between the footprint and anything resting at the place
EDGE = 1e-6             # m: a point chosen on a blocked rectangle's edge is put this far outside it
FINGER_REACH = arm.FINGER_X0 + arm.FINGER_SIZE[0] / 2   # m: an open finger's outer face from the TCP (0.04)
FINGER_HALF_WIDTH = arm.FINGER_SIZE[1] / 2              # m: a finger's half width across its stroke (0.01)

Span = tuple[float, float]          # (lo, hi), metres
Box = tuple[Span, Span]             # ((x0, x1), (y0, y1)), metres


def spec_box(spec: layout.ObjectSpec) -> Box:
    """An object's box (x, y) about its frame as it lies in its rack (long side along y)."""
    xs = [o[0] + s * part.size[0] / 2 for part in spec.parts for o in (part.offset,) for s in (-1, 1)]
    ys = [o[1] + s * part.size[1] / 2 for part in spec.parts for o in (part.offset,) for s in (-1, 1)]
    return (min(xs), max(xs)), (min(ys), max(ys))


def footprint(body: Box, yaw: float) -> Box:
    """What letting go of an object takes at the place, about the object's frame: its box `body`
    joined with the open fingers, which close across the gripper's x turned by `yaw` (the grasp's
    yaw, about the object's frame: grasp(obj) puts the TCP over it)."""
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    hx = c * FINGER_REACH + s * FINGER_HALF_WIDTH
    hy = s * FINGER_REACH + c * FINGER_HALF_WIDTH
    (x0, x1), (y0, y1) = body
    return (min(x0, -hx), max(x1, hx)), (min(y0, -hy), max(y1, hy))


def moved(box: Box, x: float, y: float) -> Box:
    """`box` shifted by (x, y)."""
    (x0, x1), (y0, y1) = box
    return (x0 + x, x1 + x), (y0 + y, y1 + y)


class Room:
    """One place's occupancy for one object: the frame points each thing resting there blocks.

    `blocked`: (what rests there, the open rectangle of frame points it blocks), in the scene's
    order. (A plain class, not a dataclass: the Session imports it at start-up, and a dataclass's
    generated methods cost ~8 M instructions to build.)"""

    __slots__ = ("place", "blocked", "aloft")

    def __init__(self, place: str, blocked: tuple[tuple[str, Box], ...] = (), aloft: bool = False):
        self.place, self.blocked, self.aloft = place, tuple(blocked), aloft

    def __repr__(self) -> str:
        return f"Room({self.place!r}, {self.blocked!r}{', aloft=True' if self.aloft else ''})"

    def __eq__(self, other) -> bool:
        return isinstance(other, Room) and (self.place, self.blocked, self.aloft) == \
            (other.place, other.blocked, other.aloft)

    __hash__ = None

    @classmethod
    def around(cls, place: str, footprint: Box, things: Iterable[tuple[str, Box]],
               clearance: float = CLEARANCE, aloft: bool = False) -> "Room":
        """The room for an object of `footprint` (about its frame) among `things` (name, world box).
        `aloft`: the object is held high above them and dropped (a hand-over): only where it ends
        matters, not the way there (`in_the_way`)."""
        (fx0, fx1), (fy0, fy1) = footprint
        return cls(place, tuple((name, ((x0 - fx1 - clearance, x1 - fx0 + clearance),
                                        (y0 - fy1 - clearance, y1 - fy0 + clearance)))
                                for name, ((x0, x1), (y0, y1)) in things), aloft)

    def occupant(self, x: float, y: float) -> str | None:
        """What the object let go with its frame at (x, y) would touch (the first such), or None."""
        for name, ((x0, x1), (y0, y1)) in self.blocked:
            if x0 < x < x1 and y0 < y < y1:
                return name
        return None

    def nearest_free(self, x: float, y: float, xs: Span, ys: Span) -> tuple[float, float] | None:
        """The free point inside [xs] x [ys] nearest to (x, y), or None when there is none.

        Exact: the free set is the rectangle less open rectangles, so its nearest point to (x, y)
        has each coordinate either (x, y)'s own (clipped into the rectangle), an edge of the
        rectangle, or an edge of a blocked one; every such combination is tried."""
        def coordinates(v: float, lo: float, hi: float, edges) -> list[float]:
            out = {min(max(v, lo), hi), lo, hi}
            out.update(e for e in edges if lo <= e <= hi)
            return sorted(out)

        cx = coordinates(x, *xs, (e for _, (bx, _) in self.blocked for e in (bx[0] - EDGE, bx[1] + EDGE)))
        cy = coordinates(y, *ys, (e for _, (_, by) in self.blocked for e in (by[0] - EDGE, by[1] + EDGE)))
        free = [(math.hypot(px - x, py - y), px, py) for px in cx for py in cy if self.occupant(px, py) is None]
        if not free:
            return None
        _, px, py = min(free)
        return px, py

    def in_the_way(self, start: tuple[float, float],
                   end: tuple[float, float]) -> tuple[tuple[float, float], str] | None:
        """Going straight from `start` to `end`: the last free point before the first thing the
        object would touch, and that thing; None when the way is free. What the object touches at
        `start` already is not in its way (it can only move off it). Aloft, only the end matters
        (the object passes high above what lies below): when it is taken, the last free point
        walking back from it, and what lies there."""
        (sx, sy), (ex, ey) = start, end
        dx, dy = ex - sx, ey - sy
        length = math.hypot(dx, dy)
        edge = EDGE / length if length > 0 else 0.0
        ahead = [(name, box) for name, box in self.blocked if not _inside(box, sx, sy)]
        if self.aloft:
            at_end = [name for name, box in ahead if _inside(box, ex, ey)]
            if not at_end:
                return None
            t = 1.0
            while t > 0.0:                  # back from the end out of every box the point is in
                entries = [_along(box, start, end)[0] for _, box in ahead if _inside(box, sx + t * dx, sy + t * dy)]
                if not entries:
                    break
                t = min(entries) - edge
            t = max(t, 0.0)
            return (sx + t * dx, sy + t * dy), at_end[0]
        first: tuple[float, str] | None = None
        for name, box in ahead:
            enter, leave = _along(box, start, end)
            if enter < leave and (first is None or enter < first[0]):
                first = (enter, name)
        if first is None:
            return None
        t = max(first[0] - edge, 0.0)
        return (sx + t * dx, sy + t * dy), first[1]


def _inside(box: Box, x: float, y: float) -> bool:
    """(x, y) is inside the open rectangle `box`."""
    (x0, x1), (y0, y1) = box
    return x0 < x < x1 and y0 < y < y1


def _along(box: Box, start: tuple[float, float], end: tuple[float, float]) -> tuple[float, float]:
    """(enter, leave): the part of the segment start-end (0 to 1) inside `box` (slabs); enter >=
    leave when the segment misses it."""
    (sx, sy), (ex, ey) = start, end
    enter, leave = 0.0, 1.0
    for s, d, (lo, hi) in ((sx, ex - sx, box[0]), (sy, ey - sy, box[1])):
        if abs(d) < 1e-15:
            if not lo < s < hi:
                enter, leave = 1.0, 0.0
            continue
        a, b = sorted(((lo - s) / d, (hi - s) / d))
        enter, leave = max(enter, a), min(leave, b)
    return enter, leave
