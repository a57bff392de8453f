"""The last resort of the fallback: a correction rebuilt from the words that fix its meaning.

When the nearest-sentence search (fallback.py) finds nothing, an utterance such as "would it be
possible for you to perhaps shift the thing a wee bit more towards the left side" may still hold
every word a correction needs: one direction ("left": axis and sign) and maybe a hedge ("a wee bit":
the level). `propose` classifies every word: a direction word, a hedge word, or a framing word
(courtesy, pronouns, modals, moving verbs) that carries nothing. The canonical in-grammar sentence
("a little more to the left") is proposed, never acted on, only when

* every word is one of those classes (an unknown verb, object, place or number: refused, so an
  out-of-domain request is never mapped);
* exactly one direction is named (two: ambiguous), and no hedge of the other size;
* no word that turns or reframes the meaning is there ("too", "not", "less", "back", «tan», «muy»,
  a complaint's "it's": "too far left" means go right, and the grammar reads those itself).
"""
from __future__ import annotations

import re

from fbcli.language import lexicon
from fbcli.language.lexicon import WORD

# (axis, direction) -> the canonical phrase, English / Spanish; the hedge goes in front.
_PHRASE = {
    "en": {("x", -1): "more to the left", ("x", 1): "more to the right", ("z", 1): "higher",
           ("z", -1): "lower", ("y", -1): "closer", ("y", 1): "farther", ("speed", 1): "faster",
           ("speed", -1): "slower", ("force", 1): "harder", ("force", -1): "gentler"},
    "es": {("x", -1): "más a la izquierda", ("x", 1): "más a la derecha", ("z", 1): "más arriba",
           ("z", -1): "más abajo", ("y", -1): "más cerca", ("y", 1): "más lejos",
           ("speed", 1): "más rápido", ("speed", -1): "más despacio", ("force", 1): "más fuerte",
           ("force", -1): "más suave"},
}
_HEDGE = {"en": {1: "a tiny bit ", 2: "a little ", 3: "", 4: "much ", 5: "very much "},
          "es": {1: "un poquito ", 2: "un poco ", 3: "", 4: "mucho ", 5: "muchísimo "}}

_X_L, _X_R, _UP, _DOWN = ("x", -1), ("x", 1), ("z", 1), ("z", -1)
_NEAR, _FAR, _FAST, _SLOW = ("y", -1), ("y", 1), ("speed", 1), ("speed", -1)
_HARD, _SOFT = ("force", 1), ("force", -1)

# Phrases first (read before single words): a direction that needs two or more words.
_PHRASES = [
    (("speed", "up"), _FAST), (("slow", "down"), _SLOW), (("towards", "me"), _NEAR),
    (("toward", "me"), _NEAR), (("direction", "of", "me"), _NEAR), (("away", "from", "me"), _FAR),
    (("closer", "to", "me"), _NEAR), (("nearer", "to", "me"), _NEAR), (("hacia", "mí"), _NEAR),
    (("hacia", "mi"), _NEAR),
] + [(("more", adj), meaning) for adjs, meaning in (
    (("far",), _FAR), (("near", "close"), _NEAR), (("fast", "quick"), _FAST), (("slow",), _SLOW),
    (("high",), _UP), (("low",), _DOWN), (("strong", "hard", "firm", "tight"), _HARD),
    (("soft", "gentle", "light", "loose"), _SOFT)) for adj in adjs]
_DIRECTION = {
    "left": _X_L, "leftwards": _X_L, "leftward": _X_L, "right": _X_R, "rightwards": _X_R,
    "rightward": _X_R, "up": _UP, "higher": _UP, "upwards": _UP, "upward": _UP, "raise": _UP,
    "down": _DOWN, "lower": _DOWN, "downwards": _DOWN, "downward": _DOWN, "closer": _NEAR,
    "nearer": _NEAR, "further": _FAR, "farther": _FAR, "away": _FAR, "faster": _FAST,
    "quicker": _FAST, "speedier": _FAST, "slower": _SLOW, "harder": _HARD, "firmer": _HARD,
    "tighter": _HARD, "stronger": _HARD, "softer": _SOFT, "gentler": _SOFT, "looser": _SOFT,
    "lighter": _SOFT, "weaker": _SOFT,
    "izquierda": _X_L, "derecha": _X_R, "arriba": _UP, "abajo": _DOWN, "cerca": _NEAR,
    "lejos": _FAR, "rápido": _FAST, "rapido": _FAST, "deprisa": _FAST, "despacio": _SLOW,
    "lento": _SLOW, "fuerte": _HARD, "suave": _SOFT, "flojo": _SOFT, "súbelo": _UP, "subelo": _UP,
    "sube": _UP, "bájalo": _DOWN, "bajalo": _DOWN, "baja": _DOWN, "fondo": _FAR, "acércalo": _NEAR,
    "acercalo": _NEAR, "aléjalo": _FAR, "alejalo": _FAR, "subas": _UP, "bajes": _DOWN,
}
# What a correction is about: present, it must agree with the direction's axis ("the grip a little
# gentler" is force; "the speed a bit lower" is not a move down, so it is refused).
_ABOUT = {"grip": "force", "force": "force", "pressure": "force", "squeeze": "force", "fuerza": "force",
          "presión": "force", "presion": "force", "speed": "speed", "pace": "speed", "velocity": "speed",
          "velocidad": "speed", "movement": "speed", "motion": "speed", "movimiento": "speed", "ritmo": "speed",
          "tempo": "speed", "strength": "force", "fuerzas": "force",
          # session 7: what people of other registers call speed and force
          "gas": "speed", "juice": "speed", "throttle": "speed", "feed": "speed", "feedrate": "speed",
          "rate": "speed", "prisa": "speed", "marcha": "speed", "caña": "speed", "rapidez": "speed",
          "gripper": "force", "clamping": "force", "clamp": "force", "muscle": "force", "welly": "force",
          "oomph": "force", "power": "force", "torque": "force", "pinch": "force", "agarre": "force",
          "apretón": "force", "apreton": "force", "potencia": "force"}
# Verbs of an amount: with what a correction is about they set its sign ("reduce the speed a
# little", «baja un poco la velocidad», "up the pressure"); so do the vertical words.
_AMOUNT_SIGN = {"reduce": -1, "decrease": -1, "lessen": -1, "cut": -1, "increase": 1, "boost": 1,
                "nerf": -1, "buff": 1, "easy": -1, "drop": -1, "lessen": -1, "lower": -1, "raise": 1,
                "soften": -1, "relax": -1, "reducí": -1, "reduce": -1, "baje": -1, "suba": 1, "aumentá": 1,
                "reducir": -1, "reduzca": -1, "disminuye": -1, "disminuir": -1, "aumenta": 1,
                "aumentar": 1, "incrementa": 1, "incrementar": 1}
# the hedge levels of the grammar's `hedge` rule (level 2 / level 1), kept equal to it by
# tests/test_readings_safety.py ("a touch", "a tad", «un poquito» are level 1 there); "wee" stays 2
# ("a wee bit" is level 2 in the grammar, "wee bit" 1)
_SMALL = {"little", "bit", "slightly", "wee", "somewhat", "poco"}
_TINY = {"tiny", "minimal", "minimally", "teeny", "poquitín", "poquitin", "pelito", "touch", "smidge",
         "smidgen", "tad", "fraction", "hair", "poquito", "pelín", "pelin", "pizca", "tantito"}
_LARGE = {"much", "lot", "lots", "loads", "way", "heaps", "considerably", "mucho", "harto",
          "bastante", "montón", "monton", "ton", "tonnes", "heap", "bunch", "nuff"} | lexicon.amount_words()
# Words that carry nothing for the robot: courtesy, pronouns, modals, moving verbs, articles.
_FRAMING = frozenset("""
a an the it this that thing one now then please kindly could would can will you your i i'm i'd we
me my us be being been is possible for to of towards toward side more bit just perhaps maybe
think should must need needs want wanted like move moving moved shift shifting go going bring
bringing push pushing pull pulling put putting take get make nudge slide scoot shove edge set
doing and okay ok so well um uh er oh hey sorry thanks thank mind if do try again again also only
robot direction position in from with but then quite very
ramp crank dial turn tone bump set adjust believe feel ought might may
better best great nice ideal ideally prefer preferred reckon guess suppose say honestly really
definitely probably kind as were done we're finished time round next on once currently where
por favor puedes podrías podrias quiero necesito lo la el un una más mas hacia al a de que se
poner mover muévelo muevelo mueve córrelo correlo corre llévalo llevalo lleva pon ponlo ahora
ya bueno oye mira gracias perdón perdon disculpa si porfa poquito correr va pa'l qué pena muevas pongas ponerlo moverlo eso esto mí
or o u
gustaría gustaria pusieras pusieses pusiera pongas tendría tendria debería deberia debe debes tiene
tienes estar estuviera quede quedara quedar intenta intente prueba trata ir vaya vayas esta vez
próxima proxima colocarlo dejarlo llevarlo creo parece pienso diría diria mejor ideal
""".split())
# Phrases that name nothing for the robot ("right now", "this time", "if it were", «esta vez»),
# left out before the words are read: "right" is no direction there, "were" / «esta» no complaint.
_NEUTRAL = [("right", "now"), ("right", "there"), ("right", "here"), ("right", "away"), ("this", "time"),
            ("next", "time"), ("if", "it", "were"), ("esta", "vez"), ("la", "próxima", "vez"),
            ("la", "proxima", "vez"), ("otra", "vez")]


def _without_phrases(words: list[str], phrases) -> list[str]:
    """`words` with every occurrence of one of `phrases` (tuples of words) left out."""
    out, i = [], 0
    while i < len(words):
        for phrase in phrases:
            if tuple(words[i:i + len(phrase)]) == phrase:
                i += len(phrase)
                break
        else:
            out.append(words[i])
            i += 1
    return out


def _without_neutral(words: list[str]) -> list[str]:
    return _without_phrases(words, _NEUTRAL)
# A comparison's tail that names nothing ("higher than that", "slower than before", «más arriba que
# antes»): left out.
_THAN = frozenset({"than", "que"})
_THAN_TAIL = frozenset("""
that this it is was it's before now last time where right currently there here one previous
eso esto antes ahora así asi la última ultima vez está esta estaba
""".split())
# Any of these and the meaning may be turned, or the grammar has a reading the rule would miss.
_TURNS = frozenset("""
not no don't dont never less too nor without other opposite reverse back past overshot ease
it's its was were went gone stop wait hold keep stay enough fine good
menos demasiado tan ni sin otra otro contrario revés reves está esta estaba muy quedó quedo
para pare espera detente quieto basta bien
""".split())
_SIDEWAYS = frozenset({"left", "right", "up", "down", "higher", "lower"})
_WORD = WORD                # lexicon.py's one word pattern (numbers with their decimals, "%")


def _direction_words(words: list[str]) -> tuple[list[tuple[str, int]], list[str]]:
    """The directions named in `words` (phrases first) and the words left to classify."""
    found, rest, i = [], [], 0
    while i < len(words):
        for phrase, meaning in _PHRASES:
            if tuple(words[i:i + len(phrase)]) == phrase:
                found.append(meaning)
                i += len(phrase)
                break
        else:
            w = words[i]
            if w in _DIRECTION:
                found.append(_DIRECTION[w])
            else:
                rest.append(w)
            i += 1
    return found, rest


# Words that name a direction or a manner even outside the rule's phrases ("it's that fast"): a
# clause holding one is never dropped.
_MEANING = frozenset(_DIRECTION) | frozenset(
    "close near far fast quick slow high low strong hard firm tight soft gentle light loose".split())
_SUBJECTS = frozenset({"it's", "its"})     # a complaint's subject: it turns only a clause with a manner word
_MARK = r"(?:(?<!\d)\.|\.(?!\d)|[?!;¿¡])"             # a full stop, not a decimal point
_CLAUSE = re.compile(_MARK + "+")


def _words(text: str) -> list[str] | None:
    """The words of `text`'s clauses that may matter: a clause after the first that names no
    direction, manner, number or turning word ("sorry, I'm being picky", "only if it's safe")
    is an afterthought and is left out; None when nothing is left."""
    kept = []
    for n, clause in enumerate(c for c in _CLAUSE.split(text) if c.strip()):
        words = [w.lower() for w in _WORD.findall(clause)]
        if n and not any(w in _MEANING or (w in _TURNS and w not in _SUBJECTS) or w[:1].isdigit() for w in words):
            continue
        kept += words
    return kept or None


def _without_than_tail(words: list[str]) -> list[str]:
    """`words` without a comparison's tail that names nothing ("… harder than that")."""
    for i, w in enumerate(words):
        if w in _THAN and i and words[i + 1:] and all(t in _THAN_TAIL or t in _FRAMING for t in words[i + 1:]):
            if w == "que" and not _THAN_TAIL & set(words[i + 1:]) - _FRAMING:
                continue                 # «quiero que lo muevas»: not a comparison
            return words[:i]
    return words


def propose(text: str, lang: str) -> str | None:
    """The canonical correction sentence `text` names, or None (see the module docstring)."""
    words = _words(text)
    words = words and _without_neutral(words)
    if not words or any(w in _TURNS or w[:1].isdigit() for w in words):
        return None
    words = [("more" if w in ("further", "farther") and _SIDEWAYS & set(words[i + 1:i + 4]) else w)
             for i, w in enumerate(words)]       # "further to the left": more to the left
    words = _without_than_tail(words)
    directions, rest = _direction_words(words)
    about = {_ABOUT[w] for w in rest if w in _ABOUT} - {"x", "y", "z"}
    if len(about) == 1:                # "lower the speed", «sube la fuerza», "reduce the pressure"
        (axis,) = about
        directions = [(axis, d[1]) if d[0] == "z" else d for d in directions]
        directions += [(axis, _AMOUNT_SIGN[w]) for w in rest if w in _AMOUNT_SIGN]
        rest = [w for w in rest if w not in _AMOUNT_SIGN]
        if not directions and ("more" in rest or "más" in rest or "mas" in rest):
            directions = [(axis, 1)]   # "more speed a little", "give it more gas", «más fuerza»
    if len(set(directions)) != 1:
        return None
    sizes = set()
    for w in rest:
        if w in _ABOUT:
            if _ABOUT[w] != directions[0][0]:
                return None
        elif w in _TINY:
            sizes.add(1)
        elif w in _LARGE:
            sizes.add(4)
        elif w in _SMALL:
            sizes.add(2)
        elif w not in _FRAMING:
            return None              # a word the rule does not know: it may be anything
    if len(sizes) > 1 and sizes != {1, 2}:
        return None                  # "a little ... a lot": which?
    level = min(sizes) if sizes else 3
    if level == 4 and "very" in rest:
        level = 5                    # "very much further"
    lang = lang if lang in _PHRASE else "en"
    return _HEDGE[lang][level] + _PHRASE[lang][directions[0]]


# Courtesy and afterthought clauses around a request ("Hi!", "thank you so much", "sorry to bother
# you", "if possible", «por favor», «qué pena»): none holds a direction, an object, a verb or a
# word that turns the meaning.
_COURTESY = frozenset("""
hi hello hey um umm uh er erm oh ah well ok okay so and but sorry so much very thank thanks you
i i'm am afraid being picky if possible that's alright with please of course for now just
kindly sir mate dear please could would mind bother to me it is
hola oye mira gracias muchas mil por favor porfa perdón perdon disculpa disculpe qué que pena
loco parce che güey wey tío tía hombre señor
easy steady there now
""".split())
_PIECES = re.compile(r"(?:(?<!\d),|,(?!\d)|" + _MARK + ")+")       # … and commas, not decimal ones


def pieces(text: str) -> list[str]:
    """The clauses of `text` that are not courtesy nor only fillers ("ugh", "yalla", «coño»: lexicon.py),
    split at punctuation and commas."""
    return [p.strip() for p in _PIECES.split(text)
            if _WORD.search(p) and not all(w.lower() in _COURTESY or w.lower() in lexicon.FILLERS
                                           for w in _WORD.findall(p))]


_COMPLAINT = frozenset({"too", "demasiado", "muy"})


def instruction(clauses: list[str]) -> str | None:
    """Of clauses that each say the same correction (checked by the caller), the instruction: the
    last without a complaint's "too" / «demasiado» / «muy» ("too fast, slow down please" -> "slow
    down please": the instruction decides the level; "faster, much faster": people escalate),
    else the last."""
    plain = [c for c in clauses if not _COMPLAINT & {w.lower() for w in _WORD.findall(c)}] or clauses
    hedged = [c for c in plain if _HEDGED & {w.lower() for w in _WORD.findall(c)}]
    return (hedged or plain)[-1] if clauses else None     # "un poco más lejos, al fondo": the hedge's level


_HEDGED = _SMALL | _TINY | _LARGE | {"very", "muchísimo", "poquito", "poquitín"}


def main_clause(text: str) -> str | None:
    """The one clause of `text` (split at punctuation and commas) that is not courtesy, when there
    are others that are: "Hi! Um, could you please put the screwdriver on the shelf? Thank you so
    much!" -> "could you please put the screwdriver on the shelf". None otherwise."""
    rest = pieces(text)
    return rest[0] if len(rest) == 1 and sum(1 for p in _PIECES.split(text) if _WORD.search(p)) > 1 else None


_KNOWN = (_FRAMING | _TURNS | frozenset(_DIRECTION) | frozenset(_ABOUT) | _SMALL | _TINY | _LARGE | _COURTESY | _THAN
          | frozenset(w for phrase, _ in _PHRASES for w in phrase))


def knows(word: str) -> bool:
    """Whether `word` (lower case) is one of the word classes this module reads."""
    return word in _KNOWN


def is_courtesy(word: str) -> bool:
    """Whether `word` (lower case) is a greeting, thanks, apology or politeness word."""
    return word in _COURTESY


_ALSO_NO_DIRECTION = frozenset({"right"})      # "right, pop the wrench on the shelf": "okay"


def keeps_directions(typed: list[str], kept, meaning: dict) -> bool:
    """Whether a candidate whose words are `kept` and whose Intent JSON is `meaning` says every
    direction `typed` names but it left out: a direction word dropped must be the candidate's own
    correction ("move it up higher" -> "higher"), never turn it into something else ("más cerca
    otra vez" -> «otra vez», a repeat)."""
    kept = {w.lower() for w in kept}
    for w in typed:
        low = w.lower()
        if low in kept or low not in _DIRECTION or low in _ALSO_NO_DIRECTION:
            continue
        axis, sign = _DIRECTION[low]
        if meaning.get("kind") != "correction" or (meaning.get("axis"), meaning.get("direction")) != (axis, sign):
            return False
    return True


# What clauses.py reads of these classes (the clause rules built on them).
WORD, COURTESY, FRAMING, TURNS, MEANING = _WORD, _COURTESY, _FRAMING, _TURNS, _MEANING
without_phrases = _without_phrases


def names_direction(word: str) -> bool:
    """Whether `word` (lower case) names a direction or a manner ("left", "near", "slower")."""
    return word in _MEANING


def denied_direction(clause: str):
    """(axis, sign) of the one direction a clause denies ("not left", «no a la izquierda», "not
    down"), else None: what a correction beside it may be the opposite of ("more to the right, not
    left")."""
    words = [w.lower() for w in _WORD.findall(clause)]
    if not words or words[0] not in lexicon.NEGATIONS:
        return None
    found, rest = _direction_words(words[1:])
    if len(set(found)) != 1 or any(w not in _FRAMING for w in rest):
        return None
    return found[0]
