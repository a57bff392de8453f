"""The report in the terminal: tables and, per task key, the learning curve and the dispersion
(pure: returns lines; the plots are fbcli.plots.series_plot, the REPL's plotting code)."""
from __future__ import annotations

import textwrap
import unicodedata
from typing import Any

from fbcli.messages import count
from fbcli.plots import series_plot
from fbcli.sanitise import visible
from fbcli.report.document import key_label, rows_of, task_keys
from fbcli.report.labels import empty_line, label
from fbcli.report.tables import (Table, execution_table, key_plots, key_sentences, measure_table,
                                 method_table, summary_table)

PLOT_HEIGHT = 7


def shown_width(text: str) -> int:
    """The columns `text` takes on a terminal once printed: as `visible` spells it (a U+202E is
    '<U+202E>', a tab '^I'), a wide or full-width character two, a combining mark none."""
    return sum(0 if unicodedata.combining(ch) or unicodedata.category(ch) in ("Mn", "Me", "Cf")
               else 2 if unicodedata.east_asian_width(ch) in ("W", "F") else 1 for ch in visible(text))


def _pad(cell: str, width: int, right: bool) -> str:
    shown = visible(cell)
    gap = " " * max(0, width - shown_width(shown))
    return gap + shown if right else shown + gap


def lines_of(table: Table, left: int = 2) -> list[str]:
    """Columns padded to their widest cell as shown (`shown_width`, every cell spelt by `visible`);
    the first `left` columns left-aligned, the rest right."""
    header, rows = table
    cols = list(zip(header, *rows)) if rows else [(h,) for h in header]
    widths = [max(shown_width(c) for c in col) for col in cols]
    return ["  ".join(_pad(c, w, i >= left) for i, (c, w) in enumerate(zip(r, widths))).rstrip()
            for r in [header, *rows]]


def fitted(table: Table, width: int, left: int = 2, keep: int = 1) -> list[str]:
    """lines_of(table) in `width` columns: when its rows are wider, its columns in groups one under
    the other (a blank line between), each group led by the first `keep` columns (who, which run)."""
    lines = lines_of(table, left)
    if all(len(x) <= width for x in lines) or len(table[0]) <= keep + 1:
        return lines
    head, rows = table
    widths = [max(len(c) for c in col) for col in zip(head, *rows)]
    lead = sum(widths[:keep]) + 2 * keep
    groups, cur, used = [], [], lead
    for i in range(keep, len(head)):
        if cur and used + widths[i] > width:
            groups.append(cur)
            cur, used = [], lead
        cur.append(i)
        used += widths[i] + 2
    groups.append(cur)
    out: list[str] = []
    for g in groups:
        cols = list(range(keep)) + g
        part = ([head[i] for i in cols], [[r[i] for i in cols] for r in rows])
        out += ([""] if out else []) + lines_of(part, min(left, keep))
    return out


def _one_user(table: Table, width: int = 10**6) -> list[str]:
    """The table without its user column when every row is the same user's (the title says whose),
    in `width` columns (fitted)."""
    head, rows = table
    if len({r[0] for r in rows}) == 1:
        return fitted((head[1:], [r[1:] for r in rows]), width, left=0)
    return fitted(table, width, keep=2)


def key_lines(doc: dict[str, Any], task: str, akey: str, *, width: int, ascii: bool, lang: str) -> list[str]:
    """One task key: its summary, executions, centre and dispersion after each, and the plots."""
    rows = rows_of(doc, task, akey)
    ok, pm, rule = ("ok", "+-", "-") if ascii else ("✓", "±", "─")
    title = key_label(rows[0], lang)
    lines = [rule * 2 + " " + title + " " + rule * max(2, width - len(title) - 4), ""]
    for sentence in key_sentences(doc, task, akey, lang):
        lines += textwrap.wrap(sentence, width)
    lines += [""] + _one_user(execution_table(rows, lang, ok), width) + [""]
    lines += [label("params", lang)] + _one_user(measure_table(rows, lang, pm), width)
    for title, series, integer in key_plots(doc, task, akey, lang):
        lines += ["", title] + series_plot(series, width=max(10, width - 12), height=PLOT_HEIGHT, ascii=ascii,
                                           integer=integer, lang=lang)
    return lines + [""]


def render(doc: dict[str, Any], *, width: int = 80, ascii: bool = False, lang: str = "en") -> list[str]:
    """The whole report as lines of text."""
    keys = task_keys(doc)
    lines = [label("title", lang) + (f" — {doc['database']}" if doc.get("database") else "")]
    if not doc["executions"]:
        return lines + [empty_line(doc, lang)]
    lines.append(label("overview", lang, users=count(len(doc["users"]), "user", lang),
                       keys=count(len(keys), "key", lang), runs=count(len(doc["executions"]), "execution", lang),
                       events=count(doc.get("events", "?"), "event", lang)))
    lines += ["", label("summary", lang)] + fitted(summary_table(doc, lang, full=False), width, keep=2)
    lines += [""] + textwrap.wrap(label("median_note", lang), width)
    if len(doc["methods"]) > 1:
        lines += ["", label("methods", lang)] + fitted(method_table(doc, lang), width, keep=2)
    lines.append("")
    for task, akey in keys:
        lines += key_lines(doc, task, akey, width=width, ascii=ascii, lang=lang)
    return lines + textwrap.wrap(label("segment_note", lang), width)
