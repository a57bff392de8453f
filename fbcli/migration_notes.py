"""What opening a task database migrated that the operator must know, said by the front end that opened it.

Light on purpose: fbcli.transfer, fbcli db and fbcli report import it, and they must not pull in the
renderer (numpy through fbcli.plots) to say one line.
"""
from __future__ import annotations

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
