"""fbcli's own directories and files are private to the user: directories 0700, files 0600.

The task database, the REPL history and the caches hold what a user said and taught; nothing
of it is for other accounts on the machine. A directory fbcli made earlier with looser bits
(an older fbcli, a different umask) is tightened when it is used again, if it is the user's own.
"""
from __future__ import annotations

import os
import stat
from pathlib import Path

DIR_MODE = 0o700
FILE_MODE = 0o600
UMASK = 0o077                   # what cli.main sets: every file fbcli creates is 0600, every dir 0700


def _tighten(path: Path, mode: int) -> None:
    try:
        st = path.stat()
        if st.st_uid == os.getuid() and stat.S_IMODE(st.st_mode) & 0o077:
            path.chmod(stat.S_IMODE(st.st_mode) & mode)
    except (OSError, AttributeError):   # not ours to change, or no getuid (Windows): leave it
        pass


def private_dir(path: str | os.PathLike) -> Path:
    """`path` as a directory, made 0700 if new (parents too) and tightened to 0700 if it is ours; OSError if
    it cannot be made."""
    p = Path(path)
    p.mkdir(parents=True, exist_ok=True, mode=DIR_MODE)
    _tighten(p, DIR_MODE)
    return p


def private_file(path: str | os.PathLike) -> Path:
    """`path`, created empty with mode 0600 if it does not exist, tightened to 0600 if it is ours."""
    p = Path(path)
    try:
        os.close(os.open(p, os.O_WRONLY | os.O_CREAT | os.O_APPEND, FILE_MODE))
    except OSError:
        return p
    _tighten(p, FILE_MODE)
    return p
