"""A Spanish session shows no internal name: no task, object, place, region, parameter, event,
program step, model or table id in English where a Spanish word belongs. Scanned: a scripted
session (verbose, every plot) of commands, corrections, meta commands, `fbcli report` and
`fbcli db check`, each with --lang es. Left out, on purpose: the operator's own lines (their echo),
the program's code (a line of a listing that is an instruction; its Spanish comment is scanned),
the help's English half (help lists both languages' sentences), and the database's path."""
from __future__ import annotations

import re

import pytest

from fbcli.domain import OBJECTS, PARAM_IDS, PLACES, REGIONS, RULES_ES, SCENE_PLACES, TASKS
from fbcli.errors import RobotError
from fbcli.messages import EVENTS
from fbcli.program import Instruction, Op, Target
from taskdb.check import TABLES

INTERNAL = sorted({*TASKS, *OBJECTS, *PLACES, *SCENE_PLACES, *REGIONS, *PARAM_IDS, *EVENTS,
                   *(o.value for o in Op), *(t.value for t in Target), "fuzzy", "fuzzy-lr", *TABLES,
                   *RULES_ES} - {""},
                  key=len, reverse=True)
NAME = re.compile(r"(?<![\w.-])(" + "|".join(re.escape(n) for n in INTERNAL) + r")(?![\w-]|\.\w)")

SCRIPT = """pon el cubo en el centro de la mesa
un poco más a la izquierda
más despacio
con más fuerza
vale
muestra el programa
muestra los parámetros
muestra el historial
muestra el progreso
deshaz
repite
usa el modelo beta
usa el modelo difuso
soy Ana
dame la llave inglesa
para
pulsa el botón
vale
vuelve a casa
coge el martillo
más arriba
reinicia
pon el destornillador en la estantería
mucho más a la derecha
vale
reinicia todo
salir
"""


def _code(line: str) -> bool:
    """Whether `line` is one instruction of a program listing (code: its comment is scanned)."""
    try:
        Instruction.parse(line)
    except RobotError:
        return False
    return True


def untranslated(text: str, skip: tuple[str, ...] = ()) -> list[str]:
    """The lines of `text` that show an internal name (outside what the module says is left out)."""
    bad = []
    english_help = False
    for line in text.splitlines():
        body = line.strip()
        if body.startswith("Commands:"):
            english_help = True                  # the help's English half, to its end
        if english_help:
            english_help = bool(body)
            continue
        if body.startswith(("›", "> ")) or any(s in line for s in skip):
            continue
        code, _, comment = body.partition("  # ")
        if _code(code):
            body = comment
        if NAME.search(body):
            bad.append(line)
    return bad


def test_the_scan_finds_what_it_looks_for():
    assert untranslated("  ✓ 5 pasos: OPEN · MOVE place · WAIT") != []
    assert untranslated("  difuso   adaptive   1   2") != []               # the report's feedback rules
    assert untranslated("  place.x   = 0.451  fuzzy-lr  centro") != []
    assert untranslated("filas: 2 users, 5 tasks") != []
    assert untranslated("  cuándo  parám.\n  12-17  cubo→mesa  speed  posición") != []
    assert untranslated("MOVE place(place.x, place.y, place.z) speed  # ir al lugar; speed") != []
    assert untranslated("› put the cube on the shelf\nMOVE grasp(object) speed  # ir al agarre del objeto") == []
    assert untranslated("  lugar.x = 0.451 (+0.125 m)  difuso-LR  centro 0.451  dispersión 0.113") == []


@pytest.mark.physical
def test_a_spanish_session_the_report_and_db_check_show_no_internal_name(run_fbcli, tmp_path):
    r = run_fbcli("--lang", "es", "--seed", "1", "--verbose", "--plots", "all", input=SCRIPT + "ayuda\n")
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stdout + r.stderr and "Programa:" in r.stdout and "Historial:" in r.stdout
    assert untranslated(r.stdout) == []
    assert untranslated(run_fbcli("--lang", "es", "--seed", "2", input="dame el cubo\nvale\n").stdout) == []
    path = str(tmp_path / "taskdb.sqlite3")
    report = run_fbcli("report", "--lang", "es")
    assert report.returncode == 0 and "dispersión por ejecución" in report.stdout
    assert untranslated(report.stdout, skip=(path,)) == []
    check = run_fbcli("db", "check", "--lang", "es")
    assert check.returncode == 0 and "filas:" in check.stdout
    assert untranslated(check.stdout, skip=(path,)) == []
