#!/usr/bin/env python3
"""Measure pocketsphinx settings on the calibration part only (docs/voice.md, "Acoustic settings").

    .venv/bin/python scripts/voice_levers.py [--jobs 2] [--conditions clean,white10] [--sets natural] [--cv]
                                             [--set option=value ...] [--warps 0.94,1.0,1.06] [--mllr-cv PATTERN]

Decodes the calib part of every fixture set with the options given over decoder.DECODER_SETTINGS
or, named after a field of denoise.FrontEnd, over the shipped front end (`--set noise=minstats`,
`--set trim_s=0.15`; cached with scripts/calibrate_voice.py's rows, keyed by both) and prints, per set and
condition, how many in-grammar first hypotheses are right and complete, and the decode time over
the audio time in the worker processes. `--cv`: a 3-fold cross-validation by file of the whole
calibration (scripts/calibrate_voice.fit: the logistic, then the bands) — each fold fitted on the
other two and scored on itself; printed as act right / act WRONG / confirm right / refuse of the
in-grammar rows and wrong acts of the out-of-grammar ones. `--warps`: the utterance decoded at each
vocal-tract warp (`warp_type inverse_linear`), the one whose grammar path fits best against the phone
loop kept (the ratio evidence), as a per-utterance warp search would. `--mllr-cv PATTERN`: each fold's
files decoded with the MLLR transform PATTERN.format(fold), estimated without them
(scripts/adapt_voice.py --exclude-fold K). The held part is never read.
"""
from __future__ import annotations

import sys
import zlib
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

import calibrate_voice  # noqa: E402
from fbcli.language import parse  # noqa: E402
from fbcli.voice import evaluate  # noqa: E402

FOLDS = 3


def fold_of(row: dict) -> int:
    """A file's fold (the same in every condition)."""
    return zlib.crc32(f"{row['set']}/{row['file']}".encode()) % FOLDS


def first_right(rows: list[dict]) -> dict[tuple[str, str], tuple[int, int]]:
    """(set, condition) -> (in-grammar first hypotheses right and complete, in-grammar rows)."""
    out: dict[tuple[str, str], list[int]] = defaultdict(lambda: [0, 0])
    for r in rows:
        if r["in_grammar"]:
            k = out[(r["set"], r["condition"])]
            k[0] += bool(r["right"] and not r["truncated"])
            k[1] += 1
    return {k: (a, n) for k, (a, n) in out.items()}


def cross_validate(rows: list[dict]) -> dict[tuple[str, str, bool], dict[str, int]]:
    """(set, condition, in grammar) -> outcome counts, each fold scored by a fit on the others."""
    out: dict[tuple[str, str, bool], dict[str, int]] = {}
    for k in range(FOLDS):
        train = [{**r, "part": "calib" if fold_of(r) != k else "cv"} for r in rows]
        cal, _ = calibrate_voice.fit(train)
        for r in rows:
            if fold_of(r) != k:
                continue
            t = evaluate.tally([r], cal, parse)
            acc = out.setdefault((r["set"], r["condition"], r["in_grammar"]), dict.fromkeys(t, 0))
            for name, v in t.items():
                acc[name] += v
    return out


def warp_search(by_warp: dict[float, list[dict]]) -> tuple[list[dict], dict[float, int]]:
    """Per (fixture, condition), the row of the warp whose hypothesis has the best ratio evidence;
    and how often each warp was chosen."""
    warps = sorted(by_warp)
    out, chosen = [], dict.fromkeys(warps, 0)
    for i in range(len(by_warp[warps[0]])):
        best = max(warps, key=lambda w: by_warp[w][i]["evidence"][0] if by_warp[w][i]["evidence"] else float("-inf"))
        chosen[best] += 1
        out.append(by_warp[best][i])
    return out, chosen


def rtf(rows: list[dict]) -> float:
    secs = sum(r["audio_seconds"] for r in rows)
    return sum(r["decode_seconds"] for r in rows) / secs if secs else 0.0


def main(argv: list[str]) -> int:
    jobs = int(argv[argv.index("--jobs") + 1]) if "--jobs" in argv else 2
    conditions = tuple(argv[argv.index("--conditions") + 1].split(",")) if "--conditions" in argv \
        else calibrate_voice.CONDITIONS
    settings = calibrate_voice.settings_of(argv)
    sets = tuple(argv[argv.index("--sets") + 1].split(",")) if "--sets" in argv else evaluate.SETS
    if "--warps" in argv:
        by_warp = {}
        for w in (float(x) for x in argv[argv.index("--warps") + 1].split(",")):
            extra = {} if w == 1.0 else {"warp_type": "inverse_linear", "warp_params": w}
            by_warp[w] = calibrate_voice.decoded(jobs, conditions=conditions, part="calib",
                                                 settings={**settings, **extra}, sets=sets)
        rows, chosen = warp_search(by_warp)
        print("warp chosen:", chosen, "; decode time summed over the warps, "
              f"RTF {sum(rtf(rs) for rs in by_warp.values()):.3f}")
    elif "--mllr-cv" in argv:            # fold k decoded with the transform estimated without it
        pattern = argv[argv.index("--mllr-cv") + 1]
        rows = []
        for k in range(FOLDS):
            decoded = calibrate_voice.decoded(jobs, conditions=conditions, part="calib",
                                              settings={**settings, "mllr": pattern.format(k)}, sets=sets)
            rows.extend(r for r in decoded if fold_of(r) == k)
    else:
        rows = calibrate_voice.decoded(jobs, conditions=conditions, part="calib", settings=settings, sets=sets)
    print(f"settings {settings or 'as shipped'}, conditions {', '.join(conditions)}; calib part")
    fr = first_right(rows)
    print("first hypothesis right and complete: " + "; ".join(
        f"{s} {c} {a}/{n}" for (s, c), (a, n) in sorted(fr.items())))
    print(f"  total {sum(a for a, _ in fr.values())}/{sum(n for _, n in fr.values())}; decode RTF {rtf(rows):.3f}")
    if "--cv" in argv:
        cv = cross_validate(rows)
        tot = dict.fromkeys(("act_right", "act_wrong", "confirm_right", "refuse"), 0)
        oog_wrong = 0
        for (s, c, ig), t in sorted(cv.items()):
            if ig:
                print(f"  cv {s} {c}: {t['act_right']} / {t['act_wrong']} / {t['confirm_right']} / {t['refuse']} "
                      f"of {t['n']}")
                for name in tot:
                    tot[name] += t[name]
            else:
                oog_wrong += t["act_wrong"]
        print(f"cv in grammar: act right {tot['act_right']}, act WRONG {tot['act_wrong']}, confirm right "
              f"{tot['confirm_right']}, refuse {tot['refuse']}; out of grammar acted on: {oog_wrong}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
