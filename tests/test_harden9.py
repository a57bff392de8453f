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
