"""What the clauses of a refused utterance say together, each clause parsed on its own.

* `agreed`: the same correction said twice, a complaint and its remedy ("too fast, slower", "too
  high, bring it down", «es demasiado rápido, más lento») or the remedy in other words ("lower, very
  very much lower"): when every clause is a correction with a direction, all the same feedback, axis
  and direction, the utterance is that correction, at the one level or amount any of them gives (a
  clause with no hedge is level 3 and says nothing about the size). Two sizes ("a bit lower, a lot
  lower") or two directions ("left, right") are no agreement: nothing is read, the fallback asks.
  An overshoot and its remedy ("you overshot it, back to the left a little", «te pasaste, pa'l otro
  lado un chin», "you've gone past it, the other way a bit"): the remedy, which says more.
* `one_request`: one request, and clauses that only echo it ("pick up the cube. the CUBE.") or
  explain it ("grip it harder, it's slipping").
* `two_requests`: two requests joined by "but" / "and" / «pero» / «y» ("put it on the shelf, but
  slowly"): one Intent holds one, so the parser refuses it and says how to ask for both.
"""
from __future__ import annotations

from typing import Callable

from fbcli.language import repair
from fbcli.language.build import NO_HEDGE
from fbcli.language.edges import DANGER_ES
from fbcli.language.intent import Correction, Intent
from fbcli.language.lexicon import EASING, NEGATIONS
from fbcli.language.tokens import fold, is_word, join, tokenise


# a clause that turns its request round ("not so hard", "don't squeeze so hard", «no tan rápido», "go
# easy on it", "take it easy") has its form's level (2, build.NOT_SO), not a size the speaker gave
_TURNING = frozenset(fold(w) for w in NEGATIONS | EASING)


def _turned(clause: str) -> bool:
    return any(fold(t) in _TURNING for t in tokenise(clause))


def clauses(text: str) -> list[str]:
    """The clauses of `text` set apart by punctuation (, ; . ! ? …), each as text; marks dropped."""
    out, cur = [], []
    for t in tokenise(text):
        if is_word(t) or t in ("%", "'") or t.isdigit():
            cur.append(t)
        elif cur and t not in ("'", "-"):
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return [join(c) for c in out]


def agreed(text: str, parse: Callable[[str], Intent | None]) -> Correction | None:
    """The one correction every clause of `text` says (above), or None. `parse(clause)`: its intent
    as an exact parse (readings included), or None."""
    parts = clauses(text)
    if len(parts) < 2:
        return None
    if len(parts) == 2:
        first = parse(parts[0])
        if _overshoot(first):
            remedy = parse(parts[1])
            if remedy is None and _back(parts[1]):             # "back a little": back by a little
                rest = [t for t in tokenise(parts[1]) if fold(t) not in _BACK]
                remedy = parse(join(rest)) if any(is_word(t) for t in rest) else None
            if not isinstance(remedy, Correction) or remedy.lang != first.lang:
                return None
            if _back(parts[1]) and (remedy.elliptical or (remedy.axis, remedy.direction) == ("y", 1)):
                # "you passed it, back a little", "overshot, bring it back a touch": back the way it came
                return Correction(None, None, None, remedy.level, remedy.amount, elliptical=True, reverse=True,
                                  lang=remedy.lang)
            return remedy if remedy.direction is not None or remedy.reverse else None
    said: list[Correction] = []
    plain: list[Correction] = []          # the clauses whose level is a size said (not a turned form's)
    for part in parts:
        intent = parse(part)
        if not isinstance(intent, Correction) or intent.elliptical or intent.reverse or intent.direction is None:
            return None
        said.append(intent)
        if not _turned(part):
            plain.append(intent)
    if len({(c.feedback, c.axis, c.direction) for c in said}) != 1 or not plain:
        return None
    sized = {(c.level, c.amount) for c in plain if c.level != NO_HEDGE or c.amount is not None}
    if len(sized) > 1:
        return None
    pick = next((c for c in plain if (c.level, c.amount) in sized), plain[0])
    langs = {c.lang for c in said}
    return pick if len(langs) == 1 else None


_BACK = frozenset(fold(w) for w in "back atrás vuelta".split())


def _back(clause: str) -> bool:
    """Whether a remedy says "back" (after an overshoot: the way it came, not away from the operator)."""
    return any(fold(t) in _BACK for t in tokenise(clause))


def _overshoot(intent: Intent | None) -> bool:
    """"you overshot it", «te pasaste»: the last correction turned round, with no direction of its own."""
    return isinstance(intent, Correction) and intent.reverse and intent.elliptical and intent.direction is None


# what joins two requests in one utterance ("put it on the shelf, but slowly", "move it left and up",
# «ponlo en la mesa, pero despacio», «… y luego …»), and the words after it that only sequence them
_JOINS = frozenset(fold(w) for w in "but and pero sino y".split())
_THEN = frozenset(fold(w) for w in "then also too luego después despues además ademas también tambien".split())


def two_requests(text: str, parse: Callable[[str], Intent | None]) -> tuple[str, str] | None:
    """The two requests `text` joins ("put it on the shelf, but slowly" -> ("put it on the shelf",
    "slowly")) when the words before a joining word and the words after it each parse as a command
    or a correction with a direction (`parse`: the exact intent, or None), not the same; else None. One Intent holds one request,
    so such an utterance is neither acted on nor asked about as half of itself."""
    tokens = tokenise(text)
    for k in range(len(tokens) - 1, 0, -1):
        if fold(tokens[k]) not in _JOINS:
            continue
        after = tokens[k + 1:]
        while after and (not is_word(after[0]) or fold(after[0]) in _THEN):
            after = after[1:]
        before = tokens[:k]
        while before and not is_word(before[-1]):
            before = before[:-1]
        if not before or not after:
            continue
        first, second = parse(join(before)), parse(join(after))
        if _request(first) and _request(second) and first != second:
            return join(before), join(after)
    return None


def _request(intent: Intent | None) -> bool:
    """A command, or a correction that names its direction ("more", «más» alone joins nothing:
    «más y más a la izquierda» is one request)."""
    return intent is not None and (intent.kind == "command" or
                                   (intent.kind == "correction" and getattr(intent, "direction", None) is not None))


def one_request(text: str, parse: Callable[[str], Intent | None], words: Callable[[str], list[str]],
                explains: Callable[[str], bool], amount: Callable[[str], bool]) -> Intent | None:
    """The one request `text` makes when every other clause only echoes it or explains it: "pick up
    the cube. the CUBE.", "slightly to the right. slightly.", "stop. just stop.", "grip it harder,
    it's slipping", «más rápido, que no tenemos todo el día». `parse(clause)`: its exact intent or
    None; `words(clause)`: its words without edge material (folded); `explains(clause)`: it only
    explains (clauses.explanation); `amount(clause)`: it is an amount alone (the grammar's
    bare_amount: "a lot, a lot more" says more, it echoes nothing). The request is a command, a
    correction or a meta request (an approval beside an explanation may be a complaint); an echo
    has only words of the request; an explanation comes after it ("is it going to rain, a bit more"
    explains nothing); no self-repair."""
    parts = clauses(text)
    if len(parts) < 2 or repair.split(tokenise(text)) is not None:     # "X, sorry, Y": a repair's
        return None
    said = [(part, parse(part), words(part)) for part in parts]
    for k, (part, intent, mine) in enumerate(said):
        if intent is None or intent.kind not in _ONE_REQUEST or not mine or set(mine) <= DANGER_ES:
            continue                 # "right, good morning": a direction word alone is no request
        whole = set(mine)

        def stands(j: int, other: str, o_intent: Intent | None, theirs: list[str]) -> bool:
            if j == k:
                return True
            if amount(other) and j < k:              # "a lot, a lot more": said again for more of it
                return False
            if o_intent is not None:                 # a clause that says something: only an echo
                return bool(theirs) and set(theirs) <= whole
            return not theirs or set(theirs) <= whole or (j > k and explains(other))
        if all(stands(j, *s) for j, s in enumerate(said)):
            return intent
        return None                  # the first request decides: a later one is no echo of an earlier
    return None


_ONE_REQUEST = frozenset({"command", "correction", "meta"})
