"""Load grammars/spanish_english.lark (importlib.resources) into a Lark LALR parser, with a disk cache."""
from __future__ import annotations

import hashlib
import os
import sys
from importlib import resources

import lark

GRAMMAR_PACKAGE = "grammars"
GRAMMAR_FILE = "spanish_english.lark"

try:  # the `regex` module matches the big per-state word alternations several times faster than `re`
    import regex as _regex  # noqa: F401
    HAVE_REGEX = True
except ImportError:  # pragma: no cover - regex is a runtime dependency; stay correct without it
    HAVE_REGEX = False


def grammar_text() -> str:
    """The grammar's source, read from the installed `grammars` package."""
    return resources.files(GRAMMAR_PACKAGE).joinpath(GRAMMAR_FILE).read_text(encoding="utf-8")


def default_cache_dir() -> str:
    """$XDG_CACHE_HOME/fbcli (or the platform's user cache dir)."""
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and os.path.isabs(xdg):
        return os.path.join(xdg, "fbcli")
    if sys.platform.startswith("linux"):
        return os.path.join(os.path.expanduser("~"), ".cache", "fbcli")
    import platformdirs
    return platformdirs.user_cache_dir("fbcli")


def _cache_file(cache_dir: str, text: str) -> str:
    key = f"{text}\0{lark.__version__}\0{sys.version_info[:2]}\0{HAVE_REGEX}".encode("utf-8")
    return os.path.join(cache_dir, f"grammar-{hashlib.sha256(key).hexdigest()[:16]}.lark-cache")


def build(transformer, cache_dir: str | None = None, strict: bool = False, use_cache: bool = True) -> lark.Lark:
    """The grammar as a Lark LALR parser with the contextual lexer, `transformer` applied inline.

    With `use_cache`, Lark keeps its tables in `cache_dir` (default: the user cache dir) in a file
    named from a hash of the grammar and the versions, and loads them from there next time. Lark
    checks the file's own hash and rebuilds a stale or damaged file; an unwritable dir only means
    no cache. `strict=True` makes Lark refuse any LALR conflict or terminal collision (interegular).
    """
    text = grammar_text()
    options = dict(parser="lalr", lexer="contextual", transformer=transformer, strict=strict,
                   regex=HAVE_REGEX, maybe_placeholders=False)
    if not use_cache or strict:
        return lark.Lark(text, **options)
    path = _cache_file(cache_dir or default_cache_dir(), text)
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
    except OSError:
        return lark.Lark(text, **options)
    return lark.Lark(text, cache=path, **options)   # Lark ignores a failed write
