"""The fixture sets, their noisy versions and what the recogniser makes of them (bench, calibration, tests).

Sets (scripts/make_voice_fixtures.py): "espeak", "natural", "people", each a manifest.tsv
with a `part` column, "calib" or "held". Conditions: "clean", "white<dB>", "babble<dB>".
Noise is seeded per (condition, file), so one recording is the same whatever else is run;
babble is a mix of four other recordings of the same set.
"""
from __future__ import annotations

import csv
import functools
import json
import multiprocessing
import zlib
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from fbcli.errors import ParseError
from fbcli.language import parse
from fbcli.voice import audio
from fbcli.voice.confidence import Evidence, is_risky
from fbcli.voice.engine import open_recognizer

DATA = Path(__file__).resolve().parent.parent.parent / "tests" / "data" / "voice"
SETS = ("espeak", "natural", "people")
CONDITIONS = ("clean", "white20", "white10", "white5", "babble20", "babble10", "babble5")


@dataclass(frozen=True)
class Fixture:
    set: str
    file: str
    utterance: str
    expected: Any        # dict subset of the intent's JSON, or "REJECT"
    voice: str
    part: str

    @property
    def path(self) -> Path:
        return set_dir(self.set) / self.file

    @property
    def in_grammar(self) -> bool:
        return self.expected != "REJECT"


def set_dir(name: str) -> Path:
    return DATA if name == "espeak" else DATA / name


def fixtures(name: str) -> list[Fixture]:
    """The set's manifest ([] when the set was not generated)."""
    path = set_dir(name) / "manifest.tsv"
    if not path.exists():
        return []
    with open(path, encoding="utf-8") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return [Fixture(name, r["file"], r["utterance"], r["expected"] if r["expected"] == "REJECT"
                    else json.loads(r["expected"]), r["voice"], r.get("part") or "calib") for r in rows]


@functools.lru_cache(maxsize=8)
def _fixtures_of(name: str) -> tuple[Fixture, ...]:
    return tuple(fixtures(name))


def noisy(fx: Fixture, condition: str, others: list[Fixture]):
    """The fixture's audio in `condition` (an fbcli.voice.audio.Audio)."""
    a = audio.load(fx.path)
    if condition == "clean":
        return a
    rng = np.random.default_rng(zlib.crc32(f"{condition}/{fx.set}/{fx.file}".encode()))
    if condition.startswith("white"):
        return audio.add_white_noise(a, float(condition[5:]), rng)
    if condition.startswith("babble"):
        pool = [o for o in others if o.file != fx.file]
        picks = rng.choice(len(pool), size=min(8, len(pool)), replace=False)
        return audio.add_babble(a, float(condition[6:]), [audio.load(pool[int(i)].path) for i in picks], rng)
    raise ValueError(f"unknown condition {condition!r}")


def matches(expected: Any, intent: dict | None) -> bool:
    return isinstance(expected, dict) and intent is not None and all(intent.get(k) == v for k, v in expected.items())


def intent_of(heard: str, parse) -> dict | None:
    """The JSON of what `parse` makes of a hypothesis (None: empty or refused)."""
    try:
        return parse(heard).to_json() if heard else None
    except ParseError:
        return None


def decode(recognizer, fx: Fixture, condition: str, others: list[Fixture], parse) -> dict:
    """One fixture through the recogniser: heard, its intent, the evidence, SNR, timings."""
    r = recognizer.recognise(noisy(fx, condition, others))
    intent = intent_of(r.heard, parse)
    e = r.evidence
    return {"set": fx.set, "file": fx.file, "condition": condition, "part": fx.part,
            "in_grammar": fx.in_grammar, "heard": r.heard, "intent": intent,
            "right": matches(fx.expected, intent), "truncated": r.truncated,
            "evidence": None if e is None else [e.ratio, e.phone_error, e.word_ratio_min,
                                                e.frames_per_phone, e.uncovered, e.log_phones],
            "snr_db": r.snr_db if np.isfinite(r.snr_db) else 99.0,
            "decode_seconds": r.decode_seconds, "audio_seconds": r.audio_seconds}


# In a decoding worker process (decode_pool): its recognisers, by (suppress_noise, settings). Worker state only.
_WORKER: dict[tuple, Any] = {}


def decode_job(job: tuple[str, str, str, bool, tuple]) -> dict:
    """One (set, file, condition, suppress_noise, settings' items) decoded in this process (its
    recogniser made once)."""
    set_name, file, condition, suppress, settings = job
    rec = _WORKER.get((suppress, settings))
    if rec is None:
        rec = _WORKER[suppress, settings] = open_recognizer("en", suppress_noise=suppress, settings=dict(settings))
    fxs = list(_fixtures_of(set_name))
    return decode(rec, next(f for f in fxs if f.file == file), condition, fxs, parse)


def decode_pool(jobs: int) -> Executor:
    """Worker processes for `decode_many` (each keeps one recogniser for all it decodes)."""
    return ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"))


def decode_many(todo: Sequence[tuple[Fixture, str]], pool: Executor | None = None, *,
                suppress_noise: bool = True, settings: dict | None = None) -> Iterable[dict]:
    """Decode (fixture, condition) pairs, in order: in `pool`'s processes, or here when there is none;
    `settings`: pocketsphinx options over decoder.DECODER_SETTINGS and front-end options
    (denoise.FrontEnd's fields)."""
    items = tuple(sorted((settings or {}).items()))
    jobs = [(fx.set, fx.file, c, suppress_noise, items) for fx, c in todo]
    if pool is None:
        return map(decode_job, jobs)
    return pool.map(decode_job, jobs, chunksize=max(1, min(4, len(jobs) // 8)))


def outcome_of(row: dict, calibration, parse, holding: bool = False) -> str:
    """act / confirm / refuse for a decoded row under `calibration` (fbcli.voice.understand's rules)."""
    if not row["heard"] or row["evidence"] is None or row["intent"] is None or row["truncated"]:
        return "refuse"
    try:
        intent = parse(row["heard"])
    except ParseError:              # the parser of today refuses what an older one took: refused, as understand does
        return "refuse"
    e = Evidence(*row["evidence"], snr_db=row["snr_db"])
    return calibration.decide(calibration.confidence(e), row["snr_db"], is_risky(intent, holding))


def tally(rows: Iterable[dict], calibration, parse) -> dict[str, int]:
    """Counts of act-right, act-wrong, confirm(-right), refuse over decoded rows."""
    t = dict.fromkeys(("n", "act_right", "act_wrong", "confirm", "confirm_right", "refuse"), 0)
    for row in rows:
        t["n"] += 1
        o = outcome_of(row, calibration, parse)
        if o == "act":
            t["act_right" if row["right"] else "act_wrong"] += 1
        elif o == "confirm":
            t["confirm"] += 1
            t["confirm_right"] += row["right"]
        else:
            t["refuse"] += 1
    return t
