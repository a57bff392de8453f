"""Paraphrase coverage and the nearest-sentence fallback, on the paraphrase and out-of-domain tables.

    python bench/paraphrase.py               # the issue's rates on the tuning and held-out parts
    python bench/paraphrase.py --calibrate   # choose the fallback thresholds on the tuning parts only

Rates per part of the paraphrase tables (tests/paraphrase_table.py): "tune" (paraphrases.tsv's
tuning rows and paraphrases_more.tsv), "held" (paraphrases.tsv's seeded 30 %), "held, clean"
(the held rows whose text is not also a tuning row), "fresh" (paraphrases_fresh.tsv, never tuned
on; when present): exact (parsed, right intent), exact or right at the first "did you mean" (the
proposal's intent is the row's), wrong exact; and how many out-of-domain utterances
(tests/data/out_of_domain.tsv, and the fresh list out_of_domain_fresh.tsv when present) were
mapped to a proposal (target 0).
Calibration uses near misses made from the tuning rows only (near_misses below: a misspelt word,
a filler inserted, a function word dropped, a word replaced by a lexicon synonym, seeded), the
tuning rows the grammar refuses, and the tuning half of the out-of-domain list.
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


def out_of_domain(part: str | None = None, name: str = "out_of_domain.tsv") -> list[tuple[str, str]]:
    rows = []
    path = ROOT / "tests" / "data" / name
    if not path.exists():
        return rows
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            lang, text, p = line.split("\t")
            if part is None or p == part:
                rows.append((lang, text))
    return rows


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


def _judge(parser, text: str, expected: dict) -> str:
    import paraphrase_table as pt
    return pt.judge(parser, text, expected)


def report(parser) -> None:
    import paraphrase_table as pt
    print(f"{'part':11} {'n':>4} {'exact':>6} {'wrong':>6} {'asked ok':>9} {'asked bad':>10} {'refused':>8}"
          f" {'exact %':>8} {'exact+ask %':>12} {'wrong %':>8}")
    parts = [("tune", pt.rows("tune")), ("held", pt.rows("held")), ("held, clean", pt.held_clean()),
             ("fresh", pt.rows("fresh"))]
    for part, table in parts:
        if not table:
            continue
        s = pt.score(parser, table)
        print(f"{part:11} {s['n']:4} {s['exact']:6} {s['exact_wrong']:6} {s['proposed']:9} {s['proposed_wrong']:10}"
              f" {s['refused']:8} {100 * s['exact_rate']:8.1f} {100 * s['exact_or_confirmed_rate']:12.1f}"
              f" {100 * s['wrong_exact_rate']:8.1f}")
    for name, part in (("out_of_domain.tsv", "tune"), ("out_of_domain.tsv", "held"),
                       ("out_of_domain_fresh.tsv", "fresh")):
        ood = out_of_domain(part, name)
        if not ood:
            continue
        mapped = [t for _, t in ood if _judge(parser, t, {}) in ("proposed", "proposed_wrong")]
        exact = [t for _, t in ood if _judge(parser, t, {}) in ("exact", "exact_wrong")]
        shown = mapped + exact if part == "tune" else []           # held / fresh rows: counts only
        langs = {x: sum(lang == x for lang, _ in ood) for x in ("en", "es")}
        print(f"out-of-domain {part}: {len(ood)} utterances (en {langs['en']}, es {langs['es']}), "
              f"{len(mapped)} mapped, {len(exact)} parsed" + (f"  {shown}" if shown else ""))


def calibrate(parser) -> None:
    import paraphrase_table as pt
    from fbcli.language import ParseError, fallback
    tune = pt.rows("tune")
    cases = [(r.text, r) for r in tune] + near_misses(tune)
    misses = []
    for text, row in cases:
        try:
            parser.parse_exact(text)
        except ParseError:
            misses.append((text, row.expected))
    ood = [t for _, t in out_of_domain("tune")]
    print(f"near misses from the tuning rows: {len(misses)}; out-of-domain (tune): {len(ood)}")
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
                if c.intent.to_json() == expected:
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
    args = ap.parse_args()
    from fbcli.language import Parser
    parser = Parser()
    if args.calibrate:
        calibrate(parser)
    else:
        report(parser)
    return 0


if __name__ == "__main__":
    sys.exit(main())
