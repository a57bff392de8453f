"""`fbcli export` / `fbcli import` run as real processes on real database files."""
from __future__ import annotations

import json
import sqlite3
from pathlib import Path

import pytest

from taskdb import TaskDB, args_key

KEY = args_key("screwdriver", "shelf", "left")
PRESS = args_key("button", None, None)


def fz(a: float, s: float = 0.2) -> dict:
    return {"kind": "fuzzy-lr", "center": a, "alpha_l": s, "alpha_r": s}


def _teach(path: Path, user: str = "ana") -> None:
    with TaskDB.open(str(path)) as db:
        db.record(user, "store", KEY, "place.x", "position", "un poco más a la derecha", {"kind": "correction"},
                  0.15, 0.25, fz(0.15), fz(0.25))
        db.record(user, "store", KEY, "place.x", "position", "much more to the right", None, 0.25, 0.5,
                  None, fz(0.5, 0.1))
        db.undo(user, "store", utterance="undo")
        with db.transaction():
            db.record(user, "store", KEY, "place.x", "approval", "OK", None, 0.25, 0.25, None, fz(0.25, 0.1))
            db.record(user, "store", KEY, "speed", "approval", "OK", None, 0.3, 0.3, None,
                      {"kind": "beta", "alpha": 12, "beta": 28})
        db.record(user, "press", PRESS, "force", "accuracy", "with more care", None, 0.3, 0.2, None,
                  {"kind": "triangular", "center": 0.2, "left": 0.1, "right": 0.1})
        db.record("bob", "store", KEY, "place.x", "position", "more to the left", None, 0.15, 0.05, None, fz(0.05))


def _snapshot(path: Path) -> dict:
    c = sqlite3.connect(path)
    snap = {t: c.execute(f"SELECT * FROM {t} ORDER BY 1, 2, 3").fetchall()
            for t in ("users", "learned", "events", "sessions")}
    c.close()
    return snap


def test_export_then_import_into_another_database(run_fbcli, tmp_path):
    src, dst, out = tmp_path / "taskdb.sqlite3", tmp_path / "other.sqlite3", tmp_path / "ana.json"
    _teach(src)
    r = run_fbcli("export", "--user", "ana", "-o", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["user"] == "ana" and len(doc["parameters"]) == 3 and len(doc["events"]) == 6
    assert {e["kind"] for e in doc["events"]} == {"position", "undo", "approval", "accuracy"}
    assert "un poco más a la derecha" in out.read_text(encoding="utf-8")      # UTF-8, not escaped
    r = run_fbcli("import", str(out), "--db", str(dst))
    assert r.returncode == 0, r.stderr
    assert "6 new events (0 already present), 3 parameters changed." in r.stdout   # carried over by the log
    with TaskDB.open(str(src)) as a, TaskDB.open(str(dst)) as b:
        assert b.parameters("ana") == a.parameters("ana") == b.replay("ana")
        assert [(e.kind, e.utterance, e.model_after) for e in b.history("ana")] == \
               [(e.kind, e.utterance, e.model_after) for e in a.history("ana")]
        assert b.users() == ["ana"]                                           # bob stays at home
        # the history came along intact: undo walks it as in the source
        assert b.undo("ana", "store").param in ("place.x", "speed")
        assert b.parameters("ana") == {("store", KEY, "place.x"): fz(0.25), ("press", PRESS, "force"):
                                       {"kind": "triangular", "center": 0.2, "left": 0.1, "right": 0.1}}
    before = _snapshot(dst)
    r = run_fbcli("import", str(out), "--db", str(dst))                      # twice: nothing new
    assert r.returncode == 0 and "0 new events (6 already present)" in r.stdout
    assert "2 parameters changed" in r.stdout               # the undo above (of "OK": 2 params) is overridden
    after = _snapshot(dst)
    assert len(after["events"]) == len(before["events"]) + 2
    assert [e[6] for e in after["events"][-2:]] == ["import", "import"]


def test_export_to_stdout_and_hostile_names(run_fbcli, tmp_path):
    name = "Robert'); DROP TABLE users;-- " + "ñ" * 280
    _teach(tmp_path / "taskdb.sqlite3", user=name)
    r = run_fbcli("export", "--user", name)
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["user"] == name and len(doc["events"]) == 6
    (tmp_path / "x.json").write_text(r.stdout, encoding="utf-8")
    r = run_fbcli("import", str(tmp_path / "x.json"), "--db", str(tmp_path / "o.sqlite3"))
    assert r.returncode == 0, r.stderr
    with TaskDB.open(str(tmp_path / "o.sqlite3")) as b:
        assert b.users() == [name] and len(b.parameters(name)) == 3


def test_import_merges_the_files_parameters_win_and_are_logged(run_fbcli, tmp_path):
    src, dst, out = tmp_path / "taskdb.sqlite3", tmp_path / "mine.sqlite3", tmp_path / "ana.json"
    _teach(src)
    assert run_fbcli("export", "--user", "ana", "-o", str(out)).returncode == 0
    doc = json.loads(out.read_text())
    doc["parameters"][0]["model"] = fz(0.9, 0.05)               # hand-edited: the file wins
    doc["events"] = []
    out.write_text(json.dumps(doc))
    pick = args_key("cube", None, None)
    with TaskDB.open(str(dst)) as db:
        db.record("ana", "pick", pick, "speed", "accuracy", "faster", None, 0.3, 0.4, None, fz(0.4))
    r = run_fbcli("import", str(out), "--db", str(dst))
    assert r.returncode == 0, r.stderr
    assert "3 parameters changed" in r.stdout
    with TaskDB.open(str(dst)) as db:
        p = db.parameters("ana")
        assert p[(doc["parameters"][0]["task"], doc["parameters"][0]["args_key"],
                  doc["parameters"][0]["param"])] == fz(0.9, 0.05)
        assert p[("pick", pick, "speed")] == fz(0.4)            # what was there stays
        assert p == db.replay("ana")
        assert db.undo("ana", "store") is None                  # undo does not walk back past an import
        assert db.undo("ana", "pick").param == "speed"


def _doc(tmp_path: Path, run_fbcli) -> dict:
    _teach(tmp_path / "taskdb.sqlite3")
    r = run_fbcli("export", "--user", "ana")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _set(path: list, value):
    def edit(d):
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    return edit


BAD = [
    ("not json", lambda d: "{ this is not json", "not JSON"),
    ("a list", lambda d: [d], "must hold a JSON object"),
    ("no events", lambda d: {k: v for k, v in d.items() if k != "events"}, "the key 'events' is missing"),
    ("other JSON", lambda d: {"x": 1}, 'it has no "format": "fbcli-export" (fbcli export writes one)'),
    ("not text", lambda d: b"\xfe\xff{}", "it is not text (an export is UTF-8 JSON)"),
    ("empty user", _set(["user"], ""), "user"),
    ("unknown kind", _set(["parameters", 1, "model", "kind"], "gaussian"), "gaussian"),
    ("NaN", _set(["events", 4, "model_after", "a"], float("nan")), "events[4].model_after.a"),
    ("Infinity value", _set(["events", 2, "value_after"], float("inf")), "events[2].value_after"),
    ("undo of nothing", _set(["events", 2, "undoes"], "f" * 32), "events[2].undoes"),
    ("duplicate parameter", lambda d: dict(d, parameters=d["parameters"] + d["parameters"][:1]), "repeats"),
    ("bad args_key", _set(["parameters", 0, "args_key"], "nope"), "args_key"),
    ("newer format", _set(["version"], 99), "newer"),
    ("string number", _set(["events", 0, "time"], "yesterday"), "events[0].time"),
    ("absurd spread", _set(["parameters", 1, "model", "alpha_l"], 20.5), "is not in (0, 10]"),
    # names the domain does not have (session 9): the first bad entry is named, nothing is written
    ("unknown task", _set(["parameters", 1, "task"], "dance"), "parameters[1]: there is no task 'dance'"),
    ("unknown parameter", _set(["parameters", 1, "param"], "place.w"),
     "parameters[1]: task store has no parameter 'place.w'"),
    ("unknown object and place", _set(["parameters", 2, "args_key"], args_key("unicorn", "moon", None)),
     "parameters[2]: there is no object 'unicorn'"),
    ("unknown place", _set(["parameters", 2, "args_key"], args_key("cube", "moon", None)),
     "parameters[2]: there is no place 'moon'"),
    ("unknown region", _set(["parameters", 2, "args_key"], args_key("cube", "table", "attic")),
     "there is no region 'attic'"),
    ("unknown argument", _set(["parameters", 2, "args_key"], json.dumps({"object": "cube", "colour": "red"})),
     "no argument 'colour'"),
    ("unknown task in the log", _set(["events", 5, "task"], "dance"), "events[5]: there is no task 'dance'"),
]


@pytest.mark.parametrize("name, edit, why", BAD, ids=[b[0] for b in BAD])
def test_a_bad_file_changes_nothing_and_says_why(run_fbcli, tmp_path, name, edit, why):
    doc = _doc(tmp_path, run_fbcli)
    dst = tmp_path / "target.sqlite3"
    with TaskDB.open(str(dst)) as db:
        db.record("ana", "pick", PRESS, "speed", "accuracy", "faster", None, 0.3, 0.4, None, fz(0.4))
    before = _snapshot(dst)
    res = edit(doc)
    bad = doc if res is None else res
    f = tmp_path / "bad.json"
    if isinstance(bad, bytes):
        f.write_bytes(bad)
    else:
        f.write_text(bad if isinstance(bad, str) else json.dumps(bad), encoding="utf-8")
    r = run_fbcli("import", str(f), "--db", str(dst))
    assert r.returncode == 2
    assert why in r.stderr and "nothing was changed" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr
    assert _snapshot(dst) == before


def test_events_of_another_user_are_refused_inside_the_transaction(run_fbcli, tmp_path):
    doc = _doc(tmp_path, run_fbcli)
    dst = tmp_path / "taskdb.sqlite3"                      # the same database: the uids belong to ana
    doc["user"] = "mallory"
    doc["events"].append(dict(doc["events"][-1], uid="a" * 32))
    f = tmp_path / "steal.json"
    f.write_text(json.dumps(doc))
    before = _snapshot(dst)
    r = run_fbcli("import", str(f))
    assert r.returncode == 2 and "another user" in r.stderr
    assert _snapshot(dst) == before                        # rolled back: no mallory, no event


def test_messages_in_spanish_and_missing_things(run_fbcli, tmp_path):
    r = run_fbcli("--lang", "es", "export", "--user", "nadie")
    assert r.returncode == 2 and "No hay ninguna base de datos" in r.stderr
    assert not (tmp_path / "taskdb.sqlite3").exists()     # export never creates a database
    _teach(tmp_path / "taskdb.sqlite3")
    r = run_fbcli("export", "--user", "nadie")
    assert r.returncode == 2 and "no user 'nadie'" in r.stderr
    r = run_fbcli("--lang", "es", "import", str(tmp_path / "missing.json"))
    assert r.returncode == 2 and "No se puede leer" in r.stderr
    r = run_fbcli("export", "--user", "ana", "-o", str(tmp_path / "no" / "dir" / "x.json"))
    assert r.returncode == 2 and "Cannot write" in r.stderr


def test_import_from_stdin(run_fbcli, tmp_path):
    _teach(tmp_path / "taskdb.sqlite3")
    text = run_fbcli("export", "--user", "bob").stdout
    r = run_fbcli("import", "-", "--db", str(tmp_path / "b.sqlite3"), input=text)
    assert r.returncode == 0 and "1 new event (0 already present), 1 parameter changed." in r.stdout, r.stderr
    with TaskDB.open(str(tmp_path / "b.sqlite3")) as db:
        assert db.parameters("bob") == {("store", KEY, "place.x"): fz(0.05)}


def test_import_counts_the_parameters_it_carried_over_in_both_languages(run_fbcli, tmp_path):
    """A fresh database gets its parameters from the file's events (replayed), not from "import"
    events: they count as changed all the same (it said "0 parameters changed" for 3)."""
    _teach(tmp_path / "taskdb.sqlite3")
    text = run_fbcli("export", "--user", "ana").stdout
    r = run_fbcli("--lang", "es", "import", "-", "--db", str(tmp_path / "es.sqlite3"), input=text)
    assert r.returncode == 0 and "6 eventos nuevos (0 ya estaban), 3 parámetros cambiados." in r.stdout, r.stderr
    r = run_fbcli("--lang", "es", "import", "-", "--db", str(tmp_path / "es.sqlite3"), input=text)
    assert "0 eventos nuevos (6 ya estaban), 0 parámetros cambiados." in r.stdout     # nothing new: none
    with TaskDB.open(str(tmp_path / "es.sqlite3")) as db:                           # one changed here ...
        db.record("ana", "press", PRESS, "force", "accuracy", "más fuerte", None, 0.2, 0.4, None, fz(0.4))
    r = run_fbcli("--lang", "es", "import", "-", "--db", str(tmp_path / "es.sqlite3"), input=text)
    assert "1 parámetro cambiado." in r.stdout                                      # ... the file's wins back
    with TaskDB.open(str(tmp_path / "es.sqlite3")) as db:
        assert db.parameters("ana")[("press", PRESS, "force")]["center"] == 0.2


def test_a_file_that_cannot_be_read_is_said_in_spanish_too(run_fbcli, tmp_path):
    """The OS says why in English ("No such file or directory"): the usual reasons are Spanish in a
    Spanish answer, and the rest are marked as English."""
    r = run_fbcli("--lang", "es", "import", str(tmp_path / "nowhere.json"))
    assert r.returncode == 2 and "no existe; no se ha cambiado nada." in r.stderr, r.stderr
    assert "No such file" not in r.stderr and "Traceback" not in r.stderr
    from fbcli.inputs import os_reason
    assert os_reason(OSError(5, "Input/output error")) == ("Input/output error", "Input/output error (en inglés)")


def test_an_unknown_user_is_named_as_fbcli_names_outside_text(run_fbcli):
    """export and rename-user named a missing user with Python's repr ('\\u202eevil', "O'Brien" in
    double quotes, Spanish with ASCII quotes): now as every other message spells it."""
    assert run_fbcli("db", "migrate").returncode == 0
    r = run_fbcli("export", "--user", "O'Brien\u202e")
    assert r.returncode == 2 and "There is no user 'O'Brien<U+202E>' in this task database." in r.stderr, r.stderr
    r = run_fbcli("--lang", "es", "db", "rename-user", "a\x1b[2Jb", "c")
    assert r.returncode == 2 and "No hay ningún usuario «a^[[2Jb»" in r.stderr, r.stderr


def test_a_file_that_cannot_be_written_is_said_in_spanish_and_counts_agree(run_fbcli, tmp_path):
    """`report --html` / `export -o` into a missing directory or onto a directory said the OS's English
    (and "it is not a regular file") inside a Spanish sentence; «Informe (1 ejecuciones)» did not agree;
    export and import took no --lang after them, as report does."""
    assert run_fbcli("--user", "ana", "-c", "put the cube in the box", "-c", "a little more to the left").returncode == 0
    (tmp_path / "adir").mkdir()
    r = run_fbcli("report", "--html", str(tmp_path / "nowhere" / "r.html"), "--lang", "es")
    assert r.returncode == 2 and r.stderr.endswith("r.html: no existe.\n") and "No such" not in r.stderr
    r = run_fbcli("report", "--html", str(tmp_path / "adir"), "--lang", "es")
    assert r.returncode == 2 and "no es un archivo normal (fbcli solo reemplaza archivos normales)" in r.stderr
    r = run_fbcli("report", "--html", str(tmp_path / "r.html"), "--lang", "es")
    assert r.returncode == 0 and r.stderr.startswith("Informe (1 ejecución) escrito en ")
    r = run_fbcli("report", "--html", str(tmp_path / "r.html"))
    assert r.returncode == 0 and r.stderr.startswith("Report (1 execution) written to ")
    r = run_fbcli("export", "--user", "ana", "-o", str(tmp_path / "nowhere" / "a.json"), "--lang", "es")
    assert r.returncode == 2 and "a.json: no existe." in r.stderr
    r = run_fbcli("import", str(tmp_path / "adir"), "--lang", "es")
    assert r.returncode == 2 and "adir: es un directorio; no se ha cambiado nada." in r.stderr, r.stderr
    r = run_fbcli("--lang", "es", "--config", str(tmp_path / "adir"), "-c", "ayuda")
    assert "adir: es un directorio; uso los valores por defecto" in r.stderr, r.stderr


def test_db_check_reports_rows_that_name_what_fbcli_does_not_know(run_fbcli, tmp_path):
    """Rows an import let in before session 9 (or a hand-edited database): `db check` says so."""
    db_path = tmp_path / "taskdb.sqlite3"
    _teach(db_path)
    r = run_fbcli("db", "check")
    assert r.returncode == 0 and "All sound" in r.stdout, r.stdout
    with TaskDB.open(str(db_path)) as db:
        db.record("ana", "dance", KEY, "place.x", "position", None, None, 0.1, 0.2, None, fz(0.2))
        db.record("ana", "store", args_key("unicorn", "moon", None), "place.x", "position", None, None, 0.1, 0.2,
                  None, fz(0.2))
        db.record("ana", "store", KEY, "place.w", "position", None, None, 0.1, 0.2, None, fz(0.2))
    r = run_fbcli("db", "check")
    assert r.returncode == 1 and "All sound" not in r.stdout
    assert "PROBLEM: task dance" in r.stdout and "there is no task 'dance'" in r.stdout
    assert "there is no object 'unicorn'" in r.stdout and "has no parameter 'place.w'" in r.stdout
    assert "(1 learned, 1 events)" in r.stdout
    rep = json.loads(run_fbcli("db", "check", "--json").stdout)
    assert not rep["ok"] and sum("does not know" in p for p in rep["problems"]) == 3


def test_a_bad_models_number_is_said_with_a_decimal_comma_in_spanish(run_fbcli, tmp_path):
    """A parameter model's own refusal (fbcli/params, a ParamError written with `:g`) reaches a
    Spanish user with the language's decimal sign, like every other number he reads."""
    doc = _doc(tmp_path, run_fbcli)
    _set(["parameters", 1, "model", "prior"], 20000.5)(doc)
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(doc), encoding="utf-8")
    es = run_fbcli("--lang", "es", "import", str(f), "--db", str(tmp_path / "t.sqlite3"))
    en = run_fbcli("import", str(f), "--db", str(tmp_path / "t.sqlite3"))
    assert es.returncode == en.returncode == 2
    assert "20000,5" in es.stderr and "20000.5" not in es.stderr, es.stderr
    assert "20000.5" in en.stderr, en.stderr
