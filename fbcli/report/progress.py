"""`show progress` in the REPL: the report of the current user and task, as a Turn carries it
(the data; the front end lays it out to its width: Progress.lines)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fbcli.report.document import build, task_keys
from fbcli.report.labels import label
from fbcli.report.text import key_lines

WIDTH = 76          # progress_lines' default: an 80-column terminal, indented


@dataclass(frozen=True)
class Progress:
    """The report document of one user, cut to the task keys shown, and those keys."""

    doc: dict[str, Any]
    keys: tuple[tuple[str, str], ...]
    lang: str

    def lines(self, width: int, ascii: bool = False) -> list[str]:
        """The summary, executions and plots of each key in `width` columns (plain ASCII: `ascii`)."""
        out: list[str] = []
        for t, k in self.keys:
            out += key_lines(self.doc, t, k, width=width, ascii=ascii, lang=self.lang)
        return out


def progress(db, user: str, task: str | None, args_key: str | None, lang: str) -> tuple[str, Progress | None]:
    """(heading, Progress): `user`'s report on the current task key (every key of `task`, or of
    every task, when there is no current one); Progress None when there is nothing to show yet."""
    doc = build(db, users=[user], task=task)
    keys = tuple(k for k in task_keys(doc) if args_key is None or k[1] == args_key)
    if not keys:
        return label("no_progress", lang, who=user), None
    doc = dict(doc, executions=[r for r in doc["executions"] if (r["task"], r["args_key"]) in keys],
               summary=[s for s in doc["summary"] if (s["task"], s["args_key"]) in keys])
    return label("progress", lang, user=user), Progress(doc, keys, lang)


def progress_lines(db, user: str, task: str | None, args_key: str | None, lang: str,
                   width: int = WIDTH) -> tuple[str, tuple[str, ...]]:
    """(heading, lines): progress() laid out in `width` columns."""
    head, shown = progress(db, user, task, args_key, lang)
    return head, tuple(shown.lines(width)) if shown is not None else ()
