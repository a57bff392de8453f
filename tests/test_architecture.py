"""The allowed imports of docs/architecture.md, checked on the source (every import, lazy ones too),
and the front ends' use of Session's public API only."""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BASE = ("fbcli.domain", "fbcli.errors", "fbcli.private")
PURE = ("fbcli.language", "fbcli.params", "fbcli.program", "fbcli.robot", "taskdb")
CORE = ("fbcli.dialogue", "fbcli.meta", "fbcli.planning", "fbcli.confirm", "fbcli.messages", "fbcli.turn")
VIEWS = ("fbcli.render", "fbcli.plots", "fbcli.report", "fbcli.table_map", "fbcli.wrap")
FRONT = ("fbcli.cli", "fbcli.__main__", "fbcli.frontend", "fbcli.repl", "fbcli.batch", "fbcli.modes", "fbcli.parse_cmd",
         "fbcli.transfer", "fbcli.dbcmd", "fbcli.config", "fbcli.realtime", "fbcli.voice", "fbcli.report.command")
# What each pure part may import besides the base (and itself).
PURE_MAY = {"fbcli.robot": ("fbcli.program",), "taskdb": ("fbcli.program", "fbcli.params")}
EXCEPTIONS = {("fbcli.meta", "fbcli.report.progress")}    # `show progress`: the report's summary lines


def _part(module: str, parts) -> str | None:
    return max((p for p in parts if module == p or module.startswith(p + ".")), key=len, default=None)


def _modules():
    for path in [*ROOT.joinpath("fbcli").rglob("*.py"), *ROOT.joinpath("taskdb").rglob("*.py")]:
        name = ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
        yield name, ast.parse(path.read_text(encoding="utf-8"))


def _imports(tree: ast.AST):
    for n in ast.walk(tree):
        if isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
            if n.module in ("fbcli", "taskdb"):
                yield from (f"{n.module}.{a.name}" for a in n.names)
            else:
                yield n.module
        elif isinstance(n, ast.Import):
            yield from (a.name for a in n.names)


def _violations():
    out = []
    for name, tree in _modules():
        for imp in _imports(tree):
            if not imp.startswith(("fbcli.", "taskdb")) or imp == "fbcli.__version__":
                continue
            if (name, imp) in EXCEPTIONS or _part(imp, BASE):
                continue
            mine, theirs = _part(name, PURE), _part(imp, PURE)
            if mine is not None and theirs != mine and theirs not in PURE_MAY.get(mine, ()):
                out.append(f"{name} -> {imp} (a pure part imports only the base and {PURE_MAY.get(mine, ())})")
            if _part(name, FRONT) is None and _part(imp, FRONT) is not None:
                out.append(f"{name} -> {imp} (only front ends import front ends)")
            if _part(name, CORE) and _part(imp, VIEWS):
                out.append(f"{name} -> {imp} (the core does not render)")
    return out


def test_imports_run_one_way():
    assert _violations() == []


FRONT_FILES = sorted(str(p.relative_to(ROOT)) for pattern in ("fbcli/modes/*.py", "fbcli/realtime/*.py",
                                                                "fbcli/voice/session_voice.py", "fbcli/repl.py",
                                                                "fbcli/frontend.py", "fbcli/batch.py")
                     for p in ROOT.glob(pattern))
SESSION_API = {"parse", "resolve", "act", "handle", "stop", "refuse", "not_understood", "language", "propose",
               "pending", "robot", "robot_started", "status", "expected_next", "close", "db"}


@pytest.mark.parametrize("front", FRONT_FILES)
def test_front_ends_use_only_the_sessions_public_api(front):
    text = (ROOT / front).read_text(encoding="utf-8")
    used = set(re.findall(r"\b(?:self\.)?session\.([A-Za-z_]+)|\bs\.([A-Za-z_]+)", text))
    members = {a or b for a, b in used} - {"strip", "lower", "split", "startswith", "endswith"}   # str s
    assert members <= SESSION_API, members


def test_nothing_refers_outside_the_repository():
    bad = []
    for path in ROOT.rglob("*"):
        if path.is_dir() or any(p in (".git", ".venv", "build", "dist") or p.endswith(".egg-info")
                                for p in path.relative_to(ROOT).parts):
            continue
        if path.suffix not in (".py", ".md", ".lark", ".toml", ".tsv", ".json", ".txt", ".sql", ".fb", ".sh", "") \
                or path.name == "test_architecture.py":
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue
        if "ARCHITECTURE.md" in text or "../shared" in text:
            bad.append(str(path.relative_to(ROOT)))
    assert bad == []
