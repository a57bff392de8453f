"""Spanish messages quote as Spanish does, «…», wherever they are written or formatted; English
keeps '…'."""
from __future__ import annotations

import ast
import pathlib
import re

import pytest

import fbcli
import taskdb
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
    the second of two string arguments in a row (Error(en, es), MESSAGES' tuples) and the
    Spanish arm of `… if lang == "es" else …`."""
    roots = [pathlib.Path(m.__file__).parent for m in (fbcli, taskdb)]
    for path in sorted(p for root in roots for p in root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            seq = node.args if isinstance(node, ast.Call) else node.elts if isinstance(node, ast.Tuple) else []
            for en, es in zip(seq, seq[1:]):
                if _literal(en) is not None and _literal(es) is not None:
                    yield path.name, es.lineno, _literal(es)
            if isinstance(node, ast.IfExp) and isinstance(node.test, ast.Compare) and \
                    any(isinstance(x, ast.Constant) and x.value == "es" for x in node.test.comparators) and \
                    _literal(node.body) is not None:
                yield path.name, node.body.lineno, _literal(node.body)


def test_no_spanish_message_in_the_source_quotes_with_ascii_quotes():
    halves = list(_spanish_halves())
    assert len(halves) > 100                                  # the scan sees the messages at all
    bad = [(f, n, t) for f, n, t in halves if ASCII_QUOTED.search(SHELL.sub("", t))]
    assert not bad, bad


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
