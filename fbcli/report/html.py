"""The report as one self-contained HTML file: the same tables and numbers as the terminal, with
inline SVG plots (no script, no network, nothing to install; it prints and scales as vectors)."""
from __future__ import annotations

import html
import json
from typing import Any

from fbcli.numerals import number
from fbcli.report.document import key_label, rows_of, task_keys
from fbcli.report.labels import empty_line, label
from fbcli.report.tables import (execution_table, key_plots, key_sentences, measure_table, method_table, num,
                                 summary_table)

COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b")
W, H, LEFT, RIGHT, TOP, BOTTOM = 640, 240, 48, 16, 28, 36

CSS = """body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222}
table{border-collapse:collapse;margin:.5em 0 1em}th,td{padding:2px 8px;text-align:right;border-bottom:1px solid #ddd;white-space:nowrap}
th:first-child,td:first-child,th:nth-child(2),td:nth-child(2){text-align:left}
h2{margin-top:2em;border-bottom:2px solid #444}.note{color:#555;font-size:12px}
svg{display:block;margin:.5em 0}svg text{font:11px sans-serif}"""


def _e(v: Any) -> str:
    return html.escape("" if v is None else str(v))


def _table(header: list[str], rows: list[list[Any]], cls: str) -> str:
    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{_e(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f'<table class="{cls}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


def svg_chart(series: list[tuple[str, list[float | None]]], title: str, *, integer: bool = False,
              x_label: str = "execution", lang: str = "en") -> str:
    """A line chart of y against run number 1..n: one polyline and its points per series (the
    numbers a reader sees with `lang`'s decimal sign; the drawing's coordinates are SVG's)."""
    n = max((len(ys) for _, ys in series), default=0)
    top = max((y for _, ys in series for y in ys if y is not None), default=0.0) or 1.0
    if integer:
        top = float(max(1, int(top + 0.999)))
    pw, ph = W - LEFT - RIGHT, H - TOP - BOTTOM
    x = (lambda i: LEFT + pw / 2) if n <= 1 else (lambda i: LEFT + i * pw / (n - 1))
    y = lambda v: TOP + ph - max(0.0, v) / top * ph      # noqa: E731
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" class="chart" width="{W}" height="{H}" '
           f'viewBox="0 0 {W} {H}" role="img" aria-label="{_e(title)}">',
           f'<text x="{LEFT}" y="16" font-weight="bold">{_e(title)}</text>',
           f'<line class="axis" x1="{LEFT}" y1="{TOP + ph}" x2="{LEFT + pw}" y2="{TOP + ph}" stroke="#444"/>',
           f'<line class="axis" x1="{LEFT}" y1="{TOP}" x2="{LEFT}" y2="{TOP + ph}" stroke="#444"/>']
    for k in range(5):                                   # y ticks: 0, top/4, ..., top
        v = top * k / 4
        if integer and not float(v).is_integer():
            continue
        out.append(f'<line x1="{LEFT - 4}" y1="{y(v):.1f}" x2="{LEFT + pw}" y2="{y(v):.1f}" stroke="#eee"/>'
                   f'<text x="{LEFT - 6}" y="{y(v) + 4:.1f}" text-anchor="end">'
                   f'{int(v) if integer else number(v, ".2f", lang)}</text>')
    step = max(1, n // 10)
    for i in range(0, n, step):
        out.append(f'<text x="{x(i):.1f}" y="{TOP + ph + 14}" text-anchor="middle">{i + 1}</text>')
    out.append(f'<text x="{LEFT + pw / 2}" y="{H - 4}" text-anchor="middle">{_e(x_label)}</text>')
    for k, (name, ys) in enumerate(series):
        colour = COLOURS[k % len(COLOURS)]
        pts = [(x(i), y(v), v, i) for i, v in enumerate(ys) if v is not None]
        if len(pts) > 1:
            out.append(f'<polyline class="series" fill="none" stroke="{colour}" stroke-width="1.5" points="'
                       + " ".join(f"{px:.1f},{py:.1f}" for px, py, _, _ in pts) + '"/>')
        if len(pts) <= 200:
            for px, py, v, i in pts:
                out.append(f'<circle class="point" cx="{px:.1f}" cy="{py:.1f}" r="3" fill="{colour}">'
                           f'<title>{_e(name)} #{i + 1}: {num(v, lang) if integer else number(v, ".3f", lang)}</title></circle>')
        lx = LEFT + pw - 120
        ly = TOP + 4 + 14 * k
        out.append(f'<rect x="{lx}" y="{ly}" width="10" height="10" fill="{colour}"/>'
                   f'<text x="{lx + 14}" y="{ly + 9}">{_e(name)}</text>')
    out.append("</svg>")
    return "".join(out)


def _key(doc: dict[str, Any], task: str, akey: str, lang: str) -> str:
    rows = rows_of(doc, task, akey)
    parts = [f"<h2>{_e(key_label(rows[0], lang))}</h2>",
             *(f'<p class="sentence">{_e(s)}</p>' for s in key_sentences(doc, task, akey, lang)),
             _table(*execution_table(rows, lang, "✓"), "executions"),
             f"<p>{_e(label('params', lang))}</p>", _table(*measure_table(rows, lang, " ± "), "measures")]
    parts += [svg_chart(series, title, integer=integer, x_label=label("execution", lang), lang=lang)
              for title, series, integer in key_plots(doc, task, akey, lang)]
    return "".join(parts)


# Inside a <script> element the HTML parser looks for "</script" and, after "<!--", for "<script"
# (which hides the next "</script>"): no "<" may be left raw, nor ">" and "&" for good measure. In
# JSON those appear only within strings, where "\u003c" is the same text.
_SCRIPT_UNSAFE = str.maketrans({"<": "\\u003c", ">": "\\u003e", "&": "\\u0026", "\u2028": "\\u2028",
                                "\u2029": "\\u2029"})


def script_json(doc: Any) -> str:
    """`doc` as JSON that a <script type="application/json"> element holds verbatim: whatever
    its strings hold (a user named "<!--<script>" or "</script>"), the element ends where fbcli
    ended it and its text json.loads back to `doc`."""
    text = json.dumps(doc, ensure_ascii=True, allow_nan=False)
    return text.translate(_SCRIPT_UNSAFE)


def render_html(doc: dict[str, Any], *, lang: str = "en") -> str:
    """The whole report as one HTML document (the JSON document is embedded, for re-use)."""
    title = label("title", lang)
    body = [f"<h1>{_e(title)}</h1>"]
    if doc.get("database"):
        body.append(f'<p class="note">{_e(doc["database"])}</p>')
    if not doc["executions"]:
        body.append(f'<p class="empty">{_e(empty_line(doc, lang))}</p>')
    else:
        body.append(f"<p>{_e(label('overview', lang, users=len(doc['users']), keys=len(task_keys(doc)), runs=len(doc['executions']), events=doc.get('events', '?')))}</p>")
        body += [f"<h2>{_e(label('summary', lang))}</h2>", _table(*summary_table(doc, lang), "summary"),
                 f'<p class="note">{_e(label("median_note", lang))}</p>']
        if len(doc["methods"]) > 1:
            body += [f"<h2>{_e(label('methods', lang))}</h2>", _table(*method_table(doc, lang), "methods")]
        body += [_key(doc, task, akey, lang) for task, akey in task_keys(doc)]
        body.append(f'<p class="note">{_e(label("segment_note", lang))}</p>')
    data = script_json(doc)
    return (f'<!DOCTYPE html>\n<html lang="{lang}"><head><meta charset="utf-8"><title>{_e(title)}</title>'
            f"<style>{CSS}</style></head><body>{''.join(body)}"
            f'<script type="application/json" id="report-data">{data}</script></body></html>\n')
