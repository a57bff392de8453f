"""ASCII plots of membership functions and densities: our own small renderer, stable for snapshots.

Each column of the plot takes the function's maximum over the column's sub-points, so a narrow
peak is never missed; curves are scaled together to the tallest one.
"""
from __future__ import annotations

from dataclasses import dataclass

UNICODE = {"after": "●", "before": "·", "axis_v": "│", "axis_h": "─", "corner": "└", "tick": "┤",
           "value": "▲", "value_before": "△"}
ASCII = {"after": "*", "before": ".", "axis_v": "|", "axis_h": "-", "corner": "+", "tick": "+",
         "value": "^", "value_before": "'"}
SUBSAMPLES = 8
PEAK_POINTS = 20001


@dataclass(frozen=True)
class Curve:
    """One function to draw: `density(x)` on [0, 1], with the role 'after' or 'before'."""

    density: object
    role: str = "after"


def _column_heights(density, width: int, lo: float, hi: float):
    import numpy as np
    n = width * SUBSAMPLES
    xs = lo + (np.arange(n) + 0.5) * (hi - lo) / n
    ys = np.nan_to_num(np.asarray(density(xs), dtype=float), nan=0.0, posinf=0.0, neginf=0.0)
    return ys.reshape(width, SUBSAMPLES).max(axis=1)


def _peak(density, lo: float, hi: float) -> float:
    """The function's maximum on a fine grid (the y-axis top: 1.00 for a membership function)."""
    import numpy as np
    xs = np.linspace(lo, hi, PEAK_POINTS)
    ys = np.nan_to_num(np.asarray(density(xs), dtype=float), nan=0.0, posinf=0.0, neginf=0.0)
    return float(ys.max()) if ys.size else 0.0


def plot(curves: list[Curve], *, value: float | None = None, value_before: float | None = None,
         width: int = 60, height: int = 12, ascii: bool = False, lo: float = 0.0, hi: float = 1.0,
         left_label: str = "", right_label: str = "") -> list[str]:
    """Lines of a plot of `curves` over [lo, hi] with markers at `value` (and `value_before`)."""
    sym = ASCII if ascii else UNICODE
    cols = [(_column_heights(c.density, width, lo, hi), c.role) for c in curves]
    top = max((_peak(c.density, lo, hi) for c in curves), default=0.0) or 1.0
    grid = [[" "] * width for _ in range(height)]
    for heights, role in sorted(cols, key=lambda hc: hc[1] == "after"):   # 'after' drawn last, on top
        rows = [None if h <= 0 else height - 1 - min(height - 1, int(round(h / top * (height - 1))))
                for h in heights]
        for i, row in enumerate(rows):
            if row is None or row == height - 1:       # nothing, or too low to tell from the axis
                continue
            # join to the neighbours so steep flanks stay continuous
            nb = [r for r in (rows[i - 1] if i else None, rows[i + 1] if i + 1 < width else None)
                  if r is not None]
            low = max([row] + [min(height - 2, r - 1) for r in nb if r > row])
            for r in range(row, low + 1):
                grid[r][i] = sym[role]
    lines = []
    for r, row in enumerate(grid):
        label = f"{top:7.2f} {sym['tick']}" if r == 0 else f"{'':7} {sym['axis_v']}"
        lines.append(label + "".join(row).rstrip())
    lines.append(f"{0.0:7.2f} {sym['corner']}" + sym["axis_h"] * width)
    marks = [" "] * width
    for v, key in ((value_before, "value_before"), (value, "value")):
        if v is not None:
            i = min(width - 1, max(0, int((v - lo) / (hi - lo) * width)))
            marks[i] = sym[key]
    lines.append(" " * 9 + "".join(marks).rstrip())
    if left_label or right_label:
        gap = max(1, width - len(left_label) - len(right_label))
        lines.append(" " * 9 + left_label + " " * gap + right_label)
    return lines
