"""The config file: defaults from TOML, bad files named by line and key, flags beat env beat file."""
import json

import pytest

from fbcli import config


def test_defaults_when_no_file(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    monkeypatch.delenv("FBCLI_CONFIG", raising=False)
    cfg, warnings = config.load()
    assert cfg == config.Config() and warnings == []


def test_values_and_bad_keys_are_reported_by_line(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('user = "ana"\nmodel = "gaussian"\ncolour = "red"\nhistory_size = 50\n', encoding="utf-8")
    cfg, warnings = config.load(str(f))
    assert cfg.user == "ana" and cfg.history_size == 50 and cfg.model is None
    assert any("line 2" in w and "'model'" in w for w in warnings)
    assert any("line 3" in w and "'colour'" in w for w in warnings)


def test_broken_toml_gives_the_defaults_and_a_message(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('user = "ana\n', encoding="utf-8")
    cfg, warnings = config.load(str(f))
    assert cfg == config.Config() and len(warnings) == 1 and "line 1" in warnings[0]


@pytest.mark.physical
def test_flags_beat_environment_beat_file(run_fbcli, tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('user = "from_file"\nmodel = "beta"\nlang = "es"\n', encoding="utf-8")
    line = "put the cube in the middle of the table\n"
    r = run_fbcli("--json", "--config", str(f), "--seed", "1", input=line + "vale\n",
                  env={"FBCLI_USER": "from_env"})
    turn = json.loads(r.stdout.splitlines()[0])
    assert turn["parameters"]["place.x"]["model"] == "beta"          # the file's model
    assert "Sostengo" in turn["message"]                              # the file's language
    r = run_fbcli("--json", "--config", str(f), "--model", "fuzzy", "--lang", "en", input=line)
    turn = json.loads(r.stdout)
    assert turn["parameters"]["place.x"]["model"] == "fuzzy-lr" and "Holding" in turn["message"]
    assert json.loads(run_fbcli("export", "--user", "from_env").stdout)["parameters"]   # the environment's user
    other = run_fbcli("export", "--user", "from_file")
    assert other.returncode != 0 or not json.loads(other.stdout)["parameters"]


@pytest.mark.slow
def test_a_bad_config_file_still_runs(run_fbcli, tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("this is not toml\n", encoding="utf-8")
    r = run_fbcli("--json", "--config", str(f), input="help\n")
    assert r.returncode == 0 and json.loads(r.stdout)["ok"]
    assert "config file" in r.stderr and "line 1" in r.stderr


def test_the_config_names_the_task_database_and_db_and_fbcli_db_win(tmp_path, monkeypatch):
    from fbcli.config import database
    cfg = tmp_path / "c.toml"
    cfg.write_text('db = "postgresql://ana@lab-server:5432/fbcli"\n')
    monkeypatch.delenv("FBCLI_DB", raising=False)
    assert database(None, str(cfg)) == "postgresql://ana@lab-server:5432/fbcli"
    assert database("/tmp/mine.sqlite3", str(cfg)) == "/tmp/mine.sqlite3"
    monkeypatch.setenv("FBCLI_DB", "/tmp/env.sqlite3")
    assert database(None, str(cfg)) == "/tmp/env.sqlite3"


def test_an_empty_db_in_the_config_is_said_not_silently_taken(tmp_path):
    from fbcli.config import load
    cfg = tmp_path / "c.toml"
    cfg.write_text('db = "  "\n')
    c, warnings = load(str(cfg))
    assert c.db is None and any("'db' must be a file path or a postgresql:// URL" in w for w in warnings)


def test_warnings_are_in_the_operators_language(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('model = "nope"\ncolour = "red"\n', encoding="utf-8")
    _, en = config.load(str(f), "en")
    _, es = config.load(str(f), "es")
    assert any("line 1" in w and "'model' must be" in w for w in en)
    assert any("línea 1" in w and "«model» debe ser" in w for w in es)
    assert any("clave desconocida «colour»" in w for w in es)
    f.write_bytes(b'user = "\xff"\n')
    assert config.load(str(f), "es")[1] == [f"no se puede leer el archivo de configuración {f}: no es UTF-8 "
                                            "(el byte 8 no vale); uso los valores por defecto"]
    f.write_text('lang = "es"\ncolour = 1\n', encoding="utf-8")       # the file's own lang, without --lang
    assert "clave desconocida" in config.load(str(f))[1][0]


def test_the_config_warning_goes_out_in_spanish_with_lang_es(run_fbcli, tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('plots = "loud"\n', encoding="utf-8")
    r = run_fbcli("--lang", "es", "--config", str(f), "-c", "ayuda")
    assert r.returncode == 0 and "fbcli: archivo de configuración" in r.stderr and "«plots» debe ser" in r.stderr


def test_a_config_that_cannot_be_read_says_why_in_spanish(tmp_path):
    """The OS says "Is a directory" / "Permission denied": a Spanish warning says it in Spanish."""
    from fbcli import config
    (warning,) = config.load(str(tmp_path), "es")[1]
    assert warning == (f"no se puede leer el archivo de configuración {tmp_path}: es un directorio; "
                       "uso los valores por defecto")
    (warning,) = config.load(str(tmp_path), "en")[1]
    assert "Is a directory" in warning
