"""Session's public API: parse, resolve, act, handle = act ∘ parse, stop; the meta dispatch table."""
from __future__ import annotations

import inspect
import re

import numpy as np
import pytest
from prompt_toolkit.document import Document

from fake_robot import FakeRobot

from fbcli import meta
from fbcli.dialogue import Session
from fbcli.errors import ParseError
from fbcli.language.intent import META_ACTIONS, Correction, Meta
from fbcli.modes.repl import GrammarCompleter, toolbar_text
from taskdb import TaskDB, load_library


def _no_robot():
    raise AssertionError("this test must not build a robot")


@pytest.fixture
def session(tmp_path):
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=_no_robot,
                user="ana")
    yield s
    db.close()


def test_parse_is_pure_and_raises_for_what_the_grammar_does_not_take(session):
    i = session.parse("a little more to the left")
    assert isinstance(i, Correction) and i.axis == "x" and i.direction == -1
    with pytest.raises(ParseError):
        session.parse("fly to the moon")
    assert session.run is None and session.last_correction is None


def test_resolve_fills_an_ellipsis_from_the_last_correction_only(session):
    more = session.parse("much more")
    assert session.resolve(more) is more                   # nothing to repeat: unchanged
    session.last_correction = session.parse("a little more to the left")
    r = session.resolve(more)
    assert (r.elliptical, r.feedback, r.axis, r.direction, r.level) == (False, "position", "x", -1, 4)
    cmd = session.parse("go home")
    assert session.resolve(cmd) is cmd


def test_handle_is_act_after_parse(session):
    text = "show history"
    a = session.handle(text).to_json()
    b = session.act(session.parse(text), text).to_json()
    assert a == b and a["ok"] and a["intent"]["action"] == "show"


def test_handle_answers_a_parse_error_as_a_turn(session):
    t = session.handle("fly to the moon")
    assert not t.ok and t.error and t.intent is None


def test_act_answers_an_ellipsis_with_nothing_before_it(session):
    t = session.act(session.parse("más"), "más")
    assert not t.ok and t.lang == "es"


def test_handle_takes_what_the_front_end_parsed_already_and_does_not_parse_again(session):
    calls = []
    parse = session.parser.parse
    session.parser.parse = lambda text: calls.append(text) or parse(text)
    help_ = session.parse("help")
    try:
        session.parse("fly to the moon")
    except ParseError as e:
        error = e
    calls.clear()
    assert session.handle("help", help_).message.startswith("Commands")
    t = session.handle("fly to the moon", error)
    assert not t.ok and t.message == session.handle("fly to the moon").message
    assert calls == ["fly to the moon"]                      # only the handle without `parsed` parsed


def test_a_line_of_which_not_one_word_is_taken_points_to_help(session):
    t = session.handle("xyzzy")
    assert not t.ok and t.message.endswith("Say help (or ?) to see what I understand.")
    assert t.message == "I did not understand 'xyzzy'. Say help (or ?) to see what I understand."  # no word list
    session.lang_pref = "es"
    assert session.handle("xyzzy").message.endswith("Di «ayuda» (o ?) para ver lo que entiendo.")
    assert session.handle("hola xyzzy").message == "No entendí «hola». Di «ayuda» (o ?) para ver lo que entiendo."
    session.lang_pref = "auto"
    assert "help (or ?)" not in session.handle("put the cube xyzzy").message      # its start was taken


def test_stop_with_nothing_moving_or_held(session):
    t = session.stop("stop", Meta("stop"))
    assert t.ok and t.message == "Nothing is running." and t.steps == ()
    assert session.handle("para").message == "No hay nada en marcha."


def test_every_meta_action_has_an_entry_in_the_dispatch_table():
    assert set(meta.ACTIONS) == set(META_ACTIONS)


def test_each_meta_action_is_declared_by_what_it_returns_and_is_run_as_declared(session):
    """SAYS gives a Turn at once, MOVES a Session path: declared, not told apart at run time."""
    assert not set(meta.SAYS) & set(meta.MOVES) and meta.ACTIONS == {**meta.SAYS, **meta.MOVES}
    for name, f in meta.SAYS.items():
        assert not inspect.isgeneratorfunction(f), name
    for name, f in meta.MOVES.items():
        assert inspect.isgeneratorfunction(f), name
    said = meta.act(session, "help", Meta("help"), "en")              # a path however the action answers
    with pytest.raises(StopIteration) as done:
        next(said)
    assert done.value.value.message.startswith("Commands")
    quit_ = meta.act(session, "quit", Meta("quit"), "en")
    with pytest.raises(StopIteration) as done:
        next(quit_)
    assert done.value.value.quit


def test_undo_and_reset_without_a_task_change_nothing(session):
    for text in ("undo", "reset", "deshaz"):
        t = session.handle(text)
        assert not t.ok and t.changes == ()


def test_help_is_bilingual(session):
    en, es = session.handle("help"), session.handle("ayuda")
    assert en.message.startswith("Commands") and es.message.startswith("Órdenes")
    assert any(ln.startswith("Órdenes") for ln in en.lines)


def test_status_is_what_the_toolbar_shows_without_reaching_into_the_session(session):
    assert session.status() == {"user": "ana", "task": None, "model": None, "param": None, "value": None,
                                "lang": None}
    assert toolbar_text(session) == " user: ana · task: — · model: per task · value: — "
    session.lang_pref = "es"
    assert toolbar_text(session) == " usuario: ana · tarea: — · modelo: según la tarea · valor: — "
    session = Session(db=session.db, library=load_library(), rng=np.random.default_rng(0), robot_factory=FakeRobot,
                      user="ana", lang="es")
    assert session.handle("pon el cubo en la estantería").ok       # named as the messages name them
    assert toolbar_text(session) == f" usuario: ana · tarea: guardar · modelo: trapezoidal · valor: " \
                                    f"lugar.x {format(session.run.values['place.x'], '.3f').replace('.', ',')} "
    assert session.handle("usa el modelo difuso").ok
    assert "modelo: difuso ·" in toolbar_text(session)
    assert "lugar.x" in toolbar_text(session, lang="en")          # the session's language first


def test_expected_next_is_the_grammars_completion_through_the_session(tmp_path):
    """What the completers offer: the Session's public read of the grammar, nothing moves."""
    db = TaskDB.open(str(tmp_path / "c.sqlite3"))
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0),
                robot_factory=lambda: pytest.fail("completion must not build a robot"), user="ana")
    try:
        assert s.expected_next("much more to the ") == ["left", "right"]
        assert "izquierda" in s.expected_next("más a la iz")
        assert s.expected_next("sideways ") == []
        offered = GrammarCompleter(lambda: s).get_completions(Document("a little more to the l"), None)
        assert [c.text for c in offered] == ["left"]
        assert s.robot_started is None and s.run is None
    finally:
        db.close()


def test_a_yes_to_a_pending_question_is_one_session_method_the_repl_and_handle_both_follow(session, monkeypatch):
    """Session.confirms(text) is the one rule for "yes to 'did you mean …?'": handle acts on what it
    gives, and the REPL's note of what a line will act on (repl._to_act) asks it too."""
    from fbcli.confirm import Proposal
    from fbcli.modes import repl
    history = Proposal("show history", session.parse("show history"), "paraphrase", distance=0.1)
    assert session.confirms("yes") is None                    # nothing pending
    session.propose("show histroy", history, "en")
    assert session.confirms("exacto") is history and session.confirms("") is history
    assert session.confirms("no") is None and session.confirms("show parameters") is None
    assert session.pending is history                         # asking changes nothing
    parsed = session.parse("show parameters")
    assert repl._to_act(session, "sí", parsed) is history.intent
    assert repl._to_act(session, "show parameters", parsed) is parsed
    help_ = Proposal("help", session.parse("help"), "paraphrase", distance=0.1)
    monkeypatch.setattr(session, "confirms", lambda text: help_)     # the rule changes: both follow it
    assert repl._to_act(session, "anything", parsed) is help_.intent
    t = session.handle("anything")
    assert t.ok and t.intent.action == "help" and session.pending is None


def _help_items(lines):
    """The sayable items of the help's lines: 'show parameters|program' -> 'show parameters',
    'show program'; 'more / much more (…)' -> 'more', 'much more'."""
    for line in lines:
        for item in line.split(":", 1)[1].split(" · "):
            item = re.sub(r"\([^)]*\)", "", item).strip()
            for said in item.split(" / "):
                first, *others = said.split("|")
                yield first.strip()
                yield from (f"{first.split()[0]} {o.strip()}" for o in others)


def test_the_help_lists_what_the_prompts_help_lists_and_every_item_is_understood(session):
    """`help` is where a newcomer looks: everything `fbcli repl --help` says one can show is in it
    (progress was missing), and each item it lists is taken as it is written."""
    from fbcli.cli import REPL_HELP, REPL_HELP_ES
    from fbcli.meta import HELP_EN, HELP_ES
    from fbcli.modes.common import is_clear
    for lines, prompt_help, verb in ((HELP_EN, REPL_HELP, "show"), (HELP_ES, REPL_HELP_ES, "muestra")):
        items = list(_help_items(lines))
        shown = re.search(rf"{verb} ([^\"»]+)[\"»]", prompt_help).group(1).split("|")
        assert {f"{verb} {w}" for w in shown} <= {i for i in items if i.startswith(verb)}, (verb, items)
        assert any(is_clear(i) for i in items)
        for item in items:
            if not is_clear(item):
                session.parse(item)                 # raises ParseError if the grammar does not take it
    for lines in (HELP_EN, HELP_ES):          # each language's items start in one column
        assert len({len(line) - len(line.split(":", 1)[1].lstrip()) for line in lines}) == 1, lines


def test_a_refused_name_is_told_the_rule_the_grammar_keeps(session):
    """'I am <70 letters>' was told names may hold '.' and '_' and digits anywhere, which the
    grammar does not take: the message says the rule that holds, and the user stays who they were."""
    for text, lang in (("I am " + "a" * 70, "en"), ("soy " + "b" * 65, "es")):
        t = session.handle(text)
        assert not t.ok and session.user == "ana"
        assert ("up to three words, each beginning with a letter" if lang == "en"
                else "hasta tres palabras, cada una empezando por una letra") in t.message
        assert "'.'" not in t.message and "«.»" not in t.message
    for name in ("Ana María", "O'Brien-Smith"):                  # what the message offers is taken
        assert session.handle(f"I am {name}").ok and session.user == name


@pytest.mark.parametrize("text, lang, why", [
    ("I am ../../x", "en", "cannot contain '/' or '\\'"), ("soy ana\\b", "es", "no puede contener «/» ni «\\»"),
    ("I am tab\tx", "en", "control characters"), ("soy ana\x07b", "es", "caracteres de control")])
def test_a_name_with_a_path_separator_or_a_control_character_is_refused_not_cut(session, text, lang, why):
    """The grammar reads "I am ../../x" as "x" (someone else's name, maybe): the line is refused."""
    session.db.user("x")
    t = session.handle(text)
    assert not t.ok and session.user == "ana" and why in t.message, t.message
    assert t.lang == lang and ("No user was changed" if lang == "en" else "No he cambiado de usuario") in t.message
    assert "\t" not in t.message and "\x07" not in t.message            # spelt out: ^I, ^G
    assert sorted(session.db.users()) == ["ana", "x"]


def test_a_full_width_name_is_the_same_user(session):
    session.handle("I am teach")
    assert session.handle("I am ｔｅａｃｈ").ok and session.user == "teach"
    assert session.db.user("ｔｅａｃｈ") == session.db.user("teach") and "ｔｅａｃｈ" not in session.db.users()
    assert session.db.user("ｂｏｂ") == session.db.user("bob") and "bob" in session.db.users()   # created folded
