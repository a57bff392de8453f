"""How the clauses of an utterance relate, for the fallback (fallback.py): which one the speaker means.

A self-repair ("move it left, no, right": `repair`), a request frame around a sentence of the
grammar ("would you be so kind as to … for me": `frame_words`, `is_frame`), an explanation after or
before the request ("…, it's fragile": `explanation`, `without_so`), a question tag ("…, right?":
`without_tag`). Word classes, not sentences; the classes of slots.py (framing, courtesy, words that
turn or name a meaning) are the ground they are built on.
"""
from __future__ import annotations

import re

from fbcli.language.repair import markers
from fbcli.language.slots import COURTESY, FRAMING, MEANING, TURNS, WORD, without_phrases


# Self-repairs: what follows the last marker is what the speaker means ("move it left, no, right", "a
# bit higher, I mean lower", «más a la izquierda, digo, a la derecha», "perfect, but a tad slower").
# The markers are repair.py's one list (`markers()`, shared with the readings): a clause made only of
# marker words ("no", "no wait", "sorry", «perdón») is a marker; so are the openings at a clause's
# start ("rather", «mejor», «digo»), a contrast ("but", «pero», «sino») anywhere but first in a clause,
# and the two-word markers ("I mean", «o sea») anywhere. A lone "no" inside a clause is not one ("no
# need to rush"); a hesitation ("um", «este») counts only beside a marker word.
_MARKERS = markers()
_REPAIR_ALONE = _MARKERS.words
_HESITATION = frozenset(w for p in _MARKERS.hesitations for w in p)
_CONTRAST = frozenset(w for p in _MARKERS.contrasts for w in p)
_REPAIR_LEAD = tuple(p[0] for p in _MARKERS.openings if len(p) == 1) + tuple(sorted(_CONTRAST))
_REPAIR_PHRASE = tuple(sorted(_MARKERS.pairs))
_CLAUSE_SPAN = re.compile(r"(?:\d[.,]\d|[^.?!;¿¡,])+")


def repair(text: str) -> tuple[str, str] | None:
    """(what was said before the last self-repair marker, what follows it) in `text`, or None when
    there is no marker or nothing after it but courtesy."""
    cut = None                        # (end of the marker, start of the marker)
    for m in _CLAUSE_SPAN.finditer(text):
        words = [(w.group().lower(), m.start() + w.start(), m.start() + w.end())
                 for w in WORD.finditer(m.group())]
        if not words:
            continue
        if all(w in _REPAIR_ALONE or w in _HESITATION for w, _, _ in words) and any(
                w in _REPAIR_ALONE for w, _, _ in words):
            cut = (m.end(), m.start())
            continue
        if words[0][0] in _REPAIR_LEAD and len(words) > 1:
            cut = (words[0][2], words[0][1])
        for i in range(len(words) - 1):
            if words[i][0] in _CONTRAST and i:
                cut = (words[i][2], words[i][1])
            if (words[i][0], words[i + 1][0]) in _REPAIR_PHRASE and i + 2 < len(words):
                cut = (words[i + 1][2], words[i][1])
    if cut is None:
        return None
    after = text[cut[0]:]
    if not any(w.lower() not in COURTESY for w in WORD.findall(after)):
        return None
    return text[:cut[1]], after


# Request frames around a sentence the grammar reads ("would you be so kind as to …", "… for me",
# "… when you get a chance", «me haces el favor de …», «… cuando puedas»): words that ask nothing
# of the robot. `frame_words` leaves out the phrases first ("if you don't mind": the only "don't"
# a frame may hold).
_FRAME_PHRASES = [("if", "you", "don't", "mind"), ("if", "you", "dont", "mind"), ("don't", "mind"),
                  ("when", "you", "get", "a", "chance"), ("when", "you", "get", "the", "chance"),
                  ("when", "you", "can"), ("if", "you", "can"), ("shall", "we"), ("will", "you"),
                  ("would", "you"), ("a", "ver"), ("cuando", "puedas"), ("si", "puedes"),
                  ("me", "haces", "el", "favor", "de"), ("hazme", "el", "favor", "de"),
                  ("assist", "me", "to"), ("assist", "me", "in"), ("assist", "me", "with"), ("help", "me", "to"),
                  ("help", "me"), ("ayúdame", "a"), ("ayudame", "a"), ("ayúdeme", "a"), ("ayudeme", "a"),
                  ("me", "ayudas", "a"), ("me", "ayuda", "a"), ("me", "hace", "el", "favor", "de"),
                  ("hágame", "el", "favor", "de"), ("hagame", "el", "favor", "de"), ("tenga", "la", "bondad", "de"),
                  ("ten", "la", "bondad", "de"), ("sería", "tan", "amable", "de"), ("seria", "tan", "amable", "de"),
                  ("haz", "el", "favor", "de"), ("por", "favor"), ("for", "me"), ("para", "mí"),
                  ("para", "mi"), ("that", "would", "be", "great"), ("that'd", "be", "great"),
                  ("that", "would", "be", "nice"), ("that'd", "be", "nice"), ("would", "be", "great"),
                  ("if", "possible"), ("if", "you", "could"), ("te", "lo", "agradecería"),
                  ("te", "lo", "agradeceria"), ("si", "no", "es", "molestia"), ("si", "es", "posible"),
                  ("si", "se", "puede"), ("to", "me"), ("a", "mí"), ("a", "mi"),
                  ("when", "you're", "ready"), ("when", "you", "are", "ready"), ("in", "your", "own", "time"),
                  ("whenever", "you're", "ready"), ("whenever", "you", "can"), ("whenever",),
                  ("cuando", "quieras"), ("cuando", "estés", "listo"), ("cuando", "puedas"),
                  ("that's", "all"), ("nada", "más"), ("nada", "mas"), ("eso", "es", "todo"),
                  ("in", "a", "minute"), ("in", "a", "moment"), ("in", "a", "sec"), ("in", "a", "second"),
                  ("in", "a", "jiffy"), ("today", "would", "be", "nice"), ("today", "would", "be", "great"),
                  ("sometime", "today"), ("hoy", "mismo"), ("be", "a", "dear", "and"), ("be", "a", "love", "and"),
                  ("be", "a", "darling", "and"), ("be", "a", "sweetheart", "and"), ("be", "a", "pet", "and"),
                  ("be", "a", "good", "boy", "and"), ("be", "a", "good", "robot", "and"), ("en", "un", "momento"), ("en", "un", "minuto"), ("en", "un", "rato")]
_FRAME = FRAMING | COURTESY | frozenset("""
so kind as for what is need needs now next then first let's lets shall we alright all right
really actually okay go ahead time chance please thanks
ahora luego primero vale bueno venga oye mira
""".split())


def frame_words(words: list[str]) -> list[str]:
    """The words of `words` (lower case) left when its request-frame phrases are taken out (each
    then checked with `is_frame`)."""
    return without_phrases(words, _FRAME_PHRASES)


def is_frame(word: str) -> bool:
    """Whether `word` (lower case) may frame a request and carry nothing: courtesy, modals,
    subject pronouns, framing; never a word that turns or names a meaning, nor an object pronoun."""
    return word in _FRAME and word not in TURNS and word not in MEANING and word not in _PRONOUNS


_PRONOUNS = frozenset({"me", "us", "him", "her", "them", "mí", "nos"})   # outside only in "for me", "to me"


# An explanation after a request ("not so strong, the cube is not made of steel", "slower,
# because it's fragile", «más despacio, que se cae»): a clause that starts with a reason word or
# states something (a copula), naming no direction, manner, amount or number and ordering nothing.
_REASON = frozenset("because since cause cos cuz coz bc bcs 'cause as porque que pues ya como".split())
_COPULA = frozenset("is are was were it's that's isn't wasn't es está esta son están estan estaba era".split())
_NO_REASON = frozenset("too less more other back demasiado menos más mas otro otra "
                       "what how where who why which when qué cómo dónde quién por qué cuál cuándo".split())   # nor a question


# … or says what would happen, or how the speaker feels or stands (session 7: "you will break it",
# "you're gonna drop it", «no lo vaya a romper», "I am scared", "we got no time", "I'm done", «tengo
# prisa»): a harm, a feeling or a state word, in any clause that names no direction or manner.
_CONSEQUENCE = frozenset("""
break breaking broke broken drop dropping dropped crush crushing crushed damage damaging smash smashing
spill spilling fall falling fell hurt hurting ruin ruining scratch crack bend dent snap snapping
romper rompe rompa rompas romperlo romperla rompes caer cae caiga caigas cayendo dañar daña dañes dañe
aplastar aplasta aplastes estropear estropea estropees quebrar quiebra quiebres partir
scared afraid nervous worried scary frightening hurry rush time late
miedo prisa apuro tiempo nervioso nerviosa asustado asustada asusta renta tarde
done finished finish through out terminado terminada acabado acabada acabé terminé
wrong oops
day days forever ages waiting mess messed escachar escacharlo escacharla chafar chafarlo espachurrar
""".split())


# … or says what the speaker wants the thing for (session 9: a purpose, "so I can see it", "I want to
# use it", West African "make I see am", «que lo necesito», «para que lo vea»)
_PURPOSE = [("so", "i"), ("so", "that"), ("so", "we"), ("make", "i"), ("make", "we"), ("mek", "i"), ("mek", "mi"),
            ("in", "order", "to"), ("i", "want", "to"), ("i", "wanna"), ("i", "need", "to"), ("i", "need", "it"),
            ("i", "want", "it"), ("i", "need", "that"), ("i'm", "going", "to"), ("i'm", "gonna"), ("i", "go"),
            ("para", "que"), ("que", "lo", "necesito"), ("que", "la", "necesito"), ("lo", "necesito"),
            ("la", "necesito"), ("lo", "quiero"), ("la", "quiero"), ("que", "lo", "quiero"), ("que", "la", "quiero"),
            ("quiero", "usarlo"), ("quiero", "usarla"), ("voy", "a")]


def purpose(words: list[str]) -> bool:
    """Whether `words` (lower case) open with a purpose lead (`_PURPOSE`)."""
    return any(tuple(words[:len(p)]) == p for p in _PURPOSE)


# The speaker's own mistake (session 9): "my mistake", "I made a mistake", "my bad", «me equivoqué», «error
# mío». After a request it takes the request back (nothing is asked: "move it left, my mistake"); beside
# an undo it is the undo's reason ("undo, I made a mistake": the parser acts on the undo).
_MISTAKE_WORDS = frozenset("mistake mistakes misspoke equivoqué equivoque equivocado equivocada confundí confundi".split())
_MISTAKE_PHRASES = [("my", "bad"), ("my", "fault"), ("my", "error"), ("error", "mío"), ("error", "mio"),
                    ("culpa", "mía"), ("culpa", "mia"), ("i", "messed", "up"), ("i", "goofed"), ("i", "screwed", "up")]


def owns_mistake(clause: str) -> bool:
    """Whether `clause` says the speaker made a mistake, and names no direction, manner or number."""
    words = [w.lower() for w in WORD.findall(clause)]
    said = bool(_MISTAKE_WORDS & set(words)) or any(
        tuple(words[i:i + len(p)]) == p for p in _MISTAKE_PHRASES for i in range(len(words)))
    return said and not any(w in MEANING or w[:1].isdigit() for w in words)


def explanation(clause: str, verb) -> bool:
    """Whether `clause` only explains (see above); `verb` tells a verb of the grammar."""
    words = [w.lower() for w in WORD.findall(clause)]
    if words and purpose(words):
        return not any(w in MEANING or w in _NO_REASON or w[:1].isdigit() for w in words)
    if not words or not (words[0] in _REASON or _COPULA & set(words) or _CONSEQUENCE & set(words)):
        return False
    return not any(w in MEANING or w in _NO_REASON or w[:1].isdigit() for w in words) and not verb(words[0])


_SPLIT_AT = frozenset("que porque because cause 'cause cuz coz cos since otherwise or".split())


def reason_split(clause: str) -> list[str] | None:
    """`clause` cut before its first reason word when what follows explains ("more gently or you will
    break it", «más suave que lo vas a romper»), else None."""
    words = list(WORD.finditer(clause))
    for k, w in enumerate(words[1:], 1):
        low = w.group().lower()
        if purpose([x.group().lower() for x in words[k:]]) and explanation(clause[w.start():], lambda _: False):
            return [clause[:w.start()], clause[w.start():]]
        if low in _SPLIT_AT or low in _SUBJECTS:
            before, after = clause[:w.start()], clause[w.start():]
            rest = {x.lower() for x in WORD.findall(after)}
            if (low in _SPLIT_AT or _CONSEQUENCE & rest) and explanation(after, lambda _: False):
                return [before, after]
            if low in _SPLIT_AT:
                return None
    return None


# Subjects that may open an explanation with no reason word before it ("not so hard you're gonna
# break it", «más despacio lo vas a tirar»).
_SUBJECTS = frozenset("you you're you'll you'd it it'll it's later lo la se te".split())


_SO = (("so",), ("and", "so"), ("therefore",), ("así", "que"), ("asi", "que"), ("entonces",), ("por", "eso"),
       ("then",))


def without_so(clause: str) -> str:
    """`clause` without a leading "so" / «así que» / «entonces» (what follows an explanation)."""
    words = list(WORD.finditer(clause))
    low = [w.group().lower() for w in words]
    for lead in _SO:
        if tuple(low[:len(lead)]) == lead and len(words) > len(lead):
            return clause[words[len(lead)].start():]
    return clause


# Question tags that ask nothing of the robot: the last clause, with a question mark ("way faster,
# right?", "…, yeah?", «…, ¿vale?», «…, ¿me entiendes?»).
_TAGS = frozenset({
    ("right",), ("yeah",), ("ok",), ("okay",), ("yes",), ("innit",), ("you", "know"), ("you", "see"), ("got", "it"),
    ("ok", "then"), ("alright",), ("eh",), ("no",),
    ("vale",), ("sí",), ("si",), ("ok",), ("no",), ("me", "entiendes"), ("entiendes",), ("sabes",), ("ves",),
    ("de", "acuerdo"), ("verdad",), ("cierto",), ("ya",), ("dale",), ("listo",),
    ("can",), ("can", "or"), ("or", "not"), ("lah",), ("ah",), ("leh",), ("abi",), ("shey",), ("nuh",)})
_TAG = re.compile(r"[,;]\s*[¿]?\s*([^\W\d_]+(?:['’][^\W\d_]+)*(?:\s+[^\W\d_]+)?)\s*\?+\s*$")


def without_tag(text: str) -> str:
    """`text` without a question tag as its last clause (see `_TAGS`), else `text`."""
    m = _TAG.search(text)
    if m and tuple(m.group(1).lower().split()) in _TAGS and WORD.search(text[:m.start()]):
        return text[:m.start()]
    return text
