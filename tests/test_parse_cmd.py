"""`fbcli parse` end to end (a real subprocess, the real grammar); what it imports: test_imports.py."""
from __future__ import annotations

import io
import json

import pytest

from cache_home import shared_cache_home
from fbcli import parse_cmd



@pytest.fixture(scope="module")
def cache_env(tmp_path_factory):
    """The run's cache home, the grammar's tables in it (tests/cache_home.py)."""
    return {"XDG_CACHE_HOME": shared_cache_home()}


@pytest.mark.slow
def test_json_lines_one_per_utterance_from_stdin(run_fbcli, cache_env):
    r = run_fbcli("parse", "--json", env=cache_env,
                  input="un poco más a la izquierda\n\n# a comment\nmuch more to the sideways\nok\n")
    assert r.returncode == 0, r.stderr
    lines = [json.loads(line) for line in r.stdout.splitlines()]
    assert [d["input"] for d in lines] == ["un poco más a la izquierda", "much more to the sideways", "ok"]
    assert lines[0] == {"input": "un poco más a la izquierda", "ok": True, "intent": {
        "kind": "correction", "feedback": "position", "axis": "x", "direction": -1, "level": 2,
        "amount": None, "elliptical": False, "lang": "es"}}
    assert lines[1]["ok"] is False and set(lines[1]) == {"input", "ok", "error", "suggestion"}
    assert lines[1]["error"].startswith("I understood 'much more to the' but not 'sideways'")
    assert lines[2]["intent"] == {"kind": "approval", "lang": "en"}


def test_text_mode_summaries_and_exit_status(run_fbcli, cache_env):
    r = run_fbcli("parse", "un poco más a la izquierda", "put the screwdriver at the other end of the table",
                  env=cache_env)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == ["correction · position · x ← · level 2 (small) · es",
                                     "command · store · screwdriver · → table (far_end) · en"]
    bad = run_fbcli("parse", "más a la izquerda", env=cache_env)
    assert bad.returncode == 1
    assert "no «izquerda»" in bad.stdout and "¿Querías decir «más a la izquierda»?" in bad.stdout
    assert "Traceback" not in bad.stdout + bad.stderr


def test_json_mode_exit_zero_even_when_nothing_parses(run_fbcli, cache_env):
    r = run_fbcli("parse", "--json", "gibberish words", env=cache_env)
    assert r.returncode == 0
    assert json.loads(r.stdout)["ok"] is False


def test_run_streams_each_answer_as_its_line_arrives():
    class Lines(io.StringIO):
        """stdin that records how many answers were written before each line was read."""
        def __init__(self, lines, out):
            super().__init__()
            self._lines, self._out, self.seen = list(lines), out, []

        def __iter__(self):
            for line in self._lines:
                self.seen.append(self._out.getvalue().count("\n"))
                yield line

    out = io.StringIO()
    stdin = Lines(["more\n", "less than nothing\n", "ok\n"], out)
    assert parse_cmd.run([], as_json=True, stdin=stdin, stdout=out) == 0
    assert stdin.seen == [0, 1, 2]
    assert [json.loads(x)["ok"] for x in out.getvalue().splitlines()] == [True, False, True]


def test_unencodable_output_still_valid_json():
    raw = io.BytesIO()
    out = io.TextIOWrapper(raw, encoding="ascii")
    parse_cmd.run(["más rápido"], as_json=True, stdout=out)
    line = raw.getvalue().decode("ascii").strip()
    assert json.loads(line)["input"] == "más rápido"


def test_what_is_not_understood_is_said_in_lang_else_in_the_utterances_language(run_fbcli):
    r = run_fbcli("parse", "--lang", "es", "xyzzy", "more slowly")
    assert r.returncode == 1 and r.stdout.startswith("no entendido · No entendí «xyzzy»")
    assert "correction · accuracy · speed slower" in r.stdout            # the summary: one format
    r = run_fbcli("--lang", "es", "parse", "--json", "xyzzy")
    assert json.loads(r.stdout)["error"].startswith("No entendí «xyzzy»")
    r = run_fbcli("parse", "xyzzy", "deprisa xx")
    assert r.stdout.splitlines()[0].startswith("not understood · I did not understand 'xyzzy'")
    assert r.stdout.splitlines()[1].startswith("no entendido · Entendí «deprisa»")


def test_plain_text_says_the_fallbacks_did_you_mean_in_the_users_language():
    """--json carries the fallback's sentence as "understood_as"; the text line says it too ("Did
    you mean '…'?", once: not again when the error's own suggestion is that sentence); the exit
    status and the JSON are as before."""
    from fbcli.language import default_parser
    utterances = ["no wait, more to the right", "put the cube on the shelf, it's fragile", "a litle more to the left"]
    parser = default_parser()
    found = {u: parse_cmd.result_json(u, parser) for u in utterances}
    asked = {u: j["understood_as"]["text"] for u, j in found.items() if "understood_as" in j}
    assert any(found[u]["suggestion"] != text for u, text in asked.items())     # one the error does not say
    for lang, question in (("en", "Did you mean '{}'?"), ("es", "¿Querías decir «{}»?")):
        out = io.StringIO()
        assert parse_cmd.run(utterances, as_json=False, stdout=out, lang=lang) == 1
        lines = dict(zip(utterances, out.getvalue().splitlines()))
        for u, text in asked.items():
            assert lines[u].endswith(question.format(text)) and lines[u].count(question.split(" ")[0]) == 1, lines[u]
    out = io.StringIO()
    assert parse_cmd.run(utterances, as_json=True, stdout=out) == 0
    assert [json.loads(x) for x in out.getvalue().splitlines()] == list(found.values())


def test_the_did_you_mean_after_an_error_ending_in_an_ellipsis_takes_no_second_stop():
    """"…, great, …" then the question: one space, not "…. Did you mean"."""
    from fbcli.language import default_parser
    e = next(err for err in _errors(default_parser(), ["no wait, more to the right", "a litle more to the left",
                                                       "put the cube on the shelf, it's fragile"])
             if err.candidate is not None)
    e.message = lambda lang, _m=e.message: "I expect: a, great, …"          # an error whose list runs on
    line = parse_cmd.not_understood_line(e, "en")
    assert "…. " not in line and line.startswith("not understood · I expect: a, great, … Did you mean '")


def _errors(parser, utterances):
    for u in utterances:
        try:
            parser.parse(u)
        except Exception as err:  # noqa: BLE001 - the parse errors only
            yield err
