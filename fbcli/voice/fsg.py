"""Compile the generated JSGF into a minimal finite-state grammar (FSG) for the decoder.

pocketsphinx's own JSGF compiler copies a rule's network at every reference, so the
fbcli grammar (fillers before and after every utterance, optional hedges everywhere)
becomes thousands of states and the search hits its active-HMM cap — it prunes the
right answer and runs at ~0.5 x real time. The language is regular, so here it is
compiled once into the smallest deterministic word automaton:

  JSGF text -> parse (the subset `jsgf.emit` writes) -> per-rule NFA (Thompson)
  -> subset construction -> Moore minimisation -> FSG text (pocketsphinx format).

Each rule is minimised before it is inlined, so copies stay small. Transitions out of
a state share its probability mass uniformly (as JSGF's compiler does).
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from fbcli.voice.errors import VoiceError

_TOKEN = re.compile(r"\s*(<[^>]+>|\(|\)\*|\)|\||;|=|[^\s<>()|;=*]+)")


# --------------------------------------------------------------------------- JSGF subset parser
def parse_jsgf(text: str) -> tuple[str, dict[str, object]]:
    """(public rule name, {rule: AST}) of a JSGF text as written by `jsgf.emit`.

    AST: ("alt", [seq...]) | ("seq", [item...]) | ("word", w) | ("ref", name) | ("star", ast) | ("null",)
    """
    rules: dict[str, object] = {}
    public = None
    body = "\n".join(ln for ln in text.splitlines() if not ln.startswith(("#", "grammar ")) and ln.strip())
    for stmt in body.split(";"):
        stmt = stmt.strip()
        if not stmt:
            continue
        is_public = stmt.startswith("public ")
        if is_public:
            stmt = stmt[len("public "):]
        head, _, rhs = stmt.partition("=")
        name = head.strip()
        if not (name.startswith("<") and name.endswith(">")):
            raise VoiceError(f"bad JSGF rule: {stmt[:60]}", f"regla JSGF incorrecta: {stmt[:60]}")
        toks = [t for t in _TOKEN.findall(rhs) if t.strip()]
        ast, pos = _alt(toks, 0)
        if pos != len(toks):
            raise VoiceError(f"bad JSGF rule {name}", f"regla JSGF incorrecta {name}")
        rules[name[1:-1]] = ast
        if is_public:
            public = name[1:-1]
    if public is None:
        raise VoiceError("the JSGF has no public rule", "el JSGF no tiene regla pública")
    return public, rules


def _alt(toks: list[str], pos: int):
    seqs = []
    seq, pos = _seq(toks, pos)
    seqs.append(seq)
    while pos < len(toks) and toks[pos] == "|":
        seq, pos = _seq(toks, pos + 1)
        seqs.append(seq)
    return ("alt", seqs), pos


def _seq(toks: list[str], pos: int):
    items = []
    while pos < len(toks) and toks[pos] not in ("|", ")", ")*"):
        t = toks[pos]
        if t == "(":
            inner, pos = _alt(toks, pos + 1)
            if pos >= len(toks) or toks[pos] not in (")", ")*"):
                raise VoiceError("unbalanced parenthesis in JSGF", "paréntesis desequilibrado en el JSGF")
            items.append(("star", inner) if toks[pos] == ")*" else inner)
            pos += 1
        elif t == "<NULL>":
            items.append(("null",))
            pos += 1
        elif t.startswith("<"):
            items.append(("ref", t[1:-1]))
            pos += 1
        else:
            items.append(("word", t))
            pos += 1
    return ("seq", items), pos


# --------------------------------------------------------------------------- automata
@dataclass(frozen=True)
class DFA:
    """A deterministic word automaton: state 0 is the start."""

    n: int
    arcs: tuple[dict[str, int], ...]      # state -> {word: next state}
    finals: frozenset[int]

    @property
    def n_arcs(self) -> int:
        return sum(len(a) for a in self.arcs)


class _NFA:
    def __init__(self):
        self.eps: list[list[int]] = []
        self.arcs: list[list[tuple[str, int]]] = []

    def state(self) -> int:
        self.eps.append([])
        self.arcs.append([])
        return len(self.eps) - 1

    def embed(self, d: DFA, s: int, e: int) -> None:
        base = [self.state() for _ in range(d.n)]
        self.eps[s].append(base[0])
        for q, out in enumerate(d.arcs):
            for w, r in out.items():
                self.arcs[base[q]].append((w, base[r]))
        for f in d.finals:
            self.eps[base[f]].append(e)


def _build(nfa: _NFA, ast, s: int, e: int, sub) -> None:
    kind = ast[0]
    if kind == "alt":
        for seq in ast[1]:
            _build(nfa, seq, s, e, sub)
    elif kind == "seq":
        items = ast[1]
        if not items:
            nfa.eps[s].append(e)
        cur = s
        for i, it in enumerate(items):
            nxt = e if i == len(items) - 1 else nfa.state()
            _build(nfa, it, cur, nxt, sub)
            cur = nxt
    elif kind == "word":
        nfa.arcs[s].append((ast[1], e))
    elif kind == "null":
        nfa.eps[s].append(e)
    elif kind == "star":
        m = nfa.state()
        nfa.eps[s].append(m)
        m2 = nfa.state()
        _build(nfa, ast[1], m, m2, sub)
        nfa.eps[m2].append(m)
        nfa.eps[m].append(e)
    elif kind == "ref":
        nfa.embed(sub(ast[1]), s, e)


def _determinise(nfa: _NFA, start: int, final: int) -> DFA:
    closure_cache: dict[int, frozenset[int]] = {}

    def closure(q: int) -> frozenset[int]:
        c = closure_cache.get(q)
        if c is None:
            seen, todo = {q}, [q]
            while todo:
                x = todo.pop()
                for y in nfa.eps[x]:
                    if y not in seen:
                        seen.add(y)
                        todo.append(y)
            c = closure_cache[q] = frozenset(seen)
        return c

    s0 = closure(start)
    index = {s0: 0}
    order = [s0]
    arcs: list[dict[str, int]] = []
    i = 0
    while i < len(order):
        cur = order[i]
        moves: dict[str, set[int]] = {}
        for q in cur:
            for w, r in nfa.arcs[q]:
                moves.setdefault(w, set()).update(closure(r))
        out: dict[str, int] = {}
        for w, tgt in moves.items():
            key = frozenset(tgt)
            if key not in index:
                index[key] = len(order)
                order.append(key)
            out[w] = index[key]
        arcs.append(out)
        i += 1
    finals = frozenset(k for k, st in enumerate(order) if final in st)
    return DFA(len(order), tuple(arcs), finals)


def minimise(d: DFA) -> DFA:
    """Moore partition refinement; unreachable states are already gone (subset construction)."""
    cls = [1 if q in d.finals else 0 for q in range(d.n)]
    while True:
        sig = {}
        new = []
        for q in range(d.n):
            key = (cls[q], tuple(sorted((w, cls[r]) for w, r in d.arcs[q].items())))
            new.append(sig.setdefault(key, len(sig)))
        if len(sig) == len(set(cls)):
            break
        cls = new
    # renumber so that the start state is 0
    ren = {cls[0]: 0}
    for q in range(d.n):
        ren.setdefault(cls[q], len(ren))
    n = len(ren)
    arcs: list[dict[str, int]] = [dict() for _ in range(n)]
    for q in range(d.n):
        arcs[ren[cls[q]]] = {w: ren[cls[r]] for w, r in d.arcs[q].items()}
    finals = frozenset(ren[cls[q]] for q in d.finals)
    return DFA(n, tuple(arcs), finals)


def compile_jsgf(text: str) -> DFA:
    """The minimal DFA of the JSGF's public rule."""
    public, rules = parse_jsgf(text)
    done: dict[str, DFA] = {}
    stack: list[str] = []

    def sub(name: str) -> DFA:
        if name in done:
            return done[name]
        if name in stack:
            raise VoiceError(f"the JSGF rule <{name}> is recursive; only repetition (x)* is supported",
                             f"la regla JSGF <{name}> es recursiva; solo se admite la repetición (x)*")
        if name not in rules:
            raise VoiceError(f"the JSGF uses <{name}> but does not define it",
                             f"el JSGF usa <{name}> pero no la define")
        stack.append(name)
        nfa = _NFA()
        s, e = nfa.state(), nfa.state()
        _build(nfa, rules[name], s, e, sub)
        done[name] = minimise(_determinise(nfa, s, e))
        stack.pop()
        return done[name]

    return sub(public)


def to_fsg_text(d: DFA, name: str = "fbcli") -> str:
    """pocketsphinx FSG text with one final state and no null transitions.

    An FSG has a single FINAL_STATE; rather than null arcs from every accepting state,
    a word that can end the sentence gets a second arc straight to the final state.
    Probabilities: uniform over the arcs that leave a state.
    """
    final = d.n
    lines = [f"FSG_BEGIN {name}", f"NUM_STATES {d.n + 1}", "START_STATE 0", f"FINAL_STATE {final}"]
    for q, out in enumerate(d.arcs):
        arcs = []
        for w in sorted(out):
            r = out[w]
            if d.arcs[r]:
                arcs.append((r, w))
            if r in d.finals:
                arcs.append((final, w))
        for r, w in arcs:
            lines.append(f"TRANSITION {q} {r} {1.0 / len(arcs):.6f} {w}")
    lines.append("FSG_END")
    return "\n".join(lines) + "\n"


def sizes_of_fsg_text(text: str) -> tuple[int, int]:
    """(states, arcs) of the automaton `to_fsg_text` wrote: its states but the added final one, and
    its arcs — the distinct (state, word) transitions (an arc into an accepting state that goes on
    was written twice, once to the final state)."""
    states, arcs = 0, set()
    for line in text.splitlines():
        if line.startswith("NUM_STATES "):
            states = int(line.split()[1]) - 1
        elif line.startswith("TRANSITION "):
            _, q, _, _, w = line.split(maxsplit=4)
            arcs.add((q, w))
    return states, len(arcs)


def accepts(d: DFA, words: list[str] | tuple[str, ...]) -> bool:
    """Whether the word sequence is a sentence of the automaton."""
    q = 0
    for w in words:
        nxt = d.arcs[q].get(w)
        if nxt is None:
            return False
        q = nxt
    return q in d.finals
