#!/usr/bin/env python3
"""Voice benchmark: grammar build, decoder start-up, real-time factor and latency per utterance.

    python bench/voice.py          # prints a results table (docs/benchmarks.md, Voice)
"""
from __future__ import annotations

import csv
import statistics
import tempfile
import time
from pathlib import Path

DATA = Path(__file__).resolve().parent.parent / "tests" / "data" / "voice"


def main() -> None:
    import json

    import numpy as np

    from fbcli.errors import ParseError
    from fbcli.language import parse
    from fbcli.voice import audio, jsgf
    from fbcli.voice.understand import understand
    from fbcli.voice.decoder import Recognizer
    from fbcli.voice.engine import compile_grammar
    from fbcli.voice.models import find_model

    model = find_model("en")
    t = time.perf_counter()
    words = model.words()
    t_dict = time.perf_counter() - t
    t = time.perf_counter()
    text = jsgf.generate(None, "en", known_word=words.__contains__)
    t_jsgf = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as td:
        t = time.perf_counter()
        g = compile_grammar(model, directory=Path(td))
        t_cold = time.perf_counter() - t
        t = time.perf_counter()
        compile_grammar(model, directory=Path(td))
        t_warm = time.perf_counter() - t
        rec = Recognizer(model, g.fsg_path)
        rows = list(csv.DictReader(open(DATA / "manifest.tsv", encoding="utf-8"), delimiter="\t"))
        lat, rtf, secs = [], [], 0.0
        counts = {}
        for noisy in (False, True):
            rng = np.random.default_rng(2026)              # the seed of tests/test_voice_recognition.py
            c = counts[noisy] = dict.fromkeys(("oog_refused", "oog", "right", "refused", "wrong", "first"), 0)
            for row in rows:
                a = audio.load(DATA / row["file"])
                if noisy:
                    a = audio.add_white_noise(a, 10.0, rng)
                r = rec.recognise(a)
                if not noisy:
                    lat.append(r.decode_seconds)
                    rtf.append(r.rtf)
                    secs += a.seconds
                u = understand(r.heard, r.confidence, rec.threshold, parse, truncated=r.truncated)
                if row["expected"] == "REJECT":
                    c["oog"] += 1
                    c["oog_refused"] += not u.ok
                    continue
                exp = json.loads(row["expected"])
                try:
                    first = parse(r.heard).to_json() if r.heard else None
                except ParseError:
                    first = None
                c["first"] += bool(first and all(first.get(k) == v for k, v in exp.items()))
                if not u.ok:
                    c["refused"] += 1
                elif all(u.intent.to_json().get(k) == v for k, v in exp.items()):
                    c["right"] += 1
                else:
                    c["wrong"] += 1
    q = statistics.quantiles(lat, n=20)
    print("| measure | value |")
    print("|---|---|")
    print(f"| dictionary load ({len(words)} words) | {t_dict * 1000:.0f} ms |")
    print(f"| JSGF generation from the .lark ({len(text.splitlines())} lines) | {t_jsgf * 1000:.0f} ms |")
    print(f"| grammar build, cold (JSGF + minimal FSG: {g.states} states, {g.arcs} arcs) | {t_cold * 1000:.0f} ms |")
    print(f"| grammar build, cached | {t_warm * 1000:.0f} ms |")
    print(f"| decoder start-up (model + FSG + phone loop) | {rec.startup_seconds * 1000:.0f} ms |")
    print(f"| utterances | {len(rows)} ({secs:.1f} s of audio) |")
    print(f"| latency per utterance p50 / p95 | {statistics.median(lat) * 1000:.0f} / {q[18] * 1000:.0f} ms |")
    print(f"| real-time factor mean / max | {statistics.mean(rtf):.3f} / {max(rtf):.3f} |")
    print()
    n = counts[False]["right"] + counts[False]["refused"] + counts[False]["wrong"]
    print("| fixtures | clean | white noise 10 dB SNR |")
    print("|---|---|---|")
    for key, label in (("oog_refused", "out-of-grammar refused"), ("right", "right intent, accepted"),
                       ("refused", "in grammar, refused"), ("wrong", "wrong intent accepted"),
                       ("first", "first hypothesis has the right intent")):
        tot = counts[False]["oog"] if key == "oog_refused" else n
        print(f"| {label} | {counts[False][key]}/{tot} | {counts[True][key]}/{tot} |")


if __name__ == "__main__":
    main()
