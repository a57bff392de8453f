"""Schema versions: every earlier database version opens and is migrated forward, data kept."""
from __future__ import annotations

import json
import os
import sqlite3
import sys

import pytest
from repl_driver import run_repl

from fbcli.errors import TaskDBError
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
        assert db.user("ANA") == 1 and db.user("josé") == db.user("JOSE\u0301") == db.user("Jose") == 2
        assert db.users() == ["Ana", "José"]              # accents aside too (version 5)


def test_version_3_users_differing_only_in_case_are_kept_apart(tmp_path):
    path = str(tmp_path / "v3.sqlite3")
    _v3_with_users(path, ["Ana", "ana"])
    with TaskDB.open(path) as db:
        assert db.users() == ["Ana", "ana"]               # nothing merged, nothing lost
        assert db.learned("Ana", "store", KEY, "place.x")["a"] == pytest.approx(0.1)
        assert db.learned("ana", "store", KEY, "place.x")["a"] == pytest.approx(0.2)
        assert db.user("ANA") == 1                        # any other spelling: the first created
        assert db.user_name("aNa") == "Ana"


# ------------------------------------------------------------------ version 5: keys without accents, both backends
def _key4(name: str) -> str:
    """The user key of version 4: NFC and case-folded, accents kept (taskdb/names.py before 005)."""
    import unicodedata
    return " ".join(unicodedata.normalize("NFC", unicodedata.normalize("NFC", name).casefold()).split())


def _version_4(target: str):
    """A database as fbcli of schema version 4 left it, on either backend: (execute, close)."""
    if target.startswith("postgresql://"):
        import psycopg

        from taskdb.backends import postgres
        raw = psycopg.connect(target, autocommit=True)
        postgres.migrate(raw, target=4)
        return (lambda sql, params=(): raw.execute(postgres._pg(sql), params)), raw.close
    conn = sqlite3.connect(target, isolation_level=None)
    migrate(conn, target=4)
    return conn.execute, conn.close


# name, taught (an event and its learned row), sessions
V4_USERS = [("María", True, 0), ("maria", False, 1), ("José", True, 1), ("jose", True, 0),
            ("Zoë", False, 0), ("zoe", False, 2), ("Ana", True, 0)]


def _fill_version_4(target: str) -> dict[str, int]:
    execute, close = _version_4(target)
    ids = {}
    for i, (name, taught, sessions) in enumerate(V4_USERS):
        uid = ids[name] = execute("INSERT INTO users (name, created, key) VALUES (?, ?, ?) RETURNING id",
                                  (name, float(i), _key4(name))).fetchone()[0]
        for s in range(sessions):
            execute("INSERT INTO sessions (user_id, started, info) VALUES (?, ?, '{}')", (uid, 10.0 + s))
        if taught:
            m = json.dumps({**M1, "a": 0.1 * (i + 1)})
            eid = execute("INSERT INTO events (time, user_id, task, args_key, param, kind, utterance, value_before,"
                          " value_after, model_after, uid, batch) VALUES (?, ?, 'store', ?, 'place.x', 'position',"
                          " 'more', 0.5, 0.7, ?, ?, ?) RETURNING id", (2.0 + i, uid, KEY, m, f"{i:032x}",
                                                                         f"b{i}")).fetchone()[0]
            execute("INSERT INTO learned VALUES (?, 'store', ?, 'place.x', ?, 0.7, 2.0, ?)", (uid, KEY, m, eid))
    close()
    return ids


def test_version_4_users_differing_in_accents_are_merged_where_safe_and_kept_apart_otherwise(db_target):
    ids = _fill_version_4(db_target)
    with TaskDB.open(db_target) as db:
        assert db.schema_version == SCHEMA_VERSION == 5 and db.opened_version == 4
        assert db.kept_apart_by_migration == [["José", "jose"]]          # what this open must say
        # María taught, maria only ran a session: one user now, shown as María typed it, with both sessions
        assert db.user("maria") == db.user("MARÍA") == ids["María"] and db.user_name("maria") == "María"
        assert db._conn.execute("SELECT count(*) FROM sessions WHERE user_id = ?", (ids["María"],)).fetchone()[0] == 1
        # neither Zoë nor zoe taught: merged into the first created
        assert db.user("zoe") == ids["Zoë"] and db.user_name("ZOE") == "Zoë"
        assert db._conn.execute("SELECT count(*) FROM sessions WHERE user_id = ?", (ids["Zoë"],)).fetchone()[0] == 2
        # José and jose both taught: two people as far as the database can tell -- kept apart, said so
        assert db.kept_apart() == [["José", "jose"]]
        assert db.user("jose") == ids["jose"] and db.user("José") == ids["José"]     # each by its exact name
        assert db.user("JOSE") == ids["José"]                                        # else the first created
        assert db.learned("jose", "store", KEY, "place.x")["a"] == pytest.approx(0.4)
        assert db.learned("José", "store", KEY, "place.x")["a"] == pytest.approx(0.3)
        assert db.users() == ["Ana", "José", "María", "Zoë", "jose"]
        assert db.event_count() == 4                                                # the log untouched
        for name in ("María", "José", "jose", "Ana"):
            assert db.replay(name) == db.parameters(name) and len(db.parameters(name)) == 1
        report = db.check()
        assert report.ok and report.kept_apart == [["José", "jose"]], report.problems
        db.record("jose", "store", KEY, "speed", "accuracy", "slower", None, 0.5, 0.4, None, M0)  # usable
        assert len(db.parameters("jose")) == 2 and len(db.parameters("José")) == 1
    with TaskDB.open(db_target) as db:                   # opening again changes nothing more
        assert db.opened_version == 5 and db.kept_apart() == [["José", "jose"]] and db.event_count() == 5
        assert db.kept_apart_by_migration == []                           # said once: by the open that migrated


def test_migrate_says_which_users_it_kept_apart_and_rename_user_settles_it(db_target, run_fbcli):
    _fill_version_4(db_target)
    r = run_fbcli("--db", db_target, "db", "migrate")
    assert r.returncode == 0 and "migrated from schema version 4 to 5" in r.stdout, r.stderr
    assert "NOTE: Users 'José', 'jose' now have one name" in r.stdout and "were not merged" in r.stdout
    assert "fbcli db rename-user" in r.stdout
    r = run_fbcli("--db", db_target, "--lang", "es", "db", "check")
    assert r.returncode == 0 and "NOTA: Los usuarios «José», «jose»" in r.stdout and "no se han unido" in r.stdout
    r = run_fbcli("--db", db_target, "db", "rename-user", "jose", "MARIA")          # another user's name
    assert r.returncode == 2 and "already a user 'María'" in r.stderr and "nothing was changed" in r.stderr
    r = run_fbcli("--db", db_target, "db", "rename-user", "jose", "Jose Luis")
    assert r.returncode == 0 and "'jose' is now called 'Jose Luis'" in r.stdout, r.stderr
    r = run_fbcli("--db", db_target, "db", "check", "--json")
    rep = json.loads(r.stdout)
    assert rep["ok"] and rep["kept_apart"] == []
    with TaskDB.open(db_target) as db:
        assert db.user_name("jose luis") == "Jose Luis" and db.user("JOSE") == db.user("José")
        assert db.learned("JOSE LUIS", "store", KEY, "place.x")["a"] == pytest.approx(0.4)    # its own teaching


NOTE_EN = "fbcli: NOTE: Users 'José', 'jose' now have one name (case and accents are not told apart)"
NOTE_ES = "fbcli: NOTA: Los usuarios «José», «jose» tienen ahora el mismo nombre"


def test_a_station_migrating_at_start_says_once_on_stderr_what_it_kept_apart(db_target, run_fbcli):
    _fill_version_4(db_target)
    r = run_fbcli("--db", db_target, "--user", "Ana", input="help\n")
    assert r.returncode == 0, r.stderr
    notes = [x for x in r.stderr.splitlines() if "NOTE" in x]
    assert len(notes) == 1 and notes[0].startswith(NOTE_EN) and "fbcli db rename-user" in notes[0], r.stderr
    assert "NOTE" not in r.stdout and "Users 'José'" not in r.stdout
    r = run_fbcli("--db", db_target, "--user", "Ana", input="help\n")      # migrated: nothing more to say
    assert r.returncode == 0 and "NOTE" not in r.stderr, r.stderr


def test_the_start_note_is_in_the_operators_language_and_never_among_the_json_lines(db_target, run_fbcli):
    _fill_version_4(db_target)
    r = run_fbcli("--db", db_target, "--json", input="help\nquit\n", env={"LANG": "es_ES.UTF-8", "LC_ALL": ""})
    assert r.returncode == 0, r.stderr
    assert [json.loads(x)["input"] for x in r.stdout.splitlines()] == ["help", "quit"]     # only Turn JSON
    notes = [x for x in r.stderr.splitlines() if "NOTA" in x]
    assert len(notes) == 1 and notes[0].startswith(NOTE_ES) and "no se han unido" in notes[0], r.stderr


@pytest.mark.parametrize("command", [("report", "--json"), ("export", "--user", "Ana"),
                                     ("db", "rename-user", "jose", "Jose Luis")])
def test_the_other_commands_that_migrate_an_old_database_say_the_note_too(tmp_path, run_fbcli, command):
    db = str(tmp_path / "v4.sqlite3")
    _fill_version_4(db)
    r = run_fbcli("--db", db, "--lang", "es", *command)
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("NOTA: ") == 1 and NOTE_ES in r.stderr and "NOTA" not in r.stdout, r.stderr
    r = run_fbcli("--db", db, *command)                     # current now: nothing more to say
    assert "NOTE" not in r.stderr


def test_the_repl_says_the_start_note_once(tmp_path, capsys):
    from fbcli.modes import repl
    path = str(tmp_path / "v4.sqlite3")
    _fill_version_4(path)
    session = repl.Deferred(lambda: _session(path))
    code, shown = run_repl(session, "help\rayuda\r\x04", {"lang": "en"})
    assert code == 0
    s = session.get()
    s.close()
    s.db.close()
    err = capsys.readouterr().err
    assert err.count("NOTE: ") == 1 and NOTE_EN in err, err
    assert "NOTE" not in shown


def test_a_repl_quit_before_its_session_is_built_still_says_the_start_note_once(tmp_path, capsys):
    """Ctrl-D is read while the session is still being built (the build waits for it): the note
    of the migration its start made is said anyway, once, before the goodbye."""
    import threading

    from fbcli.migration_notes import StartNotes
    from fbcli.modes import repl
    path = str(tmp_path / "v4.sqlite3")
    _fill_version_4(path)
    class Prompt(threading.Event):       # repl.run sets it while at the prompt, clears it once a line is read
        def __init__(self):
            super().__init__()
            self.read = threading.Event()

        def clear(self):
            super().clear()
            self.read.set()
    notes, at_prompt = StartNotes("en", sys.stderr), Prompt()

    def build():                     # as frontend.run's: the database told as soon as it is open
        try:
            db = TaskDB.open(path)
            notes.opened(db)
            at_prompt.read.wait()              # the prompt has read the Ctrl-D: only now the rest
            db.close()
            return _session(path)
        finally:
            notes.ended()
    deferred = repl.Deferred(build)
    code, shown = run_repl(deferred, "\x04", {"lang": "en"}, notes=notes, at_prompt=at_prompt)
    s = deferred.get()
    s.close()
    s.db.close()
    err = capsys.readouterr().err
    assert code == 0 and "Bye." in shown
    assert err.count("NOTE: ") == 1 and NOTE_EN in err, err


def test_a_repl_whose_session_fails_after_the_migration_says_the_note_and_the_error(tmp_path, capsys):
    from fbcli.migration_notes import StartNotes
    from fbcli.modes import repl
    path = str(tmp_path / "v4.sqlite3")
    _fill_version_4(path)
    notes = StartNotes("en", sys.stderr)

    def build():
        try:
            db = TaskDB.open(path)
            notes.opened(db)
            db.close()
            raise TaskDBError("The simulation could not start.", "La simulación no pudo arrancar.")
        finally:
            notes.ended()
    code, shown = run_repl(repl.Deferred(build), "help\r", {"lang": "en"}, notes=notes)
    err = capsys.readouterr().err
    assert code == 2 and "fbcli: The simulation could not start." in shown
    assert err.count("NOTE: ") == 1 and NOTE_EN in err, err


def test_fbcli_on_a_terminal_quit_at_once_says_the_start_note_once(tmp_path):
    import pexpect
    from cache_home import shared_cache_home
    path = str(tmp_path / "v4.sqlite3")
    _fill_version_4(path)
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(XDG_DATA_HOME=str(tmp_path / "d"), XDG_CONFIG_HOME=str(tmp_path / "c"),
               XDG_CACHE_HOME=shared_cache_home(), NO_COLOR="1", TERM="xterm")
    child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--db", path, "--user", "Ana"], env=env,
                          cwd=str(tmp_path), encoding="utf-8", timeout=90, dimensions=(24, 200))
    try:
        child.sendline("quit")                  # typed before the prompt is even drawn
        child.expect(pexpect.EOF)
    finally:
        child.close()
    assert child.exitstatus == 0 and "Bye." in child.before
    assert child.before.count("NOTE: ") == 1 and "Users 'José', 'jose' now have one name" in child.before


def _session(path: str):
    import numpy as np

    from fbcli.dialogue import Session
    from taskdb import load_library
    return Session(db=TaskDB.open(path), library=load_library(), rng=np.random.default_rng(0),
                   robot_factory=lambda: None, user="Ana")


def test_renaming_the_first_of_a_kept_apart_pair_gives_its_key_to_the_other(tmp_path):
    path = str(tmp_path / "v4.sqlite3")
    _fill_version_4(path)
    with TaskDB.open(path) as db:
        assert db.rename_user("José", "José García") == "José"
        assert db.kept_apart() == [] and db.user_name("JOSÉ") == "jose"     # jose now found in any spelling
        assert db.check().ok
        with pytest.raises(TaskDBError, match="no user 'nadie'"):
            db.rename_user("nadie", "x")


def test_rename_user_names_users_as_fbcli_does_and_says_when_it_renames_nothing(run_fbcli):
    """«Ya hay un usuario 'carl'» quoted with Python's repr in Spanish (and "O'Brien" came back as
    "\\"O'Brien\\""); `rename-user bob bob` said "'bob' is now called 'bob'"; an empty NEW_NAME was told
    to "leave the option out for the default" — there is no option and no default."""
    assert run_fbcli("--user", "bob", "-c", "help").returncode == 0
    assert run_fbcli("--user", "O'Brien", "-c", "help").returncode == 0
    r = run_fbcli("db", "rename-user", "bob", "o'brien", "--lang", "es")
    assert r.returncode == 2 and "Ya hay un usuario «O'Brien» (el mismo nombre" in r.stderr, r.stderr
    r = run_fbcli("db", "rename-user", "bob", "O'BRIEN")
    assert r.returncode == 2 and "There is already a user 'O'Brien' (the same name" in r.stderr, r.stderr
    r = run_fbcli("db", "rename-user", "bob", "bob")
    assert r.returncode == 0 and r.stdout == "'bob' is called that already; nothing was changed.\n"
    assert run_fbcli("db", "rename-user", "bob", "bob", "--lang", "es").stdout == \
        "«bob» ya se llama así; no se ha cambiado nada.\n"
    r = run_fbcli("db", "rename-user", "bob", " ")
    assert r.returncode == 2 and r.stderr.rstrip().endswith("the new name must not be empty")
    assert "leave the option out" in run_fbcli("--user", "", "-c", "help").stderr      # an option: it has a default
