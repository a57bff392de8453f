"""Where the task database lives: $FBCLI_DB, else the user data dir (created on first use)."""
from __future__ import annotations

import os
from pathlib import Path

import platformdirs

from fbcli.errors import TaskDBError
from fbcli.inputs import os_reason
from fbcli.private import private_dir

FILE_NAME = "taskdb.sqlite3"


def user_data_dir() -> Path:
    """fbcli's user data dir: $XDG_DATA_HOME/fbcli (platformdirs), e.g. ~/.local/share/fbcli."""
    xdg = os.environ.get("XDG_DATA_HOME")
    if xdg:
        return Path(xdg) / "fbcli"
    return Path(platformdirs.user_data_dir("fbcli", appauthor=False))


def default_db_path(create: bool = True) -> str:
    """$FBCLI_DB if set (used as given, ":memory:" included), else <user data dir>/taskdb.sqlite3.

    With `create`, the user data dir is made on first use (mode 0700); a path given in
    $FBCLI_DB is never created for, so a mistyped directory gets a clear error from TaskDB.open.
    """
    env = os.environ.get("FBCLI_DB")
    if env:
        return env
    d = user_data_dir()
    if create:
        try:
            private_dir(d)
        except OSError as exc:
            en, es = os_reason(exc)
            raise TaskDBError(f"Cannot create the data directory {d}: {en}. "
                              "Set FBCLI_DB or pass --db to use another file.",
                              f"No se puede crear el directorio de datos {d}: {es}. "
                              "Define FBCLI_DB o usa --db para usar otro archivo.") from None
    return str(d / FILE_NAME)
