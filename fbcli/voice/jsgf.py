"""Generate the recogniser's JSGF grammar from grammars/spanish_english.lark (one source of truth).

The .lark file is compiled with Lark's own loader (EBNF already expanded into plain
rules), then each part is carried over:

* a rule becomes a JSGF rule with the same alternatives; Lark's left-recursive
  helpers for `x+` / `x*` (``R: x | R x``) become ``x (x)*`` — JSGF decoders take
  right recursion only;
* a terminal becomes the finite set of phrases it matches: its string, or every
  string of a finite regular expression (``/m[aá]s/`` -> "más", "mas"); whitespace
  runs count as one space. Infinite terminals (digits, names) cannot be spoken as
  such and are left out;
* only the chosen language's terminals are kept (see `lark_terminal_lang`) and only
  phrases whose every word the acoustic model's dictionary knows;
* alternatives that lost a symbol are dropped, to a fixed point; what remains is
  pronounceable and — every phrase being a phrase of the .lark — parseable by it.

The spoken grammar is narrower than the typed one (`narrow_for_speech`): only the forms people
say (fbcli/voice/spoken_forms.py, derived from tables of what people say) and no fillers.
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from importlib import resources
from typing import Callable

from lark.load_grammar import load_grammar
from lark.lexer import PatternStr

from fbcli.voice import spoken_forms
from fbcli.voice.errors import VoiceError

try:                                    # Python >= 3.11
    import re._constants as sre_c  # type: ignore[import-not-found]
    import re._parser as sre_parse  # type: ignore[import-not-found]
except ImportError:                     # pragma: no cover
    import sre_constants as sre_c  # type: ignore[no-redef]
    import sre_parse  # type: ignore[no-redef]

GRAMMAR_PACKAGE, GRAMMAR_FILE = "grammars", "spanish_english.lark"
MAX_PHRASES = 256                       # a regex with more strings than this is "not finite" here
Phrase = tuple[str, ...]                # words of one way to say a terminal
# Rules of the .lark that could be left out of the recogniser (none).
SPOKEN_EXCLUDE: frozenset[str] = frozenset()
# The spoken grammar is narrower than the typed one. What typing tolerates gives the recogniser
# paths for noise and for speech fbcli does not know ("ten of clubs" was heard as "then upwards",
# "five five" as "fine fine", "okay so what now" as "okay so right now"). Alternatives of these
# rules that use one of these terminals are not offered to the recogniser: lead-in fillers other
# than "please" / "can you" / "could you", trailing "now" / "robot" / "for me", and the unit abbreviations
# (said as letters: "three m"). tests/test_voice_grammar.py shows each is rare in what people say.
SPOKEN_DROP: dict[str, frozenset[str]] = {
    "_lead": frozenset({"ROBOT", "EN_NOW", "EN_SO", "EN_HEY", "EN_AND", "EN_THEN",
                        "EN_LETS", "EN_TRY", "EN_MAYBE", "EN_ID", "EN_WOULD", "EN_WILL"}),
    "_trail": frozenset({"ROBOT", "EN_NOW", "EN_FOR"}),
    "len_unit": frozenset({"M", "MM", "CM"}),
}
# ... and these alternatives, as sequences: a doubled approval ("fine fine", "good perfect").
SPOKEN_DROP_SEQ: dict[str, frozenset[tuple[str, ...]]] = {"approval": frozenset({("_ok", "_ok")})}
# Closed word classes: every alternative is spoken, said or not in the tables of what people say
# (spoken_forms.py lists the forms of the other rules that people use; the rest is not spoken).
SPOKEN_CLOSED: frozenset[str] = frozenset({"number", "_number_word", "obj", "place", "len_unit", "pct_unit"})


@dataclass(frozen=True)
class LarkGrammar:
    """The compiled .lark: rules as alternatives of symbol names, terminals as phrase sets."""

    start: str
    rules: dict[str, tuple[tuple[str, ...], ...]]     # nonterminal -> alternatives
    terminals: dict[str, tuple[Phrase, ...] | None]    # terminal -> phrases (None: infinite)


def grammar_text() -> str:
    """The packaged grammars/spanish_english.lark (importlib.resources, works from a wheel)."""
    return resources.files(GRAMMAR_PACKAGE).joinpath(GRAMMAR_FILE).read_text(encoding="utf-8")


def load_lark(text: str, start: str | None = None) -> LarkGrammar:
    """Compile `text` with Lark's own grammar loader (EBNF expanded to BNF, as `Lark(text)` does
    before it builds a parser) and read back its rules and terminals. No parser is built: that
    took 3 of the 3.5 s of a cold grammar build, and the typed parser builds its own."""
    st = start or "start"
    grammar, _ = load_grammar(text, "<string>", [], False)
    terminals, compiled, _ = grammar.compile([st], set())
    rules: dict[str, list[tuple[str, ...]]] = {}
    for r in compiled:
        rules.setdefault(r.origin.name, []).append(tuple(s.name for s in r.expansion))
    terms: dict[str, tuple[Phrase, ...] | None] = {}
    for t in terminals:
        if isinstance(t.pattern, PatternStr):
            terms[t.name] = (_words(t.pattern.value),)
        else:
            strings = regex_strings(t.pattern.value)
            terms[t.name] = None if strings is None else tuple(dict.fromkeys(_words(s) for s in strings))
    return LarkGrammar(st, {k: tuple(v) for k, v in rules.items()}, terms)


def _words(s: str) -> Phrase:
    return tuple(unicodedata.normalize("NFC", s).lower().split())


# --------------------------------------------------------------------------- regex -> strings
def regex_strings(pattern: str, limit: int = MAX_PHRASES) -> list[str] | None:
    """Every string the regular expression matches, or None if infinite or more than `limit`."""
    try:
        tree = sre_parse.parse(pattern)
    except re.error:
        return None
    try:
        out = _seq(list(tree), limit)
    except _Infinite:
        return None
    return [re.sub(r"\s+", " ", s).strip() for s in out]


class _Infinite(Exception):
    pass


_WS = {" ", "\t", "\n", "\r", "\f", "\v"}


def _seq(items: list, limit: int) -> list[str]:
    acc = [""]
    for op, av in items:
        alts = _node(op, av, limit)
        acc = [a + b for a in acc for b in alts]
        if len(acc) > limit:
            raise _Infinite
    return acc


def _is_space_class(op, av) -> bool:
    if op is sre_c.IN:
        return all((o is sre_c.CATEGORY and a is sre_c.CATEGORY_SPACE) or
                   (o is sre_c.LITERAL and chr(a) in _WS) for o, a in av)
    return (op is sre_c.LITERAL and chr(av) in _WS) or (op is sre_c.CATEGORY and av is sre_c.CATEGORY_SPACE)


def _node(op, av, limit: int) -> list[str]:
    if op is sre_c.LITERAL:
        return [chr(av)]
    if op in (sre_c.AT, sre_c.ASSERT, sre_c.ASSERT_NOT):   # ^ $ \b, look-arounds: zero width
        return [""]
    if _is_space_class(op, av):
        return [" "]
    if op is sre_c.IN:
        chars: list[str] = []
        for o, a in av:
            if o is sre_c.LITERAL:
                chars.append(chr(a))
            elif o is sre_c.RANGE and a[1] - a[0] < limit:
                chars.extend(chr(c) for c in range(a[0], a[1] + 1))
            else:                                    # negation, categories: not a finite word set
                raise _Infinite
        return list(dict.fromkeys(chars))
    if op is sre_c.BRANCH:
        out: list[str] = []
        for branch in av[1]:
            out.extend(_seq(list(branch), limit))
        return out
    if op is sre_c.SUBPATTERN:
        return _seq(list(av[-1]), limit)
    if op in (sre_c.MAX_REPEAT, sre_c.MIN_REPEAT):
        lo, hi, sub = av
        sub = list(sub)
        if len(sub) == 1 and _is_space_class(*sub[0]):
            return [" "] if lo > 0 else ["", " "]
        if hi is sre_c.MAXREPEAT or hi > 8:
            raise _Infinite
        one = _seq(sub, limit)
        out, cur = ([""] if lo == 0 else []), [""]
        for n in range(1, hi + 1):
            cur = [a + b for a in cur for b in one]
            if len(cur) > limit:
                raise _Infinite
            if n >= lo:
                out.extend(cur)
        return out
    raise _Infinite                                  # ANY, back-references ...


# --------------------------------------------------------------------------- language of a terminal
_ES_CHARS = set("áéíóúüñ¿¡")


def lark_terminal_lang(name: str, phrase: Phrase) -> str | None:
    """'en', 'es' or None (either / unknown) for one phrase of one terminal of the grammar.

    A terminal named with a trailing ``_ES`` / ``_EN`` (or a leading ``ES_`` / ``EN_``)
    is all of that language. Failing that, a phrase with Spanish letters is Spanish.
    Anything else is taken as usable by either side (numbers, ``OK``).
    """
    up = name.upper()
    if up.endswith("_ES") or up.startswith("ES_"):
        return "es"
    if up.endswith("_EN") or up.startswith("EN_"):
        return "en"
    if any(set(w) & _ES_CHARS for w in phrase):
        return "es"
    return None


# --------------------------------------------------------------------------- pruning + emission
def closed_terminals(g: LarkGrammar) -> set[str]:
    """The terminals of SPOKEN_CLOSED's rules (all their phrases are spoken)."""
    return {s for name in SPOKEN_CLOSED for alt in g.rules.get(name, ()) for s in alt if s in g.terminals}


def said_forms(g: LarkGrammar, alternatives: dict[str, tuple[str, ...]] | None = None,
               phrases: dict[str, tuple[str, ...]] | None = None) -> LarkGrammar:
    """`g` with only the rule alternatives and terminal phrases people say (default:
    spoken_forms.ALTERNATIVES / PHRASES), every one of SPOKEN_CLOSED's and of Lark's
    repetition helpers (`__rule_star_0`: made of symbols themselves narrowed)."""
    alternatives = spoken_forms.ALTERNATIVES if alternatives is None else alternatives
    phrases = spoken_forms.PHRASES if phrases is None else phrases
    rules = {}
    for name, alts in g.rules.items():
        if name in SPOKEN_CLOSED or name.startswith("__"):
            rules[name] = alts
        else:
            said = set(alternatives.get(name, ()))
            rules[name] = tuple(a for a in alts if " ".join(a) in said)
    closed = closed_terminals(g)
    terms: dict[str, tuple[Phrase, ...] | None] = {}
    for name, ph in g.terminals.items():
        if ph is None or name in closed:
            terms[name] = ph
        else:
            said = set(phrases.get(name, ()))
            terms[name] = tuple(p for p in ph if " ".join(p) in said)
    return LarkGrammar(g.start, rules, terms)


def narrow_for_speech(g: LarkGrammar, lang: str = "en", forms: bool = True) -> LarkGrammar:
    """`g` with the spoken grammar's narrowing: for English only the forms people say
    (`said_forms`, unless `forms` is false: spoken_forms.py is derived from English tables),
    without SPOKEN_DROP / SPOKEN_DROP_SEQ, and at most one filler before and one after the
    utterance (the start rule's repetitions not recursed)."""
    if lang == "en" and forms:
        g = said_forms(g)
    rules = dict(g.rules)
    for name, drop in SPOKEN_DROP.items():
        if name in rules:
            rules[name] = tuple(a for a in rules[name] if not drop.intersection(a))
    for name, seqs in SPOKEN_DROP_SEQ.items():
        if name in rules:
            rules[name] = tuple(a for a in rules[name] if a not in seqs)
    repeats = {s for alt in rules.get(g.start, ()) for s in alt if s.startswith("__") and s in rules}
    for name in repeats:                      # "__start_star_0: _lead | __start_star_0 _lead"
        rules[name] = tuple(a for a in rules[name] if name not in a)
    return LarkGrammar(g.start, rules, g.terminals)


def speakable(g: LarkGrammar, lang: str, known_word: Callable[[str], bool] | None = None,
              terminal_lang: Callable[[str, Phrase], str | None] = lark_terminal_lang,
              exclude: frozenset[str] = frozenset(),
              ) -> tuple[dict[str, tuple[tuple[str, ...], ...]], dict[str, tuple[Phrase, ...]]]:
    """The part of `g` that can be said in `lang` with the model's words: (rules, terminals)."""
    known = known_word or (lambda w: True)
    terms: dict[str, tuple[Phrase, ...]] = {}
    for name, phrases in g.terminals.items():
        if phrases is None:
            continue
        keep = tuple(p for p in phrases if p and terminal_lang(name, p) in (None, lang)
                     and all(known(w) for w in p))
        if keep:
            terms[name] = keep
    rules = {k: list(v) for k, v in g.rules.items() if k not in exclude}
    changed = True
    while changed:
        changed = False
        for name in list(rules):
            alts = [a for a in rules[name] if all(s in terms or s in rules for s in a)]
            if len(alts) != len(rules[name]):
                changed = True
            if alts:
                rules[name] = alts
            else:
                del rules[name]
                changed = True
    # keep only what the start symbol reaches
    reach, todo = set(), [g.start]
    while todo:
        s = todo.pop()
        if s in reach or s not in rules:
            continue
        reach.add(s)
        todo.extend(x for a in rules[s] for x in a if x in rules)
    used_terms = {x for r in reach for a in rules[r] for x in a if x in terms}
    return ({k: tuple(v) for k, v in rules.items() if k in reach},
            {k: v for k, v in terms.items() if k in used_terms})


def _rname(name: str) -> str:
    return "<r_" + re.sub(r"[^A-Za-z0-9_]", "_", name) + ">"


def _tname(name: str) -> str:
    return "<t_" + re.sub(r"[^A-Za-z0-9_]", "_", name) + ">"


def _sym(s: str, terms) -> str:
    return _tname(s) if s in terms else _rname(s)


def _alt(seq: tuple[str, ...], terms) -> str:
    return " ".join(_sym(s, terms) for s in seq) if seq else "<NULL>"


def emit(rules, terms, start: str, name: str = "fbcli") -> str:
    """JSGF text: rule `<r_start>` public; left recursion rewritten as repetition."""
    out = ["#JSGF V1.0 UTF-8;", f"grammar {name};", ""]
    out.append(f"public <utterance> = {_rname(start)};")
    for rule, alts in rules.items():
        base = [a for a in alts if not (a and a[0] == rule)]
        tails = [a[1:] for a in alts if a and a[0] == rule]
        body = " | ".join(_alt(a, terms) for a in base) or "<VOID>"
        if tails:
            tail = " | ".join(_alt(t, terms) for t in tails)
            body = f"({body}) ({tail})*"
        out.append(f"{_rname(rule)} = {body};")
    for t, phrases in terms.items():
        out.append(f"{_tname(t)} = " + " | ".join(" ".join(p) for p in phrases) + ";")
    return "\n".join(out) + "\n"


def generate(text: str | None = None, lang: str = "en",
             known_word: Callable[[str], bool] | None = None,
             exclude: frozenset[str] = SPOKEN_EXCLUDE, narrow: bool = True, forms: bool = True) -> str:
    """The JSGF for `lang` from the .lark text (default: the packaged grammar); `narrow`: the
    spoken grammar's narrowing (narrow_for_speech; `forms`: with only the forms people say)."""
    g = load_lark(text if text is not None else grammar_text())
    if narrow:
        g = narrow_for_speech(g, lang, forms)
    rules, terms = speakable(g, lang, known_word, exclude=exclude)
    if g.start not in rules:
        raise VoiceError(f"the grammar has nothing that can be said in '{lang}' with this acoustic model",
                         f"la gramática no tiene nada que se pueda decir en «{lang}» con este modelo acústico")
    return emit(rules, terms, g.start)


def vocabulary(jsgf: str) -> set[str]:
    """The words of a JSGF text made by `emit` (its terminal rules' right-hand sides)."""
    words: set[str] = set()
    for line in jsgf.splitlines():
        if line.startswith("<t_"):
            rhs = line.split("=", 1)[1].rstrip(";")
            words.update(w for w in rhs.replace("|", " ").split())
    return words
