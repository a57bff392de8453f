"""sqlite3 failures turned into TaskDBError with a clear English and Spanish message."""
from __future__ import annotations

import sqlite3

from fbcli.errors import TaskDBError


def from_sqlite(exc: sqlite3.Error, path: str) -> TaskDBError:
    """The TaskDBError a user should read for `exc` on database `path`."""
    name = getattr(exc, "sqlite_errorname", "") or ""
    text = str(exc)
    if name == "SQLITE_FULL" or "disk is full" in text:
        return TaskDBError(f"The disk holding {path} is full: nothing was saved. Free some space and try again.",
                           f"El disco de {path} está lleno: no se ha guardado nada. Libere espacio e inténtelo de nuevo.")
    if name.startswith("SQLITE_IOERR") or "disk I/O error" in text:
        return TaskDBError(f"Cannot write {path} (disk full, file size limit or I/O error): nothing was saved.",
                           f"No se puede escribir {path} (disco lleno, límite de tamaño o error de E/S): "
                           "no se ha guardado nada.")
    if name.startswith("SQLITE_READONLY") or "readonly" in text:
        return TaskDBError(f"{path} is read-only: nothing was saved.",
                           f"{path} es de solo lectura: no se ha guardado nada.")
    if name.startswith("SQLITE_BUSY") or "locked" in text:
        return TaskDBError(f"{path} is busy (another fbcli is writing to it): nothing was saved. Try again.",
                           f"{path} está ocupada (otro fbcli está escribiendo): no se ha guardado nada. "
                           "Inténtelo de nuevo.")
    if name == "SQLITE_NOTADB" or "not a database" in text:
        return TaskDBError(f"{path} is not an fbcli task database (not an SQLite file). Nothing was changed.",
                           f"{path} no es una base de datos de tareas de fbcli (no es un archivo SQLite). "
                           "No se ha cambiado nada.")
    if name.startswith("SQLITE_CORRUPT") or "malformed" in text:
        return TaskDBError(f"{path} is damaged ({text}). Restore it from a copy or an export.",
                           f"{path} está dañada ({text}). Restáurela desde una copia o una exportación.")
    if name.startswith("SQLITE_CANTOPEN") or "unable to open" in text:
        return TaskDBError(f"Cannot open {path}: check that its directory exists and is writable.",
                           f"No se puede abrir {path}: compruebe que su directorio existe y se puede escribir.")
    return TaskDBError(f"Task database error on {path}: {text}.",
                       f"Error de la base de datos de tareas en {path}: {text}.")
