"""`fbcli --json` end to end in a subprocess: one Turn JSON object per line, consistent with the robot."""
import pytest
import json

from cache_home import shared_cache_home

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

SCRIPT = """put the screwdriver at the other end of the table
# a comment gets no answer

a little more to the left
much more
this is not a command
more slowly
OK
"""


def test_json_turns_one_per_line_and_consistent(run_fbcli):
    r = run_fbcli("--json", "--seed", "1", input=SCRIPT)
    assert r.returncode == 0, r.stderr
    turns = [json.loads(line) for line in r.stdout.splitlines()]
    assert len(turns) == 6
    keys = {"input", "ok", "error", "message", "intent", "task", "parameters", "robot"}
    assert all(set(t) == keys for t in turns)
    cmd, little, much, bad, slow, ok = turns
    assert cmd["ok"] and cmd["intent"]["task"] == "store"
    assert cmd["task"]["args"]["region"] == "far_end"
    # the tools start near the left end: "the other end" is the right end
    assert cmd["parameters"]["place.x"]["center"] > 0.5
    for t in (cmd, little, much):
        assert abs(t["robot"]["object_position"][0] - t["parameters"]["place.x"]["world"]) < 0.01
    assert little["parameters"]["place.x"]["value"] < cmd["parameters"]["place.x"]["value"]
    assert much["intent"]["level"] == 4 and much["intent"]["direction"] == -1 and not much["intent"]["elliptical"]
    assert much["parameters"]["place.x"]["value"] < little["parameters"]["place.x"]["value"]
    assert not bad["ok"] and bad["error"] and bad["intent"] is None
    assert slow["ok"] and list(slow["parameters"]) == ["speed"]
    assert ok["ok"] and ok["intent"] == {"kind": "approval", "lang": "en"}
    assert {s["op"].split()[0] for s in ok["robot"]["steps"]} >= {"OPEN"}


def test_json_answers_are_flushed_line_by_line(tmp_path):
    """A coprocess gets each answer before it sends the next line."""
    import os
    import subprocess
    import sys
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=str(tmp_path / "db.sqlite3"), XDG_DATA_HOME=str(tmp_path),
               XDG_CACHE_HOME=shared_cache_home())
    p = subprocess.Popen([sys.executable, "-m", "fbcli", "--json", "--seed", "2", "--user", "co"],
                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    try:
        p.stdin.write("put the cube in the middle of the table\n")
        p.stdin.flush()
        first = json.loads(p.stdout.readline())
        assert first["ok"] and first["task"]["name"] == "store"
        p.stdin.write("a bit more to the right\n")
        p.stdin.flush()
        second = json.loads(p.stdout.readline())
        assert second["parameters"]["place.x"]["value"] > first["parameters"]["place.x"]["value"]
    finally:
        p.stdin.close()
        p.wait(timeout=60)
    assert p.returncode == 0


def test_help_and_show_program_give_a_program_all_they_say(run_fbcli):
    """--json gave only `message` ("Commands: …", "Program:"): the rest of help and the program
    itself were lost to a program. Now `lines` and `program`; the history table stays out (its cells
    are formatted for a person: `fbcli export` has the events as data)."""
    import json as _json
    r = run_fbcli("--json", "--seed", "1", input="help\nput the cube in the box\nshow program\nshow history\n")
    assert r.returncode == 0, r.stderr
    help_, _, program, history = (_json.loads(x) for x in r.stdout.splitlines())
    assert help_["message"].startswith("Commands:") and any(x.startswith("Corrections:") for x in help_["lines"])
    assert any(x.startswith("Órdenes:") for x in help_["lines"])
    assert program["program"].splitlines()[:2] == ["OPEN", "MOVE grasp(object) speed"]
    assert "table" not in history and "lines" not in program
