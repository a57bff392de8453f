"""`show progress` in the REPL: the report of the current user and task, as a Turn's lines."""
from __future__ import annotations

from fbcli.report.document import build, task_keys
from fbcli.report.labels import label
from fbcli.report.text import key_lines

WIDTH = 76          # a Turn's lines are text, indented by the REPL: they fit an 80-column terminal


def progress_lines(db, user: str, task: str | None, args_key: str | None, lang: str,
                   width: int = WIDTH) -> tuple[str, tuple[str, ...]]:
    """(heading, lines): the summary, executions and plots of `user` on the current task key
    (every key of `task`, or of every task, when there is no current one)."""
    doc = build(db, users=[user], task=task)
    keys = [k for k in task_keys(doc) if args_key is None or k[1] == args_key]
    if not keys:
        return label("no_progress", lang, who=user), ()
    doc = dict(doc, executions=[r for r in doc["executions"] if (r["task"], r["args_key"]) in keys],
               summary=[s for s in doc["summary"] if (s["task"], s["args_key"]) in keys])
    lines: list[str] = []
    for t, k in keys:
        lines += key_lines(doc, t, k, width=width, ascii=False, lang=lang)
    return label("progress", lang, user=user), tuple(lines)
