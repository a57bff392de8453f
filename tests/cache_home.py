"""One XDG cache home for the fbcli processes the tests start.

Each test gives its fbcli its own data and config directories, but a cache home of its own made
every process build the grammar's tables cold (seconds each, tens of seconds under load) instead
of reading them (~0.1 s). The tables depend only on the grammar and the code that makes them
(fbcli/language/cache.py's key), so one copy serves the whole run: copied from this user's cache
when it holds the current tables, else built once. Tests of the cache itself use their own
directory.
"""
from __future__ import annotations

import atexit
import os
import shutil
import tempfile

from fbcli.language import Parser, cache, grammar

_HOME: list[str] = []          # this test process's cache home, made on first use


def shared_cache_home() -> str:
    """The XDG_CACHE_HOME for an fbcli subprocess: its `fbcli/` holds the current grammar tables."""
    if not _HOME:
        home = tempfile.mkdtemp(prefix="fbcli-test-cache-")
        atexit.register(shutil.rmtree, home, True)
        key = cache.key(grammar.grammar_text(), grammar.HAVE_REGEX)
        mine, theirs = cache.path_for(grammar.default_cache_dir(), key), cache.path_for(os.path.join(home, "fbcli"), key)
        if not os.path.isfile(mine):
            Parser()                        # builds this user's cache, as any in-process Parser() would
        if os.path.isfile(mine):
            os.makedirs(os.path.dirname(theirs), mode=0o700)
            shutil.copyfile(mine, theirs)
        else:                               # this user's cache is not writable: build into the copy
            Parser(cache_dir=os.path.dirname(theirs))
        _HOME.append(home)
    return _HOME[0]
