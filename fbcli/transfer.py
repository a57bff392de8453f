"""`fbcli export` and `fbcli import`: a user's learned parameters and events, as JSON."""
from __future__ import annotations

import os
import stat
import sys
import tempfile
from typing import Any

from fbcli.config import database
from fbcli.errors import FbcliError, TaskDBError
from fbcli.inputs import Refused, os_reason, read_limited
from fbcli.messages import operator_lang
from fbcli.migration_notes import say_migration_notes
from fbcli.sanitise import NotFiniteError, json_text, visible
from taskdb import TaskDB
from taskdb.backends import is_server_url
from taskdb.db import new_name_refused
from taskdb.exchange import load_export


def _lang(args: Any) -> str:
    return operator_lang(getattr(args, "lang", None))


#: An import file is read whole, so it is refused above this size (an export of ~50 000 events).
MAX_IMPORT_BYTES = 64 * 1024 * 1024


def _cannot_write(path: str, why: OSError | tuple[str, str]) -> TaskDBError:
    """Writing `path` failed: `why` the OSError (its reason said in both languages) or (English, Spanish)."""
    en, es = os_reason(why) if isinstance(why, OSError) else why
    return TaskDBError(f"Cannot write {visible(path)}: {en}.", f"No se puede escribir {visible(path)}: {es}.")


def _write(path: str, text: str) -> str:
    """Write `text` to `path`; what was written to (the path, or the file a symlink names).

    A new or regular file is replaced atomically (a failed write leaves the old one as it was, its
    mode kept); a symlink is followed; a FIFO or character device (/dev/null, a terminal) is written
    through, never replaced; anything else (a directory, a block device, a socket) is refused.
    """
    target = os.path.realpath(path) if os.path.islink(path) else path
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    except OSError as exc:
        raise _cannot_write(path, exc) from None
    if st is not None and (stat.S_ISFIFO(st.st_mode) or stat.S_ISCHR(st.st_mode)):
        try:
            fd = os.open(target, os.O_WRONLY | os.O_APPEND | getattr(os, "O_NOCTTY", 0))
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(text)
        except OSError as exc:
            raise _cannot_write(path, exc) from None
        return target
    if st is not None and not stat.S_ISREG(st.st_mode):
        raise _cannot_write(path, ("it is not a regular file (fbcli replaces only regular files)",
                                   "no es un archivo normal (fbcli solo reemplaza archivos normales)"))
    directory = os.path.dirname(os.path.abspath(target))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".fbcli-export-", dir=directory)
    except OSError as exc:
        raise _cannot_write(path, exc) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        if st is not None:
            os.chmod(tmp, stat.S_IMODE(st.st_mode))
        os.replace(tmp, target)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise _cannot_write(path, exc) from None
    return target


def _read(path: str) -> str:
    """The text of an import file ("-": stdin): a regular file (or stdin) of at most MAX_IMPORT_BYTES."""
    limit = MAX_IMPORT_BYTES
    try:
        if path == "-":
            text = sys.stdin.read(limit + 1)
            if len(text) > limit:
                raise Refused(f"it is larger than {limit // 2**20} MiB", f"ocupa más de {limit // 2**20} MiB")
            return text
        return read_limited(path, limit)
    except Refused as exc:
        raise _refused(path, exc.en, exc.es) from None
    except UnicodeDecodeError:
        raise _refused(path, "it is not text (an export is UTF-8 JSON)",
                       "no es texto (una exportación es JSON en UTF-8)") from None
    except OSError as exc:
        raise _refused(path, *os_reason(exc)) from None


def _refused(path: str, en: str, es: str) -> TaskDBError:
    return TaskDBError(f"Cannot read {visible(path)}: {en}; nothing was changed.",
                       f"No se puede leer {visible(path)}: {es}; no se ha cambiado nada.")


def export(db_path: str, user: str, output: str, lang: str = "en") -> tuple[dict[str, Any], str]:
    """Write the export of `user` to `output` ("-": stdout); the document and where it went. What
    opening the database migrated that the operator must know is said on stderr in `lang`."""
    writable = db_path == ":memory:" or (not is_server_url(db_path) and os.access(db_path, os.W_OK)
                                         and os.access(os.path.dirname(os.path.abspath(db_path)), os.W_OK))
    with TaskDB.open(db_path, readonly=not writable) as db:   # never creates a file; reads read-only media
        say_migration_notes(db, lang, sys.stderr)
        doc = db.export_user(user)
    try:
        text = json_text(doc, indent=1) + "\n"
    except NotFiniteError:
        raise TaskDBError(f"The data of {visible(user)} holds a number that is not finite; nothing was exported.",
                          f"Los datos de {visible(user)} contienen un número no finito; no se ha exportado nada.") \
            from None
    written = "-"
    if output in ("-", None):
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        written = _write(output, text)
    return doc, written


def import_file(db_path: str, path: str, lang: str = "en"):
    """Validate the export at `path` and import it into `db_path`; the ImportResult (migration
    notes on stderr in `lang`, as for export)."""
    doc = load_export(_read(path), visible(path))       # validated before the database is even opened
    refused = new_name_refused(doc.user)
    if refused is not None and not is_server_url(db_path) and not os.path.exists(db_path):
        raise refused                                   # no database to hold that user: none is created
    with TaskDB.open(db_path) as db:
        say_migration_notes(db, lang, sys.stderr)
        return db.import_data(doc)


def import_summary(res, lang: str) -> str:
    """What an import did, counted right in either language (1 event, 2 events; 1 parámetro, 2 parámetros)."""
    who, e, n = visible(res.user), res.events_added, res.parameters_set
    if lang == "es":
        return (f"Importado para {who}: {e} evento{_s(e)} nuevo{_s(e)} ({res.events_skipped} ya estaban), "
                f"{n} parámetro{_s(n)} cambiado{_s(n)}.")
    return (f"Imported for {who}: {e} new event{_s(e)} ({res.events_skipped} already present), "
            f"{n} parameter{_s(n)} changed.")


def _s(n: int) -> str:
    return "" if n == 1 else "s"


def run(args: Any) -> int:
    """Entry point of the `export` / `import` sub-commands; 0 on success, 2 with a message otherwise."""
    lang = _lang(args)
    try:
        db_path = database(args.db, getattr(args, "config", None))
        if args.command == "export":
            doc, written = export(db_path, args.user, getattr(args, "output", "-") or "-", lang)
            if written != "-":
                n_p, n_e, who = len(doc["parameters"]), len(doc["events"]), visible(doc["user"])
                to = visible(args.output) + ("" if written == args.output else f" ({visible(written)})")
                print(f"Exportados {n_p} parámetros y {n_e} eventos de {who} a {to}." if lang == "es"
                      else f"Exported {n_p} parameters and {n_e} events of {who} to {to}.", file=sys.stderr)
            return 0
        res = import_file(db_path, args.file, lang)
        print(import_summary(res, lang))
        return 0
    except FbcliError as exc:
        print(f"fbcli: {visible(exc.message(lang))}", file=sys.stderr)
        return 2
