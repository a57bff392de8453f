"""What the report's tables and plots hold, as (header, rows) of cells and (label, values) series:
one source for the terminal and the HTML renderers, so both show the same numbers."""
from __future__ import annotations

from typing import Any

from fbcli.domain import FAMILY_ES, RULES_ES
from fbcli.messages import count, param_label
from fbcli.numerals import number
from fbcli.report.document import key_label, rows_of, users_of
from fbcli.report.labels import label

Table = tuple[list[str], list[list[str]]]
Series = list[tuple[str, list[float | None]]]


def num(v: float | int | None, lang: str) -> str:
    """A count or a median: '3', '0.5' («0,5»), or '—' for none."""
    if v is None:
        return "—"
    return str(int(v)) if float(v).is_integer() else number(v, ".1f", lang)


def summary_table(doc: dict[str, Any], lang: str, *, full: bool = True) -> Table:
    """Per user and task key; `full` adds OK, undone and resets (the terminal has them in a sentence)."""
    L = lambda k: label(k, lang)     # noqa: E731
    head = [L("user"), L("key"), L("runs"), L("corr"), L("first"), L("later"), L("clean")]
    rows = [[s["user"], key_label(s, lang), str(s["executions"]), str(s["corrections"]), num(s["median_first"], lang),
             num(s["median_later"], lang), num(s["first_without_correction"], lang)] for s in doc["summary"]]
    if full:
        head += [L("ok"), L("undone"), L("reset")]
        for r, s in zip(rows, doc["summary"]):
            r += [str(s["approved"]), str(s["undone"]), str(s["resets"])]
    return head, rows


def summary_sentence(s: dict[str, Any], lang: str) -> str:
    """One summary row in words."""
    return label("sentence", lang, user=s["user"], runs=count(s["executions"], "execution", lang),
                 corr=count(s["corrections"], "correction", lang),
                 first=num(s["median_first"], lang), later=num(s["median_later"], lang),
                 clean=num(s["first_without_correction"], lang), ok=count(s["approved"], "approved", lang),
                 undone=count(s["undone"], "undone", lang), resets=count(s["resets"], "reset", lang))


def key_sentences(doc: dict[str, Any], task: str, akey: str, lang: str) -> list[str]:
    return [summary_sentence(s, lang) for s in doc["summary"] if s["task"] == task and s["args_key"] == akey]


def method_table(doc: dict[str, Any], lang: str) -> Table:
    L = lambda k: label(k, lang)     # noqa: E731
    head = [L("family"), L("rules"), L("seqs"), L("runs"), L("corr"), L("first"), L("later"), L("clean")]
    es = lang == "es"
    rows = [[FAMILY_ES.get(m["family"], m["family"]) if es else m["family"],
             RULES_ES.get(m["rules"], m["rules"]) if es else m["rules"], str(m["sequences"]), str(m["executions"]), str(m["corrections"]),
             num(m["median_first"], lang), num(m["median_later"], lang), num(m["first_without_correction"], lang)]
            for m in doc["methods"]]
    return head, rows


def params_of(rows: list[dict[str, Any]]) -> list[str]:
    """The parameters of these executions' rows, in the library's order."""
    names: dict[str, None] = {}
    for r in rows:
        for n in (*r["corrections_by_param"], *r["params"]):
            names.setdefault(n, None)
    return list(names)


def execution_table(rows: list[dict[str, Any]], lang: str, ok: str) -> Table:
    L = lambda k: label(k, lang)     # noqa: E731
    params = params_of(rows)
    head = [L("user"), L("n"), L("corr"), *(param_label(p, lang) for p in params), L("ok"), L("undone"), L("reset")]
    cells = [[r["user"], str(r["execution"]), str(r["corrections"]),
              *(str(r["corrections_by_param"].get(p, 0)) for p in params),
              ok if r["approved"] else "", str(r["undone"]) if r["undone"] else "", ok if r["reset"] else ""]
             for r in rows]
    return head, cells


def measure_table(rows: list[dict[str, Any]], lang: str, pm: str) -> Table:
    """Centre and dispersion of each parameter after each execution."""
    params = params_of(rows)

    def cell(r, p):
        m = r["params"].get(p)
        return "" if not m or m["center"] is None else \
            f"{number(m['center'], '.3f', lang)}{pm}{number(m['dispersion'], '.3f', lang)}"
    return ([label("user", lang), label("n", lang), *(param_label(p, lang) for p in params)],
            [[r["user"], str(r["execution"]), *(cell(r, p) for p in params)] for r in rows])


def dispersions(rows: list[dict[str, Any]], param: str) -> list[float | None]:
    out = []
    for r in rows:
        m = r["params"].get(param)
        out.append(m["dispersion"] if m and m["dispersion"] is not None else None)
    return out


def key_plots(doc: dict[str, Any], task: str, akey: str, lang: str) -> list[tuple[str, Series, bool]]:
    """(title, series, integer) of a task key's plots: corrections per execution, one series per
    user; the dispersion per execution, one series per parameter (one user) or per user (several)."""
    rows = rows_of(doc, task, akey)
    users, params = users_of(rows), params_of(rows)
    per_user = [(u, rows_of(doc, task, akey, u)) for u in users]
    plots = [(label("curve", lang), [(u, [r["corrections"] for r in rs]) for u, rs in per_user], True)]
    with_disp = [p for p in params if any(v is not None for v in dispersions(rows, p))]
    if len(users) == 1 and with_disp:
        plots.append((label("dispersion_all", lang), [(param_label(p, lang), dispersions(rows, p)) for p in with_disp],
                      False))
    else:
        plots += [(label("dispersion", lang, param=param_label(p, lang)), [(u, dispersions(rs, p)) for u, rs in per_user],
                   False)
                  for p in with_disp]
    return plots
