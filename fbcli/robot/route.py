"""The route round the arm's base: via points that keep a travelling TCP out of the dead zone near
its axis, where the elbow cannot fold enough (pure geometry, world x, y; docs/robot.md "MOVE")."""
from __future__ import annotations

import math

import numpy as np

from fbcli.robot import layout

R_CLEAR = 0.42             # m: keep the TCP this far from the base axis when travelling
ARC_STEP = 0.25            # rad between the via points of a route round the base
SIDE_EPS = 0.05            # m: a line passing this near the base axis goes round its front
FRONT = np.array((0.0, -1.0))   # from the base towards the table (the world's -y)


def around_base(a, b) -> list[tuple[float, float]]:
    """Via points (x, y) from a to b that keep R_CLEAR from the arm's base axis. Where the straight
    line would come closer, the route follows the circle of radius R_CLEAR about the base instead,
    from where the line enters it to where it leaves (from / to a start or target inside it:
    radially); elsewhere none. The route moves with a and b continuously (a few mm at the start
    move it a few mm): the arc shrinks to nothing as the line's distance from the axis nears
    R_CLEAR, and it goes round on the side the line passes, or round the front (the table's side)
    when the line passes within SIDE_EPS of the axis (either side would do there)."""
    c = np.array(layout.ROBOT_BASE[:2], float)
    a, b = np.array(a, float) - c, np.array(b, float) - c        # about the base axis
    d = b - a
    dd = float(d @ d)
    if dd < 1e-12 or float(np.linalg.norm(a + np.clip(-(a @ d) / dd, 0.0, 1.0) * d)) >= R_CLEAR:
        return []
    # where the line meets the circle: |a + t d| = R_CLEAR
    half = float(a @ d) / dd
    root = math.sqrt(max(half * half - (float(a @ a) - R_CLEAR ** 2) / dd, 0.0))
    t0, t1 = -half - root, -half + root
    enter = a + t0 * d if t0 >= 0 else on_circle(a)
    leave = b - (1 - t1) * d if t1 <= 1 else on_circle(b)
    t_in, t_out = math.atan2(enter[1], enter[0]), math.atan2(leave[1], leave[0])
    span = (t_out - t_in + math.pi) % (2 * math.pi) - math.pi     # the short way: the way the line goes
    offset = abs(float(a[0] * d[1] - a[1] * d[0])) / math.sqrt(dd)   # how near the axis the line passes
    if offset < SIDE_EPS and t0 >= 0 and t1 <= 1:    # right across it: either way is half round;
        ccw = (math.atan2(FRONT[1], FRONT[0]) - t_in) % (2 * math.pi) < span % (2 * math.pi)
        span = span % (2 * math.pi) if ccw else span % (2 * math.pi) - 2 * math.pi   # round the front
    n = max(1, math.ceil(abs(span) / ARC_STEP))
    arc = [np.array((math.cos(t_in + span * k / n), math.sin(t_in + span * k / n))) * R_CLEAR
           for k in range(1, n)]
    return [(float(x + c[0]), float(y + c[1])) for x, y in (enter, *arc, leave)]


def on_circle(p) -> np.ndarray:
    """`p` (about the base axis, inside the R_CLEAR circle) pushed out radially onto it (at the
    axis itself: to the front)."""
    r = float(np.linalg.norm(p))
    return p * (R_CLEAR / r) if r > 1e-9 else FRONT * R_CLEAR
