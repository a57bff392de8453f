"""`fbcli export` and `fbcli import`: a user's learned parameters and events, as JSON."""
from __future__ import annotations

import json
import os
import sys
import tempfile
from typing import Any

from fbcli.errors import FbcliError, TaskDBError
from taskdb import TaskDB, default_db_path
from taskdb.exchange import load_export


def _lang(args: Any) -> str:
    lang = getattr(args, "lang", None)
    if lang in ("en", "es"):
        return lang
    return "es" if os.environ.get("LANG", "").lower().startswith("es") else "en"


def _write(path: str, text: str) -> None:
    """Write `text` to `path` atomically: a failed write leaves any old file as it was."""
    directory = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".fbcli-export-", dir=directory)
    except OSError as exc:
        raise TaskDBError(f"Cannot write {path}: {exc.strerror}.", f"No se puede escribir {path}: {exc.strerror}.") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise TaskDBError(f"Cannot write {path}: {exc.strerror}.", f"No se puede escribir {path}: {exc.strerror}.") from None


def _read(path: str) -> str:
    try:
        if path == "-":
            return sys.stdin.read()
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (OSError, UnicodeDecodeError) as exc:
        why = getattr(exc, "strerror", None) or str(exc)
        raise TaskDBError(f"Cannot read {path}: {why}; nothing was changed.",
                          f"No se puede leer {path}: {why}; no se ha cambiado nada.") from None


def export(db_path: str, user: str, output: str) -> dict[str, Any]:
    """Write the export of `user` to `output` ("-": stdout); the document written."""
    writable = db_path == ":memory:" or (os.access(db_path, os.W_OK) and
                                         os.access(os.path.dirname(os.path.abspath(db_path)), os.W_OK))
    with TaskDB.open(db_path, readonly=not writable) as db:   # never creates a file; reads read-only media
        doc = db.export_user(user)
    text = json.dumps(doc, ensure_ascii=False, indent=1, allow_nan=False) + "\n"
    if output in ("-", None):
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        _write(output, text)
    return doc


def import_file(db_path: str, path: str):
    """Validate the export at `path` and import it into `db_path`; the ImportResult."""
    doc = load_export(_read(path), path)       # validated before the database is even opened
    with TaskDB.open(db_path) as db:
        return db.import_data(doc)


def run(args: Any) -> int:
    """Entry point of the `export` / `import` sub-commands; 0 on success, 2 with a message otherwise."""
    lang = _lang(args)
    try:
        db_path = args.db or default_db_path()
        if args.command == "export":
            doc = export(db_path, args.user, getattr(args, "output", "-") or "-")
            if getattr(args, "output", "-") not in ("-", None):
                n_p, n_e = len(doc["parameters"]), len(doc["events"])
                print(f"Exportados {n_p} parámetros y {n_e} eventos de {doc['user']} a {args.output}." if lang == "es"
                      else f"Exported {n_p} parameters and {n_e} events of {doc['user']} to {args.output}.",
                      file=sys.stderr)
            return 0
        res = import_file(db_path, args.file)
        print(f"Importado para {res.user}: {res.events_added} eventos nuevos ({res.events_skipped} ya estaban), "
              f"{res.parameters_set} parámetros cambiados." if lang == "es" else
              f"Imported for {res.user}: {res.events_added} new events ({res.events_skipped} already present), "
              f"{res.parameters_set} parameters changed.")
        return 0
    except FbcliError as exc:
        print(f"fbcli: {exc.message(lang)}", file=sys.stderr)
        return 2
