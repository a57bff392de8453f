"""The grammar's table cache: one file per key, written atomically, checked before it is used.

File layout: MAGIC, the 32-byte key, the payload's CRC-32 (4 bytes, big-endian), the payload
(marshal of the tables.py data). Anything that does not check out reads as no cache.
"""
from __future__ import annotations

import hashlib
import marshal
import os
import sys
import tempfile
import zlib
from importlib.util import find_spec

MAGIC = b"fbcli-grammar-1\n"
_CODE = ("grammar.py", "tables.py", "cache.py", "lalr.py", "lexer.py")   # what writes or reads the data
_HEAD = len(MAGIC) + 32 + 4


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


def read(path: str, k: bytes) -> dict | None:
    """The data in `path` if it is complete, undamaged and made for key `k`; else None."""
    try:
        with open(path, "rb") as f:
            blob = f.read()
    except OSError:
        return None
    if len(blob) < _HEAD or blob[:len(MAGIC)] != MAGIC or blob[len(MAGIC):len(MAGIC) + 32] != k:
        return None
    payload = memoryview(blob)[_HEAD:]
    if zlib.crc32(payload) != int.from_bytes(blob[_HEAD - 4:_HEAD], "big"):
        return None
    try:
        data = marshal.loads(payload)
    except (EOFError, ValueError, TypeError):
        return None
    return data if isinstance(data, dict) else None


def write(path: str, k: bytes, data: dict) -> bool:
    """Write `data` to `path` atomically (temp file + os.replace); False if the dir is not writable."""
    payload = marshal.dumps(data)
    head = MAGIC + k + zlib.crc32(payload).to_bytes(4, "big")
    tmp = None
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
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
