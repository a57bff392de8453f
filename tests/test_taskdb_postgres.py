"""The task database on a real PostgreSQL server: what only a server has (restarts, dropped connections,
roles), the refusals, `fbcli db`, export/import between backends, and one session on both backends."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from cache_home import shared_cache_home
from fbcli.errors import TaskDBError
from json_session import say, start
from taskdb import SCHEMA_VERSION, TaskDB, args_key

KEY = args_key("screwdriver", "shelf", None)


def fz(a: float) -> dict:
    """A fuzzy model as fbcli.params writes it (an import builds every model it reads)."""
    return {"kind": "fuzzy-lr", "center": a, "alpha_l": 0.2, "alpha_r": 0.2, "left": "linear", "right": "linear"}


def _rec(db, a: float, user: str = "ana") -> int:
    return db.record(user, "store", KEY, "place.x", "position", "more", None, 0.5, a, None, fz(a))


def _dbname(url: str) -> str:
    return url.rsplit("/", 1)[1]


def _terminate(cluster, url: str) -> int:
    """Cut every connection to the test's database from outside (as a DBA or a network failure would)."""
    rows = cluster.admin("SELECT pg_terminate_backend(pid) FROM pg_stat_activity"
                         " WHERE datname = %s AND pid <> pg_backend_pid()", params=(_dbname(url),))
    return len(rows)


def _fbcli(tmp_path: Path, *args: str, input: str | None = None, env: dict | None = None):
    e = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    e.update({"XDG_DATA_HOME": str(tmp_path / "data"), "XDG_CONFIG_HOME": str(tmp_path / "config"),
              "XDG_CACHE_HOME": shared_cache_home(), "NO_COLOR": "1", "COLUMNS": "80"})
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "fbcli", *args], input=input, capture_output=True, text=True,
                          env=e, cwd=tmp_path, timeout=300)


# ------------------------------------------------------------------ round trips
def _round_trips(db, action) -> int:
    from pgcluster import round_trips
    return round_trips(db._conn.raw, action)


def test_one_feedback_is_three_round_trips_and_record_alone_two(pg_fbcli_url):
    """BEGIN + the user's lock + the read; the event + the learned row; COMMIT (the WAL flush)."""
    db = TaskDB.open(pg_fbcli_url)
    _rec(db, 0.6)

    def feedback():
        with db.transaction():
            m = db.learned("ana", "store", KEY, "place.x")
            db.record("ana", "store", KEY, "place.x", "position", "more", None, m["center"], 0.7, m, fz(0.7))

    assert _round_trips(db, feedback) == 3
    assert _round_trips(db, lambda: _rec(db, 0.8)) == 2
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.8) and db.replay("ana") == db.parameters("ana")
    first, second, third = (e for e in reversed(db.history("ana")))
    assert (first.had_before, second.had_before, third.had_before) == (False, True, True)
    assert third.model_before == fz(0.7) and second.model_before == fz(0.6)      # read by the INSERT itself
    db.close()


def test_a_lock_not_granted_in_time_is_busy_and_changes_nothing(pg_fbcli_url):
    """A station waiting for another's hold on the same operator: "busy", nothing stored; then on."""
    holder, waiter = TaskDB.open(pg_fbcli_url), TaskDB.open(pg_fbcli_url, busy_timeout=0.2)
    _rec(holder, 0.6)
    with holder.transaction():
        m = holder.learned("ana", "store", KEY, "place.x")          # holds ana's row
        with pytest.raises(TaskDBError) as e:
            _rec(waiter, 0.9)
        assert "busy" in e.value.message_en and "ocupada" in e.value.message_es
        holder.record("ana", "store", KEY, "place.x", "position", "more", None, m["center"], 0.7, m, fz(0.7))
    _rec(waiter, 0.8)                                                # the same connection goes on
    assert waiter.learned("ana", "store", KEY, "place.x") == fz(0.8)
    assert [e.value_after for e in reversed(waiter.history("ana"))] == [0.6, 0.7, 0.8]
    with pytest.raises(TaskDBError):                                 # a failed statement of a pipeline
        with waiter.transaction():
            waiter.learned("ana", "store", KEY, "place.x")
            waiter.record("ana", "store", KEY, "place.x", "position", "more", None, 0.8, 0.9, None, fz(0.9),
                          session=10**9)                             # no such session: the INSERT fails
    assert waiter.event_count("ana") == 3 and waiter.replay("ana") == waiter.parameters("ana")
    holder.close()
    waiter.close()


# ------------------------------------------------------------------ connections that go away
def test_a_server_restart_fails_the_turn_in_flight_clearly_and_the_next_one_reconnects(pg_cluster, pg_url):
    db = TaskDB.open(pg_url)
    _rec(db, 0.6)
    pg_cluster.restart()
    with pytest.raises(TaskDBError) as e:
        _rec(db, 0.7)
    assert "connection" in e.value.message_en and "nothing was saved" in e.value.message_en
    assert "reconecta" in e.value.message_es
    assert db.event_count("ana") == 1                            # not stored, and said so; reconnected
    _rec(db, 0.8)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.8)
    assert db.replay("ana") == db.parameters("ana")
    db.close()


def test_a_dropped_connection_inside_a_transaction_stores_nothing_of_it(pg_cluster, pg_url):
    db = TaskDB.open(pg_url)
    _rec(db, 0.6)
    with pytest.raises(TaskDBError) as e:
        with db.transaction():
            m = db.learned("ana", "store", KEY, "place.x")
            assert _terminate(pg_cluster, pg_url) >= 1
            db.record("ana", "store", KEY, "place.x", "position", "more", None, m["center"], 0.7, m, fz(0.7))
    assert "nothing was saved" in e.value.message_en
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    assert db.event_count("ana") == 1
    db.close()


@pytest.mark.parametrize("cut", ["restart", "terminate"])
def test_a_session_acknowledges_only_what_the_server_stored(pg_cluster, pg_url, tmp_path, cut):
    p = start(tmp_path, pg_url)
    try:
        acked = 0
        assert say(p, "put the cube in the middle of the table")["ok"]
        assert say(p, "a little more to the left")["ok"]
        acked += 1
        pg_cluster.restart() if cut == "restart" else _terminate(pg_cluster, pg_url)
        turn = say(p, "a little more to the left")
        assert not turn["ok"] and "connection" in turn["message"] and "nothing was saved" in turn["message"]
        turn = say(p, "a little more to the left")           # the next turn: reconnected
        assert turn["ok"], turn
        acked += 1
        turn = say(p, "OK")
        assert turn["ok"] and "remember" in turn["message"]
        p.stdin.close()
        assert p.wait(timeout=60) == 0 and "Traceback" not in p.stderr.read()
    finally:
        p.kill()
    with TaskDB.open(pg_url) as db:
        kinds = [e.kind for e in reversed(db.history("ana", limit=100))]
        assert kinds.count("position") == acked and "approval" in kinds
        assert db.replay("ana") == db.parameters("ana")


def test_an_unreachable_server_is_a_clear_error(tmp_path):
    with pytest.raises(TaskDBError) as e:
        TaskDB.open("postgresql://fbcli@127.0.0.1:1/nothing")
    assert "Cannot connect" in e.value.message_en and "No se puede conectar" in e.value.message_es
    # the driver's lines read as one sentence each ("… refused; Is the server …?"), not run together,
    # and in Spanish they are marked as the driver's English
    assert not re.search(r"[a-z] [A-Z][a-z]+ the server", e.value.message_en), e.value.message_en
    assert "(en inglés: " in e.value.message_es and e.value.message_en.endswith(".")


# ------------------------------------------------------------------ roles, foreign and newer databases
def test_a_read_only_role_cannot_write_but_can_read_and_export(pg_cluster, pg_url, tmp_path):
    with TaskDB.open(pg_url) as db:
        _rec(db, 0.6)
    name = _dbname(pg_url)
    pg_cluster.admin("DO $$ BEGIN IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'reader') THEN "
                     f"CREATE ROLE reader LOGIN PASSWORD '{pg_cluster.password}'; END IF; END $$")
    pg_cluster.admin(f'GRANT CONNECT ON DATABASE "{name}" TO reader')
    pg_cluster.admin("GRANT SELECT ON ALL TABLES IN SCHEMA public TO reader", dbname=name)
    url = pg_cluster.url(name, role="reader")
    with pytest.raises(TaskDBError) as e:
        TaskDB.open(url)
    assert "read-only for role reader" in e.value.message_en and "solo lectura" in e.value.message_es
    with TaskDB.open(url, readonly=True) as ro:
        assert ro.learned("ana", "store", KEY, "place.x") == fz(0.6)
        assert ro.export_user("ana")["parameters"][0]["model"] == fz(0.6)
        with pytest.raises(TaskDBError) as e:
            _rec(ro, 0.9)
        assert "read-only" in e.value.message_en and "nothing was saved" in e.value.message_en
    r = _fbcli(tmp_path, "export", "--db", url, "--user", "ana")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["parameters"][0]["model"] == fz(0.6)
    with TaskDB.open(pg_url) as db:
        assert db.event_count() == 1


def test_a_database_of_another_program_is_refused_untouched(pg_cluster, pg_url):
    name = _dbname(pg_url)
    pg_cluster.admin("CREATE TABLE recipes (name text)", dbname=name)
    with pytest.raises(TaskDBError) as e:
        TaskDB.open(pg_url)
    assert "not an fbcli task database" in e.value.message_en and "no de tareas" in e.value.message_es
    tables = pg_cluster.admin("SELECT tablename FROM pg_tables WHERE schemaname = 'public'", dbname=name)
    assert tables == [("recipes",)]


def test_a_database_from_a_newer_fbcli_is_refused_untouched(pg_cluster, pg_url):
    with TaskDB.open(pg_url) as db:
        _rec(db, 0.6)
    name = _dbname(pg_url)
    pg_cluster.admin(f"UPDATE fbcli_meta SET value = '{SCHEMA_VERSION + 1}' WHERE key = 'schema_version'",
                     dbname=name)
    with pytest.raises(TaskDBError) as e:
        TaskDB.open(pg_url)
    assert "newer fbcli" in e.value.message_en and str(SCHEMA_VERSION + 1) in e.value.message_en
    assert pg_cluster.admin("SELECT count(*) FROM events", dbname=name) == [(1,)]


def test_a_password_in_the_url_is_refused_before_connecting():
    with pytest.raises(TaskDBError) as e:
        TaskDB.open("postgresql://ana:secret@127.0.0.1:1/lab")
    assert "PGPASSWORD" in e.value.message_en and "secret" not in e.value.message_en


def test_without_psycopg_a_server_url_says_what_to_install_and_sqlite_needs_nothing(tmp_path):
    code = ("import sys; sys.modules['psycopg'] = None\n"
            "from fbcli.errors import TaskDBError\nfrom taskdb import TaskDB, args_key\n"
            f"db = TaskDB.open({str(tmp_path / 't.sqlite3')!r})\n"
            "db.record('ana', 'store', args_key('cube'), 'speed', 'accuracy', None, None, 0.3, 0.2, None,"
            " {'kind': 'beta', 'alpha': 2, 'beta': 3})\n"
            "try:\n    TaskDB.open('postgresql://fbcli@127.0.0.1/lab')\n"
            "except TaskDBError as e:\n    print(e.message_en)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "fbcli[postgres]" in r.stdout


def test_the_sqlite_road_never_imports_psycopg(tmp_path):
    code = ("import sys\nfrom taskdb import TaskDB, args_key\n"
            f"with TaskDB.open({str(tmp_path / 't.sqlite3')!r}) as db:\n"
            "    db.record('ana', 'store', args_key('cube'), 'speed', 'accuracy', None, None, 0.3, 0.2, None,"
            " {'kind': 'beta', 'alpha': 2, 'beta': 3})\n"
            "print(any(m.startswith('psycopg') for m in sys.modules))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "False", r.stderr


# ------------------------------------------------------------------ between backends, and fbcli db
def test_export_from_a_file_import_into_the_server_and_back(pg_url, tmp_path):
    src = str(tmp_path / "station.sqlite3")
    with TaskDB.open(src) as db:
        _rec(db, 0.6)
        with db.transaction():
            _rec(db, 0.7)
            db.record("ana", "store", KEY, "speed", "accuracy", "más despacio", {"lang": "es"}, 0.3, 0.25, None,
                      {"kind": "beta", "alpha": 4, "beta": 6})
        db.undo("ana", "store")
        want = db.parameters("ana")
        uids = [e["uid"] for e in db.export_user("ana")["events"]]
    out = _fbcli(tmp_path, "--db", src, "export", "--user", "ana")
    assert out.returncode == 0, out.stderr
    r = _fbcli(tmp_path, "--db", pg_url, "import", "-", input=out.stdout)
    assert r.returncode == 0 and "5 new events" in r.stdout, r.stderr       # 3 feedback events, 2 undo
    with TaskDB.open(pg_url) as pg:
        assert pg.parameters("ana") == want == pg.replay("ana")
        assert [e["uid"] for e in pg.export_user("ana")["events"]] == uids
        assert pg.undo("ana", "store").value_after == 0.6             # the log came over whole
    again = _fbcli(tmp_path, "--db", pg_url, "import", "-", input=out.stdout)   # its parameters win again
    assert "0 new events (5 already present), 1 parameter changed" in again.stdout
    back = _fbcli(tmp_path, "--db", pg_url, "export", "--user", "ana")
    r = _fbcli(tmp_path, "--db", str(tmp_path / "home.sqlite3"), "import", "-", input=back.stdout)
    assert r.returncode == 0, r.stderr
    with TaskDB.open(str(tmp_path / "home.sqlite3")) as home:
        assert home.parameters("ana") == home.replay("ana") and [e.kind for e in home.history("ana", limit=50)][:2] == ["import", "undo"]


def test_db_migrate_and_check_on_both_backends(db_target, tmp_path):
    r = _fbcli(tmp_path, "--db", db_target, "db", "check")
    assert r.returncode == 2 and "db migrate" in r.stderr                # nothing there yet: never created
    r = _fbcli(tmp_path, "--db", db_target, "db", "migrate")
    assert r.returncode == 0 and f"created at schema version {SCHEMA_VERSION}" in r.stdout, r.stderr
    r = _fbcli(tmp_path, "--db", db_target, "--lang", "es", "db", "migrate")
    assert "ya está en la versión" in r.stdout
    with TaskDB.open(db_target) as db:
        _rec(db, 0.6)
        _rec(db, 0.7, user="bob")
        db.undo("bob", "store")
    r = _fbcli(tmp_path, "--db", db_target, "db", "check", "--json")
    rep = json.loads(r.stdout)
    assert r.returncode == 0 and rep["ok"] and rep["counts"]["events"] == 3 and rep["counts"]["users"] == 2
    assert rep["dialect"] == ("postgres" if db_target.startswith("postgresql://") else "sqlite")
    with TaskDB.open(db_target) as db:                     # learned changed behind the log's back
        with db.transaction():
            db._conn.execute("UPDATE learned SET model = ? WHERE param = ?",
                             (json.dumps(fz(0.1)), "place.x"))
    r = _fbcli(tmp_path, "--db", db_target, "db", "check")
    assert r.returncode == 1 and "PROBLEM: learned differs from the log's replay" in r.stdout


def test_an_old_sqlite_file_is_migrated_by_db_migrate(tmp_path):
    import sqlite3

    from taskdb.schema import migrate
    path = tmp_path / "old.sqlite3"
    conn = sqlite3.connect(path, isolation_level=None)
    migrate(conn, target=2)
    conn.close()
    r = _fbcli(tmp_path, "--db", str(path), "db", "check")
    assert r.returncode == 2 and "version 2" in r.stderr and "fbcli db migrate" in r.stderr
    r = _fbcli(tmp_path, "--db", str(path), "db", "migrate")
    assert f"migrated from schema version 2 to {SCHEMA_VERSION}" in r.stdout, r.stderr
    assert _fbcli(tmp_path, "--db", str(path), "db", "check").returncode == 0


SCRIPT = "put the pliers at the right end of the table\nmuch more to the left\nOK\n"
AGAIN = "put the pliers at the right end of the table\nshow parameters\nundo\nshow history\n"


def test_one_session_reads_the_same_on_both_backends(pg_url, tmp_path):
    """What a user sees does not depend on where the database lives (two processes, as two stations)."""
    outs = []
    for target in (str(tmp_path / "t.sqlite3"), pg_url):
        first = _fbcli(tmp_path, "--db", target, "--seed", "21", "--user", "eva", input=SCRIPT)
        second = _fbcli(tmp_path, "--db", target, "--seed", "21", "--user", "Eva", input=AGAIN)
        assert first.returncode == second.returncode == 0, first.stderr + second.stderr
        outs.append(re.sub(r"\d\d-\d\d \d\d:\d\d(:\d\d)?", "<time>", first.stdout + second.stdout))
    assert outs[0] == outs[1]
    assert "I will remember that" in outs[0]


def test_a_newcomer_at_another_station_starts_from_what_the_lab_taught(pg_url, tmp_path):
    """Two operators teach at two stations (processes) on the lab's server; a third, new, at a third."""
    teach = "put the cube in the middle of the table\nmuch more to the left\nOK\n"
    for user, seed in (("ana", "1"), ("bob", "2")):
        r = _fbcli(tmp_path, "--db", pg_url, "--seed", seed, "--user", user, input=teach)
        assert r.returncode == 0 and "I will remember that" in r.stdout, r.stderr
    with TaskDB.open(pg_url) as db:
        key = args_key("cube", "table", "middle")
        taught = [db.learned(u, "store", key, "place.x") for u in ("ana", "bob")]
    assert all(taught)
    r = _fbcli(tmp_path, "--db", pg_url, "--seed", "3", "--user", "carla", "--json",
               input="put the cube in the middle of the table\n")
    turn = json.loads(r.stdout.splitlines()[0])
    p = turn["parameters"]["place.x"]
    assert turn["ok"] and p["source"] == "lab" and "2 other operators" in turn["message"], turn
    assert p["center"] == pytest.approx(sum(m["center"] for m in taught) / 2, abs=0.02)
    assert p["center"] < 0.45                                   # left of the library's middle (0.5)
