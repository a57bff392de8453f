"""The grammar cache's format 3 (fbcli/language/cache.py, tables.py): a JSON line and raw int arrays,
scanners as indices into shared branches (dispatch.Pieces), nothing compiled at load."""
from __future__ import annotations

import ast
import hashlib
import json
from array import array
from pathlib import Path

import pytest

from fbcli.language import cache, grammar, tables
from fbcli.language.dispatch import Dispatch, Pieces
from test_grammar_cache import _small_parses as _parses     # one helper for both files

SMALL = r"""
start: cmd+
cmd: "go" NAME? | "stop" | "Go" "home"i
NAME: /[a-z]+/
%import common.WS
%ignore WS
"""


@pytest.fixture()
def small(tmp_path):
    """(the cache file of SMALL after a cold build, its key)."""
    k = cache.key(SMALL, grammar.HAVE_REGEX)
    grammar.build(None, cache_dir=str(tmp_path), text=SMALL)
    return Path(cache.path_for(str(tmp_path), k)), k


def _rewrite(f: Path, k: bytes, change) -> None:
    """Rewrite the file's data through `change(data)`, with a valid hash (a forged file)."""
    data = cache.read(str(f), k)
    change(data)
    payload = cache._pack(data)
    f.write_bytes(cache.MAGIC + k.hex().encode() + b"\n" + hashlib.sha256(payload).hexdigest().encode() + b"\n"
                  + payload)


def test_the_table_is_int_arrays_and_reads_back_as_written(small):
    f, k = small
    data = cache.read(str(f), k)
    for name in ("action_start", "action_symbol", "action_value"):
        assert isinstance(data[name], array) and data[name].typecode == tables.ARRAY_TYPE
    assert len(data["action_start"]) == len(data["state_scanner"]) + 1
    again = f.parent / "again.fbcache"
    assert cache.write(str(again), k, data)
    assert cache.read(str(again), k) == data


def test_a_cached_load_compiles_nothing_until_a_parse(small, tmp_path):
    f, _k = small
    g = grammar.build(None, cache_dir=str(tmp_path), text=SMALL)
    assert g.compiled_scanners == 0
    assert _parses(g, "go home stop") and not _parses(g, "home")
    n = g.compiled_scanners
    assert n > 0
    assert _parses(g, "go home stop") and g.compiled_scanners == n       # compiled once, kept


def test_the_cache_takes_the_arrays_typecode_from_tables_py_alone(small):
    f, _k = small
    blob = f.read_bytes()
    head = json.loads(blob[cache._HEAD:blob.index(b"\n", cache._HEAD)])
    assert {t for _name, t, _n in head["arrays"]} == {tables.ARRAY_TYPE}
    assert cache.ARRAY_TYPE is tables.ARRAY_TYPE
    # no typecode of its own: array(...) and the typecode checks name ARRAY_TYPE, never a literal
    tree = ast.parse(Path(cache.__file__).read_text(encoding="utf-8"))
    typecodes = set("bBuhHiIlLqQfd")
    literals = [(n.lineno, n.value) for n in ast.walk(tree)
                if isinstance(n, ast.Constant) and isinstance(n.value, str) and n.value in typecodes]
    assert not literals, literals


@pytest.mark.parametrize("how", ["short-array", "long-array", "wrong-typecode", "array-in-data"])
def test_arrays_that_do_not_add_up_are_not_read(small, how):
    f, k = small
    blob = f.read_bytes()
    head_end = blob.index(b"\n", cache._HEAD)
    head = json.loads(blob[cache._HEAD:head_end])
    arrays = blob[head_end + 1:]
    if how == "short-array":
        arrays = arrays[:-4]
    elif how == "long-array":
        arrays += b"\0\0\0\0"
    elif how == "wrong-typecode":
        head["arrays"][0][1] = "d"
    else:
        head["data"][head["arrays"][0][0]] = [0]
    payload = json.dumps(head).encode() + b"\n" + arrays
    f.write_bytes(cache.MAGIC + k.hex().encode() + b"\n" + hashlib.sha256(payload).hexdigest().encode() + b"\n"
                  + payload)
    assert cache.read(str(f), k) is None


def test_a_forged_table_out_of_range_stops_the_parse_cleanly(small, tmp_path):
    """A file forged with a valid hash whose actions point nowhere: the state has no way on, the
    parse fails as an utterance out of the grammar does (no IndexError, nothing run)."""
    f, k = small

    def point_nowhere(data):
        first = data["action_start"][data["start"]]          # the start state's first entries
        data["action_symbol"][first] = 10 ** 6
        data["action_value"][first + 1] = 10 ** 6
    _rewrite(f, k, point_nowhere)
    g = grammar.build(None, cache_dir=str(tmp_path), text=SMALL)
    assert not _parses(g, "go home")
    assert g.lalr.terminals_of(g.lalr.start) == []


def test_scanner_indices_out_of_range_are_not_read(small):
    f, k = small
    _rewrite(f, k, lambda data: data["scanners"][0][0][0][0].append(len(data["branches"])))
    assert cache.read(str(f), k) is None


def test_pieces_keep_a_branch_once_and_its_ascii_answers_are_the_tests():
    import re
    pieces = Pieces([], [], [], re.compile)
    a = pieces.add(re.compile("(?P<GO>(?i:go))|(?P<NAME>[a-z]+)|(?P<N>\\d+)"))
    b = pieces.add(re.compile("(?P<NAME>[a-z]+)|(?P<STOP>stop)"))
    assert a[0][1] == b[0][0] and len(pieces.branches) == 4              # NAME is kept once
    for pattern, flags, ascii_ in pieces.tests:
        test = re.compile(pattern, flags)
        assert ascii_ == "".join(c for c in map(chr, range(128)) if test.fullmatch(c))
    d = Dispatch(pieces, *a)
    assert pieces.compiled == 0                                          # nothing until asked
    assert d.pattern("G").pattern == "(?P<GO>(?i:go))"
    assert d.pattern("g").pattern == "(?P<GO>(?i:go))|(?P<NAME>[a-z]+)"
    assert d.pattern("7").pattern == "(?P<N>\\d+)" and d.pattern("-") is None
    assert d.pattern("é") is None and d.pattern("٣").pattern == "(?P<N>\\d+)"     # beyond ASCII: the test itself
    assert Dispatch(pieces, *b).pattern("s").pattern == "(?P<NAME>[a-z]+)|(?P<STOP>stop)"
    same = Dispatch(pieces, *a)
    assert same.whole is d.whole                                         # one compile for both


def _renumbered(data: dict, rng) -> dict:
    """`data` with its states, symbols, scanners, branches and tests numbered in a random order and
    each state's actions shuffled: the tables Lark makes in another process (its sets iterate in
    another order), as far as they differ."""
    n, syms, vals, starts = len(data["state_scanner"]), data["action_symbol"], data["action_value"], data["action_start"]
    state = dict(enumerate(rng.permutation(n).tolist()))
    symbol = dict(enumerate(rng.permutation(len(data["symbols"])).tolist()))
    scanner = dict(enumerate(rng.permutation(len(data["scanners"])).tolist()))
    branch = dict(enumerate(rng.permutation(len(data["branches"])).tolist()))
    test = dict(enumerate(rng.permutation(len(data["tests"])).tolist()))

    def inverse(m: dict) -> list:
        out = [0] * len(m)
        for old, new in m.items():
            out[new] = old
        return out

    new_starts, new_syms, new_vals = array(tables.ARRAY_TYPE, [0]), array(tables.ARRAY_TYPE), array(tables.ARRAY_TYPE)
    for old in inverse(state):
        entries = [(symbol[syms[j]], state[vals[j]] if vals[j] >= 0 else vals[j]) for j in range(starts[old], starts[old + 1])]
        for i in rng.permutation(len(entries)).tolist():
            new_syms.append(entries[i][0])
            new_vals.append(entries[i][1])
        new_starts.append(len(new_syms))

    def alternations(alts):
        return [[[branch[b] for b in ids], flags] for ids, flags in alts]
    scanners = []
    for old in inverse(scanner):
        alts, unless = data["scanners"][old]
        names = list(unless)
        scanners.append([alternations(alts), {t: alternations(unless[t]) for t in rng.permutation(names).tolist()}])
    return {**data, "start": state[data["start"]], "end": state[data["end"]],
            "symbols": [data["symbols"][i] for i in inverse(symbol)],
            "action_start": new_starts, "action_symbol": new_syms, "action_value": new_vals,
            "state_scanner": [scanner[data["state_scanner"][old]] for old in inverse(state)], "scanners": scanners,
            "branches": [data["branches"][b] for b in inverse(branch)],
            "branch_test": [test[data["branch_test"][b]] if data["branch_test"][b] >= 0 else -1 for b in inverse(branch)],
            "tests": [data["tests"][t] for t in inverse(test)]}


def test_tables_numbered_in_any_order_are_written_as_the_same_file_and_parse_the_same(small, tmp_path):
    import numpy as np
    f, k = small
    data = cache.read(str(f), k)
    assert cache._pack(cache.canonical(data)) == cache._pack(data)          # written canonical: a fixed point
    for seed in range(5):
        other = _renumbered(data, np.random.default_rng(seed))
        assert cache._pack(other) != cache._pack(data)                   # another numbering indeed
        path = tmp_path / f"other{seed}.fbcache"
        assert cache.write(str(path), k, cache.canonical(other))
        assert path.read_bytes() == f.read_bytes()
        g = grammar.Grammar(other, None)                                # the renumbered tables parse alike
        for text in ("go home stop", "go x go", "Go HOME", "home", "go go go y", "stop stop"):
            assert _parses(g, text) == _parses(grammar.build(None, cache_dir=str(tmp_path), text=SMALL), text)


_COLD_BUILD = ("import sys\nfrom fbcli.language import grammar\n"
               "grammar.build(None, cache_dir=sys.argv[1])\n")


@pytest.mark.slow
def test_cold_builds_under_different_hash_seeds_write_the_same_cache_file(tmp_path):
    import os
    import subprocess
    import sys
    files = []
    for seed in ("1", "2"):
        d = tmp_path / seed
        env = {**os.environ, "PYTHONHASHSEED": seed}
        subprocess.run([sys.executable, "-c", _COLD_BUILD, str(d)], env=env, check=True, timeout=600)
        files.append(sorted(d.glob("grammar-*.fbcache")))
    assert len(files[0]) == 1 and [p.name for p in files[0]] == [p.name for p in files[1]]     # one key
    assert files[0][0].read_bytes() == files[1][0].read_bytes()
