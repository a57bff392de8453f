"""The allowed imports of docs/architecture.md, checked on the source (every import, lazy ones too),
and the front ends' use of Session's public API only."""
from __future__ import annotations

import ast
import functools
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BASE = ("fbcli.domain", "fbcli.errors", "fbcli.private", "fbcli.sanitise", "fbcli.inputs", "fbcli.lang",
        "fbcli.numerals", "fbcli.textfold")
PURE = ("fbcli.language", "fbcli.params", "fbcli.program", "fbcli.robot", "taskdb")
CORE = ("fbcli.dialogue", "fbcli.meta", "fbcli.planning", "fbcli.confirm", "fbcli.messages", "fbcli.turn",
        "fbcli.stepwise", "fbcli.migration_notes")
VIEWS = ("fbcli.render", "fbcli.plots", "fbcli.report", "fbcli.table_map", "fbcli.wrap")
FRONT = ("fbcli.cli", "fbcli.__main__", "fbcli.usage", "fbcli.frontend", "fbcli.warmup", "fbcli.repl", "fbcli.batch",
         "fbcli.modes", "fbcli.parse_cmd", "fbcli.transfer", "fbcli.dbcmd", "fbcli.config", "fbcli.realtime", "fbcli.voice",
         "fbcli.report.command")
# What each pure part may import besides the base (and itself).
PURE_MAY = {"fbcli.robot": ("fbcli.program",), "taskdb": ("fbcli.program", "fbcli.params")}
EXCEPTIONS = {("fbcli.meta", "fbcli.report.progress")}    # `show progress`: the report's summary lines


def _part(module: str, parts) -> str | None:
    return max((p for p in parts if module == p or module.startswith(p + ".")), key=len, default=None)


def _sources():
    return [*ROOT.joinpath("fbcli").rglob("*.py"), *ROOT.joinpath("taskdb").rglob("*.py")]


@functools.lru_cache(maxsize=None)
def _parsed(path: Path) -> tuple[list[str], ast.Module]:
    text = path.read_text(encoding="utf-8")
    return text.splitlines(), ast.parse(text)


def _modules():
    for path in _sources():
        name = ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
        yield name, _parsed(path)[1]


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
SESSION_API = {"parse", "resolve", "act", "handle", "begin", "stop", "refuse", "not_understood", "language", "propose",
               "pending", "confirms", "robot", "robot_started", "status", "expected_next", "close", "db"}


@pytest.mark.parametrize("front", FRONT_FILES)
def test_front_ends_use_only_the_sessions_public_api(front):
    text = (ROOT / front).read_text(encoding="utf-8")
    used = set(re.findall(r"\b(?:self\.)?session\.([A-Za-z_]+)|\bs\.([A-Za-z_]+)", text))
    members = {a or b for a, b in used} - {"strip", "lower", "split", "startswith", "endswith"}   # str s
    assert members <= SESSION_API, members


OUTSIDE = ("ARCHITECTURE.md", "../shared", "/work/shared")     # the first plan and the session's files: not in a clone


def test_nothing_refers_outside_the_repository():
    """No file of the repository (any text file, whatever its suffix) names what a clone lacks."""
    bad = []
    for path in ROOT.rglob("*"):
        if path.is_dir() or any(p in (".git", ".venv", "build", "dist", "__pycache__", ".pytest_cache")
                                or p.endswith(".egg-info") for p in path.relative_to(ROOT).parts):
            continue
        if path.name == "test_architecture.py" or path.stat().st_size > 5_000_000:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue
        if any(word in text for word in OUTSIDE):
            bad.append(str(path.relative_to(ROOT)))
    assert bad == []


def _lazy_imports_without_a_reason():
    """Imports inside functions with no comment saying "lazy" on the line, in their block of imports
    (or the line above it), or on the first line of a statement around them in that function."""
    out = []
    for path in _sources():
        src, tree = _parsed(path)
        for fn in ast.walk(tree):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            around: dict[int, list[int]] = {}      # import line -> first lines of statements around it

            def visit(node, outer):
                for child in ast.iter_child_nodes(node):
                    if isinstance(child, (ast.Import, ast.ImportFrom)):
                        around[child.lineno] = outer
                    elif not isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                        visit(child, outer + [child.lineno] if isinstance(child, ast.stmt) else outer)
            visit(fn, [])
            for line, outer in around.items():
                first = line - 1
                while first > 0 and (not src[first - 1].strip() or src[first - 1].lstrip().startswith(("import ", "from "))):
                    first -= 1
                said = [*src[max(first - 1, 0):line], *(src[i - 1] for i in outer)]
                if not any("#" in s and "lazy" in s.split("#", 1)[1] for s in said):
                    out.append(f"{path.relative_to(ROOT)}:{line}: {src[line - 1].strip()}")
    return out


def test_imports_inside_functions_are_lazy_start_up_and_say_so():
    bad = _lazy_imports_without_a_reason()
    assert bad == [], ("import these at the top of the module, or, if waiting serves start-up (pybullet, "
                       "scipy.stats, prompt_toolkit, pocketsphinx, a sub-command), say so: '# lazy: why'", bad)


def _module_graph() -> dict[str, set[str]]:
    """fbcli's and taskdb's modules -> the modules of theirs each imports (lazy imports too)."""
    trees = dict(_modules())
    graph = {}
    for name, tree in trees.items():
        deps = set()
        for n in ast.walk(tree):
            if isinstance(n, ast.ImportFrom) and n.module and n.level == 0:
                # `from fbcli.robot import layout` is fbcli.robot.layout; `from fbcli.robot import Robot`
                # is fbcli.robot (its __init__)
                deps |= {f"{n.module}.{a.name}" if f"{n.module}.{a.name}" in trees else n.module for a in n.names}
            elif isinstance(n, ast.Import):
                deps |= {a.name for a in n.names}
        graph[name] = {d for d in deps if d in trees and d != name}
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]    # the check checks
    graph = _module_graph()
    assert graph["taskdb.db"] and graph["fbcli.dialogue"] >= {"fbcli.meta", "fbcli.planning"}
    assert _cycles(graph) == []


ARCHITECTURE = ROOT / "docs" / "architecture.md"


def _section(title: str) -> str:
    text = ARCHITECTURE.read_text(encoding="utf-8")
    return text.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]


def _source_files() -> set[str]:
    return {str(p.relative_to(ROOT)) for p in _sources()}


def test_the_architecture_lists_every_module_once_with_one_line_each():
    listed = re.findall(r"^((?:fbcli|taskdb)/\S+\.py) +(\S.*)$", _section("Modules, one line each"), re.M)
    names = [path for path, _ in listed]
    assert len(names) == len(set(names)), [n for n in names if names.count(n) > 1]
    assert set(names) == _source_files(), (
        "docs/architecture.md, 'Modules, one line each': give each new module its line (path, then what it "
        "holds), drop the lines of modules that went",
        {"listed, not in the tree": sorted(set(names) - _source_files()),
         "in the tree, not listed": sorted(_source_files() - set(names))})


def test_every_file_and_module_the_architecture_names_exists():
    text = ARCHITECTURE.read_text(encoding="utf-8")
    missing = [p for p in set(re.findall(r"\b((?:fbcli|taskdb|tests|bench|scripts|docs|grammars)/[\w/.-]*\w)", text))
               if not (ROOT / p).exists() and not (ROOT / p).with_suffix(".py").exists()]
    modules = {".".join(Path(f).with_suffix("").parts).removesuffix(".__init__") for f in _source_files()}
    dotted = [m for m in set(re.findall(r"\b((?:fbcli|taskdb)\.[a-z_]+(?:\.[a-z_]+)*)", text))
              if not any(m == x or m.startswith(x + ".") for x in modules)]   # a module, or a name in one
    basenames = {p.name for d in ("fbcli", "taskdb", "tests", "bench", "scripts") for p in (ROOT / d).rglob("*.py")}
    bare = [b for b in set(re.findall(r"(?<![/\w.])([a-z_]+\.py)\b", text)) if b not in basenames]
    assert (missing, dotted, bare) == ([], [], [])


def test_the_import_table_of_the_architecture_names_every_part_the_test_checks():
    block = _section("Allowed imports")
    for part in (*BASE, *PURE, *CORE, *VIEWS, *FRONT):
        short = part.removeprefix("fbcli.").replace(".", "/")
        assert re.search(rf"(?<![\w/]){re.escape(part)}\b|(?<![\w/.]){re.escape(short)}\b", block), part


def test_every_module_has_its_place_in_the_import_table():
    unplaced = [name for name, _ in _modules() if name != "fbcli"
                and not any(_part(name, parts) for parts in (BASE, PURE, CORE, VIEWS, FRONT))]
    assert unplaced == []
