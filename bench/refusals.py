"""The paraphrase rows the grammar does not parse exactly, grouped by why: which words it does not
know (and in how many writers' sets each occurs) and where a known word is not allowed.

    python bench/refusals.py                      # every tuned-on table (tune, held, writer)
    python bench/refusals.py --skip paraphrases_w6.tsv --rows   # keep one set back; list rows

A word earns a rule only if it is a general class or occurs in at least two writers' sets: the
count after each word says in how many writers' sets (part "writer" or "fresh": people who never saw
the grammar) it does; the engineers' own tables (paraphrases.tsv, paraphrases_more.tsv) are listed
but never counted as writers. Held-out sets (paraphrases_fresh_*.tsv) are left out unless named
with --only.
"""
from __future__ import annotations

import argparse
import sys
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip", action="append", default=[], help="a table to keep back (not shown)")
    ap.add_argument("--only", action="append", default=[], help="only these tables (may be held-out ones)")
    ap.add_argument("--rows", action="store_true", help="list each row not parsed exactly")
    args = ap.parse_args()
    import paraphrase_table as pt
    from fbcli.language import ParseError, Parser
    parser = Parser()
    tables = pt.rows("tune") + pt.rows("held") + pt.rows("writer")
    if args.only:
        tables = [r for r in pt.rows() if r.source in args.only]
    tables = [r for r in tables if r.source not in args.skip]
    unknown: dict[str, set[str]] = defaultdict(set)          # word -> the writers' sets it occurs in
    at_word: Counter = Counter()
    kinds: Counter = Counter()
    for r in tables:
        j = pt.outcome(parser, r)
        if j == "exact":
            continue
        kinds[j] += 1
        readings = parser._readings().read(r.text)
        text = readings[-1].text if readings else r.text
        try:
            parser.parse_exact(text)
            word = None
        except ParseError as e:
            word = e.word
        missing = [w for w in text.lower().split() if w.isalpha() and w not in parser.vocabulary()]
        for w in set(missing):
            unknown[w]                                  # listed even when no writer's set has it
            if r.part in ("writer", "fresh"):
                unknown[w].add(r.source)
        if not missing and word is not None:
            at_word[word.lower() or "<end>"] += 1
        if args.rows:
            print(f"{r.source[12:-4]:10} {j:14} {r.text}  ->  {text}  [{', '.join(missing) or 'at ' + repr(word)}]")
    print("\nnot exact:", dict(kinds))
    print("\nunknown words, by writers' sets they occur in (then rows):")
    ranked = sorted(unknown.items(), key=lambda kv: (-len(kv[1]), kv[0]))
    print(", ".join(f"{w} {len(s)}" for w, s in ranked if len(s) >= 2))
    print("\nall words known, refused at (word: rows):")
    print(", ".join(f"{w} {n}" for w, n in at_word.most_common(40)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
