"""The grammar's table cache: one file per key, JSON and raw int arrays (nothing in it can run code),
checked before use.

File layout: MAGIC (names the format and its version), the 64-hex-digit key, the payload's SHA-256
(64 hex digits), each on its own line, then the payload: one line of UTF-8 JSON ({"data": the
tables.py data but its arrays, "arrays": [[name, typecode, length]]}, the typecode
tables.ARRAY_TYPE, the one definition) and the arrays' bytes, little-endian, one after another. A
file whose magic, key or hash does not match, whose lengths do not add up, or whose data is not
shaped as tables.py makes it, reads as no cache (the caller rebuilds and rewrites it). The arrays
are read with `array.frombytes`: a copy of bytes, no parsing, so a load costs a few ms.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import sys
from array import array
from importlib.util import find_spec

from fbcli.language.tables import ARRAY_TYPE
from fbcli.private import private_dir

MAGIC = b"fbcli-grammar-arrays-3\n"
_CODE = ("grammar.py", "tables.py", "cache.py", "lalr.py", "lexer.py", "dispatch.py")   # what writes or reads the data
_HEAD = len(MAGIC) + 65 + 65
_NAME = re.compile(r"[A-Za-z_$][A-Za-z0-9_$]*\Z")      # a terminal, rule or callback name


def _file_bytes(path: str | None) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read()
    except (OSError, TypeError):
        return b"?"


def key(text: str, use_regex: bool) -> bytes:
    """sha256 of the grammar, the code that makes and reads the tables, Lark, regex and Python."""
    h = hashlib.sha256(text.encode("utf-8"))
    here = os.path.dirname(os.path.abspath(__file__))
    for name in _CODE:
        h.update(b"\0" + name.encode() + b"\0" + _file_bytes(os.path.join(here, name)))
    lark_spec = find_spec("lark")                 # its __init__ holds __version__; not imported here
    h.update(b"\0lark\0" + _file_bytes(lark_spec.origin if lark_spec else None))
    if use_regex:
        import regex      # lazy: only for the key, and only when the grammar uses it
        h.update(b"\0regex\0" + regex.__version__.encode())
    h.update(f"\0{sys.implementation.cache_tag}\0{sys.version}\0{use_regex}".encode())
    return h.digest()


def path_for(cache_dir: str, k: bytes) -> str:
    return os.path.join(cache_dir, f"grammar-{k.hex()[:16]}.fbcache")


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _names(v) -> bool:
    return isinstance(v, list) and all(isinstance(x, str) and _NAME.match(x) for x in v)


_KEYS = {"terminals", "ignore", "start", "end", "symbols", "action_start", "action_symbol", "action_value",
         "rules", "branches", "branch_test", "tests", "state_scanner", "scanners"}
_ARRAYS = ("action_start", "action_symbol", "action_value")


def _ints(v, lo: int, hi: int) -> bool:
    """Whether `v` is a list of ints all in [lo, hi)."""
    return isinstance(v, list) and (not v or (set(map(type, v)) == {int} and lo <= min(v) and max(v) < hi))


def _alternations(v, n_branches: int) -> bool:
    return isinstance(v, list) and all(
        isinstance(a, list) and len(a) == 2 and _ints(a[0], 0, n_branches) and a[0] and _is_int(a[1]) for a in v)


def _scanner_shaped(sc, n_branches: int) -> bool:
    return (isinstance(sc, list) and len(sc) == 2 and _alternations(sc[0], n_branches) and isinstance(sc[1], dict)
            and all(_NAME.match(k) and _alternations(v, n_branches) for k, v in sc[1].items()))


def _rule_shaped(r) -> bool:
    return (isinstance(r, list) and len(r) == 5 and isinstance(r[0], str) and _is_int(r[1]) and r[1] >= 0
            and isinstance(r[2], str) and _NAME.match(r[2]) and isinstance(r[3], bool)
            and (r[4] is None or (isinstance(r[4], list) and all(
                isinstance(i, list) and len(i) == 2 and _is_int(i[0]) and isinstance(i[1], bool) for i in r[4]))))


def _shaped(d) -> bool:
    """Whether `d` has the shape tables.py gives its data (types and index ranges; the hash vouches for the rest).

    The action entries of a state are checked when lalr.py first decodes it (two arrays of
    ~140,000 ints: checking them all here would double the load).
    """
    if not isinstance(d, dict) or set(d) != _KEYS or not all(isinstance(d[a], array) for a in _ARRAYS):
        return False
    n = len(d["state_scanner"]) if isinstance(d["state_scanner"], list) else -1
    starts, syms, values = (d[a] for a in _ARRAYS)
    nb = len(d["branches"]) if isinstance(d["branches"], list) else -1
    nt = len(d["tests"]) if isinstance(d["tests"], list) else -1
    ns = len(d["scanners"]) if isinstance(d["scanners"], list) else -1
    nr = len(d["rules"]) if isinstance(d["rules"], list) else -1
    return (isinstance(d["terminals"], list)
            and all(isinstance(t, list) and len(t) == 3 and isinstance(t[0], str) and t[1] in ("str", "re")
                    and isinstance(t[2], str) for t in d["terminals"])
            and _names(d["ignore"]) and _is_int(d["start"]) and _is_int(d["end"])
            and 0 <= d["start"] < n and 0 <= d["end"] < n
            and isinstance(d["symbols"], list) and all(isinstance(x, str) for x in d["symbols"])
            and len(starts) == n + 1 and starts[0] == 0 and starts[-1] == len(syms) == len(values)
            and all(a <= b for a, b in zip(starts, starts[1:]))
            and nr >= 0 and all(_rule_shaped(r) for r in d["rules"])
            and nb >= 0 and all(isinstance(b, str) for b in d["branches"])
            and _ints(d["branch_test"], -1, nt) and len(d["branch_test"]) == nb
            and nt >= 0 and all(isinstance(t, list) and len(t) == 3 and isinstance(t[0], str) and _is_int(t[1])
                                and isinstance(t[2], str) for t in d["tests"])
            and _ints(d["state_scanner"], 0, ns)
            and ns >= 0 and all(_scanner_shaped(sc, nb) for sc in d["scanners"]))


def _tuples(rule: list) -> tuple:
    """A rule as tables.py made it (JSON has no tuples)."""
    o, size, name, expand1, include = rule
    return (o, size, name, expand1, None if include is None else tuple((i, b) for i, b in include))


def _unpack(blob: bytes, start: int) -> dict | None:
    """The data of the payload at blob[start:] (a JSON line, then the arrays' bytes); None if it
    does not add up."""
    nl = blob.find(b"\n", start)
    if nl < 0:
        return None
    try:
        head = json.loads(blob[start:nl].decode("utf-8"))
    except (ValueError, RecursionError):
        return None
    if not (isinstance(head, dict) and set(head) == {"data", "arrays"} and isinstance(head["data"], dict)
            and isinstance(head["arrays"], list)):
        return None
    data, pos = head["data"], nl + 1
    for spec in head["arrays"]:
        if not (isinstance(spec, list) and len(spec) == 3 and isinstance(spec[0], str) and spec[1] == ARRAY_TYPE
                and _is_int(spec[2]) and spec[2] >= 0 and spec[0] not in data):
            return None
        a = array(ARRAY_TYPE)
        end = pos + spec[2] * a.itemsize
        if end > len(blob):
            return None
        a.frombytes(memoryview(blob)[pos:end])
        if sys.byteorder != "little":
            a.byteswap()
        data[spec[0]], pos = a, end
    return data if pos == len(blob) else None


def _pack(data: dict) -> bytes:
    """`data` as a payload: its int arrays as bytes after one line of JSON holding the rest."""
    rest = {k: v for k, v in data.items() if not isinstance(v, array)}
    arrays = [(k, v) for k, v in data.items() if isinstance(v, array)]
    for k, v in arrays:
        if v.typecode != ARRAY_TYPE:
            raise ValueError(f"array {k} has typecode {v.typecode!r}, not {ARRAY_TYPE!r}")
    head = {"data": rest, "arrays": [[k, ARRAY_TYPE, len(v)] for k, v in arrays]}
    out = [json.dumps(head, separators=(",", ":"), ensure_ascii=False).encode("utf-8"), b"\n"]
    for _k, v in arrays:
        if sys.byteorder != "little":
            v = array(ARRAY_TYPE, v)
            v.byteswap()
        out.append(v.tobytes())
    return b"".join(out)


def read(path: str, k: bytes) -> dict | None:
    """The data in `path` if it is complete, undamaged, of this format and made for key `k`; else None."""
    try:
        with open(path, "rb") as f:
            blob = f.read()
    except OSError:
        return None
    head = MAGIC + k.hex().encode() + b"\n"
    if len(blob) < _HEAD or not blob.startswith(head):
        return None
    digest, payload = blob[len(head):_HEAD], memoryview(blob)[_HEAD:]
    if digest != hashlib.sha256(payload).hexdigest().encode() + b"\n":
        return None
    data = _unpack(blob, _HEAD)
    if data is None or not _shaped(data):
        return None
    data["terminals"] = [tuple(t) for t in data["terminals"]]
    data["rules"] = [_tuples(r) for r in data["rules"]]
    return data


def canonical(data: dict) -> dict:
    """`data` (as tables.py makes it) numbered in an order of its own, whatever order Lark's sets
    came in: states breadth-first from the start state, each state's actions by symbol name;
    symbols by name; scanners, branches and tests in the order those states first use them (a
    scanner's 'unless' checks by terminal name). The same grammar gives the same tables, and the
    same cache file, in every process (Lark numbers its LALR states, symbols and lexer states as
    its sets iterate, which PYTHONHASHSEED changes). The parse is the same: only numbers change."""
    symbols, starts = data["symbols"], data["action_start"]
    syms, values = data["action_symbol"], data["action_value"]

    def entries(s: int) -> list[tuple[str, int]]:
        return sorted((symbols[syms[j]], values[j]) for j in range(starts[s], starts[s + 1]))

    order, state = [data["start"]], {data["start"]: 0}
    for s in order:                                  # breadth-first: `order` grows as states are found
        for _name, v in entries(s):
            if v >= 0 and v not in state:
                state[v] = len(order)
                order.append(v)
    for s in range(len(starts) - 1):                 # none is unreachable in an LALR table; kept if one were
        if s not in state:
            state[s] = len(order)
            order.append(s)
    names = sorted(symbols)
    symbol = {name: i for i, name in enumerate(names)}
    new_starts, new_syms, new_values = array(ARRAY_TYPE, [0]), array(ARRAY_TYPE), array(ARRAY_TYPE)
    for s in order:
        for name, v in entries(s):
            new_syms.append(symbol[name])
            new_values.append(state[v] if v >= 0 else v)
        new_starts.append(len(new_syms))

    scanner, branch, test = {}, {}, {}               # old index -> new, in order of first use

    def number(table: dict, old: int) -> int:
        return table.setdefault(old, len(table))

    def alternations(alts: list) -> list:
        return [[[number(branch, b) for b in ids], flags] for ids, flags in alts]

    state_scanner = [number(scanner, data["state_scanner"][s]) for s in order]
    old_scanners = {new: data["scanners"][old] for old, new in scanner.items()}
    scanners = []
    for i in range(len(old_scanners)):
        alts, unless = old_scanners[i]
        scanners.append([alternations(alts), {t: alternations(unless[t]) for t in sorted(unless)}])
    for b in range(len(data["branches"])):           # a branch no scanner uses (none does): kept, last
        number(branch, b)
    by_new = sorted(branch, key=branch.get)
    branch_test = [-1 if data["branch_test"][b] < 0 else number(test, data["branch_test"][b]) for b in by_new]
    for t in range(len(data["tests"])):
        number(test, t)
    return {**data, "start": state[data["start"]], "end": state[data["end"]], "symbols": names,
            "action_start": new_starts, "action_symbol": new_syms, "action_value": new_values,
            "state_scanner": state_scanner, "scanners": scanners,
            "branches": [data["branches"][b] for b in by_new], "branch_test": branch_test,
            "tests": [data["tests"][t] for t in sorted(test, key=test.get)]}


def write(path: str, k: bytes, data: dict) -> bool:
    """Write `data` (JSON-able values and int arrays) to `path` atomically (temp file + os.replace),
    private to the user (0600 in a 0700 dir); False if the dir is not writable. The grammar's
    tables are written as `canonical` numbers them (the same file from every process)."""
    payload = _pack(data)
    head = MAGIC + k.hex().encode() + b"\n" + hashlib.sha256(payload).hexdigest().encode() + b"\n"
    import tempfile      # lazy: ~8 ms of imports, only when a cold build writes the file
    tmp = None
    try:
        private_dir(os.path.dirname(path))
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".grammar-", suffix=".tmp")
        with os.fdopen(fd, "wb") as f:
            f.write(head)
            f.write(payload)
        os.replace(tmp, path)
        return True
    except OSError:
        if tmp:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        return False
