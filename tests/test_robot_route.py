"""route.around_base: the route round the arm's base, without a simulator."""
import math

import numpy as np

from fbcli.robot import layout
from fbcli.robot.route import ARC_STEP, R_CLEAR, around_base

BASE = np.array(layout.ROBOT_BASE[:2])
TARGETS = [(0.68, 0.30), (-0.70, 0.30), (0.15, -0.05), (-0.45, 0.02), (0.0, -0.21)]   # shelf, box, table, rack, operator


def _route(a, b):
    return [tuple(a), *around_base(a, b), tuple(b)]


def _points(route, step=0.005):
    out = []
    for p, q in zip(route, route[1:]):
        p, q = np.array(p), np.array(q)
        n = max(1, math.ceil(np.linalg.norm(q - p) / step))
        out += [p + (q - p) * k / n for k in range(n + 1)]
    return np.array(out)


def _apart(r1, r2) -> float:
    """The Hausdorff distance between two routes (m)."""
    s1, s2 = _points(r1), _points(r2)
    d = np.linalg.norm(s1[:, None] - s2[None], axis=2)
    return float(max(d.min(1).max(), d.min(0).max()))


def test_a_few_millimetres_at_the_start_move_the_route_a_few_millimetres():
    # session 5's route flipped: from (-0.728, -0.210) to the shelf it went straight past the base,
    # from 3 mm to the right round an arc bulging 0.44 m away
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(300):
        a = (rng.uniform(-0.85, 0.85), rng.uniform(-0.3, 0.4))
        if np.linalg.norm(np.array(a) - BASE) < 0.3:
            continue                        # (the TCP is never that near the base axis)
        b = TARGETS[rng.integers(len(TARGETS))]
        for da in ((0.003, 0.0), (0.0, 0.003)):
            worst = max(worst, _apart(_route(a, b), _route((a[0] + da[0], a[1] + da[1]), b)))
    assert worst < 0.01
    assert _apart(_route((-0.7281, -0.2103), (0.68, 0.30)), _route((-0.7251, -0.2103), (0.68, 0.30))) < 0.01


def test_the_route_keeps_clear_of_the_base_and_is_straight_where_the_line_is():
    for a in [(-0.70, 0.30), (-0.45, 0.02), (-0.728, -0.21), (0.15, -0.05)]:
        for b in TARGETS:
            route = _points(_route(a, b))
            sag = R_CLEAR * (1 - math.cos(ARC_STEP / 2))         # a chord between two via points
            assert np.linalg.norm(route - BASE, axis=1).min() >= R_CLEAR - sag - 1e-9, (a, b)
    assert around_base((0.15, -0.05), (0.0, -0.21)) == []          # the line keeps away: straight
    # box to shelf: round the front of the base (the table's side), never behind it
    via = np.array(around_base((-0.70, 0.30), (0.68, 0.30)))
    assert len(via) >= 3 and (via[:, 1] < BASE[1]).all()
    assert np.allclose(np.linalg.norm(via - BASE, axis=1), R_CLEAR)


def test_a_line_right_across_the_base_axis_goes_round_the_front_whichever_side_it_passes():
    for dy in (-0.01, 0.01):                 # passing 1 cm in front of the axis, or 1 cm behind it
        via = np.array(around_base((-0.7, BASE[1] + dy), (0.7, BASE[1] + dy)))
        assert via[len(via) // 2][1] < BASE[1] - 0.9 * R_CLEAR
