"""The schema's versions: schema.sql for a new file, migrations/NNN_*.sql to bring an old one forward."""
from __future__ import annotations

import re
import sqlite3
from importlib import resources

from fbcli.errors import TaskDBError
from taskdb.names import SQL_FUNCTION, rekey, user_key

APPLICATION_ID = 0x46424331          # "FBC1" in PRAGMA application_id
SCHEMA_VERSION = 5                   # PRAGMA user_version of the current schema
# what a migration does in Python after its SQL, on either backend: step(execute) with `?` placeholders
ACCENT_FREE_KEYS = 5                 # 005: users.key without accents; merges where safe, keeps apart the rest
STEPS = {ACCENT_FREE_KEYS: rekey}    # (taskdb/names.py)
_MIGRATION = re.compile(r"^(\d{3})_[a-z0-9_]+\.sql$")


def _read(name: str) -> str:
    return resources.files("taskdb").joinpath(name).read_text(encoding="utf-8")


def migrations() -> dict[int, str]:
    """{version: SQL} of migrations/NNN_*.sql: script N takes a database from version N-1 to N."""
    found: dict[int, str] = {}
    for entry in resources.files("taskdb").joinpath("migrations").iterdir():
        m = _MIGRATION.match(entry.name)
        if m:
            found[int(m.group(1))] = entry.read_text(encoding="utf-8")
    if sorted(found) != list(range(1, SCHEMA_VERSION + 1)):
        raise TaskDBError(f"taskdb/migrations is incomplete: found versions {sorted(found)}.",
                          f"taskdb/migrations está incompleto: versiones {sorted(found)}.")
    return found


def statements(script: str) -> list[str]:
    """Split an SQL script into whole statements (triggers' inner ';' included)."""
    out, buf = [], ""
    for line in script.splitlines(keepends=True):
        buf += line
        if sqlite3.complete_statement(buf):
            if buf.strip() and not all(s.strip().startswith("--") or not s.strip() for s in buf.splitlines()):
                out.append(buf.strip())
            buf = ""
    if buf.strip() and any(s.strip() and not s.strip().startswith("--") for s in buf.splitlines()):
        raise TaskDBError("An SQL script ends in an incomplete statement.",
                          "Un guion SQL termina con una sentencia incompleta.")
    return out


def migrate(conn: sqlite3.Connection, target: int = SCHEMA_VERSION) -> int:
    """Bring the database to version `target` inside one BEGIN IMMEDIATE transaction; the old version.

    A new (version 0) database gets schema.sql in one step when `target` is current, else the
    migrations one by one. Re-reads the version under the write lock, so two processes opening a
    new file at once apply it once.
    """
    if conn.execute("PRAGMA user_version").fetchone()[0] >= target:
        return target
    conn.create_function(SQL_FUNCTION, 1, user_key, deterministic=True)
    conn.execute("BEGIN IMMEDIATE")
    try:
        old = conn.execute("PRAGMA user_version").fetchone()[0]
        if old < target:
            if old == 0 and target == SCHEMA_VERSION:
                scripts = [(0, _read("schema.sql"))]     # a new file: no rows for a step to change
            else:
                every = migrations()
                scripts = [(v, every[v]) for v in range(old + 1, target + 1)]
            for version, script in scripts:
                for stmt in statements(script):
                    conn.execute(stmt)
                if version in STEPS:
                    STEPS[version](conn.execute)
            conn.execute(f"PRAGMA user_version = {int(target)}")
        conn.execute("COMMIT")
        return old
    except BaseException:
        if conn.in_transaction:
            conn.execute("ROLLBACK")
        raise
