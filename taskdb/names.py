"""A user's identity: the key one name is found by, whatever its case, accents or Unicode composition."""
from __future__ import annotations

import unicodedata
from dataclasses import dataclass
from typing import Any, Callable

from fbcli.textfold import folded

SQL_FUNCTION = "fbcli_user_key"      # user_key() as an SQL function (migration 004 calls it)


def user_key(name: str) -> str:
    """NFC, case-folded, the accents of Latin letters taken off, whitespace runs as one space: "María",
    "maria", "MARIA" and " maría " share a key (as accents are optional everywhere else in fbcli), and
    so do names typed composed or decomposed. Marks on other scripts' letters stay (they tell letters
    apart there: Japanese "が" is not "か")."""
    folded = unicodedata.normalize("NFD", unicodedata.normalize("NFC", name).casefold())
    kept, on_latin = [], False
    for ch in folded:
        if not unicodedata.combining(ch):
            on_latin = unicodedata.name(ch, "").startswith("LATIN ")
        elif on_latin:
            continue                 # an accent, tilde, cedilla, diaeresis ... of a Latin letter
        kept.append(ch)
    return " ".join(unicodedata.normalize("NFC", "".join(kept)).split())


def entered_name(name: str) -> str:
    """A user name as fbcli takes it in: the fold an utterance gets (fbcli.textfold.folded):
    width and font forms folded, then NFC — full-width "ｔｅａｃｈ" is "teach", but "Mª" stays "Mª"
    (one rule for names and utterances, not full NFKC)."""
    return folded(name)


def compatible_folded(name: str) -> str:
    """`name` as typed unless it holds compatibility forms (full-width letters, ligatures): then
    entered_name(name). A name typed decomposed ("José" with a combining accent) stays as typed."""
    folded = entered_name(name)
    return name if folded == unicodedata.normalize("NFC", name) else folded


#: what a user name may not hold: a path separator, or a control, format or unassigned character
_NOT_IN_NAMES = ("/", "\\")


def name_refusal(name: str) -> tuple[str, str] | None:
    """Why (English, Spanish) `name` cannot be a new user name: it holds a path separator ("../x")
    or a control or format character (a tab, U+202E); None when it can. Said instead of cutting the
    name down to what is left ("x": maybe someone else's name)."""
    if any(sep in name for sep in _NOT_IN_NAMES):
        return ("a user name cannot contain '/' or '\\'", "un nombre de usuario no puede contener «/» ni «\\»")
    if any(unicodedata.category(ch)[0] == "C" for ch in name):
        return ("a user name cannot contain control characters (a tab, an escape, a direction mark)",
                "un nombre de usuario no puede contener caracteres de control (un tabulador, un escape, una "
                "marca de dirección)")
    return None


def find_user(conn: Any, name: str) -> tuple[int, str] | None:
    """(id, name as first typed) of the user `name` names: that exact name, else its key, else
    (a full-width or other compatibility form) the same for entered_name(name).

    `conn`: a backends.Connection (or anything with execute(sql, params) taking `?` placeholders)."""
    row = conn.execute("SELECT id, name FROM users WHERE name = ? OR key = ? ORDER BY name = ? DESC LIMIT 1",
                       (name, user_key(name), name)).fetchone()
    folded = entered_name(name)
    if row is None and folded != name:
        return find_user(conn, folded)
    return row


@dataclass(frozen=True)
class _User:
    id: int
    name: str
    taught: bool                     # has events or learned rows: what a merge could not move


_USERS = ("SELECT u.id, u.name, CASE WHEN EXISTS (SELECT 1 FROM events e WHERE e.user_id = u.id)"
          " OR EXISTS (SELECT 1 FROM learned l WHERE l.user_id = u.id) THEN 1 ELSE 0 END FROM users u ORDER BY u.id")


def _groups(execute: Callable[..., Any]) -> list[list[_User]]:
    """The users by user_key(name), each group oldest first, groups in the order of their oldest user."""
    groups: dict[str, list[_User]] = {}
    for uid, name, taught in execute(_USERS).fetchall():
        groups.setdefault(user_key(name), []).append(_User(uid, name, bool(taught)))
    return list(groups.values())


def rekey(execute: Callable[..., Any]) -> list[list[str]]:
    """Give every user the key of its name (migration 005, inside its transaction; `execute(sql,
    params)` with `?` placeholders), merging the users whose names now share a key where that is safe.

    Safe: at most one of them taught anything (events or learned rows; the log is append-only, so
    those cannot move to another user). The others (no more than sessions) are merged into it -- or,
    if none taught, into the first created --, which keeps its id and its name as typed; their
    sessions move to it. Where two or more taught, they are different people as far as this database
    can tell: nothing of them is merged, the first created gets the key (any spelling finds it) and
    the others are found by their exact name. Returns those groups' names, oldest first.
    """
    execute("UPDATE users SET key = NULL")
    apart = []
    for members in _groups(execute):
        key = user_key(members[0].name)
        teachers = [m for m in members if m.taught]
        if len(teachers) > 1:
            apart.append([m.name for m in members])
            keeper = members[0]
        else:
            keeper = teachers[0] if teachers else members[0]
            for m in members:
                if m is not keeper:
                    execute("UPDATE sessions SET user_id = ? WHERE user_id = ?", (keeper.id, m.id))
                    execute("DELETE FROM users WHERE id = ?", (m.id,))
        execute("UPDATE users SET key = ? WHERE id = ?", (key, keeper.id))
    return apart


def kept_apart(conn: Any) -> list[list[str]]:
    """The names of users that share a key but were not merged (each group oldest first): what rekey()
    refused, and any older database's users that differ only in case or accents."""
    return [[m.name for m in g] for g in _groups(conn.execute) if len(g) > 1]


def kept_apart_message(names: list[str], lang: str) -> str:
    """What an operator reads about one group kept apart, and what to do about it."""
    first = names[0]
    if lang == "es":
        shown = ", ".join(f"«{n}»" for n in names)
        return (f"Los usuarios {shown} tienen ahora el mismo nombre (no se distinguen mayúsculas ni acentos), "
                f"pero cada uno enseñó algo: no se han unido. Cada uno conserva lo suyo y se encuentra por su "
                f"nombre exacto; cualquier otra grafía encuentra a «{first}». Si son personas distintas, da "
                f"otro nombre a los demás: fbcli db rename-user NOMBRE NUEVO_NOMBRE. Si son la misma persona, "
                f"lo enseñado no se puede mover (el registro no se reescribe): esa persona debe usar un solo "
                f"nombre exacto.")
    shown = ", ".join(f"'{n}'" for n in names)
    return (f"Users {shown} now have one name (case and accents are not told apart) but each taught "
            f"something, so they were not merged. Each keeps what it taught and is found by its exact name; "
            f"any other spelling finds '{first}'. If they are different people, give the others a name of "
            f"their own: fbcli db rename-user NAME NEW_NAME. If they are one person, what each taught cannot be "
            f"moved (the log is never rewritten): use one exact name from now on.")


def kept_apart_note(names: list[str], lang: str) -> str:
    """The note's line: "NOTE: " / "NOTA: " and kept_apart_message()."""
    return ("NOTA: " if lang == "es" else "NOTE: ") + kept_apart_message(names, lang)
