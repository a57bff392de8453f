"""The report in the terminal: tables and, per task key, the learning curve and the dispersion
(pure: returns lines; the plots are fbcli.plots.series_plot, the REPL's plotting code)."""
from __future__ import annotations

import textwrap
from typing import Any

from fbcli.plots import series_plot
from fbcli.report.document import key_label, rows_of, task_keys, users_of
from fbcli.report.labels import label

PLOT_HEIGHT = 7


def _num(v: float | int | None) -> str:
    if v is None:
        return "—"
    return str(int(v)) if float(v).is_integer() else f"{v:.1f}"


def _table(header: list[str], rows: list[list[str]], left: int = 2) -> list[str]:
    """Columns padded to their widest cell; the first `left` columns left-aligned, the rest right."""
    cols = list(zip(header, *rows)) if rows else [(h,) for h in header]
    widths = [max(len(c) for c in col) for col in cols]
    out = []
    for r in [header, *rows]:
        cells = [c.ljust(w) if i < left else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))]
        out.append("  ".join(cells).rstrip())
    return out


def _drop_user(lines_rows: tuple[list[str], list[list[str]]], one_user: bool) -> list[str]:
    """The table without its user column when every row is the same user's (the title says whose)."""
    head, rows = lines_rows
    if one_user:
        return _table(head[1:], [r[1:] for r in rows], left=0)
    return _table(head, rows)


def summary_lines(doc: dict[str, Any], lang: str) -> list[str]:
    L = lambda k: label(k, lang)     # noqa: E731
    head = [L("user"), L("key"), L("runs"), L("corr"), L("first"), L("later"), L("clean"), L("ok"),
            L("undone"), L("reset")]
    rows = [[s["user"], key_label(s), str(s["executions"]), str(s["corrections"]), _num(s["median_first"]),
             _num(s["median_later"]), _num(s["first_without_correction"]), str(s["approved"]), str(s["undone"]),
             str(s["resets"])] for s in doc["summary"]]
    return _table(head, rows)


def summary_sentence(s: dict[str, Any], lang: str) -> str:
    """One summary row in words."""
    return label("sentence", lang, user=s["user"], runs=s["executions"], corr=s["corrections"],
                 first=_num(s["median_first"]), later=_num(s["median_later"]),
                 clean=_num(s["first_without_correction"]), ok=s["approved"], undone=s["undone"],
                 resets=s["resets"])


def method_lines(doc: dict[str, Any], lang: str) -> list[str]:
    L = lambda k: label(k, lang)     # noqa: E731
    head = [L("family"), L("rules"), L("seqs"), L("runs"), L("corr"), L("first"), L("later"), L("clean")]
    rows = [[m["family"], m["rules"], str(m["sequences"]), str(m["executions"]), str(m["corrections"]),
             _num(m["median_first"]), _num(m["median_later"]), _num(m["first_without_correction"])]
            for m in doc["methods"]]
    return _table(head, rows)


def _params_of(rows: list[dict[str, Any]]) -> list[str]:
    names: dict[str, None] = {}
    for r in rows:
        for n in r["corrections_by_param"]:
            names.setdefault(n, None)
        for n in r["params"]:
            names.setdefault(n, None)
    return list(names)


def execution_lines(rows: list[dict[str, Any]], lang: str, ok: str, params: list[str]) -> list[str]:
    L = lambda k: label(k, lang)     # noqa: E731
    head = [L("user"), L("n"), L("corr"), *params, L("ok"), L("undone"), L("reset")]
    table = [[r["user"], str(r["execution"]), str(r["corrections"]),
              *(str(r["corrections_by_param"].get(p, 0)) for p in params),
              ok if r["approved"] else "", str(r["undone"]) if r["undone"] else "", ok if r["reset"] else ""]
             for r in rows]
    return _drop_user((head, table), len({r["user"] for r in rows}) == 1)


def measure_lines(rows: list[dict[str, Any]], lang: str, pm: str, params: list[str]) -> list[str]:
    head = [label("user", lang), label("n", lang), *params]

    def cell(r, p):
        m = r["params"].get(p)
        if not m or m["center"] is None:
            return ""
        return f"{m['center']:.3f}{pm}{m['dispersion']:.3f}"
    return _drop_user((head, [[r["user"], str(r["execution"]), *(cell(r, p) for p in params)] for r in rows]),
                      len({r["user"] for r in rows}) == 1)


def _dispersions(rows: list[dict[str, Any]], param: str) -> list[float | None]:
    out = []
    for r in rows:
        m = r["params"].get(param)
        out.append(m["dispersion"] if m and m["dispersion"] is not None else None)
    return out


def key_lines(doc: dict[str, Any], task: str, akey: str, *, width: int, ascii: bool, lang: str) -> list[str]:
    """One task key: its executions, centre and dispersion after each, and the two plots."""
    rows = rows_of(doc, task, akey)
    users = users_of(rows)
    params = _params_of(rows)
    ok, pm, rule = ("ok", "+-", "-") if ascii else ("✓", "±", "─")
    title = key_label(rows[0])
    lines = [rule * 2 + " " + title + " " + rule * max(2, width - len(title) - 4), ""]
    for s in doc["summary"]:
        if s["task"] == task and s["args_key"] == akey:
            lines += textwrap.wrap(summary_sentence(s, lang), width)
    lines.append("")
    lines += execution_lines(rows, lang, ok, params) + [""]
    lines += [label("params", lang)] + measure_lines(rows, lang, pm, params) + [""]
    plot_w = max(10, width - 12)
    per_user = [(u, rows_of(doc, task, akey, u)) for u in users]
    lines.append(label("curve", lang))
    lines += series_plot([(u, [r["corrections"] for r in rs]) for u, rs in per_user], width=plot_w,
                         height=PLOT_HEIGHT, ascii=ascii, integer=True)
    with_disp = [p for p in params if any(v is not None for v in _dispersions(rows, p))]
    if len(users) == 1 and with_disp:
        lines += ["", label("dispersion_all", lang)]
        lines += series_plot([(p, _dispersions(rows, p)) for p in with_disp], width=plot_w,
                             height=PLOT_HEIGHT, ascii=ascii)
    else:
        for p in with_disp:
            lines += ["", label("dispersion", lang, param=p)]
            lines += series_plot([(u, _dispersions(rs, p)) for u, rs in per_user], width=plot_w,
                                 height=PLOT_HEIGHT, ascii=ascii)
    return lines + [""]


def render(doc: dict[str, Any], *, width: int = 80, ascii: bool = False, lang: str = "en") -> list[str]:
    """The whole report as lines of text."""
    keys = task_keys(doc)
    lines = [label("title", lang) + (f" — {doc['database']}" if doc.get("database") else "")]
    if not doc["executions"]:
        users = doc["filters"].get("users") or []
        which = (" (" + ", ".join(users) + ")") if users else ""
        return lines + [label("empty", lang, which=which)]
    lines.append(label("overview", lang, users=len(doc["users"]), keys=len(keys),
                       runs=len(doc["executions"]), events=doc.get("events", "?")))
    lines += ["", label("summary", lang)] + summary_lines(doc, lang)
    lines += [""] + textwrap.wrap(label("median_note", lang), width)
    if len(doc["methods"]) > 1:
        lines += ["", label("methods", lang)] + method_lines(doc, lang)
    lines.append("")
    for task, akey in keys:
        lines += key_lines(doc, task, akey, width=width, ascii=ascii, lang=lang)
    lines += textwrap.wrap(label("segment_note", lang), width)
    return lines
