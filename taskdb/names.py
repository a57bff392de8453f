"""A user's identity: the key one name is found by, whatever its case or Unicode composition."""
from __future__ import annotations

import unicodedata
from typing import Any

SQL_FUNCTION = "fbcli_user_key"      # user_key() as an SQL function (migration 004 calls it)


def user_key(name: str) -> str:
    """NFC, case-folded, whitespace runs as one space: "Ana", "ANA" and " ana " share a key, and so do
    "José" typed composed or decomposed. Accents stay: "José" and "Jose" are two users."""
    folded = unicodedata.normalize("NFC", name).casefold()
    return " ".join(unicodedata.normalize("NFC", folded).split())


def find_user(conn: Any, name: str) -> tuple[int, str] | None:
    """(id, name as first typed) of the user `name` names: that exact name, else its key.

    `conn`: a backends.Connection (or anything with execute(sql, params) taking `?` placeholders)."""
    return conn.execute("SELECT id, name FROM users WHERE name = ? OR key = ? ORDER BY name = ? DESC LIMIT 1",
                        (name, user_key(name), name)).fetchone()
