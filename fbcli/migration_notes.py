"""What opening a task database migrated that the operator must know, said by the front end that opened it.

Light on purpose: fbcli.transfer, fbcli db and fbcli report import it, and they must not pull in the
renderer (numpy through fbcli.plots) to say one line.
"""
from __future__ import annotations

import threading
from typing import IO

from fbcli.messages import operator_lang
from fbcli.sanitise import visible
from taskdb.names import kept_apart_note


def say_migration_notes(db, lang_pref: str | None, stream: IO[str]) -> None:
    """The namesakes migration 005 kept apart when `db` was opened, one `fbcli: NOTE: …` line each on
    `stream` (stderr: never among --json's Turn lines), in the operator's language (`lang_pref`,
    else the locale's)."""
    lang = operator_lang(lang_pref)
    for names in db.kept_apart_by_migration:
        stream.write(f"fbcli: {visible(kept_apart_note(names, lang))}\n")
    stream.flush()


class StartNotes:
    """The migration notes of a session built in the background (the REPL's), said exactly once.

    The building thread calls `opened(db)` as soon as it has opened the task database (which is
    what migrates it) and `ended()` when the build is over, whether it opened it or failed first.
    The front end calls `say()` between prompts (says them if the database is open by then) and
    `say(wait=True)` on its way out, whatever the way: it waits for the open alone, not for the
    rest of the build, so a REPL quit at once still says what its start migrated."""

    def __init__(self, lang_pref: str | None, stream: IO[str]):
        self.lang_pref, self.stream = lang_pref, stream
        self._db = None
        self._settled = threading.Event()      # the database is open, or the build is over
        self._lock = threading.Lock()
        self._said = False

    def opened(self, db) -> None:
        """The database the build opened (the first one told: the open that migrated)."""
        if self._db is None:
            self._db = db
        self._settled.set()

    def ended(self) -> None:
        self._settled.set()

    def say(self, wait: bool = False) -> None:
        """Say the notes if not said yet and the database is open (`wait`: until it is open or
        the build is over)."""
        if wait:
            self._settled.wait()
        with self._lock:
            if self._said or not self._settled.is_set():
                return
            self._said = True
            if self._db is not None:
                say_migration_notes(self._db, self.lang_pref, self.stream)
