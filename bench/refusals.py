"""The paraphrase rows the grammar does not parse exactly, grouped by why: which words it does not
know (and in how many writers' sets each occurs) and where a known word is not allowed.

    python bench/refusals.py                      # every tuned-on table (tune, held, writer)
    python bench/refusals.py --skip paraphrases_w6.tsv --rows   # keep one set back; list rows
    python bench/refusals.py --classes            # per writer: what each session-7 fallback class lifts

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
    ap.add_argument("--classes", action="store_true",
                    help="rows right at the first ask per writer's set, and what each fallback class adds")
    args = ap.parse_args()
    if args.classes:
        return classes()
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


def _switched_off(name: str):
    """A context that switches one of session 7's fallback classes off (module attributes, put back)."""
    from contextlib import contextmanager
    from fbcli.language import clauses, fallback, lexicon

    @contextmanager
    def off():
        saved = []

        def put(obj, attr, value):
            saved.append((obj, attr, getattr(obj, attr)))
            setattr(obj, attr, value)
        if name == "respelling (all of it)":
            put(fallback.Fallback, "respelt", lambda self, readings: None)
        elif name == "variety word tables":
            put(lexicon, "RESPELLINGS", {lang: {w: tuple(t.split()) for w, t in chat.items()}
                                         for lang, chat in (("en", lexicon.CHAT_EN), ("es", lexicon.CHAT_ES))})
        elif name == "spelling rules":
            put(lexicon, "respelling_candidates", lambda word, lang: [])
        elif name == "phrase and word-order rules":
            put(lexicon, "_phrases_rules", lambda words, lang, native, known=None: words)
            put(lexicon, "RESPELLED_PHRASES", {"en": {}, "es": {}})
        elif name == "consequences and feelings":
            put(clauses, "_CONSEQUENCE", frozenset())
            put(clauses, "reason_split", lambda clause: None)
        elif name == "approvals beside asides":
            put(fallback.Fallback, "_approved", lambda self, text: None)
        try:
            yield
        finally:
            for obj, attr, value in reversed(saved):
                setattr(obj, attr, value)
    return off()


CLASSES = ("respelling (all of it)", "variety word tables", "spelling rules", "phrase and word-order rules",
           "consequences and feelings", "approvals beside asides")


def classes() -> int:
    """Rows exact or right at the first ask per writer's set, then how many fewer with each class off."""
    import paraphrase_table as pt
    from fbcli.language import Parser
    rows = [r for r in pt.rows() if r.part in ("writer", "fresh") and r.source.startswith("paraphrases_w")]
    names = sorted({r.source for r in rows}, key=lambda s: int(s[len("paraphrases_w"):-4]))

    def score() -> Counter:
        parser = Parser()
        return Counter(r.source for r in rows if pt.outcome(parser, r) in ("exact", "proposed"))
    full = score()
    print(f"{'class switched off':32}" + "".join(f"{n[12:-4]:>5}" for n in names))
    print(f"{'none (rows right, of 150)':32}" + "".join(f"{full[n]:5}" for n in names))
    for name in CLASSES:
        with _switched_off(name):
            less = score()
        print(f"{name:32}" + "".join(f"{full[n] - less[n]:5}" for n in names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
