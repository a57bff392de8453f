"""sqlite3 failures turned into TaskDBError with a clear English and Spanish message."""
from __future__ import annotations

import sqlite3

from fbcli.errors import TaskDBError

# (error-name prefix, words of the message text, English, Spanish); {path} and {text} are filled in.
_MESSAGES = (
    ("SQLITE_FULL", "disk is full",
     "The disk holding {path} is full: nothing was saved. Free some space and try again.",
     "El disco de {path} está lleno: no se ha guardado nada. Libera espacio e inténtalo de nuevo."),
    ("SQLITE_IOERR", "disk I/O error",
     "Cannot write {path} (disk full, file size limit or I/O error): nothing was saved.",
     "No se puede escribir {path} (disco lleno, límite de tamaño o error de E/S): no se ha guardado nada."),
    ("SQLITE_READONLY", "readonly",
     "{path} is read-only: nothing was saved.", "{path} es de solo lectura: no se ha guardado nada."),
    ("SQLITE_BUSY", "locked",
     "{path} is busy (another fbcli is writing to it): nothing was saved. Try again.",
     "La base de datos {path} está ocupada (otro fbcli está escribiendo en ella): no se ha guardado nada. "
     "Inténtalo de nuevo."),
    ("SQLITE_NOTADB", "not a database",
     "{path} is not an fbcli task database (not an SQLite file). Nothing was changed.",
     "{path} no es una base de datos de tareas de fbcli (no es un archivo SQLite). No se ha cambiado nada."),
    ("SQLITE_CORRUPT", "malformed",
     "{path} is damaged (SQLite says: {text}). Restore it from a copy or an export.",
     "La base de datos {path} está dañada (SQLite dice, en inglés: {text}). Restáurala desde una copia "
     "o una exportación."),
    ("SQLITE_CANTOPEN", "unable to open",
     "Cannot open {path}: check that its directory exists and is writable.",
     "No se puede abrir {path}: comprueba que su directorio existe y se puede escribir."),
)


def from_sqlite(exc: sqlite3.Error, path: str) -> TaskDBError:
    """The TaskDBError a user should read for `exc` on database `path`: the first row of _MESSAGES
    whose error name (sqlite_errorname) or words (the message) match, else a generic one."""
    name = getattr(exc, "sqlite_errorname", "") or ""
    text = str(exc)
    for prefix, words, en, es in _MESSAGES:
        if name.startswith(prefix) or words in text:
            return TaskDBError(en.format(path=path, text=text), es.format(path=path, text=text))
    return TaskDBError(f"Task database error on {path} (SQLite says: {text}).",
                       f"Error de la base de datos de tareas en {path} (SQLite dice, en inglés: {text}).")
