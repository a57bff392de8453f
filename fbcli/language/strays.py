"""Words fbcli does not know that sit where nothing is asked of the robot, so may be left out.

Any word the grammar, the lexicon and the spelling rule do not know may be anything: in the slot of
a verb or an object ("paint the cube red", "put the kettle on", "spin faster") it names something
fbcli cannot do, and the utterance is refused. But people wrap a request in words of their own that
carry nothing for the robot: a vocative or an interjection ("make it a lot faster yaar", «más a la
izquierda, pana»), a tag, a filler before the verb ("dude move it left"). `find` says which unknown
words of an utterance sit only in such places, judged by structure, not by the word:

* a clause of its own (between commas or marks) of at most `MAX_CLAUSE` words, each unknown or a
  filler, beside a clause with words fbcli knows (a vocative, an interjection: «ahí está, joya»);
* the first word of a clause, right before a verb of the grammar or a courtesy word ("bro put it
  on the shelf"), never before anything else ("dance to the left": the verb's own slot);
* the last word of a clause, after a word that does not open a slot: not after a verb ("press
  play"), a subject or a modal ("can you dance"), an article, a possessive, a preposition or a
  number ("turn left at the lights"), nor after a noun or a noun's modifier that follows one ("put
  it on the left burner", "… on the table lamp": the noun of that phrase; "a bit more gently zorp"
  is a tag).

Every unknown word must be one of those, at most `MAX_STRAYS` of them and at most `MAX_SHARE` of
the words ("slower dude" may be "faster music": too little is known), or there are none (an
utterance with an unknown word elsewhere is refused whole). The fallback reads the utterance
without them and asks, never acts.
"""
from __future__ import annotations

import re
from typing import Callable

from fbcli.language.lexicon import WORD

MAX_STRAYS = 2
MAX_CLAUSE = 2
MAX_SHARE = 1 / 3       # of the utterance's words: the words fbcli knows must say most of it

_CLAUSE = re.compile(r"(?:(?<!\d)[.,]|[.,](?!\d)|[;:!?¿¡…()\"«»“”])+|\s-\s")   # not a decimal point
_WORD = WORD                # lexicon.py's one word pattern

# Words after which the next word fills a slot (an object, a place, an amount): never a stray.
SLOT_OPENERS = frozenset("""
the a an this that these those my your his her our their its some any every each no another other
of to in on at into onto from with for by under over near next behind beside inside off up down
than more less most much very too so is are was be get please
you i we they he she it me us him them can could would will should must shall
it's that's i'm you're he's she's we're they're there's here's isn't aren't
la el los las un una unos unas lo le les mi mis tu tus su sus nuestro este esta estos estas ese esa
esos esas aquel aquella otro otra del al de en a con para por sobre bajo tras hacia hasta entre
más menos muy tan es está son te se nos me
""".split())

# Courtesy and modal words a stray may come right before ("mate, could you …", "bro please …").
_BEFORE = frozenset("""
please kindly could would can will you just now then ok okay so and that's it's you're i'm we're
there's let's
por porfa puedes podrías podrias me ahora ya bueno y
""".split())


def _clauses(text: str) -> list[list[tuple[str, int, int]]]:
    """The words of each clause of `text` as (lower-case word, start, end)."""
    out, start = [], 0
    for m in list(_CLAUSE.finditer(text)) + [None]:
        stop = m.start() if m else len(text)
        words = [(w.group().lower().replace("’", "'"), w.start() + start, w.end() + start)
                 for w in _WORD.finditer(text[start:stop])]
        if words:
            out.append(words)
        if m:
            start = m.end()
    return out


# Words that open a noun phrase: after one, the words up to the noun are its modifiers.
NP_OPENERS = frozenset("""
the a an this that these those my your his her our their its some any every each another
of to in on at into onto from with for by under over near behind beside inside
la el los las un una unos unas mi mis tu tus su sus este esta estos estas ese esa esos esas aquel
del al de en con para por sobre bajo tras hacia hasta entre
""".split())
# Amount words that end a hedge ("a bit yaar", "a little mate"): no noun follows them.
_AMOUNTS = frozenset("bit little lot touch tad smidge notch hair fraction poco poquito pelín pelin pizca".split())


def _in_a_noun_phrase(words: list[str], k: int, noun) -> bool:
    """Whether the last word `words[k]` ends a noun phrase opened two words before ("the brisk
    walk", "on the table lamp"; not "a bit zorp"), or follows a noun-like word after another
    opener ("more sugar zorp"; not "more gently zorp", "that's lovely zorp")."""
    if k < 2 or words[k - 2] not in SLOT_OPENERS:
        return False
    if words[k - 2] in NP_OPENERS:
        return words[k - 1] not in _AMOUNTS
    return noun(words[k - 1])


def find(text: str, known: Callable[[str], bool], verb: Callable[[str], bool],
         filler: Callable[[str], bool], noun: Callable[[str], bool] = lambda w: True,
         aside: Callable[[str], bool] | None = None) -> list[tuple[int, int]]:
    """The (start, end) spans in `text` of its unknown words when every one is a stray (see the
    module docstring); [] when there is none, or any unknown word is in a slot, or too many.
    `noun` tells a word that may head or modify a noun phrase ("table", "left", "red"): after one
    that follows an article, an unknown word is that phrase's noun. `aside` tells a word that is
    no word fbcli knows as such, though it may be a close spelling of one that names nothing
    ("eish", "ang"): in a clause of its own such words are strays too (default: unknown words)."""
    clauses = _clauses(text)
    found, apart = [], 0
    aside = aside or (lambda w: not known(w))
    for n, clause in enumerate(clauses):
        words = [w for w, _, _ in clause]
        alone = (len(words) <= MAX_CLAUSE and all(aside(w) or filler(w) for w in words)
                 and any(known(w) and not filler(w) for i, c in enumerate(clauses) if i != n for w, _, _ in c))
        for k, (w, s, e) in enumerate(clause):
            if known(w) and not (alone and (aside(w) or filler(w))):
                continue
            before = words[k - 1] if k else None
            after = words[k + 1] if k + 1 < len(words) else None
            if alone:
                apart += 1
            elif k == 0 and after is not None and known(after) and (verb(after) or after in _BEFORE):
                pass
            elif (after is None and before is not None and known(before) and not verb(before)
                  and before not in SLOT_OPENERS and not before[0].isdigit()
                  and not _in_a_noun_phrase(words, k, noun)):
                pass
            else:
                return []
            found.append((s, e))
    total = sum(len(c) for c in clauses)
    # a word set apart by commas counts for no share: "wug, wonderful" is "wonderful"
    return found if len(found) <= MAX_STRAYS and len(found) - apart <= MAX_SHARE * total else []


def without(text: str, spans: list[tuple[int, int]]) -> str:
    """`text` with the words at `spans` left out."""
    out, last = [], 0
    for s, e in sorted(spans):
        out.append(text[last:s])
        last = e
    out.append(text[last:])
    return "".join(out)
