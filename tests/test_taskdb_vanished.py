"""The database file deleted or replaced under a running fbcli: said at once, nothing acknowledged."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from fbcli.errors import TaskDBError
from json_session import say, start
from taskdb import TaskDB, args_key

KEY = args_key("cube", "table", "middle")


def fz(a: float) -> dict:
    return {"kind": "fuzzy-lr", "a": a, "alpha_l": 0.2, "alpha_r": 0.2}


def _rec(db, a: float) -> int:
    return db.record("ana", "store", KEY, "place.x", "position", "more", None, 0.5, a, None, fz(a))


def _remove(path: Path) -> None:
    for suffix in ("", "-wal", "-shm"):
        Path(str(path) + suffix).unlink(missing_ok=True)


def test_a_deleted_database_refuses_every_write_and_read_saying_so(tmp_path):
    path = tmp_path / "t.sqlite3"
    db = TaskDB.open(str(path))
    _rec(db, 0.6)
    _remove(path)
    for op in (lambda: _rec(db, 0.7), lambda: db.learned("ana", "store", KEY, "place.x"),
               lambda: db.undo("ana", "store")):
        with pytest.raises(TaskDBError) as e:
            op()
        assert "was deleted" in e.value.message_en and "nothing was saved" in e.value.message_en
        assert "se ha borrado" in e.value.message_es
    assert not path.exists()                        # never silently re-created
    db.close()


def test_deleted_inside_a_transaction_rolls_back_instead_of_committing(tmp_path):
    path = tmp_path / "t.sqlite3"
    db = TaskDB.open(str(path))
    with pytest.raises(TaskDBError) as e:
        with db.transaction():
            _rec(db, 0.6)
            _remove(path)
    assert "was deleted" in e.value.message_en
    db.close()


def test_a_replaced_database_says_so_once_then_uses_the_new_file(tmp_path):
    path, other = tmp_path / "t.sqlite3", tmp_path / "restored.sqlite3"
    db = TaskDB.open(str(path))
    _rec(db, 0.6)
    with TaskDB.open(str(other)) as o:
        o.record("bob", "store", KEY, "place.x", "position", None, None, 0.5, 0.3, None, fz(0.3))
    os.replace(other, path)
    with pytest.raises(TaskDBError) as e:
        _rec(db, 0.7)
    assert "was replaced" in e.value.message_en and "not saved" in e.value.message_en
    assert "se ha sustituido" in e.value.message_es
    _rec(db, 0.8)                                   # the next turn: on the new file
    assert db.learned("bob", "store", KEY, "place.x") == fz(0.3)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.8)
    db.close()
    with TaskDB.open(str(path)) as again:
        assert again.event_count("ana") == 1 and again.replay("ana") == again.parameters("ana")


@pytest.mark.physical
@pytest.mark.parametrize("lines, word", [
    (("put the cube in the middle of the table", "a little more to the left", "OK"), "was deleted"),
    (("coloca el cubo en el centro de la mesa", "un poco más a la izquierda", "vale"), "se ha borrado"),
])
def test_a_running_session_never_acknowledges_what_the_deleted_file_did_not_store(tmp_path, lines, word):
    p = start(tmp_path, str(tmp_path / "taskdb.sqlite3"))
    try:
        command, correction, ok = lines
        assert say(p, command)["ok"]
        assert say(p, correction)["ok"]                   # stored: the file is there
        _remove(tmp_path / "taskdb.sqlite3")
        for line in (correction, ok):
            turn = say(p, line)
            assert not turn["ok"] and word in turn["message"], turn
            assert "remember" not in turn["message"] and "recordaré" not in turn["message"]
        p.stdin.close()
        assert p.wait(timeout=60) == 0 and "Traceback" not in p.stderr.read()
    finally:
        p.kill()
    assert not (tmp_path / "taskdb.sqlite3").exists()


def test_a_stale_wal_of_the_deleted_file_is_not_replayed_into_the_next_one(tmp_path):
    path = tmp_path / "t.sqlite3"
    db = TaskDB.open(str(path))
    _rec(db, 0.6)
    assert Path(str(path) + "-wal").exists()
    path.unlink()                                    # only the main file, as `rm taskdb.sqlite3` does
    with pytest.raises(TaskDBError):
        _rec(db, 0.7)
    db.close()
    with TaskDB.open(str(path)) as fresh:           # a new database at the name: empty and sound
        assert fresh.users() == [] and fresh.integrity_check() == "ok"


def test_a_relative_path_stays_the_same_file_after_a_change_of_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    db = TaskDB.open("t.sqlite3")
    _rec(db, 0.6)
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")       # not a deleted file: the same one, found from here
    _rec(db, 0.7)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.7)
    db.close()
