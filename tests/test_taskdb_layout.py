"""taskdb's modules import each other one way only; exchange (the export document) touches no database."""
from __future__ import annotations

import ast
from pathlib import Path

TASKDB = Path(__file__).resolve().parent.parent / "taskdb"


def _imports(path: Path) -> set[str]:
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
            out |= {f"{node.module}.{a.name}" for a in node.names}
    return out


def _modules() -> dict[str, set[str]]:
    mods = {}
    for f in TASKDB.rglob("*.py"):
        rel = f.relative_to(TASKDB.parent).with_suffix("")
        name = ".".join(p for p in rel.parts if p != "__init__")
        mods[name] = _imports(f)
    return mods


def test_no_import_cycle_inside_taskdb():
    mods = _modules()
    graph = {m: {d for d in deps if d in mods and d != m and not m.startswith(d + ".")} for m, deps in mods.items()}
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for d in graph[m]:
            assert state.get(d) != 1, f"import cycle: {' -> '.join(path + [m, d])}"
            if d not in state:
                visit(d, path + [m])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [])


def test_exchange_is_pure_and_the_sqlite_road_never_imports_psycopg():
    mods = _modules()
    assert not any(d.startswith(("taskdb.db", "taskdb.backends", "sqlite3", "psycopg")) for d in mods["taskdb.exchange"])
    for m, deps in mods.items():
        if m != "taskdb.backends.postgres":
            assert not any(d.startswith("psycopg") for d in deps), m


def test_taskdb_imports_nothing_of_the_robot_language_or_dialogue():
    """(fbcli.params only in validate.py: an imported model is built by the code that builds models.)"""
    for m, deps in _modules().items():
        assert not any(d.startswith(("fbcli.robot", "fbcli.language", "fbcli.dialogue")) for d in deps), m
        assert m == "taskdb.validate" or not any(d.startswith("fbcli.params") for d in deps), m
