"""`fbcli db check`: is a task database sound? The engine's own check, the schema version, the counts,
and what taskdb promises of its data: learned equals the replay of the log for every user, every
undo names an earlier event of its user, every user key is the key of its name, every key names a
task, parameter and arguments fbcli knows (taskdb/known.py); and (not a problem)
the namesakes kept apart. Reads only."""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any

from taskdb.known import unknown
from taskdb.library import load_library
from taskdb.names import kept_apart, user_key
from taskdb.schema import SCHEMA_VERSION

TABLES = ("users", "tasks", "learned", "events", "sessions")


@dataclass(frozen=True)
class CheckReport:
    where: str
    dialect: str
    schema_version: int
    current_version: int
    counts: dict[str, int]
    problems: list[str] = field(default_factory=list)
    kept_apart: list[list[str]] = field(default_factory=list)   # namesakes not merged (names.kept_apart)
    problems_es: list[str] = field(default_factory=list)  # `problems` in Spanish where they have it

    @property
    def ok(self) -> bool:
        return not self.problems

    def problems_in(self, lang: str) -> list[str]:
        """`problems` in `lang` ("es": problems_es, where it holds them all)."""
        return self.problems_es if lang == "es" and len(self.problems_es) == len(self.problems) else self.problems

    def to_json(self) -> dict[str, Any]:
        return dict(asdict(self), ok=self.ok)


def _replay_problems(conn: Any) -> list[str]:
    """Keys whose learned row is not the last model_after of their events (one pass over the log)."""
    last: dict[tuple, str | None] = {}
    for uid, task, akey, param, ma in conn.execute(
            "SELECT user_id, task, args_key, param, model_after FROM events ORDER BY id"):
        last[(uid, task, akey, param)] = ma
    learned = {(uid, t, k, p): m for uid, t, k, p, m in conn.execute(
        "SELECT user_id, task, args_key, param, model FROM learned")}
    replayed = {k: m for k, m in last.items() if m is not None}
    out = []
    for key in sorted(set(learned) | set(replayed), key=repr):
        a, b = learned.get(key), replayed.get(key)
        if (None if a is None else json.loads(a)) != (None if b is None else json.loads(b)):
            out.append(f"learned differs from the log's replay for user {key[0]}, task {key[1]}, "
                       f"{key[2]}, {key[3]}")
    return out


def _reference_problems(conn: Any) -> list[str]:
    out = []
    bad_undo = conn.execute("SELECT count(*) FROM events e LEFT JOIN events t ON t.id = e.undoes"
                            " WHERE e.undoes IS NOT NULL AND (t.id IS NULL OR t.user_id <> e.user_id"
                            " OR t.id >= e.id)").fetchone()[0]
    if bad_undo:
        out.append(f"{bad_undo} undo events do not name an earlier event of their user")
    for uid, name, key in conn.execute("SELECT id, name, key FROM users"):
        if key is not None and key != user_key(name):
            out.append(f"user {uid}: key {key!r} is not the key of {name!r}")
    return out


def _domain_problems(conn: Any) -> list[str]:
    """Stored keys that name a task, parameter, object, place or region fbcli does not know
    (taskdb.known): what an import before session 9 let in, or a hand-edited database."""
    library = load_library()
    rows: dict[tuple, dict[str, int]] = {}
    for table in ("learned", "events"):
        for task, akey, param, n in conn.execute(
                f"SELECT task, args_key, param, count(*) FROM {table} GROUP BY task, args_key, param"):
            rows.setdefault((task, akey, param), {"learned": 0, "events": 0})[table] = n
    out = []
    for (task, akey, param), n in sorted(rows.items(), key=repr):
        why = unknown(task, akey, param, library)
        if why is not None:
            out.append((f"task {task}, {akey}, {param} ({n['learned']} learned, {n['events']} events) names "
                        f"what fbcli does not know: {why[0]}",
                        f"tarea {task}, {akey}, {param} (aprendidos: {n['learned']}, eventos: {n['events']}) "
                        f"nombra lo que fbcli no conoce: {why[1]}"))
    return out


def check(conn: Any) -> CheckReport:
    """The report on an open backends.Connection (read-only is enough); TaskDB.check() calls it."""
    counts = {t: conn.execute(f"SELECT count(*) FROM {t}").fetchone()[0] for t in TABLES}
    english = conn.integrity() + _replay_problems(conn) + _reference_problems(conn)
    domain = _domain_problems(conn)
    return CheckReport(conn.where, conn.dialect, conn.schema_version(), SCHEMA_VERSION, counts,
                       english + [en for en, _ in domain], kept_apart(conn),
                       english + [es for _, es in domain])
