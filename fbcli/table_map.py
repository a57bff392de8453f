"""A top-down map of the work cell as text: the table, the shelf and the box, the tools, the
held object, the arm, and where the learned place model would put things (shading).

Seen from above with the operator at the bottom: x runs left -> right, y near (bottom) ->
far (top), as in the world frame. Pure: it draws a SceneView, it reads no simulator.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from fbcli.messages import OBJECTS_ES
from fbcli.robot import layout

X_RANGE = (-0.90, 0.86)                    # metres shown along x (box .. shelf)
Y_RANGE = (-0.34, 0.56)                    # metres shown along y (near edge .. the arm)
LETTERS = {"screwdriver": "s", "wrench": "w", "pliers": "p", "cube": "c", "hammer": "h", "button": "b"}
UNICODE = {"h": "─", "v": "│", "tl": "┌", "tr": "┐", "bl": "└", "br": "┘", "shade": " ░▒▓█", "arm": "◉"}
ASCII = {"h": "-", "v": "|", "tl": "+", "tr": "+", "bl": "+", "br": "+", "shade": " .:=#", "arm": "@"}
MIN_COLS = 24


@dataclass(frozen=True)
class SceneView:
    """What the map shows: tool positions (world x, y), the held tool, and the place model.

    `shade(x, y)` gives the learned place model's membership (0..1) at world (x, y), or is None.
    """

    objects: dict[str, tuple[float, float]] = field(default_factory=dict)
    held: str | None = None
    place: str | None = None
    shade: Callable[[float, float], float] | None = None


def map_size(width: int) -> tuple[int, int]:
    """Columns and rows of a map `width` characters wide (a character is about twice as tall as wide)."""
    cols = max(MIN_COLS, width)
    span_x, span_y = X_RANGE[1] - X_RANGE[0], Y_RANGE[1] - Y_RANGE[0]
    rows = max(6, round(cols * span_y / span_x / 2))
    return cols, rows


def draw_map(view: SceneView, width: int, *, ascii: bool = False, es: bool = False) -> list[str]:
    """The map's rows, `width` characters wide (its legend: `legend`)."""
    sym = ASCII if ascii else UNICODE
    cols, rows = map_size(width)
    grid = [[" "] * cols for _ in range(rows)]

    def col(x: float) -> int:
        return min(cols - 1, max(0, int((x - X_RANGE[0]) / (X_RANGE[1] - X_RANGE[0]) * cols)))

    def row(y: float) -> int:
        return min(rows - 1, max(0, int((Y_RANGE[1] - y) / (Y_RANGE[1] - Y_RANGE[0]) * rows)))

    def centre(c: int, r: int) -> tuple[float, float]:
        x = X_RANGE[0] + (c + 0.5) * (X_RANGE[1] - X_RANGE[0]) / cols
        y = Y_RANGE[1] - (r + 0.5) * (Y_RANGE[1] - Y_RANGE[0]) / rows
        return x, y

    if view.shade is not None:
        levels = sym["shade"]
        for r in range(rows):
            for c in range(cols):
                mu = float(view.shade(*centre(c, r)))
                if mu > 0.02:
                    grid[r][c] = levels[min(len(levels) - 1, 1 + int(mu * (len(levels) - 1)))]
    for (x0, x1), (y0, y1) in ((layout.SHELF_X, layout.SHELF_Y), (layout.BOX_X, layout.BOX_Y),
                               (layout.TABLE_X, layout.TABLE_Y)):          # the table's outline on top
        _rect(grid, sym, col(x0), col(x1), row(y1), row(y0))
    for name, (x0, x1), (y0, y1) in (("shelf" if not es else "estante", layout.SHELF_X, layout.SHELF_Y),
                                     ("box" if not es else "caja", layout.BOX_X, layout.BOX_Y)):
        _label(grid, name, col(x0) + 1, col(x1) - 1, row(y1) + 1 if row(y0) - row(y1) > 1 else row(y1))
    bx, by = layout.ROBOT_BASE[:2]
    grid[row(by)][col(bx)] = sym["arm"]
    for name, (x, y) in sorted(view.objects.items()):
        letter = LETTERS.get(name, name[:1])
        grid[row(y)][col(x)] = letter.upper() if name == view.held else letter
    return ["".join(r).rstrip() for r in grid]


def legend(view: SceneView, *, ascii: bool = False, es: bool = False) -> str:
    """One line saying what the letters and the shading mean."""
    sym = ASCII if ascii else UNICODE
    names = [f"{LETTERS.get(n, n[:1])} {OBJECTS_ES.get(n, n).split(' ', 1)[-1] if es else n}"
             for n in view.objects]
    parts = [*names, f"{sym['arm']} " + ("brazo" if es else "arm")]
    if view.held:
        parts.append(f"{LETTERS.get(view.held, view.held[:1]).upper()} " + ("en la pinza" if es else "held"))
    if view.shade is not None:
        parts.append(sym["shade"][1:4] + " " + ("el lugar aprendido" if es else "learned place"))
    return ("Vista desde arriba (tú abajo): " if es else "Top view (you at the bottom): ") + " · ".join(parts)


def _rect(grid, sym, c0: int, c1: int, r0: int, r1: int) -> None:
    for c in range(c0, c1 + 1):
        for r in (r0, r1):
            if grid[r][c] in (" ",) or grid[r][c] in sym["shade"]:
                grid[r][c] = sym["h"]
    for r in range(r0, r1 + 1):
        for c in (c0, c1):
            grid[r][c] = sym["v"]
    grid[r0][c0], grid[r0][c1], grid[r1][c0], grid[r1][c1] = sym["tl"], sym["tr"], sym["bl"], sym["br"]


def _label(grid, text: str, c0: int, c1: int, r: int) -> None:
    room = c1 - c0 + 1
    if room < 3:
        return
    if len(text) > room:
        text = text[:room - 1] + "."
    start = c0 + (room - len(text)) // 2
    for i, ch in enumerate(text):
        if grid[r][start + i] == " ":
            grid[r][start + i] = ch


def scene_view(session) -> SceneView | None:
    """The SceneView of a session's robot now (None when the robot has not been started)."""
    robot = getattr(session, "robot_started", None)
    if robot is None:
        return None
    try:
        objects = {n: tuple(robot.object_position(n)[:2]) for n in (*layout.OBJECTS, "button")}
        held = getattr(robot.grasp, "held", None)
    except Exception:  # noqa: BLE001 - a picture must never break a turn
        return None
    run = getattr(session, "run", None)
    shade, place = None, None
    if run is not None and run.args.get("place") and {"place.x", "place.y"} <= set(run.models):
        place = run.args["place"]
        shade = _place_shade(run)
    return SceneView(objects=objects, held=held, place=place, shade=shade)


def _place_shade(run):
    """Membership of world (x, y) in the run's place.x and place.y models, each scaled to peak 1."""
    fx, fy = run.models["place.x"].density, run.models["place.y"].density
    sx, sy = run.specs["place.x"], run.specs["place.y"]
    grid = np.linspace(0.0, 1.0, 2001)
    px = float(np.max(fx(grid))) or 1.0
    py = float(np.max(fy(grid))) or 1.0

    def shade(x: float, y: float) -> float:
        u, v = float(sx.from_world(x)), float(sy.from_world(y))
        if not (0.0 <= u <= 1.0 and 0.0 <= v <= 1.0):
            return 0.0
        return float(fx(np.array([u]))[0]) / px * float(fy(np.array([v]))[0]) / py
    return shade
