#!/usr/bin/env python3
"""Write fbcli/voice/spoken_forms.py: the forms of the .lark that people say, for the spoken grammar.

    .venv/bin/python scripts/spoken_forms.py [--check]

Parses the English rows of what people say to a robot (SOURCES: the paper's and users' examples,
and the paraphrase tables written from how people phrase requests, not from the grammar) with
Lark's LALR parser built from grammars/spanish_english.lark, and records each rule alternative
(as Lark compiles it: EBNF expanded, the form fbcli/voice/jsgf.py reads) and each terminal phrase
the parses use. The recogniser's grammar keeps only those (jsgf.narrow_for_speech); the closed
word classes of jsgf.SPOKEN_CLOSED (numbers, objects, places, units) keep every alternative.
tests/data/paraphrases_fresh.tsv is never read here: tests/test_voice_grammar.py measures on it
what the narrowing loses. `--check`: exit 1 when the module differs from what the data gives.
"""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fbcli.language.normalise import normalise  # noqa: E402
from fbcli.voice import jsgf  # noqa: E402

DATA = ROOT / "tests" / "data"
# (file, column of the utterance); English rows only
SOURCES = (("utterances.tsv", 0), ("paraphrases.tsv", 1), ("paraphrases_more.tsv", 1), ("paraphrases_w1.tsv", 1),
           ("paraphrases_w2.tsv", 1))
OUT = ROOT / "fbcli" / "voice" / "spoken_forms.py"


def english_rows() -> list[str]:
    """The English utterances of SOURCES."""
    out = []
    for name, col in SOURCES:
        for line in (DATA / name).read_text(encoding="utf-8").splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            cells = line.split("\t")
            english = '"lang": "en"' in line if col == 0 else cells[0] == "en"
            if english and len(cells) > col:
                out.append(cells[col])
    return out


def forms_used(text: str, utterances: list[str]) -> tuple[set[tuple[str, tuple[str, ...]]], set[tuple[str, jsgf.Phrase]]]:
    """(rule alternatives, terminal phrases) that Lark's parses of `utterances` use; an utterance
    the grammar does not take as written adds nothing."""
    import lark
    lk = lark.Lark(text, parser="lalr", lexer="contextual", maybe_placeholders=False, keep_all_tokens=True)
    reduced: list[tuple[str, tuple[str, ...]]] = []
    callbacks = lk.parser.parser.parser.callbacks      # one per compiled rule: record which reduced
    for rule in list(callbacks):
        key = (str(rule.origin.name), tuple(str(s.name) for s in rule.expansion))
        callbacks[rule] = lambda children, key=key: (reduced.append(key), lark.Tree(key[0], children))[1]
    alts, phrases = set(), set()
    for u in utterances:
        reduced.clear()
        try:
            tree = lk.parse(normalise(u).lower())
        except lark.exceptions.LarkError:
            continue
        alts.update(reduced)
        phrases.update((str(t.type), tuple(t.value.lower().split()))
                       for t in tree.scan_values(lambda v: isinstance(v, lark.Token)))
    return alts, phrases


def render(text: str) -> str:
    """The module's source for the packaged grammar `text`."""
    utterances = english_rows()
    alts, phrases = forms_used(text, utterances)
    g = jsgf.load_lark(text)
    kept_alts: dict[str, list[str]] = {}
    for name, rule_alts in g.rules.items():
        name = str(name)
        if name in jsgf.SPOKEN_CLOSED or name.startswith("__"):
            continue
        kept = [" ".join(a) for a in rule_alts if (name, a) in alts]
        if kept:
            kept_alts[name] = kept
    closed_terms = jsgf.closed_terminals(g)
    kept_phrases: dict[str, list[str]] = {}
    for name, ph in g.terminals.items():
        name = str(name)
        if ph is None or name in closed_terms:
            continue
        kept = [" ".join(p) for p in ph if (name, p) in phrases]
        if kept:
            kept_phrases[name] = kept
    lines = [
        '"""The forms of grammars/spanish_english.lark that people say: the spoken grammar keeps only these.',
        "",
        f"Written by scripts/spoken_forms.py (do not edit) from the {len(utterances)} English rows of",
        *(f"tests/data/{n}" for n, _ in SOURCES),
        "— every rule alternative (Lark's compiled form) and terminal phrase a parse of one of them uses.",
        "jsgf.narrow_for_speech drops every other one, except in the closed classes of jsgf.SPOKEN_CLOSED.",
        '"""',
        "",
        "ALTERNATIVES: dict[str, tuple[str, ...]] = {",
    ]
    for k, v in sorted(kept_alts.items()):
        lines += [f"    {k!r}: ("] + [f"        {a!r}," for a in v] + ["    ),"]
    lines += ["}", "", "PHRASES: dict[str, tuple[str, ...]] = {"]
    lines += [f"    {k!r}: ({', '.join(repr(p) for p in v)},)," for k, v in sorted(kept_phrases.items())]
    lines += ["}", ""]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    src = render(jsgf.grammar_text())
    if "--check" in argv:
        same = OUT.exists() and OUT.read_text(encoding="utf-8") == src
        print("fbcli/voice/spoken_forms.py is " + ("up to date" if same else "out of date: run scripts/spoken_forms.py"))
        return 0 if same else 1
    OUT.write_text(src, encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
