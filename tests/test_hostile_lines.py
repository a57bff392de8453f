"""What a newcomer's or a hostile script can feed the piped front ends (text, --strict, --json,
Spanish) and the database options: every line answered in the operator's language, no traceback,
output bounded by what was typed (a line of a megabyte is not echoed whole)."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from cache_home import shared_cache_home

HOSTILE = (b"left " * 200_000 + b"\n"                  # a megabyte: too long to parse, cut in the echo
           + b"put the cube\x00 on the shelf\n"          # NUL
           + b"\xff\xfe\xc3( more to the left\n"         # not UTF-8
           + b"\x1b[31mred\x1b[0m\n"                     # an escape code
           + b"\xe2\x80\xae OK\n"                        # a right-to-left override
           + "más ".encode() * 5000 + b"a la izquierda\n"
           + b"hello\n")


def _run(tmp_path, *args: str, stdin: bytes = b"") -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=str(tmp_path / "taskdb.sqlite3"), XDG_DATA_HOME=str(tmp_path / "data"), NO_COLOR="1",
               XDG_CONFIG_HOME=str(tmp_path / "config"), XDG_CACHE_HOME=shared_cache_home(), FBCLI_USER="tester",
               COLUMNS="80")
    return subprocess.run([sys.executable, "-m", "fbcli", *args], input=stdin, capture_output=True, env=env,
                          timeout=300, cwd=tmp_path)


@pytest.mark.parametrize("args", [(), ("--strict",), ("--lang", "es"), ("--json",)])
def test_hostile_lines_are_each_answered_and_never_a_traceback(tmp_path, args):
    r = _run(tmp_path, "--plots", "none", *args, stdin=HOSTILE)
    out, err = r.stdout.decode("utf-8"), r.stderr.decode("utf-8")          # strict: valid UTF-8
    assert "Traceback" not in out + err and "internal error" not in out + err and err == ""
    if "--json" in args:                           # the megabyte line's JSON input is whole
        turns = [json.loads(ln) for ln in out.splitlines()]
        assert len(turns) == 7 and not turns[0]["ok"] and turns[0]["input"] == "left " * 199_999 + "left"
        assert [t["ok"] for t in turns] == [False, False, False, False, True, False, False]
        return
    assert len(out) < 60_000                       # its echo is cut
    es = "--lang" in args
    answers = [ln for ln in out.splitlines() if ln.startswith(("✗", "?", "Fine", "Bien"))]
    if "--strict" in args:
        assert r.returncode == 1 and len(answers) == 1         # it stops at the first line not understood
    else:
        assert r.returncode == 0 and len(answers) == 7
    assert ("solo analizo frases de hasta 500" if es else "I only parse utterances of up to 500") in out
    if not args:
        assert "✗ I did not understand 'hello'. Say help (or ?) to see what I understand." in out
        assert "^@" in out and "^[[31mred" in out and "<U+202E>" in out and "\x1b" not in out


@pytest.mark.parametrize("front", [("-c", "help"), ("--json", "-c", "help"), ("report",), ("db", "check"),
                                   ("export", "--user", "tester")])
@pytest.mark.parametrize("what", ["directory", "garbage", "missing dir"])
def test_a_database_path_that_is_no_database_is_one_line_in_the_users_language(tmp_path, front, what):
    path = {"directory": tmp_path / "a_dir", "garbage": tmp_path / "garbage.sqlite3",
            "missing dir": tmp_path / "nowhere" / "t.sqlite3"}[what]
    if what == "directory":
        path.mkdir()
    if what == "garbage":
        path.write_bytes(b"not a database\n" * 300)
    for lang, word in (("en", "fbcli: "), ("es", "fbcli: ")):
        r = _run(tmp_path, "--lang", lang, "--db", str(path), *front) if front[0] not in ("report", "db", "export") \
            else _run(tmp_path, *front, "--db", str(path), *(("--lang", lang) if front[0] != "export" else ()))
        err = r.stderr.decode("utf-8")
        assert r.returncode == 2 and err.startswith(word) and len(err.strip().splitlines()) == 1, err
        assert "Traceback" not in err and "internal error" not in err
    if what == "garbage":
        assert path.read_bytes() == b"not a database\n" * 300          # nothing was changed
