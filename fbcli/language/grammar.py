"""Load grammars/spanish_english.lark (importlib.resources) as an LALR parser, tables cached on disk.

A cold build runs Lark once (tables.py) and keeps what the parser needs in the user cache dir
(cache.py); later loads read that file and parse with lalr.py and lexer.py, without Lark.
"""
from __future__ import annotations

import os
import sys
from importlib.util import find_spec

from fbcli.language import cache
from fbcli.language.lalr import InteractiveParser, LalrParser
from fbcli.language.dispatch import Dispatch, Pieces
from fbcli.language.lexer import ContextualLexer, Scanner

GRAMMAR_PACKAGE = "grammars"
GRAMMAR_FILE = "spanish_english.lark"

try:  # the `regex` module matches the big per-state word alternations several times faster than `re`
    import regex as _compiler
    HAVE_REGEX = True
except ImportError:  # pragma: no cover - regex is a runtime dependency; stay correct without it
    import re as _compiler
    HAVE_REGEX = False


def grammar_text() -> str:
    """The grammar's source, read from the installed `grammars` package.

    Straight from the package's directory when it has one (importlib.resources costs a few ms
    of imports on first use); through importlib.resources otherwise (e.g. a zip).
    """
    spec = find_spec(GRAMMAR_PACKAGE)
    for where in (spec.submodule_search_locations or ()) if spec else ():
        try:
            with open(os.path.join(where, GRAMMAR_FILE), encoding="utf-8") as f:
                return f.read()
        except OSError:
            pass
    from importlib import resources      # lazy: a few ms of imports, only for a zipped install
    return resources.files(GRAMMAR_PACKAGE).joinpath(GRAMMAR_FILE).read_text(encoding="utf-8")


def default_cache_dir() -> str:
    """$XDG_CACHE_HOME/fbcli (or the platform's user cache dir)."""
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and os.path.isabs(xdg):
        return os.path.join(xdg, "fbcli")
    if sys.platform.startswith("linux"):
        return os.path.join(os.path.expanduser("~"), ".cache", "fbcli")
    import platformdirs                  # lazy: not needed on Linux (the fast path above)
    return platformdirs.user_cache_dir("fbcli")


def _scanner(spec: list, pieces: Pieces) -> Scanner:
    """A state's Scanner from its cached spec (see tables.py); it compiles what a match needs, when it does."""
    alternations, unless = spec
    return Scanner([Dispatch(pieces, ids, flags) for ids, flags in alternations],
                   {name: [Dispatch(pieces, ids, flags) for ids, flags in alts] for name, alts in unless.items()})


class Grammar:
    """The loaded grammar: `parse_interactive(text)`, and `terminals` as (name, kind, pattern)."""

    def __init__(self, data: dict, transformer):
        self.terminals = [tuple(t) for t in data["terminals"]]
        actions = (data["symbols"], data["action_start"], data["action_symbol"], data["action_value"])
        self._parser = LalrParser(actions, data["rules"], data["start"], data["end"], transformer)
        self._pieces = Pieces(data["branches"], data["branch_test"], data["tests"], _compiler.compile)
        specs = data["scanners"]
        self._lexer = ContextualLexer(data["state_scanner"], lambda i: _scanner(specs[i], self._pieces),
                                      frozenset(data["ignore"]))
        self._lexer.scanner(self._parser.start)       # every parse needs it; a bad spec fails here

    @property
    def compiled_scanners(self) -> int:
        """How many of the lexer's alternations are compiled (each per first character, on first use)."""
        return self._pieces.compiled

    @property
    def lalr(self) -> LalrParser:
        """The LALR tables and driver (the fallback walks them without building anything)."""
        return self._parser

    def parse_interactive(self, text: str) -> InteractiveParser:
        return InteractiveParser(self._parser, self._lexer, text)


def build(transformer, cache_dir: str | None = None, strict: bool = False, use_cache: bool = True,
          text: str | None = None) -> Grammar:
    """The grammar (default: the packaged one) with `transformer`'s methods as its rules' callbacks.

    With `use_cache`, the tables are read from `cache_dir` (default: the user cache dir), from a
    file named from a hash of the grammar, this code and the versions; a missing, stale or
    damaged file means a cold build that rewrites it, and an unwritable dir only means no cache.
    `strict=True` always builds cold and makes Lark refuse any LALR conflict or terminal collision.
    """
    text = grammar_text() if text is None else text
    path = None
    if use_cache and not strict:
        key = cache.key(text, HAVE_REGEX)
        path = cache.path_for(cache_dir or default_cache_dir(), key)
        data = cache.read(path, key)
        if data is not None:
            try:
                return Grammar(data, transformer)
            except Exception:       # a file that passed its checks but is not what this code reads
                pass
    from fbcli.language import tables      # lazy: it imports Lark, on a cache miss only
    data = cache.canonical(tables.from_lark(text, strict=strict, use_regex=HAVE_REGEX))   # alike in every process
    if path is not None:
        cache.write(path, key, data)
    return Grammar(data, transformer)
