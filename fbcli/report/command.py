"""`fbcli report`: read the task database (never writing to it) and print or write the report."""
from __future__ import annotations

import os
import shutil
import sys
from datetime import datetime
from typing import Any

from fbcli.config import database
from fbcli.errors import FbcliError, TaskDBError
from fbcli.messages import count
from fbcli.migration_notes import say_migration_notes
from fbcli.render import can_encode, to_ascii
from fbcli.sanitise import visible
from fbcli.report.document import build
from fbcli.report.html import render_html
from fbcli.report.text import render
from fbcli.sanitise import finite_or_null, json_text, visible
from fbcli.transfer import _lang, _write
from taskdb import TaskDB


def parse_since(text: str) -> float:
    """Unix time of an ISO date or date-time ("2026-12-16", "2026-12-16 14:30"); local time unless
    it names a zone."""
    try:
        when = datetime.fromisoformat(text.strip())
    except ValueError:
        raise TaskDBError(f"--since '{visible(text)}' is not a date: write it as YYYY-MM-DD or 'YYYY-MM-DD HH:MM'.",
                          f"--since «{visible(text)}» no es una fecha: escríbela como AAAA-MM-DD o "
                          "«AAAA-MM-DD HH:MM».") from None
    return when.timestamp()


def _open(path: str):
    """The database at `path`, read-only unless it must be upgraded first; never creates one."""
    if "://" not in path and (not os.path.exists(path) or not os.access(path, os.W_OK)):
        return TaskDB.open(path, readonly=True)
    return TaskDB.open(path)


def _users(db, names: list[str] | None) -> list[str] | None:
    if not names:
        return None
    known = []
    for name in names:
        found = db.user_name(name)
        if found is None:
            others = visible(", ".join(db.users()) or "—")
            raise TaskDBError(f"There is no user '{visible(name)}' in {visible(db.path)} (users: {others}).",
                              f"No hay ningún usuario «{visible(name)}» en {visible(db.path)} (usuarios: {others}).")
        if found not in known:
            known.append(found)
    return known


def _task(db, task: str | None) -> str | None:
    if task is not None and task not in db.library.tasks:
        names = ", ".join(sorted(db.library.tasks))
        raise TaskDBError(f"There is no task '{visible(task)}' (tasks: {names}).",
                          f"No hay ninguna tarea «{visible(task)}» (tareas: {names}).")
    return task


def make(db_path: str, *, users: list[str] | None, task: str | None, since: str | None,
         lang: str = "en") -> dict[str, Any]:
    """The report document of the database at `db_path` with these filters (as typed); what opening
    it migrated that the operator must know is said on stderr in `lang`."""
    t0 = None if since is None else parse_since(since)
    with _open(db_path) as db:
        say_migration_notes(db, lang, sys.stderr)
        names, task = _users(db, users), _task(db, task)
        filters = {"users": names, "task": task, "since": since, "since_time": t0}
        return build(db, users=names, task=task, since=t0, filters=filters)


def run(args: Any) -> int:
    """Entry point of `fbcli report`; 0 on success, 2 with a message otherwise."""
    lang = _lang(args)
    try:
        users = args.users or ([args.user] if getattr(args, "user", None) else None)   # `fbcli --user ana report`
        doc = make(database(args.db, getattr(args, "config", None)), users=users, task=args.task,
                   since=args.since, lang=lang)
        if args.html:
            _write(args.html, render_html(doc, lang=lang))
            n = len(doc["executions"])
            runs = count(n, "execution", lang)
            print(f"Informe ({runs}) escrito en {visible(args.html)}." if lang == "es"
                  else f"Report ({runs}) written to {visible(args.html)}.", file=sys.stderr)
        if args.json:
            sys.stdout.write(json_text(finite_or_null(doc), indent=1) + "\n")
        elif not args.html:
            ascii = not can_encode(sys.stdout)
            width = shutil.get_terminal_size((80, 24)).columns
            for line in render(doc, width=max(40, width), ascii=ascii, lang=lang):
                print(to_ascii(visible(line)) if ascii else visible(line))
        sys.stdout.flush()
        return 0
    except FbcliError as exc:
        print(f"fbcli: {visible(exc.message(lang))}", file=sys.stderr)
        return 2
