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


def _one_user(table: Table) -> list[str]:
    """The table without its user column when every row is the same user's (the title says whose)."""
    head, rows = table
    if len({r[0] for r in rows}) == 1:
        return lines_of((head[1:], [r[1:] for r in rows]), left=0)
    return lines_of(table)


def key_lines(doc: dict[str, Any], task: str, akey: str, *, width: int, ascii: bool, lang: str) -> list[str]:
    """One task key: its summary, executions, centre and dispersion after each, and the plots."""
    rows = rows_of(doc, task, akey)
    ok, pm, rule = ("ok", "+-", "-") if ascii else ("✓", "±", "─")
    title = key_label(rows[0], lang)
    lines = [rule * 2 + " " + title + " " + rule * max(2, width - len(title) - 4), ""]
    for sentence in key_sentences(doc, task, akey, lang):
        lines += textwrap.wrap(sentence, width)
    lines += [""] + _one_user(execution_table(rows, lang, ok)) + [""]
    lines += [label("params", lang)] + _one_user(measure_table(rows, lang, pm))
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
    lines += ["", label("summary", lang)] + lines_of(summary_table(doc, lang, full=False))
    lines += [""] + textwrap.wrap(label("median_note", lang), width)
    if len(doc["methods"]) > 1:
        lines += ["", label("methods", lang)] + lines_of(method_table(doc, lang))
    lines.append("")
    for task, akey in keys:
        lines += key_lines(doc, task, akey, width=width, ascii=ascii, lang=lang)
    return lines + textwrap.wrap(label("segment_note", lang), width)
