"""Reliability on real files and real processes: concurrency, SIGKILL, bad files, bad places, full disks."""
from __future__ import annotations

import contextlib
import hashlib
import json
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from fbcli.errors import TaskDBError
from taskdb import TaskDB, args_key
from taskdb.schema import SCHEMA_VERSION

KEY = args_key("screwdriver", "shelf", None)
M0 = {"kind": "fuzzy-lr", "a": 0.5, "alpha_l": 0.3, "alpha_r": 0.3, "n": 0}


def _python(code: str, *args: str, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", textwrap.dedent(code), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def _digest(p: Path) -> str:
    return hashlib.sha256(p.read_bytes()).hexdigest()


def _files(d: Path) -> dict[str, str]:
    return {f.name: _digest(f) for f in sorted(d.iterdir()) if f.is_file()}


# ------------------------------------------------------------------ N stations at once, nothing lost
STATION = """
import sys, time
from pathlib import Path
from taskdb import TaskDB, args_key
target, user, who, n, go = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), Path(sys.argv[5])
while not go.exists():
    time.sleep(0.001)
db = TaskDB.open(target)
key = args_key("screwdriver", "shelf", None)
for i in range(n):
    with db.transaction():               # read, compute, write: atomic against the other stations
        m = db.learned(user, "store", key, "place.x") or {"kind": "fuzzy-lr", "a": 0.5, "alpha_l": 0.3,
                                                          "alpha_r": 0.3, "n": 0}
        new = dict(m, a=(m["a"] + 0.001) % 1.0, n=m["n"] + 1, by=who)
        eid = db.record(user, "store", key, "place.x", "position", f"{who} more to the right {i}", None,
                        m["a"], new["a"], m, new)
    print(eid, flush=True)               # acknowledged: committed
db.close()
"""


@pytest.mark.slow
@pytest.mark.parametrize("stations, corrections, users", [(2, 200, 1), (16, 100, 4)])
def test_stations_correcting_at_once_lose_nothing(db_target, tmp_path, stations, corrections, users):
    """N stations x M corrections; `users` operators, each at N/users stations teaching one key."""
    go = tmp_path / "go"
    procs = [_python(STATION, db_target, f"op{i % users}", f"s{i}", str(corrections), str(go))
             for i in range(stations)]
    time.sleep(0.3)
    go.touch()                                         # all start at the same moment (a new database)
    acked = []
    for p in procs:
        out, err = p.communicate(timeout=600)
        assert p.returncode == 0, err                  # 0 errors
        acked += [int(x) for x in out.split()]
    assert len(acked) == stations * corrections
    with TaskDB.open(db_target) as db:
        assert db.event_count() == stations * corrections
        per_user = stations // users * corrections
        for u in range(users):
            user = f"op{u}"
            assert db.event_count(user) == per_user
            final = db.learned(user, "store", KEY, "place.x")
            assert final["n"] == per_user              # every read-modify-write saw the one before
            assert db.replay(user) == db.parameters(user)
            logged = {e.id for e in db.history(user, limit=per_user)}
            mine = {e for i, e in enumerate(acked) if (i // corrections) % users == u}
            assert mine <= logged                      # every acknowledged correction is in the log
        assert db.integrity_check() == "ok"


# ------------------------------------------------------------------ SIGKILL in the middle of a burst
BURST = """
import sys
from taskdb import TaskDB, args_key
db = TaskDB.open(sys.argv[1])
key = args_key("screwdriver", "shelf", None)
i = 0
while True:
    with db.transaction():               # one feedback touching three parameters
        for p in ("place.x", "speed", "force"):
            m = db.learned("ana", "store", key, p) or {"kind": "beta", "alpha": 10, "beta": 10, "n": 0}
            db.record("ana", "store", key, p, "approval", "OK " * 50, None, None, 0.5, m,
                      dict(m, alpha=m["alpha"] + 1, n=m["n"] + 1))
    i += 1
    print(i, flush=True)                 # acknowledged
"""


def test_sigkill_mid_burst_leaves_a_sound_database_equal_to_its_replay(db_target, tmp_path):
    p = _python(BURST, db_target)
    acked = 0
    for line in p.stdout:                               # let it run a few hundred transactions
        acked = int(line)
        if acked >= 300:
            break
    os.kill(p.pid, signal.SIGKILL)
    p.wait(timeout=30)
    assert p.returncode == -signal.SIGKILL
    if not db_target.startswith("postgresql://"):
        assert (tmp_path / "taskdb.sqlite3-wal").exists()   # killed with a live WAL: recovery needed
    with TaskDB.open(db_target) as db:
        assert db.integrity_check() == "ok"
        params = db.parameters("ana")
        assert params == db.replay("ana")
        n = db.event_count("ana")
        assert n >= 3 * acked and n % 3 == 0           # all it acknowledged, and whole feedbacks only
        assert {m["n"] for m in params.values()} == {n // 3}


# ------------------------------------------------------------------ files that are not ours
def _expect_refusal(path: Path, *words: str) -> TaskDBError:
    before = _files(path.parent)
    with pytest.raises(TaskDBError) as e:
        TaskDB.open(str(path))
    assert _files(path.parent) == before               # nothing changed, nothing created
    for w in words:
        assert w in e.value.message_en
    assert e.value.message_es != e.value.message_en
    return e.value


def test_a_file_that_is_not_a_database(tmp_path):
    p = tmp_path / "notes.sqlite3"
    p.write_text("shopping list: screws, a hammer\n" * 200)
    _expect_refusal(p, "not an fbcli task database")


def test_a_damaged_database_is_said_in_the_operators_language_with_sqlites_words_marked(tmp_path, run_fbcli):
    """A half-copied database: `fbcli db check` says it is damaged and what to do, in Spanish too,
    SQLite's own English words marked as such (they stood bare inside the Spanish sentence)."""
    p = tmp_path / "half.sqlite3"
    with TaskDB.open(str(p)) as db:
        for i in range(300):
            db.record("ana", "store", args_key({"object": "cube", "place": "shelf", "region": None}), "speed",
                      "accuracy", f"faster {i}", None, 0.3, 0.31, None,
                      {"kind": "fuzzy-lr", "center": 0.31, "dispersion": 0.2})
    with open(p, "r+b") as f:
        f.truncate(p.stat().st_size // 2)
    es = run_fbcli("--lang", "es", "db", "check", "--db", str(p))
    en = run_fbcli("--lang", "en", "db", "check", "--db", str(p))
    assert es.returncode == en.returncode == 2 and "Traceback" not in es.stderr + en.stderr
    assert f"La base de datos {p} está dañada (SQLite dice, en inglés: " in es.stderr, es.stderr
    assert "Restáurala desde una copia o una exportación." in es.stderr
    assert f"{p} is damaged (SQLite says: " in en.stderr, en.stderr


def test_an_sqlite_database_of_another_program(tmp_path):
    p = tmp_path / "other.sqlite3"
    c = sqlite3.connect(p)
    c.execute("CREATE TABLE recipes (name TEXT)")
    c.execute("INSERT INTO recipes VALUES ('tortilla')")
    c.commit()
    c.close()
    _expect_refusal(p, "not an fbcli task database")


def test_a_database_from_a_newer_fbcli(tmp_path):
    p = tmp_path / "new.sqlite3"
    with TaskDB.open(str(p)) as db:
        db.record("ana", "store", KEY, "place.x", "position", None, None, 0.5, 0.6, None, M0)
    c = sqlite3.connect(p, isolation_level=None)
    c.execute("PRAGMA journal_mode = DELETE")
    c.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    c.close()
    _expect_refusal(p, "newer fbcli", str(SCHEMA_VERSION + 1))


def test_a_missing_directory(tmp_path):
    p = tmp_path / "no" / "such" / "dir" / "t.sqlite3"
    with pytest.raises(TaskDBError) as e:
        TaskDB.open(str(p))
    assert "does not exist" in e.value.message_en and "no existe" in e.value.message_es
    assert not (tmp_path / "no").exists()


@contextlib.contextmanager
def _tmpfs(where: Path, size: str):
    """A tiny tmpfs at `where` (needs root); skips the test where mounting is not allowed."""
    where.mkdir()
    if os.geteuid() != 0:
        pytest.skip("mounting a tmpfs needs root")
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)], capture_output=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs: {r.stderr.decode().strip()}")
    try:
        yield where
    finally:
        subprocess.run(["umount", "-l", str(where)], capture_output=True)


def _make_read_only(d: Path) -> None:
    if os.geteuid() == 0:
        subprocess.run(["mount", "-o", "remount,ro", str(d)], check=True)
    else:
        d.chmod(0o555)


def test_a_read_only_directory(tmp_path):
    ctx = _tmpfs(tmp_path / "ro", "1m") if os.geteuid() == 0 else contextlib.nullcontext(tmp_path / "ro")
    if os.geteuid() != 0:
        (tmp_path / "ro").mkdir()
    with ctx as d:
        p = d / "t.sqlite3"
        with TaskDB.open(str(p)) as db:
            db.record("ana", "store", KEY, "place.x", "position", None, None, 0.5, 0.6, None, M0)
        _make_read_only(d)
        try:
            e = _expect_refusal(p, "read-only")                  # an existing database there
            assert "solo lectura" in e.message_es
            _expect_refusal(d / "new.sqlite3", "read-only")      # a new one there
            assert not (d / "new.sqlite3").exists()
            with TaskDB.open(str(p), readonly=True) as db:       # but it can still be read (export)
                assert db.learned("ana", "store", KEY, "place.x") == M0
                assert db.export_user("ana")["parameters"][0]["model"] == M0
        finally:
            if os.geteuid() != 0:
                d.chmod(0o755)


# ------------------------------------------------------------------ a full disk
FILLER = """
import json, resource, sys
from fbcli.errors import TaskDBError
from taskdb import TaskDB, args_key
path, limit = sys.argv[1], int(sys.argv[2])
db = TaskDB.open(path)
key = args_key("screwdriver", "shelf", None)
ok = 0
def one(i):
    db.record("ana", "store", key, "place.x", "position", "x" * 3000 + str(i), None, 0.5, 0.6, None,
              {"kind": "fuzzy-lr", "a": 0.6, "alpha_l": 0.1, "alpha_r": 0.1, "n": i})
for i in range(5):
    one(i); ok += 1
if limit:
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
try:
    for i in range(5, 100000):
        one(i); ok += 1
    print(json.dumps({"ok": ok, "error": None}))
except TaskDBError as e:
    print(json.dumps({"ok": ok, "error": e.message_en, "es": e.message_es,
                      "params": {json.dumps(k): v for k, v in db.parameters("ana").items()}}))
"""


def _fill_and_check(path: Path, limit: int, before: int = 0) -> dict:
    p = _python(FILLER, str(path), str(limit))
    out, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    res = json.loads(out)
    assert res["error"], "the disk never filled"
    with TaskDB.open(str(path), readonly=True) as db:     # what is on disk: sound, consistent, untouched
        assert db.integrity_check() == "ok"
        assert db.event_count("ana") == before + res["ok"]   # the failed feedback left no event ...
        params = db.parameters("ana")
        assert params == db.replay("ana")                 # ... and no half update
        assert {json.dumps(k): v for k, v in params.items()} == res["params"]
        assert params[("store", KEY, "place.x")]["n"] == res["ok"] - 1
    return res


def test_a_full_disk_tiny_tmpfs(tmp_path):
    with _tmpfs(tmp_path / "small", "1m") as d:
        res = _fill_and_check(d / "t.sqlite3", 0)
        assert "full" in res["error"] and "nothing was saved" in res["error"]
        assert "lleno" in res["es"]


def test_a_full_disk_file_size_limit(tmp_path):
    path = tmp_path / "t.sqlite3"
    with TaskDB.open(str(path)) as db:                    # size the limit just above what exists
        db.record("ana", "store", KEY, "place.x", "position", None, None, 0.5, 0.6, None, M0)
    size = max(f.stat().st_size for f in tmp_path.iterdir())
    res = _fill_and_check(path, size + 64 * 1024, before=1)
    assert "nothing was saved" in res["error"]


# ------------------------------------------------------------------ several processes creating one new file
OPENER = """
import sys, time
from pathlib import Path
from taskdb import TaskDB
path, go = sys.argv[1], Path(sys.argv[2])
while not go.exists():
    time.sleep(0.0005)
TaskDB.open(path).close()
"""


@pytest.mark.slow
def test_processes_creating_the_same_new_database_at_once_all_succeed(tmp_path):
    """The race two first-time fbcli processes run into: both see an empty file, one creates it."""
    for i in range(30):                     # the race is narrow: ~2 % of opens hit it before the fix
        path, go = str(tmp_path / f"t{i}.sqlite3"), tmp_path / f"go{i}"
        _open_at_once(path, go)


def test_stations_creating_the_same_new_server_database_at_once_all_succeed(pg_cluster, tmp_path):
    for i in range(5):                      # migrations run under an advisory lock: one creates, all open
        name = f"race_{os.getpid()}_{i}"
        url = pg_cluster.create_database(name)
        try:
            _open_at_once(url, tmp_path / f"go{i}")
        finally:
            pg_cluster.drop_database(name)


def _open_at_once(path: str, go: Path) -> None:
    procs = [_python(OPENER, path, str(go)) for _ in range(3)]
    time.sleep(0.15)
    go.touch()
    for p in procs:
        _, err = p.communicate(timeout=120)
        assert p.returncode == 0, err
    with TaskDB.open(path) as db:
        assert db.integrity_check() == "ok" and db.schema_version == SCHEMA_VERSION
