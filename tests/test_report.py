"""`fbcli report`: the counts of a scripted session (real parser, learning core, PyBullet robot and
SQLite), an empty database, undo and reset, two users and two rule sets, a 100 000-event log,
and the terminal, JSON and HTML views showing the same numbers."""
from __future__ import annotations

import html as htmllib
import json
import re

import numpy as np
import pytest

from fbcli.dialogue import Session
from fbcli.params import Triangular
from fbcli.report import build, render_html, render_text
from fbcli.report.executions import executions
from fbcli.robot import Robot
from taskdb import TaskDB, args_key, load_library

SCREWDRIVER = "put the screwdriver at the other end of the table"
CUBE = "put the cube in the middle of the table"


@pytest.fixture(scope="module")
def robot():
    r = Robot(seed=0)
    yield r
    r.close()


def _session(db, robot, user, seed=5, rules="adaptive", family=None):
    return Session(db=db, library=load_library(), rng=np.random.default_rng(seed), robot_factory=lambda: robot,
                   user=user, rules=rules, family=family)


def _say(s, *lines):
    for line in lines:
        t = s.handle(line)
        assert t.ok, (line, t.message)


@pytest.fixture(scope="module")
def scripted(tmp_path_factory, robot):
    """A database taught by a script whose corrections are known (the EXPECTED table below)."""
    path = tmp_path_factory.mktemp("report") / "taskdb.sqlite3"
    db = TaskDB.open(str(path))
    ana = _session(db, robot, "Ana")
    _say(ana, SCREWDRIVER, "a little more to the left", "a little more to the left", "more slowly", "OK")   # 1: 3
    _say(ana, SCREWDRIVER, "a little more to the right", "OK")                                           # 2: 1
    _say(ana, SCREWDRIVER, "OK")                                                                         # 3: 0
    _say(ana, SCREWDRIVER, "a little more to the left")               # 4: 1, not approved: the command again
    _say(ana, SCREWDRIVER, "a little more to the left", "more slowly", "undo", "OK")           # 5: 2, 1 undone
    _say(ana, CUBE, "OK")                                                                        # cube 1: 0
    _say(ana, SCREWDRIVER, "OK", "undo", "a little more to the right", "OK")    # 6: OK undone, then 1, then OK
    bob = _session(db, robot, "bob", seed=9, rules="paper")
    _say(bob, SCREWDRIVER, "much more to the left", "OK")                                       # bob 1: 1
    _say(bob, SCREWDRIVER, "a little more to the left", "reset", "OK")                          # bob 2: 1, reset
    carla = _session(db, robot, "carla", seed=11, family="beta")
    _say(carla, SCREWDRIVER, "a little more to the right", "OK")                                 # carla 1: 1
    yield db
    db.close()


KEY = args_key("screwdriver", "table", "far_end")
# (user, key, corrections, by parameter, approved, undone, reset) for each execution, in order
EXPECTED = [
    ("Ana", KEY, 3, {"place.x": 2, "speed": 1}, True, 0, False),
    ("Ana", KEY, 1, {"place.x": 1}, True, 0, False),
    ("Ana", KEY, 0, {}, True, 0, False),
    ("Ana", KEY, 1, {"place.x": 1}, False, 0, False),
    ("Ana", KEY, 2, {"place.x": 1, "speed": 1}, True, 1, False),
    ("Ana", args_key("cube", "table", "middle"), 0, {}, True, 0, False),
    ("Ana", KEY, 1, {"place.x": 1}, True, 1, False),
    ("bob", KEY, 1, {"place.x": 1}, True, 0, False),
    ("bob", KEY, 1, {"place.x": 1}, True, 0, True),
    ("carla", KEY, 1, {"place.x": 1}, True, 0, False),
]


def _row_tuple(r):
    nonzero = {p: n for p, n in r["corrections_by_param"].items() if n}
    return (r["user"], r["args_key"], r["corrections"], nonzero, r["approved"], r["undone"], r["reset"])


@pytest.mark.physical
def test_the_reports_counts_are_what_the_session_did(scripted):
    doc = build(scripted)
    assert [_row_tuple(r) for r in doc["executions"]] == EXPECTED
    ana = [r for r in doc["executions"] if r["user"] == "Ana" and r["args_key"] == KEY]
    assert [r["execution"] for r in ana] == [1, 2, 3, 4, 5, 6]
    assert all(isinstance(r["corrections"], int) for r in doc["executions"])
    # every parameter of the task has a count, so the rows load as one table
    assert set(ana[2]["corrections_by_param"]) == {"place.x", "place.y", "place.z", "speed", "force"}
    assert {r["rules"] for r in doc["executions"] if r["user"] == "bob"} == {"paper"}
    assert {r["rules"] for r in doc["executions"] if r["user"] == "Ana"} == {"adaptive"}


@pytest.mark.physical
def test_the_summary_has_medians_and_the_first_run_without_correction(scripted):
    doc = build(scripted)
    s = {(r["user"], r["args_key"]): r for r in doc["summary"]}
    ana = s[("Ana", KEY)]
    assert ana["executions"] == 6 and ana["corrections"] == 8
    assert ana["median_first"] == 3 and ana["median_later"] == 1       # later: 1, 0, 1, 2, 1
    assert ana["first_without_correction"] == 3
    assert ana["approved"] == 5 and ana["undone"] == 2 and ana["resets"] == 0
    assert s[("bob", KEY)]["resets"] == 1 and s[("bob", KEY)]["first_without_correction"] is None
    methods = {(m["family"], m["rules"]): m for m in doc["methods"]}
    assert methods[("fuzzy", "paper")]["executions"] == 2
    assert methods[("fuzzy", "adaptive")]["sequences"] == 2          # Ana's screwdriver and cube
    assert methods[("beta", "adaptive")]["executions"] == 1 and len(methods) == 3
    assert [r["family"] for r in doc["executions"]][-1] == "beta"


@pytest.mark.physical
def test_centre_and_dispersion_after_each_run_are_the_models_the_session_left(scripted, robot):
    doc = build(scripted, users=["Ana"])
    last = [r for r in doc["executions"] if r["args_key"] == KEY][-1]
    stored = scripted.learned("Ana", "store", KEY, "place.x")
    from fbcli.params import model_from_dict
    m = model_from_dict(stored)
    assert last["params"]["place.x"]["center"] == pytest.approx(m.center, abs=1e-6)
    assert last["params"]["place.x"]["dispersion"] == pytest.approx(m.dispersion, abs=1e-6)
    first = [r for r in doc["executions"] if r["args_key"] == KEY][0]["params"]["place.x"]
    assert first["dispersion"] > last["params"]["place.x"]["dispersion"]     # it narrowed
    assert 0.0 <= first["sampled"] <= 1.0 and first["value"] < first["sampled"]   # moved left twice


@pytest.mark.physical
def test_filters_by_user_task_and_date(scripted):
    assert {r["user"] for r in build(scripted, users=["bob"])["executions"]} == {"bob"}
    assert build(scripted, task="pick")["executions"] == []
    assert build(scripted, since=4102444800.0)["executions"] == []           # 2100-01-01
    both = build(scripted, users=["Ana", "bob"])
    assert len(both["executions"]) == len([e for e in EXPECTED if e[0] in ("Ana", "bob")])


@pytest.mark.physical
def test_terminal_json_and_html_show_the_same_numbers(scripted):
    doc = build(scripted)
    text = render_text(doc, width=100)
    summary_rows = [line.split() for line in text if line.startswith(("Ana ", "bob ", "carla "))]
    joined = " ".join(text)                                  # sentences are wrapped to the width
    # the summary rows: runs, corrections, first, later, first without correction (the last 5 cells);
    # OK, undone and resets in each key's sentence
    for s in doc["summary"]:
        cells = [r for r in summary_rows if r[0] == s["user"] and s["object"] in r][0]
        want = [s["executions"], s["corrections"], s["median_first"], s["median_later"],
                s["first_without_correction"]]
        assert cells[-5:] == ["—" if v is None else str(int(v)) if float(v).is_integer() else f"{v:.1f}"
                              for v in want]
        runs, corr = s["executions"], s["corrections"]
        assert (f"{s['user']}: {runs} execution{'s' * (runs != 1)}, {corr} correction{'s' * (corr != 1)}" in joined
                and f"{s['approved']} approved, {s['undone']} undone, {s['resets']} reset" in joined)
    # each execution row: user, number, corrections
    # the screwdriver's runs (two users: a user column), each row: user, number, corrections
    exec_rows = [r for r in summary_rows if len(r) >= 3 and r[1].isdigit() and r[2].isdigit()]
    assert sorted((r[0], r[1], r[2]) for r in exec_rows) == \
        sorted((r["user"], str(r["execution"]), str(r["corrections"])) for r in doc["executions"]
               if r["args_key"] == KEY)
    page = render_html(doc)
    cells = re.findall(r'<table class="executions">.*?</table>', page, re.S)
    html_rows = [[htmllib.unescape(c) for c in re.findall(r"<td>(.*?)</td>", tr)]
                 for t in cells for tr in re.findall(r"<tr>(.*?)</tr>", t)]
    html_rows = [r for r in html_rows if r]
    assert sorted((r[0], r[1], r[2]) for r in html_rows) == \
        sorted((r["user"], str(r["execution"]), str(r["corrections"])) for r in doc["executions"])
    # the families and rules compared, in both views
    methods = [line.split() for line in text if line.startswith(("fuzzy ", "beta "))]
    want = [[m["family"], m["rules"], str(m["sequences"]), str(m["executions"]), str(m["corrections"])]
            for m in doc["methods"]]
    assert [r[:5] for r in methods] == want
    table = re.search(r'<table class="methods">.*?</table>', page, re.S).group(0)
    assert [[htmllib.unescape(c) for c in re.findall(r"<td>(.*?)</td>", tr)][:5]
            for tr in re.findall(r"<tr>(.*?)</tr>", table) if "<td>" in tr] == want
    embedded = re.search(r'<script type="application/json" id="report-data">(.*?)</script>', page, re.S)
    assert json.loads(embedded.group(1).replace("<\\/", "</")) == json.loads(json.dumps(doc))


def test_an_empty_database_has_an_empty_report_and_a_plain_message(tmp_path):
    db = TaskDB.open(str(tmp_path / "empty.sqlite3"))
    doc = build(db)
    db.close()
    assert doc["executions"] == [] and doc["summary"] == [] and doc["methods"] == [] and doc["events"] == 0
    text = render_text(doc)
    assert any("No executions" in line for line in text)
    assert any("No hay ejecuciones" in line for line in render_text(doc, lang="es"))
    assert "<svg" not in render_html(doc)


class _Ev:
    """A log row as executions() reads it (the fields TaskDB's Event has)."""

    _ids = iter(range(1, 10**9))

    def __init__(self, kind, param, vb, va, batch, undoes=None, user="u", akey="{}", session=1):
        self.id, self.kind, self.param, self.value_before, self.value_after = next(self._ids), kind, param, vb, va
        self.batch, self.undoes, self.user, self.task, self.args_key, self.session = batch, undoes, user, "t", akey, session
        self.time = float(self.id)
        self.model_after = {"kind": "triangular", "center": va or 0.5, "left": 0.1, "right": 0.1}


def test_executions_follow_the_session_rows_and_without_them_the_values():
    a = _Ev("position", "p", 0.5, 0.4, "a", session=None)
    b = _Ev("position", "p", 0.4, 0.3, "b", session=None)       # no session: same run, it goes on from 0.4
    c = _Ev("position", "p", 0.7, 0.6, "c", session=None)       # a new sample: 0.7 was never in use
    d = _Ev("position", "p", 0.6, 0.5, "d", session=2)          # the session says: another execution
    e = _Ev("position", "p", 0.9, 0.8, "e", session=2)          # ... and this one is the same
    f = _Ev("approval", "p", 0.8, 0.8, "f", session=2)
    g = _Ev("position", "p", 0.8, 0.7, "g", session=2)          # after the OK, same execution: reopened
    h = _Ev("position", "p", 0.7, 0.6, "h", session=3)          # the same value, but a new execution
    i = _Ev("approval", "p", 0.6, 0.6, "i", session=3)
    j = _Ev("position", "p", 0.6, 0.5, "j", session=None)       # no session, after an OK: a new one
    runs = executions([a, b, c, d, e, f, g, h, i, j])
    assert [r.corrections for r in runs] == [2, 1, 3, 1, 1]
    assert [r.approved for r in runs] == [False, False, False, True, False]
    assert [r.params["p"].sampled for r in runs] == [0.5, 0.7, 0.6, 0.7, 0.6]


@pytest.mark.slow
def test_a_large_log_is_reported_in_full():
    """100 000 events written through TaskDB.record: 20 000 runs of 4 corrections and an OK."""
    db = TaskDB.open(":memory:")             # the log in memory: no disk writes to wait for
    model = Triangular(0.5, 0.2, 0.2).to_dict()
    keys = [args_key("cube", "table", r) for r in ("middle", "left_end", "right_end", "far_end")]
    runs = 20_000
    for i in range(runs):                 # each feedback its own transaction, as a session writes them
        user, akey = ("ana", "bob")[i % 2], keys[(i // 2) % len(keys)]
        v = 0.1 + 0.8 * ((i * 7919) % 1000) / 1000
        for k in range(4):
            m = dict(model, left=0.2 / (k + 2), right=0.2 / (k + 2))
            db.record(user, "store", akey, "place.x", "position", "a little more to the left", None,
                      v - k * 1e-3, v - (k + 1) * 1e-3, None, m)
        db.record(user, "store", akey, "place.x", "approval", "OK", None, v - 4e-3, v - 4e-3, None, model)
    assert db.event_count() == 100_000
    doc = build(db)
    db.close()
    assert doc["events"] == 100_000
    assert len(doc["executions"]) == runs
    assert all(r["corrections"] == 4 and r["approved"] for r in doc["executions"])
    assert sum(s["executions"] for s in doc["summary"]) == runs and len(doc["summary"]) == 8
    lines = render_text(doc, width=80)
    assert max(len(line) for line in lines if "┤" in line or "│" in line) <= 80


@pytest.mark.physical
def test_show_progress_in_the_session_is_the_report_of_the_user_and_task(scripted, robot):
    ana = _session(scripted, robot, "ana")
    t = ana.handle("show progress")                     # no task yet: every key of Ana's
    assert t.ok and t.message == "Progress of Ana:"
    lines = t.progress.lines(76)                         # laid out at the width it is shown in
    rows = [line.split() for line in lines]           # one user: no user column
    runs = [(r[0], r[1]) for r in rows if len(r) > 2 and r[0].isdigit() and r[1].isdigit()]
    assert runs == [(str(i), str(e[2])) for i, e in enumerate((e for e in EXPECTED if e[:2] == ("Ana", KEY)), 1)] \
        + [("1", "0")]
    assert any("corrections per execution" in line for line in lines)
    # the cube's key becomes current (what follows is about); whether the grasp succeeds is not the
    # point: carla's screwdriver lies leaning on the cube, and the grasp under it succeeds or not
    # with a few mm anywhere before (R_CLEAR 0.42 -> 0.425 m failed it at 3e644a7)
    cube = ana.handle(CUBE)
    assert cube.task == {"name": "store", "args": {"object": "cube", "place": "table", "region": "middle"}}, cube.message
    t = ana.handle("muestra el progreso")               # the current key only, in Spanish
    assert t.message == "Progreso de Ana:"
    lines = t.progress.lines(76)
    assert any("correcciones por ejecución" in line for line in lines)
    assert not any("screwdriver" in line for line in lines)
    assert max(len(line) for line in lines) <= 76
    dora = _session(scripted, robot, "dora")
    t = dora.handle("show progress")
    assert t.ok and "No progress yet for dora" in t.message


@pytest.mark.physical
def test_the_command_line_report_json_and_its_refusals(tmp_path, run_fbcli):
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    m = Triangular(0.4, 0.1, 0.1).to_dict()
    key = args_key("cube", "table", "middle")
    db.record("Ana", "store", key, "place.x", "position", "more to the left", None, 0.5, 0.4, None, m)
    db.record("Ana", "store", key, "place.x", "approval", "OK", None, 0.4, 0.4, None, m)
    db.close()
    p = run_fbcli("report", "--json")
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    assert [(r["user"], r["execution"], r["corrections"], r["approved"]) for r in doc["executions"]] == \
        [("Ana", 1, 1, True)]
    assert doc["executions"][0]["params"]["place.x"] == {"sampled": 0.5, "value": 0.4, "model": "triangular",
                                                         "center": 0.4, "dispersion": 0.1}
    p = run_fbcli("report", "--user", "ana", "--task", "store", "--since", "2000-01-01")
    assert p.returncode == 0 and "Ana" in p.stdout and "corrections per execution" in p.stdout
    for args, en, es in [(("--user", "zoe"), "There is no user 'zoe'", "No hay ningún usuario «zoe»"),
                         (("--task", "fly"), "There is no task 'fly'", "No hay ninguna tarea «fly»"),
                         (("--since", "yesterday"), "is not a date", "no es una fecha"),
                         # hostile names are spelt as everywhere else ('<U+202E>', '^['), not as Python's repr
                         (("--user", "O'Brien\u202e"), "There is no user 'O'Brien<U+202E>'",
                          "No hay ningún usuario «O'Brien<U+202E>»"),
                         (("--task", "a\x1b[2J"), "There is no task 'a^[[2J'", "No hay ninguna tarea «a^[[2J»")]:
        p = run_fbcli("report", *args)
        assert p.returncode == 2 and en in p.stderr and "Traceback" not in p.stderr, p.stderr
        p = run_fbcli("--lang", "es", "report", *args)
        assert p.returncode == 2 and es in p.stderr, p.stderr
    p = run_fbcli("report", "--db", str(tmp_path / "none.sqlite3"))
    assert p.returncode == 2 and "There is no task database" in p.stderr
    assert not (tmp_path / "none.sqlite3").exists()                   # a report never creates one


def test_the_report_reads_either_backend(db_target):
    """The same log through SQLite and PostgreSQL gives the same executions (TaskDB.events is portable SQL)."""
    db = TaskDB.open(db_target)
    m = Triangular(0.4, 0.1, 0.1).to_dict()
    key = args_key("cube", "table", "middle")
    sid = db.start_session("ana", {"rules": "paper", "family": None})     # one row per execution, as
    db.record("ana", "store", key, "place.x", "position", "left", None, 0.5, 0.4, None, m, session=sid)
    db.record("ana", "store", key, "place.x", "position", "left", None, 0.4, 0.3, None, m, session=sid)
    db.undo("ana", "store", session=sid)
    db.record("ana", "store", key, "place.x", "approval", "OK", None, 0.4, 0.4, None, m, session=sid)
    sid = db.start_session("ana", {"rules": "paper", "family": None})     # Session.log_session does
    db.record("ana", "store", key, "place.x", "position", "left", None, 0.8, 0.7, None, m, session=sid)
    db.reset("ana", "store", session=sid)
    doc = build(db, users=["ANA"])
    db.close()
    assert [(r["corrections"], r["approved"], r["undone"], r["reset"], r["rules"]) for r in doc["executions"]] == \
        [(2, True, 1, False, "paper"), (1, False, 0, True, "paper")]
    assert doc["executions"][0]["params"]["place.x"]["value"] == 0.4


def test_names_in_the_html_are_text_not_markup():
    doc = {"report": 1, "database": "<db>", "filters": {}, "events": 1, "users": ["<b>eve</b>"], "methods": [],
           "executions": [{"user": "<b>eve</b>", "task": "store", "object": "cube", "place": "table",
                           "region": None, "args_key": "{}", "execution": 1, "corrections": 0,
                           "corrections_by_param": {}, "approved": True, "undone": 0, "reset": False,
                           "params": {}}],
           "summary": []}
    page = render_html(doc)
    assert "<b>eve</b>" not in page.split('<script type="application/json"')[0]
    assert "&lt;b&gt;eve&lt;/b&gt;" in page


def test_a_task_key_is_named_in_the_readers_language():
    from fbcli.report.document import key_label
    row = {"task": "store", "object": "screwdriver", "place": "table", "region": "far_end"}
    assert key_label(row) == "store screwdriver → table (far end)"        # for people: no id
    assert key_label(row, "es") == "guardar destornillador → mesa (otro extremo)"
    assert key_label({"task": "home"}, "es") == "volver a casa"


def test_counts_are_said_in_the_number_they_take_not_as_word_s():
    one = {"report": 1, "database": "db", "filters": {}, "events": 1, "users": ["eve"], "methods": [],
           "executions": [{"user": "eve", "task": "store", "object": "cube", "place": "table", "region": None,
                           "args_key": "{}", "execution": 1, "corrections": 1, "corrections_by_param": {},
                           "approved": True, "undone": 0, "reset": False, "params": {}}],
           "summary": [{"user": "eve", "task": "store", "args_key": "{}", "object": "cube", "place": "table",
                        "region": None, "executions": 1, "corrections": 1, "median_first": 1, "median_later": None,
                        "first_without_correction": None, "approved": 1, "undone": 0, "resets": 2}]}
    en, es = render_text(one), render_text(one, lang="es")
    assert "1 user, 1 task key, 1 execution from 1 event" in en
    assert "1 usuario, 1 tarea, 1 ejecución de 1 evento" in es
    assert not any("(s)" in line or "(es)" in line for line in en + es)
    from fbcli.report.tables import summary_sentence
    assert summary_sentence(one["summary"][0], "es").startswith("eve: 1 ejecución, 1 corrección; ")
    assert summary_sentence(one["summary"][0], "es").endswith("1 aprobada, 0 deshechas, 2 reinicios")
    assert summary_sentence(one["summary"][0], "en").endswith("1 approved, 0 undone, 2 resets")


def test_the_reports_counts_are_the_messages_counts():
    """One counting function and one noun table (fbcli.messages): the report had its own copy."""
    from fbcli import messages
    from fbcli.report import labels
    assert not hasattr(labels, "counted") and not hasattr(labels, "COUNTED")
    assert messages.count(3, "execution", "es") == "3 ejecuciones" and messages.count("?", "event", "en") == "? events"


HOSTILE = ["<!--<script>", "</script><b>x", "a&b>c", "\u2028eve\u2029", "tab\tname", "\u202eana", "李明", "ana"]


@pytest.fixture(scope="module")
def hostile_doc(tmp_path_factory):
    db = TaskDB.open(str(tmp_path_factory.mktemp("hostile") / "taskdb.sqlite3"))
    key = args_key("cube", "table", "middle")
    model = Triangular(0.5, 0.2, 0.2).to_dict()
    for user in HOSTILE:
        db.record(user, "store", key, "place.x", "position", "more to the left", None, 0.5, 0.4, None, model)
        db.record(user, "store", key, "place.x", "approval", "OK", None, 0.4, 0.4, None, model)
    doc = build(db)
    db.close()
    assert sorted(doc["users"]) == sorted(HOSTILE)
    return doc


def test_the_json_in_the_html_round_trips_whatever_the_names(hostile_doc):
    """As an HTML parser reads a script element: its text runs to the first '</script' — and after
    '<!--<script>' the parser would skip that one — so no '<' may be left raw in it."""
    page = render_html(hostile_doc)
    opening = '<script type="application/json" id="report-data">'
    start = page.index(opening) + len(opening)
    data = page[start:page.index("</script", start)]
    assert "<" not in data and ">" not in data and "&" not in data and "\u2028" not in data
    assert json.loads(data) == json.loads(json.dumps(hostile_doc))
    assert page.index("</script", start) == page.rindex("</script")      # the element fbcli ended


def test_the_text_reports_columns_line_up_as_shown(hostile_doc):
    import unicodedata

    from fbcli.sanitise import visible

    def shown_width(line: str) -> int:          # a terminal's columns: CJK takes two
        return sum(2 if unicodedata.east_asian_width(c) == "W" else 1 for c in line)
    lines = render_text(hostile_doc, width=100)
    head = lines.index(next(ln for ln in lines if ln.startswith("Summary"))) + 1
    table = lines[head:head + 1 + len(HOSTILE)]
    assert all(visible(ln) == ln for ln in table)                        # spelt as printed: <U+202E>, ^I
    assert any("<U+202E>ana" in ln for ln in table) and any("tab^Iname" in ln for ln in table)
    assert len({shown_width(ln) for ln in table}) == 1, table            # right-aligned: one width
    runs = [shown_width(ln[:ln.index("store")]) for ln in table[1:]]     # the key column starts in one place
    assert len(set(runs)) == 1, table


def test_a_filter_that_matches_nothing_says_so_not_that_nothing_was_taught(scripted):
    from fbcli.report.labels import empty_line
    for filters, en, es in [({"task": "press"}, "No executions match the filter (task press).",
                             "Ninguna ejecución cumple el filtro (tarea pulsar)."),
                            ({"since": "2099-01-01", "since_time": 4070908800.0},
                             "No executions match the filter (since 2099-01-01).",
                             "Ninguna ejecución cumple el filtro (desde 2099-01-01)."),
                            ({"users": ["Ana"], "task": "home"}, "No executions match the filter (user Ana, task home).",
                             "Ninguna ejecución cumple el filtro (usuario Ana, tarea volver a casa).")]:
        doc = build(scripted, users=filters.get("users"), task=filters.get("task"), since=filters.get("since_time"),
                    filters=filters)
        assert doc["executions"] == [] and scripted.event_count() > 0
        assert render_text(doc)[-1] == en and render_text(doc, lang="es")[-1] == es
        assert empty_line(doc, "en") == en and f'<p class="empty">{en}</p>' in render_html(doc)
        assert "nothing has been corrected" not in " ".join(render_text(doc))
    empty = build(scripted, users=None, task=None, since=None, filters={})
    assert empty["executions"]                           # no filter: the runs are all there
