#!/usr/bin/env python3
"""Fit the voice confidence on the calibration part of the fixtures; write fbcli/voice/calibration.py.

    .venv/bin/python scripts/calibrate_voice.py [--jobs 2] [--decode-only] [--all] [--held-only | --calib-only]
                                                [--set option=value ...]

Decodes every fixture set (fbcli/voice/evaluate.py) in every condition (clean; white and
babble noise at 20, 10, 5 dB SNR; see CONDITIONS; `--calib-only`: the calibration part only, so the
held part is not decoded until it is reported on) — caching each decoded row in tests/data/voice/.cache/decoded.jsonl (keyed
by the recogniser's source, the grammar and the file), then fits the logistic on rows of the
calibration part only, those that could be acted on (a complete hypothesis the parser takes;
label: it has the right intent; out-of-grammar rows are 0),
and sets per SNR band: act = just above every wrong or out-of-grammar row of that band in the
calibration part (logit + ACT_MARGIN), act_risky = ACT_RISKY_MARGIN above that, confirm =
the confidence below which the band's right rows are rare (CONFIRM_QUANTILE), capped at act.
"""
from __future__ import annotations

import functools
import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fbcli.voice import evaluate  # noqa: E402

CACHE = evaluate.DATA / ".cache" / "decoded.jsonl"
# bands of the estimated SNR (denoise.estimate_snr_db): 5 dB fixtures come out at ~6-9, 10 dB at ~11-14, 20 dB at ~20-24
SNR_BANDS = (9.0, 17.0, 30.0, math.inf)
# The conditions calibrated on: every one the safety target covers (>= 10 dB). The 5 dB ones land
# under 9 dB of estimated SNR, a band left without rows: it never acts (MIN_BAND_ROWS). `--all`
# decodes the seven of evaluate.CONDITIONS. (Calibrated without the 20 dB ones, the 17-30 dB band —
# babble 10 dB rows — acted on a held white 20 dB "to the left a bit" heard as "... a pinch".)
CONDITIONS = ("clean", "white20", "white10", "babble20", "babble10")
MIN_BAND_ROWS = 40         # a band with fewer calibration rows never acts (act 1.0): confirm at best
ACT_MARGIN = 0.75          # logit units above the most confident wrong / out-of-grammar row
ACT_RISKY_MARGIN = 1.5     # further, for far / fast / while-holding intents
CONFIRM_QUANTILE = 0.01    # the band's right rows below the confirm threshold


# Front-end fields added after rows were cached, with the value that decodes as before: left out of the
# key at that value, so the rows decoded before the field existed stay valid.
KEYED_FROM_DEFAULT = {"comfort_ref": "input"}


def code_key(settings: dict | None = None) -> str:
    """What decoding a fixture depends on: the decoder's settings (`settings` over DECODER_SETTINGS),
    the front end (denoise.FrontEnd with the `settings` named after its fields), the evidence
    version, and the FSG."""
    from dataclasses import asdict

    from fbcli.voice import decoder
    from fbcli.voice.denoise import FrontEnd
    from fbcli.voice.engine import compile_grammar
    from fbcli.voice.models import find_model
    front, options = FrontEnd.split(settings)
    fields = {k: v for k, v in asdict(front).items() if k not in KEYED_FROM_DEFAULT or KEYED_FROM_DEFAULT[k] != v}
    model = find_model("en")
    options.setdefault("noise_prime", decoder.NOISE_PRIME)       # the shipped values keyed as if named
    for k, v in decoder.NOISY_SETTINGS.items():
        options.setdefault(f"noisy_{k}", v)
    mllr = options.pop("mllr", model.mllr)            # keyed by its content, not its path
    denoised = options.pop("mllr_denoised", model.mllr_denoised)
    if not mllr:
        options.pop("mllr_noisy", None)
    h = hashlib.sha256(json.dumps([{**decoder.DECODER_SETTINGS, **options}, decoder.EVIDENCE_VERSION, fields],
                                  sort_keys=True).encode())
    h.update(Path(compile_grammar(model).fsg_path).read_bytes())
    if mllr:
        h.update(b"mllr" + Path(mllr).read_bytes())
    if denoised:                                      # absent: the key as before there was one
        h.update(b"mllr_denoised" + Path(denoised).read_bytes())
    return h.hexdigest()[:16]


def _row_key(key: str, fx, condition: str) -> str:
    return f"{key}/{fx.set}/{fx.file}/{condition}/{hashlib.sha1(fx.path.read_bytes()).hexdigest()[:12]}"


def wanted(conditions, part: str | None, sets=evaluate.SETS) -> list[tuple[object, str]]:
    """(fixture, condition) pairs of `part` ("held", "calib"; None: both) of `sets`, condition by condition."""
    out = []
    for c in conditions:                      # condition by condition: clean first
        for s in sets:
            out.extend((fx, c) for fx in evaluate.fixtures(s) if part is None or fx.part == part)
    return out


def decoded(jobs: int = 2, verbose: bool = True, *, conditions=None, part: str | None = None,
            settings: dict | None = None, sets=evaluate.SETS) -> list[dict]:
    """Every wanted (fixture, condition) decoded (`conditions`: CONDITIONS unless given; `settings`:
    pocketsphinx options over decoder.DECODER_SETTINGS), from the cache where it is there."""
    key = code_key(settings)
    pairs = wanted(conditions or CONDITIONS, part, sets)
    cache: dict[str, dict] = {}
    if CACHE.exists():
        for line in CACHE.read_text(encoding="utf-8").splitlines():
            try:
                d = json.loads(line)
                cache[d["key"]] = d["row"]
            except (ValueError, KeyError):
                continue
    todo = [(fx, c) for fx, c in pairs if _row_key(key, fx, c) not in cache]
    if todo:
        if verbose:
            print(f"decoding {len(todo)} (fixture, condition) pairs with {jobs} processes", file=sys.stderr)
        CACHE.parent.mkdir(parents=True, exist_ok=True)
        with evaluate.decode_pool(jobs) as pool, open(CACHE, "a", encoding="utf-8") as f:
            for (fx, c), row in zip(todo, evaluate.decode_many(todo, pool, settings=settings)):
                k = _row_key(key, fx, c)
                cache[k] = row
                f.write(json.dumps({"key": k, "row": row}) + "\n")
                f.flush()
    return [relabel(cache[_row_key(key, fx, c)], fx) for fx, c in pairs]


def relabel(row: dict, fx) -> dict:
    """The row with the labels of the manifest as it is now and the intent today's parser makes of
    what was heard (neither is part of decoding: a relabelled fixture or a grammar change that
    leaves the spoken FSG as it was needs no new decoding), and the evidence's `log_phones` where it
    was decoded before there was one (it is the hypothesis' phone count: the same from its text as
    the decoder computes it)."""
    intent = evaluate.intent_of(row["heard"], _parse)
    row = {**row, "intent": intent, "in_grammar": fx.in_grammar, "right": evaluate.matches(fx.expected, intent),
           "part": fx.part}
    if row["evidence"] is not None and len(row["evidence"]) == 5:
        row["evidence"] = [*row["evidence"], math.log(max(_phone_count(row["heard"]), 1))]
    return row


@functools.lru_cache(maxsize=None)
def _parse(text: str):
    from fbcli.language import parse
    return parse(text)


@functools.cache
def _recognizer():
    from fbcli.voice.engine import open_recognizer
    return open_recognizer("en")


def _phone_count(text: str) -> int:
    return _recognizer().phone_count(text)


def _logit(p: float) -> float:
    p = min(max(p, 1e-12), 1 - 1e-12)
    return math.log(p / (1 - p))


def _sigmoid(z: float) -> float:
    return 1.0 / (1.0 + math.exp(-max(min(z, 60.0), -60.0)))


def fit(rows: list[dict]):
    from fbcli.voice.confidence import Calibration, Evidence, fit_logistic
    # only what could be acted on: an empty, partial or unparsed hypothesis is refused before the confidence
    train = [r for r in rows if r["part"] == "calib" and r["evidence"] is not None and r["heard"]
             and not r["truncated"] and r["intent"] is not None]
    x = np.array([Evidence(*r["evidence"]).vector() for r in train])
    y = np.array([1.0 if r["right"] else 0.0 for r in train])
    mean, scale, w, b = fit_logistic(x, y)
    provisional = Calibration(tuple(mean), tuple(scale), tuple(w), b, ((math.inf, 1.0, 1.0, 1.0),))
    bands, lo = [], -math.inf
    for below in SNR_BANDS:
        in_band = [r for r in train if lo <= r["snr_db"] < below]
        conf = [(provisional.confidence(Evidence(*r["evidence"])), r["right"]) for r in in_band]
        neg = [c for c, ok in conf if not ok]
        pos = sorted(c for c, ok in conf if ok)
        if len(in_band) < MIN_BAND_ROWS or not neg or not pos:
            bands.append([below, 1.0, 1.0, None])          # never acts; confirm as the next band
        else:
            act = _sigmoid(_logit(max(neg)) + ACT_MARGIN)
            risky = _sigmoid(_logit(act) + ACT_RISKY_MARGIN)
            confirm = min(pos[int(len(pos) * CONFIRM_QUANTILE)], act)
            bands.append([below, round(act, 6), round(risky, 6), round(confirm, 6)])
        lo = below
    for i, band in enumerate(bands):
        if band[3] is None:
            band[3] = next((o[3] for o in bands[i + 1:] + bands[::-1] if o[3] is not None), 0.5)
    bands = [tuple(band) for band in bands]
    return Calibration(tuple(float(v) for v in mean), tuple(float(v) for v in scale),
                       tuple(float(v) for v in w), float(b), tuple(bands)), len(train)


def write(cal, n_train: int) -> None:
    d = cal.to_json()
    bands = ",\n        ".join("[" + ", ".join("math.inf" if math.isinf(v) else repr(v) for v in b) + "]"
                               for b in d["bands"])
    text = f'''"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on {n_train} decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions {", ".join(CONDITIONS)}); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {{
    "features": {d["features"]!r},
    "mean": {[round(v, 6) for v in d["mean"]]!r},
    "scale": {[round(v, 6) for v in d["scale"]]!r},
    "weights": {[round(v, 6) for v in d["weights"]]!r},
    "bias": {round(d["bias"], 6)!r},
    "bands": [
        {bands},
    ],
}}
'''
    (ROOT / "fbcli" / "voice" / "calibration.py").write_text(text, encoding="utf-8")


def settings_of(argv: list[str]) -> dict:
    """`--set option=value` pairs (pocketsphinx options; numbers and yes/no read as such)."""
    out = {}
    for i, a in enumerate(argv[:-1]):
        if a == "--set":
            k, _, v = argv[i + 1].partition("=")
            out[k] = {"yes": True, "no": False, "none": None}.get(v, v)
            try:
                out[k] = float(v) if any(ch in v for ch in ".e") else int(v)
            except ValueError:
                pass
    return out


def main(argv: list[str]) -> int:
    conditions = evaluate.CONDITIONS if "--all" in argv else CONDITIONS
    jobs = int(argv[argv.index("--jobs") + 1]) if "--jobs" in argv else 2
    part = "held" if "--held-only" in argv else "calib" if "--calib-only" in argv else None
    rows = decoded(jobs, conditions=conditions, part=part, settings=settings_of(argv))
    if "--decode-only" in argv:
        return 0
    cal, n = fit(rows)
    write(cal, n)
    print(json.dumps(cal.to_json(), indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
