"""The grammar's table cache: one file per key, plain JSON (nothing in it can run code), checked before use.

File layout: MAGIC (names the format and its version), the 64-hex-digit key, the payload's
SHA-256 (64 hex digits), each on its own line, then the payload: the tables.py data as UTF-8
JSON. A file whose magic, key or hash does not match, or whose payload is not shaped as
tables.py makes it, reads as no cache (the caller rebuilds and rewrites it).
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import sys
import tempfile
from importlib.util import find_spec

from fbcli.private import private_dir

MAGIC = b"fbcli-grammar-json-2\n"
_CODE = ("grammar.py", "tables.py", "cache.py", "lalr.py", "lexer.py")   # what writes or reads the data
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


def _shaped(d) -> bool:
    """Whether `d` has the shape tables.py gives its data (types only; the hash vouches for the rest)."""
    if not isinstance(d, dict) or set(d) != {"terminals", "ignore", "start", "end", "states", "rules",
                                             "state_scanner", "scanners"}:
        return False
    n, k = len(d["states"]) if isinstance(d["states"], list) else -1, \
        len(d["scanners"]) if isinstance(d["scanners"], list) else -1
    return (isinstance(d["terminals"], list)
            and all(isinstance(t, list) and len(t) == 3 and isinstance(t[0], str) and t[1] in ("str", "re")
                    and isinstance(t[2], str) for t in d["terminals"])
            and _names(d["ignore"]) and _is_int(d["start"]) and _is_int(d["end"])
            and 0 <= d["start"] < n and 0 <= d["end"] < n
            and all(isinstance(x, str) for x in d["states"])
            and isinstance(d["rules"], list)
            and all(isinstance(r, list) and len(r) == 5 and isinstance(r[0], str) and _is_int(r[1]) and r[1] >= 0
                    and isinstance(r[2], str) and _NAME.match(r[2]) and isinstance(r[3], bool)
                    and (r[4] is None or (isinstance(r[4], list) and all(
                        isinstance(i, list) and len(i) == 2 and _is_int(i[0]) and isinstance(i[1], bool)
                        for i in r[4])))
                    for r in d["rules"])
            and isinstance(d["state_scanner"], list) and len(d["state_scanner"]) == n
            and all(_is_int(i) and 0 <= i < k for i in d["state_scanner"])
            and all(isinstance(x, str) for x in d["scanners"]))


def _tuples(rule: list) -> tuple:
    """A rule as tables.py made it (JSON has no tuples)."""
    o, size, name, expand1, include = rule
    return (o, size, name, expand1, None if include is None else tuple((i, b) for i, b in include))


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
    try:
        data = json.loads(bytes(payload).decode("utf-8"))
    except (ValueError, RecursionError):
        return None
    if not _shaped(data):
        return None
    data["terminals"] = [tuple(t) for t in data["terminals"]]
    data["rules"] = [_tuples(r) for r in data["rules"]]
    return data


def write(path: str, k: bytes, data: dict) -> bool:
    """Write `data` to `path` atomically (temp file + os.replace), private to the user (0600 in a 0700
    dir); False if the dir is not writable."""
    payload = json.dumps(data, separators=(",", ":"), ensure_ascii=False).encode("utf-8")
    head = MAGIC + k.hex().encode() + b"\n" + hashlib.sha256(payload).hexdigest().encode() + b"\n"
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
