"""What the speech tests share within one test run (tests/test_voice_*): one recogniser, one
decode per (fixture, condition), worker processes for the batches, a warm grammar cache for
fbcli subprocesses.

Nothing is kept between runs: every figure a test checks is decoded in the run that checks it.
FBCLI_TEST_VOICE_JOBS sets the decoding processes (default: up to 2, one per core; 1 = here).
"""
from __future__ import annotations

import atexit
import functools
import os
import shutil
from concurrent.futures import Future
from pathlib import Path
from typing import Any

from fbcli.language import parse
from fbcli.voice import evaluate

_ROWS: dict[tuple[str, str, str, bool], Any] = {}      # a decoded row, or the Future that will be one

# What test_voice_recognition.py decodes: the held part of each set in these conditions (out-of-
# grammar and in-grammar checks share them), and espeak-ng at 10 dB once more without the noise
# suppression. prefetch() starts them in the worker processes when the run begins.
HELD_RUNS = [(s, c) for s in ("espeak", "natural", "people") for c in ("clean", "white10", "babble10")] \
    + [("people", "white5")]
PLAIN_RUN = ("espeak", "white10")


@functools.cache
def recognizer():
    """The run's one Recognizer (generated grammar, from the content-keyed cache)."""
    from fbcli.voice.engine import open_recognizer
    rec = open_recognizer("en")
    atexit.register(rec.close)
    return rec


def _jobs() -> int:
    try:
        return max(1, int(os.environ.get("FBCLI_TEST_VOICE_JOBS", "")))
    except ValueError:
        return max(1, min(2, os.cpu_count() or 1))


@functools.cache
def _pool():
    pool = evaluate.decode_pool(_jobs())
    atexit.register(lambda: pool.shutdown(cancel_futures=True))
    return pool


def _submit(pairs, suppress_noise: bool) -> None:
    """Start decoding the pairs not yet decoded or under way (in the workers; here with one job)."""
    todo = [(fx, c) for fx, c in pairs if (fx.set, fx.file, c, suppress_noise) not in _ROWS]
    if not todo:
        return
    if _jobs() == 1 or len(todo) < 8:
        for (fx, c), row in zip(todo, evaluate.decode_many(todo, None, suppress_noise=suppress_noise)):
            _ROWS[(fx.set, fx.file, c, suppress_noise)] = row
        return
    for fx, c in todo:
        _ROWS[(fx.set, fx.file, c, suppress_noise)] = _pool().submit(
            evaluate.decode_job, (fx.set, fx.file, c, suppress_noise, ()))


def decoded(pairs: list[tuple[evaluate.Fixture, str]], *, suppress_noise: bool = True) -> list[dict]:
    """evaluate.decode rows for (fixture, condition) pairs, each decoded once per run."""
    _submit(pairs, suppress_noise)
    out = []
    for fx, c in pairs:
        k = (fx.set, fx.file, c, suppress_noise)
        if isinstance(_ROWS[k], Future):
            _ROWS[k] = _ROWS[k].result()
        out.append(_ROWS[k])
    return out


def _held_pairs(set_name: str, condition: str):
    return [(fx, condition) for fx in evaluate.fixtures(set_name) if fx.part == "held"]


def prefetch() -> None:
    """Start test_voice_recognition.py's decoding at once, in the worker processes, so that it runs
    beside the tests before it (conftest.py calls this when that module is in the run)."""
    if _jobs() == 1:
        return
    try:
        import pocketsphinx  # noqa: F401 - without the voice extra those tests skip
    except ImportError:
        return
    for s, c in HELD_RUNS:
        _submit(_held_pairs(s, c), True)
    _submit([(fx, c) for fx, c in _held_pairs(*PLAIN_RUN) if fx.in_grammar], False)


def held(set_name: str, condition: str) -> list[dict]:
    """The held-out part of a set (never used by the calibration) decoded in `condition`; [] when
    the set is not generated."""
    return decoded(_held_pairs(set_name, condition))


def fixture(set_name: str, file: str) -> evaluate.Fixture:
    return next(fx for fx in evaluate.fixtures(set_name) if fx.file == file)


def outcome(set_name: str, file: str, condition: str = "clean", holding: bool = False) -> tuple[str, str]:
    """(outcome, heard) of one fixture under the shipped calibration, as fbcli would decide it."""
    row = decoded([(fixture(set_name, file), condition)])[0]
    return evaluate.outcome_of(row, recognizer().calibration, parse, holding), row["heard"]


@functools.cache
def grammar_cache_home() -> str:
    """The run's XDG_CACHE_HOME for fbcli subprocesses (tests/cache_home.py: the parser's tables)
    with the speech grammar in it too (copied from this user's cache, built there once if need be;
    keyed by the grammar's content, so a warm cache answers exactly as a cold one)."""
    from cache_home import shared_cache_home
    from fbcli.voice.engine import compile_grammar
    from fbcli.voice.models import find_model
    home = shared_cache_home()
    voice = Path(home) / "fbcli" / "voice"
    voice.mkdir(parents=True, exist_ok=True)
    mine = compile_grammar(find_model("en"))      # this user's cache, as the run's recogniser reads it
    for f in (mine.jsgf_path, mine.fsg_path):      # copied: a cold build costs ~1 s of CPU
        shutil.copyfile(f, voice / Path(f).name)
    return home
