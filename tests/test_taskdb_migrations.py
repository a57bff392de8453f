"""Schema versions: every earlier database version opens and is migrated forward, data kept."""
from __future__ import annotations

import json
import sqlite3

import pytest

from taskdb import SCHEMA_VERSION, TaskDB, args_key
from taskdb.schema import APPLICATION_ID, migrate, migrations, statements

KEY = args_key("screwdriver", "shelf", None)
M0 = {"kind": "fuzzy-lr", "a": 0.5, "alpha_l": 0.3, "alpha_r": 0.3}
M1 = {"kind": "fuzzy-lr", "a": 0.7, "alpha_l": 0.15, "alpha_r": 0.15}


def _structure(conn: sqlite3.Connection) -> dict:
    out = {}
    for (name, kind) in conn.execute("SELECT name, type FROM sqlite_master WHERE name NOT LIKE 'sqlite_%'"
                                     " ORDER BY name"):
        if kind == "table":
            out[name] = ("table", conn.execute(f"PRAGMA table_xinfo({name})").fetchall(),
                         sorted(conn.execute(f"PRAGMA index_list({name})").fetchall()),
                         conn.execute(f"PRAGMA foreign_key_list({name})").fetchall())
        elif kind == "index":
            out[name] = ("index", conn.execute(f"PRAGMA index_xinfo({name})").fetchall())
        else:
            out[name] = (kind,)
    return out


def _old_db(path: str, version: int) -> None:
    """A database as fbcli of schema `version` left it: its tables, one user, one feedback."""
    conn = sqlite3.connect(path, isolation_level=None)
    if version == 0:
        conn.close()
        return
    migrate(conn, target=version)
    conn.execute("INSERT INTO users (id, name, created) VALUES (1, 'ana', 1.0)")
    extra = ", uid, batch" if version >= 3 else ""          # fbcli of version 3 wrote these itself
    values = ", '00112233445566778899aabbccddeeff', 'b1'" if version >= 3 else ""
    conn.execute("INSERT INTO events (id, time, user_id, task, args_key, param, kind, utterance, intent,"
                 f" value_before, value_after, model_before, model_after{extra}) VALUES"
                 " (1, 2.0, 1, 'store', ?, 'place.x', 'position', 'more to the right', NULL, 0.5, 0.7, NULL, ?"
                 f"{values})", (KEY, json.dumps(M1)))
    conn.execute("INSERT INTO learned VALUES (1, 'store', ?, 'place.x', ?, 0.7, 2.0, 1)", (KEY, json.dumps(M1)))
    conn.close()


def test_migrations_are_complete_and_split_cleanly():
    found = migrations()
    assert sorted(found) == list(range(1, SCHEMA_VERSION + 1))
    trig = [s for s in statements(found[1]) if s.lstrip().upper().startswith("CREATE TRIGGER")]
    assert len(trig) == 2 and all(s.rstrip().endswith("END;") for s in trig)


def test_schema_sql_equals_the_migrations_applied_in_turn(tmp_path):
    fresh = sqlite3.connect(str(tmp_path / "fresh.sqlite3"), isolation_level=None)
    migrate(fresh)
    stepped = sqlite3.connect(str(tmp_path / "stepped.sqlite3"), isolation_level=None)
    for v in range(1, SCHEMA_VERSION + 1):
        migrate(stepped, target=v)
        assert stepped.execute("PRAGMA user_version").fetchone()[0] == v
    assert _structure(fresh) == _structure(stepped)
    for c in (fresh, stepped):
        assert c.execute("PRAGMA application_id").fetchone()[0] == APPLICATION_ID


@pytest.mark.parametrize("version", range(0, SCHEMA_VERSION))
def test_a_database_of_every_earlier_version_opens_migrated(tmp_path, version):
    path = str(tmp_path / f"v{version}.sqlite3")
    _old_db(path, version)
    with TaskDB.open(path) as db:
        assert db.schema_version == SCHEMA_VERSION
        if version == 0:
            assert db.users() == []
            return
        assert db.learned("ana", "store", KEY, "place.x") == M1
        (e,) = db.history("ana")
        assert (e.utterance, e.value_after, e.model_after) == ("more to the right", 0.7, M1)
        assert len(e.uid) >= 16 and e.batch
        assert db.replay("ana") == db.parameters("ana")
        db.record("ana", "store", KEY, "place.x", "approval", "OK", None, 0.7, 0.7, M1, M0)
        db.undo("ana", "store")
        assert db.learned("ana", "store", KEY, "place.x") == M1
        db.undo("ana", "store")                      # the migrated event: no row before it -> defaults
        assert db.learned("ana", "store", KEY, "place.x") is None
        with pytest.raises(sqlite3.IntegrityError):
            db._conn.execute("DELETE FROM events")
    with TaskDB.open(path) as db:                    # opening again changes nothing more
        assert db.schema_version == SCHEMA_VERSION and db.event_count("ana") == 4


def test_migration_gives_distinct_uids(tmp_path):
    path = str(tmp_path / "v2.sqlite3")
    conn = sqlite3.connect(path, isolation_level=None)
    migrate(conn, target=2)
    conn.execute("INSERT INTO users VALUES (1, 'ana', 1.0)")
    for i in range(50):
        conn.execute("INSERT INTO events (time, user_id, task, args_key, param, kind, model_after)"
                     " VALUES (?, 1, 'store', ?, 'speed', 'accuracy', ?)", (i, KEY, json.dumps(M0)))
    conn.close()
    with TaskDB.open(path) as db:
        uids = {e.uid for e in db.history("ana", limit=100)}
        assert len(uids) == 50


def _v3_with_users(path: str, names: list[str]) -> None:
    conn = sqlite3.connect(path, isolation_level=None)
    migrate(conn, target=3)
    for i, name in enumerate(names, 1):
        conn.execute("INSERT INTO users (id, name, created) VALUES (?, ?, ?)", (i, name, float(i)))
        conn.execute("INSERT INTO learned VALUES (?, 'store', ?, 'place.x', ?, 0.7, 2.0, ?)",
                     (i, KEY, json.dumps({**M1, "a": 0.1 * i}), i))
    conn.close()


def test_a_version_3_user_is_found_by_any_case(tmp_path):
    path = str(tmp_path / "v3.sqlite3")
    _v3_with_users(path, ["Ana", "José"])
    with TaskDB.open(path) as db:
        assert db.schema_version == SCHEMA_VERSION
        for name in ("Ana", "ana", "ANA", " ana "):
            assert db.learned(name, "store", KEY, "place.x")["a"] == pytest.approx(0.1), name
            assert db.user_name(name) == "Ana"
        assert db.user("ANA") == 1 and db.user("josé") == db.user("JOSE\u0301") == 2
        assert db.user("Jose") == 3                       # accents are not case
        assert db.users() == ["Ana", "Jose", "José"]


def test_version_3_users_differing_only_in_case_are_kept_apart(tmp_path):
    path = str(tmp_path / "v3.sqlite3")
    _v3_with_users(path, ["Ana", "ana"])
    with TaskDB.open(path) as db:
        assert db.users() == ["Ana", "ana"]               # nothing merged, nothing lost
        assert db.learned("Ana", "store", KEY, "place.x")["a"] == pytest.approx(0.1)
        assert db.learned("ana", "store", KEY, "place.x")["a"] == pytest.approx(0.2)
        assert db.user("ANA") == 1                        # any other spelling: the first created
        assert db.user_name("aNa") == "Ana"
