"""`fbcli db check`, `migrate` and `rename-user`: the task database's health, schema version and user
names, either backend."""
from __future__ import annotations

import json
import sys
from typing import Any

from fbcli.config import database
from fbcli.errors import FbcliError
from fbcli.messages import operator_lang, quote
from fbcli.migration_notes import say_migration_notes
from fbcli.sanitise import json_text, visible
from taskdb import TaskDB
from taskdb.names import kept_apart_note


def _print(text: str, file=None) -> None:
    """print(), what came from outside (paths, user names, SQLite's words) shown, never sent to the
    terminal (fbcli/sanitise.py)."""
    print(visible(text, lines=True), file=file)


#: the database's tables as `db check` counts their rows in Spanish (its --json keeps the names)
TABLES_ES = {"users": "usuarios", "tasks": "tareas", "learned": "aprendidos", "events": "eventos",
             "sessions": "sesiones"}


def _check_text(r: Any, lang: str) -> list[str]:
    es = lang == "es"
    head = (f"{r.where} ({r.dialect}): versión del esquema {r.schema_version} (este fbcli: {r.current_version})" if es
            else f"{r.where} ({r.dialect}): schema version {r.schema_version} (this fbcli: {r.current_version})")
    counts = ", ".join(f"{n} {TABLES_ES.get(t, t) if es else t}" for t, n in r.counts.items())
    lines = [head, ("filas: " if es else "rows: ") + counts]
    if r.ok:
        lines.append("Todo en orden: el registro reproduce lo aprendido." if es
                     else "All sound: the log replays to what is learned.")
    else:
        lines += [("PROBLEMA: " if es else "PROBLEM: ") + p for p in r.problems_in(lang)]
    return lines + [kept_apart_note(g, lang) for g in r.kept_apart]


def check(target: str, lang: str, as_json: bool) -> int:
    """Print the check of `target`; 0 when sound, 1 when it found problems."""
    with TaskDB.open(target, readonly=True) as db:      # reads only: never creates or migrates
        report = db.check()
    if as_json:
        _print(json_text(report.to_json()))
    else:
        _print("\n".join(_check_text(report, lang)))
    return 0 if report.ok else 1


def migrate(target: str, lang: str) -> int:
    """Create or upgrade `target` to this fbcli's schema; say from which version."""
    with TaskDB.open(target) as db:
        old, new, apart = db.opened_version, db.schema_version, db.kept_apart()
    es = lang == "es"
    if old == new:
        _print(f"{db.path}: ya está en la versión {new}; nada que hacer." if es
              else f"{db.path}: already at schema version {new}; nothing to do.")
    elif old == 0:
        _print(f"{db.path}: creada con la versión {new} del esquema." if es
              else f"{db.path}: created at schema version {new}.")
    else:
        _print(f"{db.path}: actualizada de la versión {old} a la {new}." if es
              else f"{db.path}: migrated from schema version {old} to {new}.")
    for names in apart:               # the database is usable; the operator decides what they are
        _print(kept_apart_note(names, lang))
    return 0


def rename_user(target: str, name: str, new_name: str, lang: str) -> int:
    """`fbcli db rename-user NAME NEW_NAME`: what a namesake kept apart needs."""
    with TaskDB.open(target) as db:
        say_migration_notes(db, lang, sys.stderr)      # the groups it then keeps apart: what to rename
        old = db.rename_user(name, new_name)
    same = old == new_name
    old, new = quote(old, lang), quote(new_name, lang)
    if same:                                           # "bob" -> "bob": a rename that renames nothing
        _print(f"{old} ya se llama así; no se ha cambiado nada." if lang == "es"
               else f"{old} is called that already; nothing was changed.")
        return 0
    _print(f"{old} se llama ahora {new}; lo que enseñó sigue siendo suyo." if lang == "es"
          else f"{old} is now called {new}; what it taught stays its own.")
    return 0


def run(args: Any) -> int:
    """Entry point of `fbcli db check|migrate|rename-user`; 0 / 1 (check found problems) / 2 with a message."""
    lang = operator_lang(getattr(args, "lang", None))
    try:
        target = database(args.db, getattr(args, "config", None))
        if args.action == "check":
            return check(target, lang, args.json)
        if args.action == "rename-user":
            return rename_user(target, args.name, args.new_name, lang)
        return migrate(target, lang)
    except FbcliError as exc:
        _print(f"fbcli: {exc.message(lang)}", file=sys.stderr)
        return 2
