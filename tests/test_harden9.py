"""Session 9 review defects in user names, imports and `db check`, through the paths a user hits."""
from __future__ import annotations

import json

from taskdb import TaskDB, args_key
from taskdb.names import entered_name
from fbcli.textfold import folded


def fz(a: float, s: float = 0.2) -> dict:
    return {"kind": "fuzzy-lr", "center": a, "alpha_l": s, "alpha_r": s}


def test_a_user_name_gets_the_fold_an_utterance_gets(run_fbcli, tmp_path):
    """Full NFKC made 'Mª José' «Ma José»; the utterances' width/font fold keeps «ª»."""
    r = run_fbcli("--user", "Mª José", "-c", "ayuda")
    assert r.returncode == 0, r.stderr
    r = run_fbcli("--user", "ｔｅａｃｈ", "-c", "help")
    assert r.returncode == 0, r.stderr
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:
        assert sorted(db.users()) == ["Mª José", "teach"]
    for name in ("Mª José", "ｔｅａｃｈ", "nº ﬁ", "𝐀na"):
        assert entered_name(name) == folded(name)


def test_a_tab_after_the_carrier_phrase_is_whitespace(run_fbcli):
    """'I am<TAB>ana' is ana; a tab inside the name, a separator or a direction mark is still refused."""
    r = run_fbcli(input="I am\tana\n")
    assert "Hello, ana." in r.stdout and "No user was changed" not in r.stdout, r.stdout
    r = run_fbcli(input="soy \t ana\n")
    assert "Hola, ana." in r.stdout, r.stdout
    for line in ("I am ana\tb", "I am ../../x"):
        r = run_fbcli(input=line + "\n")
        assert "No user was changed" in r.stdout, (line, r.stdout)


def test_db_check_says_unknown_names_in_spanish(run_fbcli, tmp_path):
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:
        db.record("ana", "store", args_key("unicorn", "moon", None), "place.x", "position", None, None, 0.1, 0.2,
                  None, fz(0.2))
    r = run_fbcli("db", "--lang", "es", "check")
    assert r.returncode == 1
    assert "PROBLEMA: tarea store" in r.stdout and "no existe el objeto «unicorn»" in r.stdout, r.stdout
    assert "does not know" not in r.stdout and "there is no" not in r.stdout
    r = run_fbcli("db", "check")
    assert "PROBLEM: task store" in r.stdout and "there is no object 'unicorn'" in r.stdout
    r = run_fbcli("db", "check", "--json")
    doc = json.loads(r.stdout)
    assert len(doc["problems_es"]) == len(doc["problems"]) == 1


def test_an_old_user_with_a_slash_keeps_its_data_and_a_new_one_is_told_how_to_rename(run_fbcli, tmp_path):
    """--user 'ana/b', taught before session 9, is accepted; a new 'bob/c' is refused with
    `fbcli db rename-user`, and so is an import whose user is new and has such a name (nothing written)."""
    db_path = tmp_path / "taskdb.sqlite3"
    with TaskDB.open(str(db_path)) as db:           # what an older fbcli let in
        db.record("ana/b", "store", args_key("screwdriver", "shelf", "left"), "place.x", "position", None, None,
                  0.1, 0.2, None, fz(0.2))
    r = run_fbcli("--user", "ana/b", "--json", "-c", "help")
    assert r.returncode == 0 and "cannot contain" not in r.stderr, r.stderr
    for args, env in [(("--user", "bob/c"), {}), ((), {"FBCLI_USER": "bob/c"})]:
        r = run_fbcli(*args, "-c", "help", env=env)
        assert r.returncode == 2 and "cannot contain '/'" in r.stderr and "fbcli db rename-user" in r.stderr, r.stderr
    r = run_fbcli("--lang", "es", "--user", "bob/c", "-c", "ayuda")
    assert r.returncode == 2 and "fbcli db rename-user NOMBRE NUEVO_NOMBRE" in r.stderr, r.stderr
    r = run_fbcli("export", "--user", "ana/b", "-o", str(tmp_path / "a.json"))
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "a.json").read_text(encoding="utf-8"))
    doc["user"] = "x/y\u202e"
    (tmp_path / "bad.json").write_text(json.dumps(doc), encoding="utf-8")
    with TaskDB.open(str(db_path)) as db:
        before = (db.users(), len(db.history("ana/b")))
    r = run_fbcli("import", str(tmp_path / "bad.json"))
    assert r.returncode == 2 and "nothing was imported" in r.stderr and "fbcli db rename-user" in r.stderr, r.stderr
    assert "Imported" not in r.stdout
    with TaskDB.open(str(db_path)) as db:
        assert (db.users(), len(db.history("ana/b"))) == before
    r = run_fbcli("import", str(tmp_path / "bad.json"), "--db", str(tmp_path / "new.sqlite3"))
    assert r.returncode == 2 and not (tmp_path / "new.sqlite3").exists()
    r = run_fbcli("import", str(tmp_path / "a.json"))          # a user the database holds: imported
    assert r.returncode == 0 and "Imported for ana/b" in r.stdout, r.stdout + r.stderr


def test_an_args_key_not_in_the_sessions_form_is_refused_by_import_and_reported_by_check(run_fbcli, tmp_path):
    """An args_key without '"region": null' imported ("14 parameters changed") but no session read it
    (place.x "source": "default"); import refuses it, db check reports one already stored."""
    r = run_fbcli("--user", "ana", "-c", "give me the pliers", "-c", "a little more to the left", "-c", "OK")
    assert r.returncode == 0, r.stderr
    r = run_fbcli("export", "--user", "ana", "-o", str(tmp_path / "a.json"))
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "a.json").read_text(encoding="utf-8"))
    short = json.dumps({k: v for k, v in json.loads(doc["parameters"][0]["args_key"]).items() if v is not None})
    assert short != doc["parameters"][0]["args_key"]
    doc["user"] = "bob"
    doc["parameters"][0]["args_key"] = short
    (tmp_path / "bad.json").write_text(json.dumps(doc), encoding="utf-8")
    r = run_fbcli("import", str(tmp_path / "bad.json"))
    assert r.returncode == 2 and "parameters[0]: its arguments are not written as fbcli writes them" in r.stderr, \
        r.stdout + r.stderr
    r = run_fbcli("import", str(tmp_path / "bad.json"), "--lang", "es")
    assert r.returncode == 2 and "no están escritos como los escribe fbcli" in r.stderr, r.stderr
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:
        assert "bob" not in db.users()
        assert run_fbcli("db", "check").returncode == 0
        db.record("ana", "give", short, "place.x", "position", None, None, 0.1, 0.2, None, fz(0.2))
    r = run_fbcli("db", "check")
    assert r.returncode == 1 and "its arguments are not written as fbcli writes them" in r.stdout, r.stdout
    r = run_fbcli("--user", "ana", "--json", "-c", "give me the pliers")     # the right form is what it reads
    assert json.loads(r.stdout.splitlines()[0])["parameters"]["place.x"]["source"] == "learned", r.stdout
