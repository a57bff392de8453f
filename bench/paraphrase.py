"""Paraphrase coverage and the nearest-sentence fallback, on the paraphrase and out-of-domain tables.

    python bench/paraphrase.py               # the issue's rates, one line per part and per writer
    python bench/paraphrase.py --calibrate   # choose the fallback thresholds on the tuning parts only

Rates per part of the paraphrase tables (tests/paraphrase_table.py): "tune" (paraphrases.tsv's
tuning rows and paraphrases_more.tsv), "held" (paraphrases.tsv's seeded 30 %), "held, clean"
(the held rows whose text is not also a row tuned on), then one line per writer's set: those
tuned on (part "writer": paraphrases_fresh.tsv, session 4's writer, tuned on from session 5;
paraphrases_w1.tsv … paraphrases_w21.tsv, each held out and scored once before it was tuned on),
then the writers' sets pooled, and those held out (any paraphrases_fresh_*.tsv, part "fresh":
never tuned on; none are in the repository between two sessions' final scores). Each line: exact (parsed, right intent), exact or right at the first
"did you mean", wrong exact. Then how many utterances of each out-of-domain list (and part) were
mapped to a proposal (target 0).
Calibration uses the tuned-on rows only ("tune" and "writer") and near misses made from them
(near_misses below: a misspelt word, a filler inserted, a function word dropped, a word replaced
by a lexicon synonym, seeded), against the tuned-on out-of-domain lists ("tune" and "writer").
"""
from __future__ import annotations

import argparse
import itertools
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

FILLER_WORDS = {"en": ["um", "just", "like", "uh", "actually"], "es": ["eh", "pues", "mira", "venga"]}
FUNCTION_WORDS = {"the", "a", "to", "it", "la", "el", "de", "al", "lo"}


def out_of_domain(part: str | None = None, data: Path | None = None) -> list[tuple[str, str]]:
    """(lang, utterance) of every out-of-domain list's rows of `part` (None: all)."""
    import paraphrase_table as pt
    return [(r.lang, r.text) for r in pt.ood(part, data=data or pt.DATA)]


def _misspell(word: str, rng: random.Random) -> str:
    i = rng.randrange(len(word))
    kind = rng.randrange(3)
    if kind == 0:
        return word[:i] + word[i + 1:]                                  # a letter dropped
    if kind == 1 and i + 1 < len(word):
        return word[:i] + word[i + 1] + word[i] + word[i + 2:]          # two letters swapped
    return word[:i] + word[i] + word[i:]                                 # a letter doubled


def near_misses(rows, seed: int = 7) -> list[tuple[str, object]]:
    """(utterance, row) variants of `rows` a person might type or say, one change each, seeded."""
    from fbcli.language.lexicon import SYNONYMS
    inverse: dict[str, list[str]] = {}
    for word, targets in SYNONYMS.items():
        for t in targets:
            if t != word:
                inverse.setdefault(t, []).append(word)
    rng = random.Random(seed)
    out = []
    for row in rows:
        words = row.text.split()
        content = [i for i, w in enumerate(words) if len(w) >= 5 and w.isalpha()]
        if content:
            i = rng.choice(content)
            out.append((" ".join(words[:i] + [_misspell(words[i], rng)] + words[i + 1:]), row))
        j = rng.randrange(len(words) + 1)
        out.append((" ".join(words[:j] + [rng.choice(FILLER_WORDS[row.lang])] + words[j:]), row))
        fn = [i for i, w in enumerate(words) if w.lower() in FUNCTION_WORDS]
        if fn:
            i = rng.choice(fn)
            out.append((" ".join(words[:i] + words[i + 1:]), row))
        syn = [i for i, w in enumerate(words) if w.lower() in inverse]
        if syn:
            i = rng.choice(syn)
            out.append((" ".join(words[:i] + [rng.choice(sorted(inverse[words[i].lower()]))] + words[i + 1:]), row))
    return out


def _line(label: str, s: dict) -> str:
    return (f"{label:40} {s['n']:4} {s['exact']:6} {s['exact_wrong']:6} {s['proposed']:9} {s['proposed_wrong']:10}"
            f" {s['refused']:8} {100 * s['exact_rate']:8.1f} {100 * s['exact_or_confirmed_rate']:12.1f}"
            f" {100 * s['wrong_exact_rate']:8.1f}")


def report(parser, data: Path | None = None) -> None:
    """Print the rates of every part and of every writer's set (tuned on, then held out) in `data`."""
    import paraphrase_table as pt
    data = data or pt.DATA
    print(f"{'part':40} {'n':>4} {'exact':>6} {'wrong':>6} {'asked ok':>9} {'asked bad':>10} {'refused':>8}"
          f" {'exact %':>8} {'exact+ask %':>12} {'wrong %':>8}")
    parts = [("tune", pt.rows("tune", data=data)), ("held", pt.rows("held", data=data))]
    if data == pt.DATA:
        parts.append(("held, clean", pt.held_clean()))
    parts += [(f"{name} (writer, tuned on)", table) for name, table in pt.by_source("writer", data).items()]
    writers = pt.by_source("writer", data)
    if len(writers) > 1:
        parts.append((f"writers' sets pooled ({len(writers)})", [r for t in writers.values() for r in t]))
    parts += [(f"{name} (HELD OUT)", table) for name, table in pt.by_source("fresh", data).items()]
    for label, table in parts:
        if table:
            print(_line(label, pt.score(parser, table)))
    lists: dict[tuple[str, str], list] = {}
    for r in pt.ood(data=data):
        lists.setdefault((r.source, r.part), []).append(r)
    for (name, part), ood in sorted(lists.items(), key=lambda kv: (pt._name_order(kv[0][0]), pt.PARTS.index(kv[0][1]))):
        seen = [(r.text, pt.judge(parser, r.text, {})) for r in ood]
        mapped = [t for t, j in seen if j in ("proposed", "proposed_wrong")]
        exact = [t for t, j in seen if j in ("exact", "exact_wrong")]
        shown = mapped + exact if part != "fresh" else []          # held lists: counts only
        langs = {x: sum(r.lang == x for r in ood) for x in ("en", "es")}
        label = "HELD OUT" if part == "fresh" else part
        print(f"out-of-domain {name} ({label}): {len(ood)} utterances (en {langs['en']}, es {langs['es']}), "
              f"{len(mapped)} mapped, {len(exact)} parsed" + (f"  {shown}" if shown else ""))


def calibrate(parser) -> None:
    import paraphrase_table as pt
    from fbcli.language import ParseError, fallback
    tune = pt.rows("tune") + pt.rows("writer")
    cases = [(r.text, r) for r in tune] + near_misses(tune)
    misses = []
    for text, row in cases:
        try:
            parser.parse_exact(text)
        except ParseError:
            misses.append((text, row.expected))
    ood = [t for _, t in out_of_domain("tune") + out_of_domain("writer")]
    print(f"tuned-on rows and their near misses the grammar refuses: {len(misses)}; "
          f"out-of-domain (tune, writer): {len(ood)}")
    grid = list(itertools.product((1.0, 1.2, 1.4, 1.6, 1.8), (0.3, 0.35, 0.45, 0.6), (0.2, 0.3, 0.5)))
    fb = parser._fallback()
    saved = fallback.MAX_DISTANCE
    fallback.MAX_DISTANCE = max(g[0] for g in grid) + max(g[2] for g in grid)   # search wide once
    try:
        ranked_misses = [(fb.ranked(t), len(fallback._WORD.findall(t)), e) for t, e in misses]
        ranked_ood = [(fb.ranked(t), len(fallback._WORD.findall(t))) for t in ood]
    finally:
        fallback.MAX_DISTANCE = saved
    results = []
    for dist, per_word, margin in grid:
        right = wrong = 0
        for found, n, expected in ranked_misses:
            c = fallback.decide(found, n, dist, per_word, margin)
            if c is not None:
                if pt.matches(c.intent.to_json(), expected):
                    right += 1
                else:
                    wrong += 1
        mapped = sum(fallback.decide(found, n, dist, per_word, margin) is not None for found, n in ranked_ood)
        results.append((mapped == 0, right - 3 * wrong, right, wrong, mapped, dist, per_word, margin))
    results.sort(reverse=True)
    print(f"{'ood ok':>6} {'score':>6} {'right':>6} {'wrong':>6} {'mapped':>7} {'max':>5} {'/word':>6} {'margin':>7}")
    for r in results[:12]:
        print(f"{str(r[0]):>6} {r[1]:6} {r[2]:6} {r[3]:6} {r[4]:7} {r[5]:5} {r[6]:6} {r[7]:7}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calibrate", action="store_true", help="grid-search the fallback thresholds (tuning parts)")
    ap.add_argument("--data", type=Path, default=None,
                    help="the tables' directory (default tests/data; the report only)")
    args = ap.parse_args()
    from fbcli.language import Parser
    parser = Parser()
    if args.calibrate:
        calibrate(parser)
    else:
        report(parser, args.data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
