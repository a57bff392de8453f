"""Spanish messages quote as Spanish does, «…», and speak to the operator as tú (never usted),
wherever they are written or formatted; English keeps '…'."""
from __future__ import annotations

import ast
import pathlib
import re

import pytest

import fbcli
import taskdb
from fbcli import meta
from fbcli.language.errors import ParseError
from fbcli.messages import LABELS, MESSAGES, quote
from fbcli.render import render_turn
from fbcli.turn import Turn

ASCII_QUOTED = re.compile(r"'[^'\s][^']*'")
SHELL = re.compile(r"pip install '[^']*'")        # a command to copy keeps the shell's quotes


def _literal(node) -> str | None:
    """The text of a string literal, an f-string (its fields as {}) or a sum of them; else None."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.JoinedStr):
        return "".join(v.value if isinstance(v, ast.Constant) else "{}" for v in node.values)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        a, b = _literal(node.left), _literal(node.right)
        return None if a is None or b is None else a + b
    return None


def _spanish_halves():
    """(file, line, text) of every Spanish half of an (English, Spanish) pair in fbcli's and taskdb's source:
    the second of two string arguments in a row (Error(en, es)), of a pair (MESSAGES' tuples), the
    Spanish arm of `… if lang == "es" else …`, and what an `if lang == "es":` block returns."""
    roots = [pathlib.Path(m.__file__).parent for m in (fbcli, taskdb)]
    for path in sorted(p for root in roots for p in root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            seq = node.args if isinstance(node, ast.Call) else \
                node.elts if isinstance(node, ast.Tuple) and len(node.elts) == 2 else []     # (en, es)
            for en, es in zip(seq, seq[1:]):
                if _literal(en) is not None and _literal(es) is not None:
                    yield path.name, es.lineno, _literal(es)
            if isinstance(node, (ast.IfExp, ast.If)) and _tests_spanish(node.test):
                if isinstance(node, ast.IfExp) and _literal(node.body) is not None:
                    yield path.name, node.body.lineno, _literal(node.body)
                for stmt in node.body if isinstance(node, ast.If) else ():     # `if lang == "es": return …`
                    for ret in ast.walk(stmt):
                        if isinstance(ret, ast.Return) and ret.value is not None and _literal(ret.value) is not None:
                            yield path.name, ret.lineno, _literal(ret.value)


def _tests_spanish(test) -> bool:
    """Whether `test` is a comparison with "es" (lang == "es")."""
    return isinstance(test, ast.Compare) and any(isinstance(x, ast.Constant) and x.value == "es"
                                                 for x in test.comparators)


def test_no_spanish_message_in_the_source_quotes_with_ascii_quotes():
    halves = list(_spanish_halves())
    assert len(halves) > 100                                  # the scan sees the messages at all
    bad = [(f, n, t) for f, n, t in halves if ASCII_QUOTED.search(SHELL.sub("", t))]
    assert not bad, bad


# fbcli speaks to the operator as tú everywhere (the session: "corrígeme", "di una orden"): a
# Spanish message must not switch to usted. Usted imperatives and pronouns a message would use.
USTED = re.compile(r"\b(?:usted|ustedes|use|utilice|elija|dé|compruebe|actualice|actualícela|actualícelo|"
                   r"ponga|póngalo|pongan|escriba|escríbala|escríbalo|pruebe|indique|ejecute|vuelva|intente|"
                   r"inténtelo|revise|espere|pulse|diga|haga|tenga|libere|restaure|restáurela|reinicie|defina|"
                   r"créela|créelo|ábrala|ábralo|repítalo|instale|conecte|descomprima|apunte|exporte|importe|"
                   r"mire|consulte|añada|quite|asegúrese|lea|seleccione|cambie|borre|elimine|abra|cierre|"
                   r"guarde|copie|renombre|véase|sírvase|disculpe|perdone)\b", re.IGNORECASE)


def test_no_spanish_message_addresses_the_user_as_usted():
    halves = list(_spanish_halves())
    assert any(f == "names.py" for f, _n, _t in halves)        # `if lang == "es": return …` is seen too
    halves += [("meta.py", 0, line) for line in meta.HELP_ES]
    bad = [(f, n, t) for f, n, t in halves if USTED.search(t)]
    assert not bad, bad
    assert USTED.search("escríbala como AAAA-MM-DD") and USTED.search("Inténtelo de nuevo.")
    assert not USTED.search("escríbela como AAAA-MM-DD; inténtalo de nuevo; usa «fuzzy»; elige otro --db")


@pytest.mark.parametrize("table", [MESSAGES, LABELS])
def test_the_message_tables_quote_spanish_with_guillemets(table):
    for key, (en, es) in table.items():
        assert not ASCII_QUOTED.search(es), (key, es)


def test_the_misspelling_suggestion_is_quoted_in_spanish():
    e = ParseError.not_understood("más a la", "izquerda", ["izquierda", "derecha"], "más a la izquierda", "es")
    assert e.message("es") == ("Entendí «más a la» pero no «izquerda»; después espero: izquierda, derecha. "
                               "¿Querías decir «más a la izquierda»?")
    assert e.message("en").endswith("Did you mean 'más a la izquierda'?")


@pytest.mark.parametrize("lang, line", [("es", "  ¿Querías decir «más a la izquierda»?"),
                                        ("en", "  Did you mean 'más a la izquierda'?")])
def test_a_suggestion_shown_under_the_error_is_quoted_in_the_turns_language(lang, line):
    turn = Turn(input="más a la izquerda", ok=False, message="✗", lang=lang, suggestion="más a la izquierda")
    assert render_turn(turn)[-1] == line


def test_quote():
    assert quote("un poco más", "es") == "«un poco más»" and quote("a little more", "en") == "'a little more'"


PLACEHOLDER = re.compile(r"<[a-z_]+>", re.IGNORECASE)       # the grammar's <number>, <name> …


@pytest.mark.parametrize("text, lang, word", [
    ("more to the left by", "en", "a number"), ("mueve", "es", "un número"), ("más rápido en", "es", "un número"),
    ("I am Ana go", "en", "a name"), ("soy Ana ve", "es", "un nombre")])
def test_an_expected_number_or_name_is_said_in_the_users_language(text, lang, word):
    """The list after a half sentence said the grammar's placeholder ("<number>") in both languages."""
    from fbcli.language import Parser
    with pytest.raises(ParseError) as e:
        Parser().parse(text)
    said = e.value.message(lang)
    assert (f"espero: {word}," if lang == "es" else f"I expect: {word},") in said, said
    assert not PLACEHOLDER.search(e.value.message("en") + e.value.message("es"))


def test_no_transcript_shows_a_user_a_placeholder_in_angle_brackets():
    shown = {p.name: PLACEHOLDER.findall(p.read_text(encoding="utf-8"))
             for p in (pathlib.Path(__file__).parent / "transcripts").glob("*.out")}
    assert shown and not {k: v for k, v in shown.items() if v}


def test_spanish_change_lines_name_the_parameter_in_spanish_and_json_keeps_the_ids(tmp_path):
    """«velocidad» / «fuerza» / «lugar.x» in the rows, values line and plot titles of a Spanish
    turn (English keeps the ids); the Turn JSON's keys are the ids, unchanged."""
    import numpy as np
    from fake_robot import FakeRobot

    from fbcli.dialogue import Session
    from fbcli.modes.common import turn_lines
    from fbcli.render import Style
    from taskdb import TaskDB, load_library
    db, robot = TaskDB.open(str(tmp_path / "t.sqlite3")), FakeRobot()
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(1), robot_factory=lambda: robot,
                user="ana", shared_priors=False)
    try:
        shown, turns = {}, {}
        for line in ("pon el cubo en el centro de la mesa", "un poco más a la izquierda", "más despacio",
                     "más fuerte", "vale", "push the button", "harder"):
            turn = s.handle(line)
            assert turn.ok, turn.message
            shown[line], turns[line] = "\n".join(turn_lines(s, turn, Style(width=80, plots="all"))), turn
        for line, word in (("más fuerte", "fuerza"), ("más despacio", "velocidad")):
            assert re.search(rf"^  {word} ", shown[line], re.M), shown[line]
            assert not re.search(r"\b(speed|force|place\.[xyz])\b", shown[line]), shown[line]
        for line in ("pon el cubo en el centro de la mesa", "un poco más a la izquierda"):
            assert "lugar.x" in shown[line] and not re.search(r"\b(speed|force|place\.[xyz])\b", shown[line])
        assert re.search(r"^  force ", shown["harder"], re.M) and "fuerza" not in shown["harder"]
        assert list(turns["más despacio"].to_json()["parameters"]) == ["speed"]
        assert list(turns["más fuerte"].to_json()["parameters"]) == ["force"]
        assert {"place.x", "speed", "force"} <= set(turns["pon el cubo en el centro de la mesa"].to_json()["parameters"])
    finally:
        robot.close()
        db.close()


def test_a_program_lines_numbers_carry_their_arguments_units_in_spanish():
    """«cerrar la pinza 12 N», not «12 m»: each number of a step in the SI unit of its argument."""
    from fbcli.messages import step_gloss
    assert step_gloss("CLOSE 12", "es") == "cerrar la pinza 12 N"
    assert step_gloss("PRESS 15 0.4", "es") == "pulsar 15 N 0,4 m/s"
    assert step_gloss("DEPART 0.1 speed", "es") == "apartarse 0,1 m; velocidad"


def test_where_something_is_held_is_said_with_the_places_own_preposition():
    """"Holding the cube in the box", "on the shelf", "at the other end of the table" — not "at the
    box" — and the region the operator named, in both languages (it said "at the table" for the
    other end of it)."""
    from fbcli.messages import say
    cases = {("box", None): ("Holding the cube in the box", "Sostengo el cubo en la caja"),
             ("shelf", None): ("Holding the cube on the shelf", "Sostengo el cubo en la estantería"),
             ("table", "far_end"): ("Holding the cube at the other end of the table",
                                    "Sostengo el cubo en el otro extremo de la mesa"),
             ("table", "left"): ("Holding the cube on the left of the table",
                                 "Sostengo el cubo a la izquierda de la mesa"),
             ("operator", None): ("Holding the cube at the hand-over point",
                                  "Sostengo el cubo en el punto de entrega")}
    for (place, region), (en, es) in cases.items():
        assert say("started", "en", obj="cube", place=place, region=region).startswith(en + " — ")
        assert say("started", "es", obj="cube", place=place, region=region).startswith(es + "; ")
    assert say("no_room", "en", obj="cube", place="shelf").startswith("There is no free room for the cube on the shelf.")


def test_spanish_sentences_a_newcomer_read_as_telegraphese_say_it_naturally():
    """«La velocidad ahora 19.9 %» had no verb, «antes de un segundo» reads as "before one second",
    «vuelven a como estaban» and «nada más se ha aprendido» are not how one says it."""
    from fbcli.messages import say
    assert say("accuracy", "es", param="speed", world="19,9 %", center=0.157, dispersion=0.197) == \
        "La velocidad queda en 19,9 % para lo que sigue (centro 0,157; dispersión 0,197)."
    assert say("interrupt_again", "es") == "Pulsa Ctrl-C otra vez en menos de un segundo para salir."
    assert say("undone_all", "es", what="vale") == \
        "He deshecho «vale»: los parámetros de la tarea vuelven a estar como antes."
    assert say("stopped_kept", "es", what="la velocidad").endswith("(la velocidad); no he aprendido nada más.")


PLIERS = {   # every message that names a tool with a verb or pronoun agreeing with it: the pliers are plural
    # key: (the pliers' role there: obj, the tool moved, or other, what lies in its way; English; Spanish)
    "clipped.low": ("obj", "as low as the pliers go above", "Los alicates no pueden bajar más sobre la estantería"),
    "at_limit": ("obj", "The pliers are at the edge of the shelf already (place x 0.3 m): they cannot go",
                 "Ya están los alicates en el borde de la estantería (la x del lugar en 0.3 m): no pueden ir"),
    "at_limit.low": ("obj", "The pliers are as low as they go above", "Ya están los alicates lo más bajo posible"),
    "at_limit.high": ("obj", "The pliers are as high as I hold them above",
                      "Ya están los alicates lo más alto que los sostengo sobre"),
    "room_redrawn": ("other", "The pliers lay where I first drew", "la primera vez estaban los alicates,"),
    "room_nearest": ("other", "The pliers lay where I drew", "Donde saqué el lugar estaban los alicates y"),
    "room_taught": ("other", "the pliers lie there.", "ahí están los alicates."),
    "room_taught_show": ("other", "The pliers lie at the place", "para el cubo están los alicates,"),
    "room_stopped_beside": ("other", "The pliers are in the way: I stopped beside them.",
                            "Están en medio los alicates: me he detenido a su lado."),
    "room_blocked": ("other", "the pliers are in the way.", "los alicates están en medio."),
    "undo_room_nearest": ("other", "(The pliers lie where the cube was,", "(Donde estaba el cubo ahora están los alicates,"),
    "undo_no_room": ("other", "The pliers lie where the cube was,", "Donde estaba el cubo ahora están los alicates,"),
    "undo_blocked": ("other", "the pliers are in the way.", "los alicates están en medio."),
    "undo_no_room.obj": ("obj", "The cube lies where the pliers were,", "Donde estaban los alicates ahora está el cubo,"),
}


@pytest.mark.parametrize("key", sorted(PLIERS))
def test_a_plural_tool_is_said_in_the_plural_in_both_languages(key):
    """«Ya está los alicates …», "The pliers is at the edge …": the pliers agree (domain.PLURAL_OBJECTS),
    as the tool moved (obj) and as what lies in its way (other); the cube stays singular."""
    from fbcli.messages import say
    role, en, es = PLIERS[key]
    key = key.removesuffix(".obj")
    fields = dict(place="shelf", param="place.x", world="0.3 m", how="2 cm to the left", params="x",
                  obj="pliers" if role == "obj" else "cube", other="pliers" if role == "other" else "cube")
    assert en in say(key, "en", **fields) and es in say(key, "es", **fields)
    cube = say(key, "es", **{**fields, "obj": "cube", "other": "cube"}) + say(key, "en", **{**fields, "obj": "cube", "other": "cube"})
    assert not {"están", "estaban", "pueden", "los", "are", "lie", "them", "they", "were"} & set(re.findall(r"\w+", cube))


def test_a_plural_tool_out_of_reach_is_said_in_the_plural():
    """The grasp check's refusal (fbcli/robot/robot.py) agrees with the pliers too."""
    from fbcli.errors import RobotError
    from fbcli.robot import Robot
    r = Robot(seed=0)
    try:
        r.p.resetBasePositionAndOrientation(r.scene.objects["pliers"], (0.0, -0.45, 0.02), (0, 0, 0, 1))
        with pytest.raises(RobotError) as e:
            r.check_grasp("pliers")
        assert e.value.message("en").startswith("The pliers lie where the arm cannot reach them, at (0.000, -0.450) m")
        assert e.value.message("es").startswith("Los alicates están donde el brazo no llega, en (0,000; -0,450) m")
    finally:
        r.close()
