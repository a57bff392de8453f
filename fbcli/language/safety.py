"""Shapes that must never act (issue 20, session 8's held-out writers): a yes/no question about
where or how something is ("is the hammer on the shelf?", «¿el martillo está en el estante?»), a
request whose object is a place ("move the table to the left", «mueve la mesa para allá»), and a
user "name" that is a state ("I'm knackered", «estoy cansado»). Pure word checks over the typed text."""
from __future__ import annotations

import re

from fbcli.language.lexicon import is_verb
from fbcli.language.tokens import fold, is_word, tokenise

_SEGMENT_END = re.compile(r"[.!?;:…]|\.\.\.")
_CLAUSE = re.compile(r"[,;…]|\.\.\.|—|-{2,}")

# a yes/no question's copula ("is it …", «¿está …»), its location/state words, and the modals or
# request verbs that make a question a polite request ("could it go …", «¿puedes poner …?»)
_EN_COPULA = frozenset("is are isn't aren't was were 's".split())
_EN_AFTER = frozenset("on in at under inside near by beside behind over above below".split())
_ES_ESTAR = frozenset("esta estan estaba estaban estara estaran".split())
_ES_SER = frozenset("es son".split())
_ES_AFTER = frozenset("el la los las un una en sobre dentro encima debajo bien mal listo lista".split())
_MODALS = frozenset(("can could would will may might should shall mind please "
                     "puedes puede podrias podria podes pueden podrian puedo podemos quieres quiere "
                     "querrias importa favor me").split())


# an approval asked ("is that ok?", «¿está bien así?»): left to the grammar and the fallback, as before
_APPROVING = frozenset(("is it that this that's it's ok okay fine good right correct alright better now so "
                        "like esta es bien asi eso esto ya vale correcto perfecto").split())


def _raw(text: str) -> list[str]:
    """The words of `text` as typed (tokens.tokenise: one apostrophe, no marks)."""
    return [t for t in tokenise(text) if is_word(t)]


def _words(text: str) -> list[str]:
    """The words of `text` in the shared fold (lower case, no accents)."""
    return [fold(w) for w in _raw(text)]


def _questions(text: str) -> list[str]:
    """The segments of `text` asked as questions: from «¿» (or the previous sentence end) to «?»,
    or from «¿» to the end when no «?» closes it."""
    out, start, opened = [], 0, False
    for i, ch in enumerate(text):
        if ch == "¿":
            if opened:
                out.append(text[start:i])
            start, opened = i + 1, True
        elif ch in ".!;:…" and not opened:
            start = i + 1
        elif ch == "?":
            out.append(text[start:i])
            start, opened = i + 1, False
    if opened:
        out.append(text[start:])
    return out


_WH = frozenset("what where how which who why when whats where's que donde como cual quien cuando cuanto".split())
_EN_DETERMINERS = frozenset("the my your these those a an".split())


def _inverted(words: list[str]) -> bool:
    """An English copula before its subject or a location ("is the cube …", "the pliers are on …"),
    with no modal after it ("is it… could it go higher" asks for a move) and no wh-word first."""
    if not words or words[0] in _WH:
        return False
    for i, w in enumerate(words[:-1]):
        if w in _EN_COPULA and (words[i + 1] in _EN_DETERMINERS or words[i + 1] in _EN_AFTER) and \
                not any(m in _MODALS for m in words[i + 1:]):
            return True
    return False


# a question for a reason ("why are you so slow?", «¿por qué vas tan lento?») is no request; "why
# don't you …", "why not …", «¿por qué no …?» suggest one and are left to the grammar and the fallback
_WHY = (("why",), ("how", "come"), ("por", "que"))
_SUGGESTING = frozenset("don't dont not no".split())


def reason_question(text: str) -> bool:
    """Whether `text` asks "why" / "how come" / «por qué» anywhere ("mate, why are you so slow"),
    not as a suggestion ("why not …", "why don't you …")."""
    words = _words(text)
    for i in range(len(words)):
        for opening in _WHY:
            n = len(opening)
            if tuple(words[i:i + n]) == opening and not (len(words) > i + n and words[i + n] in _SUGGESTING):
                return True
    return False


# a wh-question ("what is the time?", "Chale, how far?", «¿dónde está el martillo?»), after an optional
# interjection or name (one clause of one or two words): asks, never requests; "how about …", "what
# about …", "what if …", «¿qué tal …?», «¿y si …?» suggest a move and are left to the grammar and fallback
_SUGGESTS = frozenset("about 'bout bout if tal".split())
_ADDRESS_WORDS = 2
# a question about fbcli itself is a request for help or a report ("what can I say?", "how to use?",
# «¿qué sabes hacer?», «¿qué has aprendido?»): left to the grammar and the fallback
_ABOUT_FBCLI = frozenset(("help say use controls commands learned learnt taught ayuda ayudame ayudeme decir "
                          "digo usar uso funciona hacer aprendido").split())


def wh_question(text: str) -> bool:
    """Whether a question segment of `text` opens with a wh-word (what / where / when / who / which /
    how, «qué / dónde / cuándo / quién / cuál / cómo / cuánto»), after an optional interjection or
    name ("Chale, how far?", "Robbie, what time is it?"), not as a suggestion ("how about …")."""
    if _ABOUT_FBCLI & set(_words(text)):
        return False
    for segment in _questions(text):
        clauses = [c for c in (_words(c) for c in _CLAUSE.split(segment)) if c]
        if len(clauses) > 1 and len(clauses[0]) <= _ADDRESS_WORDS and clauses[0][0] not in _WH:
            clauses = clauses[1:]
        words = clauses[0] if clauses else []
        if words and words[0] in _WH - {"why"} and not (len(words) > 1 and words[1] in _SUGGESTS):
            return True
    return False


# "right now" / "right away" after no word of a move ("What is the time right now?", "do it right away"):
# a time, never the direction right; "to the right now", "more right now", "move right now" keep it
_TEMPORAL_RIGHT = re.compile(r"\b(right)(\s+)(now|away)\b", re.IGNORECASE)
_MOVE_BEFORE_RIGHT = frozenset(("the to more further farther bit little tad touch slightly go move turn shift "
                                "slide towards toward far your my").split())


def without_temporal_right(text: str) -> str:
    """`text` with each temporal "right now" / "right away" read as "now" (of the same length: the
    words' positions stay), unless a word of a move comes before "right"."""
    def now(m: re.Match) -> str:
        before = _words(text[:m.start()])
        if before and before[-1] in _MOVE_BEFORE_RIGHT:
            return m.group(0)
        return " " * len(m.group(1) + m.group(2)) + "now" + " " * (len(m.group(3)) - 3)
    return _TEMPORAL_RIGHT.sub(now, text)


def copula_question(text: str) -> bool:
    """Whether `text` asks a yes/no question about where or how something is, with a copula and no
    modal or request word: "is the cube in the box?", "the pliers are on the table?", «¿está el cubo
    en la caja?», «¿el martillo está en el estante?» (not "can you put …?", «¿puedes poner …?»);
    in English also unmarked ("mate, is the hammer on the shelf"), as a «¿» alone marks Spanish;
    and a question for a reason ("why are you so slow?", reason_question) or a wh-question
    ("what is the time right now?", wh_question)."""
    if reason_question(text) or wh_question(text):
        return True
    for segment in _questions(text):
        words = _words(segment)
        if not words or set(words) <= _APPROVING:
            continue
        if _inverted(words):
            return True
        if any(w in _MODALS for w in words):
            continue
        clauses = [_words(c) for c in _CLAUSE.split(segment)]
        if any(c and c[0] in _EN_COPULA for c in clauses):
            return True
        for i, w in enumerate(words):
            nxt = words[i + 1] if i + 1 < len(words) else ""
            if w in _ES_ESTAR and (nxt in _ES_AFTER or i > 0 or nxt == ""):
                return True
            if w in _ES_SER and i == 0:                       # «¿es el cubo rojo?»
                return True
    return any(_inverted(_words(s)) for s in re.split(r"[.!?;:…]", text))


# a statement of where or how a tool is ("the hammer's on the shelf", "the cube is still in the box",
# «el martillo está en el estante»): a determiner, a tool or place, a copula; for "it" / «eso» a copula
# and a word of place after it ("it's on the shelf"; not "it's too far left", a complaint)
_TOOLS = frozenset(("hammer hammers cube cubes block blocks screwdriver screwdrivers wrench wrenches spanner "
                    "spanners pliers button martillo cubo bloque destornillador llave alicates tenazas boton "
                    "box table shelf caja mesa estante estanteria repisa balda").split())
_EN_STATED = frozenset("is was are were isn't wasn't seems looks sits stays remains".split())
_ES_STATED = frozenset("esta estan estaba estaban sigue siguen queda quedan quedo quedaron".split())
_PLACED = frozenset("on in at inside under near by beside behind here there en sobre dentro encima debajo "
                    "aqui ahi alli".split())
_STATE_DETERMINERS = frozenset("the my your this that these those el la los las mi tu este ese esta esa".split())
_STILL = frozenset("still already not now sitting lying".split())


def copula_statement(text: str) -> bool:
    """Whether `text` says where or how something is: "the hammer's on the shelf", "the pliers are on
    the table", «el martillo está en el estante», "it's in the box" (not "it's too far left"). The
    statement opens a clause that only a word of address or an interjection comes before ("mate, the
    hammer's on the shelf"; not "not so strong, the cube is not made of steel": a reason)."""
    for k, clause in enumerate(c for c in re.split(r"[,;.!?…¿¡]|\.\.\.|—", text) if _words(c)):
        words = _words(clause) + ["", "", ""]
        first, second = words[0], words[1]
        if first in _STATE_DETERMINERS and (second in _TOOLS or second[:-2] in _TOOLS and second.endswith("'s")):
            cop, after = ("is", words[2]) if second.endswith("'s") else (words[2], words[3])
            if (cop in _EN_STATED or cop in _ES_STATED) and (after in _PLACED or after in _STILL or after == "to"
                                                             or after == "" and second.endswith("'s")):
                return _alone(text, k)        # "the cube is fragile, so gentler please": a reason, no statement
        if first in ("it's", "its") and second in _PLACED or \
                first in ("it", "eso", "esto") and (second in _EN_STATED or second in _ES_STATED) and words[2] in _PLACED:
            return _alone(text, k)
        if len(_words(clause)) > 1 or is_verb(first):      # a clause that says something: no statement after it
            return False
    return False


def _alone(text: str, k: int) -> bool:
    """Whether the clauses after the `k`-th (with words) are at most a tag or a word of address (two
    words): "the hammer's on the shelf, right?", not "…, put it in the box"."""
    later = [c for c in re.split(r"[,;.!?…¿¡]|\.\.\.|—", text) if _words(c)][k + 1:]
    return all(len(_words(c)) <= 2 and not is_verb(_words(c)[0]) for c in later)


# places and furniture a request may name as its object by mistake (fbcli moves only the tools)
PLACE_WORDS = frozenset(("table tables shelf shelves box boxes bin crate desk bench workbench floor wall tray "
                         "cupboard drawer counter rack mesa mesas estante estantes estanteria repisa caja cajas "
                         "banco suelo pared bandeja cajon armario mueble").split())
_DETERMINERS = frozenset("the this that a an my your these those el la los las este esta ese esa un una mi tu".split())


def moved_place(text: str) -> str | None:
    """The place a request names as its object ("move the table to the left" -> "table", «mueve la
    mesa para allá» -> "mesa"), else None: a verb, a determiner, then a place word."""
    raw = _raw(text)
    words = [fold(w) for w in raw]
    for i in range(len(words) - 2):
        if is_verb(words[i]) and words[i + 1] in _DETERMINERS and words[i + 2] in PLACE_WORDS:
            return raw[i + 2]
    return None


# states and feelings said with "I'm" / «estoy» / «soy», never a name (a name is anything else)
STATE_WORDS = frozenset((
    "tired knackered exhausted hungry thirsty sleepy bored busy done ready fine ok okay good great well sick ill "
    "sorry happy sad angry mad cold hot lost confused new here back late early sure afraid scared nervous "
    "finished stuck annoyed frustrated cool right wrong home away off out not so very really just "
    "kinda starving shattered wiped pooped crackered gutted chuffed "
    "cansado cansada agotado agotada hambriento hambrienta sediento sedienta aburrido aburrida ocupado ocupada "
    "listo lista bien mal enfermo enferma contento contenta triste enfadado enfadada nuevo nueva aqui alli "
    "perdido perdida confundido confundida seguro segura nervioso nerviosa harto harta muy "
    "frio caliente malo mala bueno buena reventado reventada molido molida muerto muerta").split())
_STATE_ENDINGS = ("ed", "ing", "ado", "ada", "ido", "ida", "ados", "adas", "idos", "idas", "oso", "osa")


def state_not_name(name: str) -> bool:
    """Whether a user "name" is a state or feeling ("knackered", "tired", «cansado», «nuevo aquí»):
    one of STATE_WORDS, or a lower-case word of 7 letters or more with a participle's or
    adjective's ending ("eve", "ted", «ana maría» stay names; capitalised, any word but those)."""
    words = name.split()
    if not words:
        return False
    folded = [fold(w.lower()) for w in words]
    if any(w in STATE_WORDS for w in folded):
        return True
    return words[0] == words[0].lower() and len(folded[0]) >= 7 and folded[0].endswith(_STATE_ENDINGS)
