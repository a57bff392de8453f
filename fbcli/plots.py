"""ASCII plots of membership functions and densities: our own small renderer, stable for snapshots.

Each column of the plot takes the function's maximum over the column's sub-points, so a narrow
peak is never missed; curves are scaled together to the tallest one.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fbcli.numerals import number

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
    n = width * SUBSAMPLES
    xs = lo + (np.arange(n) + 0.5) * (hi - lo) / n
    ys = np.nan_to_num(np.asarray(density(xs), dtype=float), nan=0.0, posinf=0.0, neginf=0.0)
    return ys.reshape(width, SUBSAMPLES).max(axis=1)


def _peak(density, lo: float, hi: float) -> float:
    """The function's maximum on a fine grid (the y-axis top: 1.00 for a membership function)."""
    xs = np.linspace(lo, hi, PEAK_POINTS)
    ys = np.nan_to_num(np.asarray(density(xs), dtype=float), nan=0.0, posinf=0.0, neginf=0.0)
    return float(ys.max()) if ys.size else 0.0


def plot(curves: list[Curve], *, value: float | None = None, value_before: float | None = None,
         width: int = 60, height: int = 12, ascii: bool = False, lo: float = 0.0, hi: float = 1.0,
         left_label: str = "", right_label: str = "", lang: str = "en") -> list[str]:
    """Lines of a plot of `curves` over [lo, hi] with markers at `value` (and `value_before`); the
    axis numbers with `lang`'s decimal sign."""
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
        label = f"{number(top, '7.2f', lang)} {sym['tick']}" if r == 0 else f"{'':7} {sym['axis_v']}"
        lines.append(label + "".join(row).rstrip())
    lines.append(f"{number(0.0, '7.2f', lang)} {sym['corner']}" + sym["axis_h"] * width)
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


SERIES_MARKS = ("●", "▲", "■", "◆", "✚", "○")
SERIES_MARKS_ASCII = ("*", "^", "#", "@", "+", "o")


def series_plot(series: list[tuple[str, list[float | None]]], *, width: int = 60, height: int = 8,
                ascii: bool = False, integer: bool = False, lang: str = "en") -> list[str]:
    """Lines of a plot of y against run number 1..n, one mark per series (None: no point), with
    the same axes as `plot`; a legend line names each series' mark when there are several. More
    runs than columns: each column shows the mean of its runs."""
    sym = ASCII if ascii else UNICODE
    marks = SERIES_MARKS_ASCII if ascii else SERIES_MARKS
    n = max((len(ys) for _, ys in series), default=0)
    width = max(width, 1)
    if n > width:
        series = [(label, _binned(ys, n, width)) for label, ys in series]
        n_shown, n = n, width
    else:
        n_shown = n
    values = [y for _, ys in series for y in ys if y is not None]
    top = max(values, default=0.0) or 1.0
    if integer:
        top = float(max(1, int(top + 0.999)))
    grid = [[" "] * width for _ in range(height)]
    col = (lambda i: 0) if n <= 1 else (lambda i: int(round(i * (width - 1) / (n - 1))))
    for k, (_, ys) in enumerate(series):
        for i, y in enumerate(ys):
            if y is not None:
                grid[height - 1 - int(round(max(0.0, y) / top * (height - 1)))][col(i)] = marks[k % len(marks)]
    fmt = "7d" if integer else "7.2f"
    lines = []
    for r, row in enumerate(grid):                  # the bottom row is y = 0, the top one y = top
        label = (number(int(top) if integer else top, fmt, lang) + " " + sym["tick"] if r == 0 else
                 number(0 if integer else 0.0, fmt, lang) + " " + sym["tick"] if r == height - 1 else
                 f"{'':7} {sym['axis_v']}")
        lines.append(label + "".join(row).rstrip())
    lines.append(f"{'':7} {sym['corner']}" + sym["axis_h"] * width)
    ticks = f"1{'':>{max(0, width - 1 - len(str(n_shown)))}}{n_shown}" if n_shown > 1 else "1"
    lines.append(" " * 9 + ticks)
    if len(series) > 1:
        lines.append(" " * 9 + "  ".join(f"{marks[k % len(marks)]} {label}" for k, (label, _) in enumerate(series)))
    return lines


def _binned(ys: list[float | None], n: int, width: int) -> list[float | None]:
    """`ys` (of n runs) as `width` column means (None where a column has no value)."""
    sums, counts = [0.0] * width, [0] * width
    for i, y in enumerate(ys):
        if y is not None:
            c = i * width // n
            sums[c] += y
            counts[c] += 1
    return [s / c if c else None for s, c in zip(sums, counts)]
