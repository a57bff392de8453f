"""Transcript snapshots: each tests/transcripts/NAME.fb script, piped into fbcli, must print NAME.out.

A script's first line `#! ARGS` gives fbcli's options; a line `#--- new process` starts a second
fbcli process on the same database. Regenerate after an intended change with
`FBCLI_UPDATE_SNAPSHOTS=1 make test` — then read every changed .out: they are the product's face.
"""
from __future__ import annotations

import os
import shlex
from pathlib import Path

import pytest

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

HERE = Path(__file__).resolve().parent / "transcripts"
SCRIPTS = sorted(HERE.glob("*.fb"))
SEPARATOR = "#--- new process"
_RUNS: dict[str, str] = {}       # script name -> its output in this run (the same-seed test reuses one)


def run_script(run_fbcli, script: Path, env: dict | None = None) -> str:
    text = script.read_text(encoding="utf-8")
    first, _, body = text.partition("\n")
    args = shlex.split(first[2:]) if first.startswith("#!") else []
    body = body if first.startswith("#!") else text
    out = []
    for i, section in enumerate(body.split(SEPARATOR + "\n")):
        if i:
            out.append(f"=== new process: fbcli {' '.join(args)}\n")
        r = run_fbcli(*args, input=section, env=env)
        assert r.returncode == 0, r.stderr
        assert "Traceback" not in r.stdout + r.stderr
        assert "pybullet build time" not in r.stdout + r.stderr
        out.append(r.stdout)
    return "".join(out)


@pytest.mark.parametrize("script", SCRIPTS, ids=[s.stem for s in SCRIPTS])
def test_transcript(run_fbcli, script):
    got = _RUNS[script.name] = run_script(run_fbcli, script)
    expected_file = script.with_suffix(".out")
    if os.environ.get("FBCLI_UPDATE_SNAPSHOTS") or not expected_file.exists():
        expected_file.write_text(got, encoding="utf-8")
        if not os.environ.get("FBCLI_UPDATE_SNAPSHOTS"):
            pytest.fail(f"wrote a new snapshot {expected_file.name}; read it and commit it")
    assert got == expected_file.read_text(encoding="utf-8")


def test_the_same_seed_gives_the_same_transcript(run_fbcli, tmp_path):
    script = HERE / "table2_beta.fb"
    first = _RUNS.get(script.name) or run_script(run_fbcli, script, env={"FBCLI_DB": str(tmp_path / "a.sqlite3")})
    second = run_script(run_fbcli, script, env={"FBCLI_DB": str(tmp_path / "b.sqlite3")})
    assert first == second


def test_no_snapshot_line_is_wider_than_80_columns():
    """The snapshots are piped at COLUMNS=80 (conftest): every line must fit."""
    for out in sorted(HERE.glob("*.out")):
        for n, line in enumerate(out.read_text(encoding="utf-8").splitlines(), 1):
            assert len(line) <= 80, f"{out.name}:{n} is {len(line)} columns: {line!r}"


def _blocks(text: str) -> list[list[str]]:
    """The answers of a transcript: (echo line, the lines after it)."""
    blocks, cur = [], None
    for line in text.splitlines():
        if line.startswith(("› ", "> ")):
            cur = [line]
            blocks.append(cur)
        elif cur is not None and line.strip():
            cur.append(line)
    return blocks


NEXT_WORDS = ("correct me", "say OK", "Say OK", "corrígeme", "di vale", "Di vale", "new command",
              "orden nueva", "repeat", "repite")


def test_the_last_line_after_a_command_or_a_correction_says_what_to_do_next():
    checked = 0
    for out in sorted(HERE.glob("*.out")):
        for block in _blocks(out.read_text(encoding="utf-8")):
            body = " ".join(block[1:])
            moved = ("Holding" in body or "Sostengo" in body or "Moved " in body or "He movido" in body)
            if not moved or "✗" in body:
                continue
            checked += 1
            assert any(w in block[-1] for w in NEXT_WORDS), f"{out.name}: {block[0]!r} ends {block[-1]!r}"
    assert checked >= 10


# What English answers say; none of it may appear in a Spanish session's answers.
ENGLISH = ("Task:", "(was", "centre ", "dispersion ", "Top view", " steps", " step,", "simulated", "Holding",
           "Moved ", "Say OK", "Nothing", "There is", "I understood", "I did not", "expect:", "Forgot", "Undid",
           "Let go", "Hello", "Bye", "before", "after", "clears the screen", "(position)", "(accuracy)",
           "(undone)", "(reset)", "approval", " held", "learned place", " arm ", "What next", "Good —",
           "starting from", "as you taught", "other operator", "Kept everything", "Pressed")


def test_a_whole_spanish_session_answers_in_spanish():
    """Every answer of spanish_session (--lang es) but the bilingual help and the program listing
    (the robot's own language): labels, steps, errors, parameter lines, plot legends, map, messages."""
    text = (HERE / "spanish_session.out").read_text(encoding="utf-8")
    checked = 0
    for block in _blocks(text):
        if block[0] in ("› ayuda", "› muestra el programa"):
            continue
        checked += 1
        for line in block[1:]:
            found = [w for w in ENGLISH if w in line]
            assert not found, f"{block[0]!r}: {line!r} has {found}"
    assert checked >= 20


def test_the_readme_tour_is_what_fbcli_prints_now(run_fbcli):
    """README's tour is a capture of the interactive screen: the same lines piped must print the
    same (each `fbcli> X` is the echo `› X`; the banner, blank lines and toolbar left aside)."""
    readme = (HERE.parent.parent / "README.md").read_text(encoding="utf-8")
    block = readme.split("$ fbcli --seed 1 --user ana\n", 1)[1].split("```", 1)[0].splitlines()
    said = [x[len("fbcli> "):] for x in block if x.startswith("fbcli> ")]
    first = next(i for i, x in enumerate(block) if x.startswith("fbcli> "))
    last = max(i for i, x in enumerate(block) if x.startswith("fbcli>"))      # the prompt left waiting
    shown = [("› " + x[len("fbcli> "):]) if x.startswith("fbcli> ") else x for x in block[first:last] if x.strip()]
    assert len(said) >= 2 and len(shown) > 30
    r = run_fbcli("--seed", "1", "--user", "ana", input="\n".join(said) + "\n")
    assert r.returncode == 0, r.stderr
    assert [x for x in r.stdout.splitlines() if x.strip()] == shown
