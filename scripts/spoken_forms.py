#!/usr/bin/env python3
"""Write fbcli/voice/spoken_forms.py: the forms of the .lark that people say, for the spoken grammar.

    .venv/bin/python scripts/spoken_forms.py [--check]

Parses the English rows of what people say to a robot (SOURCES: the paper's and users' examples,
and the paraphrase tables written from how people phrase requests, not from the grammar) with
Lark's LALR parser built from grammars/spanish_english.lark, and records each rule alternative
(as Lark compiles it: EBNF expanded, the form fbcli/voice/jsgf.py reads) and each terminal phrase
the parses use. The recogniser's grammar keeps only those (jsgf.narrow_for_speech); the closed
word classes of jsgf.SPOKEN_CLOSED (numbers, objects, places, units) keep every alternative.
The writers' tables (WRITERS) are read like the rest; tests/test_voice_grammar.py leaves each writer
out in turn to measure what the narrowing loses for a speaker it was not derived from. A row that
says what a held-out voice fixture says (by normalised text; make_voice_fixtures.held_utterances)
is left out, so the held figures of bench/voice.py are on sentences the spoken grammar was not
derived from. `--check`: exit 1 when the module differs from what the data gives.
"""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

from fbcli.language.normalise import normalise  # noqa: E402
from fbcli.voice import jsgf  # noqa: E402
from make_voice_fixtures import held_utterances  # noqa: E402

DATA = ROOT / "tests" / "data"
# (file, column of the utterance); English rows only
SOURCES = (("utterances.tsv", 0), ("paraphrases.tsv", 1), ("paraphrases_more.tsv", 1), ("paraphrases_fresh.tsv", 1),
           ("paraphrases_w1.tsv", 1), ("paraphrases_w2.tsv", 1))
WRITERS = ("paraphrases_fresh.tsv", "paraphrases_w1.tsv", "paraphrases_w2.tsv")   # people who never saw the grammar
OUT = ROOT / "fbcli" / "voice" / "spoken_forms.py"


def text_key(text: str) -> str:
    """An utterance as compared with the held fixtures: normalised, lower case, single-spaced."""
    return " ".join(normalise(text).lower().split())


def held_keys() -> frozenset[str]:
    """What the held part of every voice fixture set says (text_key)."""
    return frozenset(text_key(t) for texts in held_utterances().values() for t in texts)


def english_rows(name: str, *, held: bool = False) -> list[str]:
    """The English utterances of one of SOURCES' files; without those a held voice fixture says
    unless `held`."""
    col = dict(SOURCES)[name]
    skip = frozenset() if held else held_keys()
    out = []
    for line in (DATA / name).read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        cells = line.split("\t")
        english = '"lang": "en"' in line if col == 0 else cells[0] == "en"
        if english and len(cells) > col and text_key(cells[col]) not in skip:
            out.append(cells[col])
    return out


Form = tuple[str, tuple[str, ...]]    # (rule, alternative's symbols) or (terminal, phrase's words)


class FormParser:
    """Lark's LALR parser of the grammar, recording which compiled rule alternatives a parse reduces."""

    def __init__(self, text: str):
        import lark
        self._lark = lark
        # cache=True: Lark keeps the built tables in the temporary directory, keyed by the grammar
        # text and these options (5 s of CPU to build, a tenth of that to load)
        self._lk = lark.Lark(text, parser="lalr", lexer="contextual", maybe_placeholders=False,
                             keep_all_tokens=True, cache=True)
        self._reduced: list[Form] = []
        callbacks = self._lk.parser.parser.parser.callbacks      # one per compiled rule
        for rule in list(callbacks):
            key = (str(rule.origin.name), tuple(str(s.name) for s in rule.expansion))
            callbacks[rule] = lambda children, key=key: (self._reduced.append(key), lark.Tree(key[0], children))[1]

    def forms(self, utterance: str) -> tuple[set[Form], set[Form]] | None:
        """(rule alternatives, terminal phrases) the parse of `utterance` uses; None when the grammar
        does not take it as written."""
        lark = self._lark
        self._reduced.clear()
        try:
            tree = self._lk.parse(normalise(utterance).lower())
        except lark.exceptions.LarkError:
            return None
        return set(self._reduced), {(str(t.type), tuple(t.value.lower().split()))
                                    for t in tree.scan_values(lambda v: isinstance(v, lark.Token))}


def forms_used(text: str, utterances: list[str]) -> tuple[set[Form], set[Form]]:
    """(rule alternatives, terminal phrases) that the parses of `utterances` use; an utterance
    the grammar does not take as written adds nothing."""
    parser, alts, phrases = FormParser(text), set(), set()
    for u in utterances:
        got = parser.forms(u)
        if got:
            alts.update(got[0])
            phrases.update(got[1])
    return alts, phrases


def render(text: str) -> str:
    """The module's source for the packaged grammar `text`."""
    utterances = [u for name, _ in SOURCES for u in english_rows(name)]
    n_held = sum(len(english_rows(name, held=True)) for name, _ in SOURCES) - len(utterances)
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
        f"Left out: {n_held} rows that say what a held-out voice fixture says (the held figures are on",
        "sentences this was not derived from).",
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
