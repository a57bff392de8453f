"""Parser: text -> Intent with the one grammar; explains what it could not parse."""
from __future__ import annotations

import re
from dataclasses import replace
from typing import TYPE_CHECKING

from fbcli.language import grammar, numbers, repair, spelling
from fbcli.language.agreement import agreed, one_request, two_requests
from fbcli.language.agreement import clauses as agreement_clauses
from fbcli.language.build import IntentBuilder
from fbcli.language.clauses import explanation, owns_mistake
from fbcli.language.edges import DANGER_ES, SAYS_SOMETHING, THANKS, doubted, retracts
from fbcli.language.errors import ParseError
from fbcli.language.fallback import RELEASE_MESSAGE, Candidate, Fallback, nearest, release_asked
from fbcli.language.intent import Intent, lower_case_name
from fbcli.language.lexicon import PROHIBITIONS, RESPELLINGS, common_lang, is_verb, negates
from fbcli.language.lexer import UnexpectedInput
from fbcli.language.normalise import MAX_CHARS, collapse, folded, normalise
from fbcli.language.safety import (copula_question, copula_statement, moved_place, state_not_name,
                                   without_temporal_right)
from fbcli.language.tokens import fold, is_word, join, match_before, phrase_index, tokenise
from fbcli.language.vocab import FILLERS, PLACEHOLDER_WORDS, PLACEHOLDERS, Vocabulary, decide_lang, lang_of

if TYPE_CHECKING:
    from fbcli.language.readings import Reading, Readings

_WORD_CHAR = re.compile(r"\w")
_MAX_FIXES = 3
# Words of the grammar that may stand inside a name of several words ("María del Carmen"),
# though not at its end; any other word of the grammar there ends the name ("I am Ana go home").
_NAME_PARTICLES = frozenset({"ES_DE", "ES_DEL", "ES_LA", "ES_LAS", "ES_LOS"})


class _Refused(Exception):
    """A token the tables accept but the parser refuses at `pos`."""

    def __init__(self, pos: int):
        self.pos = pos


class _Glued(_Refused):
    """A word token that does not end at a word boundary ("a" matched at the start of "ala")."""


class _WordInName(_Refused):
    """A word of the grammar read as a later word of a name, or typed in lower case as its first."""


# words a repair may replace one by another ("in the box, sorry, on the shelf")
_SPLICE_KINDS = (frozenset("in on at into onto to inside en a sobre al dentro encima".split()),
                 frozenset("the el la los las".split()))


# A question tag after the request asks for agreement, never a direction: "a touch more, right?",
# "more to the left, no?", «un poco más, ¿verdad?». Only set apart by a comma and with its question
# mark ("more to the left, right" may be a self-correction; "right?" alone is a question).
_TAG_QUESTION = re.compile(r"[,;]\s*¿?\s*(?:right|correct|yeah|yes|ok|okay|alright|all right|no|eh|innit|yeah\s+no"
                           r"|vale|s[ií]|verdad|cierto|no\s+es\s+cierto|de\s+acuerdo|ok\s+then)\s*\?+\s*$", re.I)


# what may end the words before a question tag when the tag is a self-correction's target instead
_REPAIR_ENDS = phrase_index(" ".join(p) for p in (lambda m: m.strong | m.weak | m.hesitations)(repair.markers()))
_HESITATION_ENDS = phrase_index(" ".join(p) for p in repair.markers().hesitations)


def without_tag_question(text: str) -> str:
    """`text` without a question tag at its end (above), when something is left before it and
    that does not end in a repair marker or a hesitation ("left, sorry, right?", "go left, er,
    right?": the "right" is the repair's target, left to the repair step, repair.py)."""
    m = _TAG_QUESTION.search(text)
    if m and _WORD_CHAR.search(text, 0, m.start()):
        before = tokenise(text[:m.start()])
        if match_before(before, len(before), _REPAIR_ENDS):
            return text
        return text[:m.start()]
    return text


def hesitant_tag(text: str) -> bool:
    """Whether `text` ends in a question tag right after a hesitation ("left, um, right?"): the tag
    may be the target of a self-correction the hesitation begins, or a check; no reading acts on it."""
    m = _TAG_QUESTION.search(text)
    if not m:
        return False
    before = tokenise(text[:m.start()])
    return bool(match_before(before, len(before), _HESITATION_ENDS))


def _self_standing(intent: Intent) -> bool:
    """A command, a meta request, or a correction that names its own direction: what may follow a
    dropped "right," / "no," at the start (not "a bit more", nor "thanks" after "no,")."""
    if intent.kind in ("command", "meta"):
        return True
    if intent.kind == "correction" and intent.reverse:       # "no, the other way": it names its own turn
        return True
    return intent.kind == "correction" and not intent.elliptical and intent.direction is not None


def _negated(tokens: list[str]) -> bool:
    """Whether a word fbcli does not know is a variety's spelling of a negation ("doan", "dinnae",
    "neva": lexicon.RESPELLINGS), which the nearest-sentence search would otherwise drop."""
    return any(RESPELLINGS[lang].get(t.lower(), ("",))[0] in PROHIBITIONS for t in tokens for lang in ("en", "es"))


# the words that make an amount a comparative one ("a lot more", «mucho más»: a correction, even
# with a thanks after it); the thanks words are edges.THANKS
_COMPARATIVES = frozenset("more less again mas menos otra".split())


def _thanked_amount(norm: str, candidate: Candidate) -> bool:
    """Whether the fallback's candidate is an amount alone ("a lot", «mucho»: elliptical, no
    direction) for an utterance with a thanks in it ("thanks a bunch", «gracias mazo», "much
    obliged, a lot") and no comparative of the user's own ("a lot more, gracias" is a correction;
    the "more" the fallback adds to "a lot, gracias" is not the user's): a yes would repeat the last
    correction, and a thanks is never a correction."""
    said = {fold(w) for w in tokenise(norm.lower()) if is_word(w)}
    intent = candidate.intent
    return (getattr(intent, "elliptical", False) and getattr(intent, "direction", None) is None
            and not getattr(intent, "reverse", False) and bool(said & THANKS) and not said & _COMPARATIVES)


# a clause that takes the request back or calls it needless ("my mistake", "it was a prank", «no
# es necesario»), or names a harm the request may cause or cure ("it's crushing", «se resbala»):
# no explanation that lets the request act (the fallback, which only asks, still counts a mistake
# as one: clauses._CONSEQUENCE)
_CANCELLING = frozenset(fold(w) for w in """mistake mistakes error wrong oops prank joke joking kidding
    unnecessary necessary needed need needless pointless equivocado equivocada equivoqué equivoque error
    broma bromeando necesario necesaria innecesario innecesaria""".split())
_HARM = frozenset(fold(w) for w in """crush crushes crushing crushed slip slips slipping slipped break breaks
    breaking aplasta aplastando aplastas resbala resbalando resbalas""".split())
# a negated statement of the speaker's time is a reason for haste, not a cancel («que no tenemos
# todo el día», "we got no time")
_TIME = frozenset(fold(w) for w in "time día dia prisa tiempo all day".split())
# the words of the grammar an explanation may hold (it says something about the thing or the
# speaker, never about the robot's work: "it's slipping", «que no tenemos todo el día»)
_EXPLAINING = frozenset(fold(w) for w in """it it's its is was you you're you'll you've we we're i i'm me my
    the a an that that's this so because cause as since and or of to in on be are will gonna going get got
    que lo la el los las le se te me no es está esta estás un una y o de del en al porque pues ya va vas
    tenemos todo mí mi""".split())


# a second half that limits the first ("faster but not too fast", "left but not so far"): no request
# of its own to say after the first (alone, "not too fast" slows down)
_LIMIT = ("not so", "not too", "not that", "no tan", "no demasiado", "pero no tan", "no muy")


def _two_requests_error(text: str, first: str, second: str, lang: str) -> ParseError:
    """Two requests in one utterance: nothing done, and how to ask for both (or, when the second
    only limits the first, to say the amount)."""
    shown = collapse(normalise(text))
    if " ".join(fold(w) for w in tokenise(second.lower()) if is_word(w)).startswith(_LIMIT):
        return ParseError(
            f"'{shown}' asks for '{first}' and limits it with '{second}'. Say how much instead, "
            f"e.g. 'a little faster' or 'a bit to the left'. Nothing was done.",
            f"«{shown}» pide «{first}» y lo limita con «{second}». Di cuánto, por ejemplo «un poco "
            f"más rápido» o «un poco a la izquierda». No se ha hecho nada.", lang=lang)
    return ParseError(
        f"'{shown}' asks for two things: '{first}' and '{second}'. I take one request at a time: "
        f"say '{first}', then '{second}'. Nothing was done.",
        f"«{shown}» pide dos cosas: «{first}» y «{second}». Atiendo una petición cada vez: di "
        f"«{first}» y luego «{second}». No se ha hecho nada.", lang=lang)


def _amount_alone(text: str, intent: Intent) -> bool:
    """Whether `intent` is an amount alone ("a lot", «mucho»: elliptical, no direction, unit or
    turn) and `text` holds no comparative ("a bit more?" asks for more: it acts)."""
    if intent.kind != "correction" or not intent.elliptical or intent.direction is not None:
        return False
    if intent.amount is not None or getattr(intent, "reverse", False) or intent.level is None:
        return False
    return not {fold(w) for w in tokenise(text.lower()) if is_word(w)} & _COMPARATIVES


# "no undo" with no mark after the "no" may be "do not undo" (as "no smoking"): never acted on;
# "no, undo" (an interjection set apart) and «no deshaz» (Spanish says «no deshagas» for "do not") are
_NO_UNDO = re.compile(r"\bno\s+undo\b", re.I)


def _no_undo_error(text: str) -> ParseError:
    shown = collapse(normalise(text))
    return ParseError(
        f"'{shown}' may mean 'do not undo', so nothing was done: to undo the last correction say "
        "'undo' (or 'no, undo').",
        f"«{shown}» puede querer decir «no deshagas», así que no se ha hecho nada: para deshacer la "
        "última corrección di «deshaz».", lang="en")


def _thanks_error(text: str, lang: str) -> ParseError:
    """A thanks the grammar refuses after a bare amount ("thanks a lot", «muchas gracias»): no
    correction, with what to say for one."""
    shown = collapse(normalise(text))
    return ParseError(
        f"'{shown}' is a thanks, not a correction: say 'a lot more' to repeat the last "
        "correction by a lot. Nothing was done.",
        f"«{shown}» es un agradecimiento, no una corrección: di «mucho más» para repetir "
        "la última corrección mucho. No se ha hecho nada.", lang=lang)


def _question_error(text: str, lang: str | None, statement: bool = False) -> ParseError:
    """"is the hammer on the shelf?", «¿el martillo está en el estante?»: a question, no request;
    `statement`: "the hammer's on the shelf", «el martillo está en el estante», a statement."""
    said = ("That says where or how something is; it is no request, so nothing was done. ",
            "Eso dice dónde o cómo está algo; no es una petición, así que no se ha hecho nada. ") if statement else \
           ("That is a question about where or how something is; I cannot answer it, and nothing was done. ",
            "Eso es una pregunta sobre dónde o cómo está algo; no sé responderla y no se ha hecho nada. ")
    return ParseError(
        said[0] + "To ask for a move, say it as a request: 'put the hammer on the shelf'.",
        said[1] + "Para pedir un movimiento, dilo como una petición: «pon el martillo en la estantería».", lang=lang or "en")


def _place_error(place: str, lang: str) -> ParseError:
    """"move the table to the left": the object named is a place; only the tools can be moved."""
    return ParseError(
        f"'{place}' is a place, not something I can move; nothing was done. I can move the screwdriver, "
        "wrench, hammer, pliers and cube ('move the cube to the left'), or the tool I hold ('move it left').",
        f"«{place}» es un lugar, no algo que pueda mover; no se ha hecho nada. Puedo mover el destornillador, "
        "la llave, el martillo, los alicates y el cubo («mueve el cubo a la izquierda»), o lo que tengo "
        "(«muévelo a la izquierda»).", lang=lang)


def _state_error(name: str, lang: str) -> ParseError:
    """"I'm knackered", «estoy cansado»: a state, not a name; the user stays who it was."""
    return ParseError(
        f"'{name}' does not look like a name, so the user is unchanged. To set the user, say the name "
        "with a capital: 'I am Ana' or 'set user to Ana'.",
        f"«{name}» no parece un nombre, así que el usuario no cambia. Para fijar el usuario, di el nombre "
        "con mayúscula: «soy Ana» o «usuario Ana».", lang=lang)


class Parser:
    """The bilingual grammar, loaded once; `parse` is pure and safe to call again and again."""

    def __init__(self, *, cache_dir: str | None = None, use_cache: bool = True, strict: bool = False):
        self._grammar = grammar.build(IntentBuilder(), cache_dir=cache_dir, strict=strict, use_cache=use_cache)
        self._vocab = Vocabulary.from_terminals(self._grammar.terminals)
        self._fallback_search = None
        self._readings_made = None

    # ------------------------------------------------------------------ parsing
    def parse(self, text: str) -> Intent:
        """The intent of `text`; raises ParseError (with understood/expected/suggestion) otherwise.

        The error's `candidate` is the nearest in-grammar sentence (fallback.py) when there is one
        close enough to ask about; the intent is never taken from it here.
        """
        return self._parse_text(text, fallback=True)

    def parse_exact(self, text: str) -> Intent:
        """`parse` without looking for a nearest sentence (the error's `candidate` stays None)."""
        return self._parse_text(text, fallback=False)

    def _parse_text(self, text: str, fallback: bool) -> Intent:
        intent = self._read_text(text, fallback)
        if intent.kind == "meta" and intent.action == "set_user" and state_not_name(intent.arg or ""):
            raise _state_error(intent.arg, intent.lang)
        if intent.kind == "meta" and intent.action == "undo" and isinstance(text, str) and _NO_UNDO.search(text):
            raise _no_undo_error(text)
        if isinstance(text, str) and text.rstrip().endswith("?") and _amount_alone(text, intent):
            raise self._asked_amount(text, intent)
        return intent

    def _asked_amount(self, text: str, intent: Intent) -> ParseError:
        """"a lot?", «¿mucho?»: an amount alone asked as a question is asked back (the amount with
        its comparative, "a lot more", as the candidate), never acted on."""
        said = collapse(normalise(without_tag_question(text)))
        shown = f"¿{said}?" if intent.lang == "es" else f"{said}?"
        more = f"{said} {'más' if intent.lang == 'es' else 'more'}"
        err = ParseError(
            f"'{shown}' is asked as a question, so nothing was done: say '{more}' to repeat the last "
            "correction by that much.",
            f"«{shown}» es una pregunta, así que no se ha hecho nada: di «{more}» para repetir la "
            "última corrección en esa medida.", lang=intent.lang)
        try:
            meant = self.parse_exact(more)
        except ParseError:
            return err
        if meant == intent:
            err.candidate = Candidate(more, meant, spelling.distance(normalise(text), more))
        return err

    def _read_text(self, text: str, fallback: bool, whole: bool = True) -> Intent:
        """`parse` / `parse_exact`; `whole=False` for one clause of a refused utterance (the clause
        stage below is not run again inside it)."""
        if not isinstance(text, str):
            raise ParseError("An utterance must be text.", "Una frase debe ser texto.")
        if len(text) <= MAX_CHARS:      # "ＯＫ" is "OK" for every check below (a folded form may be longer)
            text = folded(text)
        if len(text) > MAX_CHARS:
            raise ParseError.too_long(len(text), MAX_CHARS, self._refusal_lang(text[:MAX_CHARS]))
        if "\x00" in text:          # refused here, once, for every front end (not blanked and stored later)
            raise ParseError("That line holds a NUL character (^@); nothing was done.",
                             "Esa línea contiene un carácter NUL (^@); no se ha hecho nada.",
                             lang=self._refusal_lang(text.replace("\x00", " ")))
        numbers.checked(text, self._vocab.guess_lang)       # "-2 cm to the left", "NaN cm": refused
        text = without_temporal_right(text)                 # "do it right now": a time, not the right
        typed = text
        if "?" in text:
            text = without_tag_question(text)
        norm = normalise(text)
        if not norm.strip():
            raise ParseError.empty()
        try:
            return self._parse(norm)       # the grammar takes no copula question or statement as a request
        except (UnexpectedInput, _Refused) as e:
            err = self._explain(norm, e)
            err.lang = self._vocab.guess_lang(norm, default=None) or common_lang(text) or "en"   # «¿hablas …?»
        # only now, where the grammar refused: a question or a statement of where or how something is
        # is neither read again nor asked about ("is the hammer on the shelf?", «el martillo está en …»)
        if copula_question(typed):
            raise _question_error(typed, self._refusal_lang(typed))
        if copula_statement(typed):
            raise _question_error(typed, self._refusal_lang(typed), statement=True)
        place = moved_place(text)
        if place is not None:        # "move the table to the left": never asked as "move to the left"
            raise _place_error(place, err.lang)
        hesitant = "?" in text and hesitant_tag(text)
        # the respelt readings (its variety's spelling) only for the fallback: never acted on
        readings = self._readings().read(text, respelt=fallback, plain=not hesitant)
        for reading in readings:
            intent = None if reading.respelt else self._parse_reading(reading)
            if intent is not None:
                return intent
        if whole and not hesitant and not retracts(tokenise(text)):
            same = self._by_clauses(text)
            if same is not None:
                return same
        thanked = next((a for r in readings if not r.respelt and (a := self._bare_thanks(r))), None)
        if thanked is not None:       # "thanks a lot": the grammar takes no thanks after a bare amount
            approved = self._approval_before_thanks(text)
            if approved is not None:
                return approved
            raise _thanks_error(text, thanked.lang)
        released = release_asked(text, self._fallback().is_object)
        if released is not None:
            raise ParseError(*RELEASE_MESSAGE, lang=released)     # "let go": no such task; what to say
        if fallback and (retracts(tokens := tokenise(text)) or _negated(tokens)):
            fallback = False     # "move it left, jk": taken back; "doan move it left": a negation the
            #                      search would drop as an unknown word; nothing to ask about either
        if fallback:
            # the fallback searches from the readings when there are some: the noise they dropped
            # would only have let the search stretch an out-of-domain request ("oye, pásame la sal")
            # first the utterance in the grammar's spelling of its speaker's variety (the respelt
            # readings, fallback.py's `respelt`: "put di cube pon di shelf", «má' pa' la izquierda»)
            found = self._hesitant_target(text, norm) if hesitant else None
            found = found or self._fallback().respelt(readings)
            readings = [r for r in readings if not r.respelt and not r.exact_only]
            for reading in readings if found is None else ():
                found = self._nearest_reading(reading)
                if found is not None:
                    break
            if found is None and not readings:
                found = self.nearest(norm, err.suggestion, clauses=text)
            err.candidate = self._fallback().well_spelt(found or self._spelled(norm, err.suggestion))
            if err.candidate is not None and (self._fallback().unknown_verb_approved(text, err.candidate)
                                              or self._fallback().cut_and_mixed(text, err.candidate)):
                err.candidate = None       # "can you cook rice" is never asked as 'cool nice'
            if err.candidate is not None:
                err.lang = err.candidate.intent.lang      # asked in the language of what is proposed
            if err.candidate is not None and _thanked_amount(norm, err.candidate):
                approved = self._approval_before_thanks(text)
                if approved is not None:
                    return approved
                raise _thanks_error(text, err.candidate.intent.lang)   # "thanks a bunch" is not asked as "a lot"
        raise err

    def _hesitant_target(self, text: str, norm: str) -> Candidate | None:
        """"left, um, right?": the direction after the hesitation, to ask about (a self-correction's
        likelier target; never acted on unasked), when the tag alone is a correction with one."""
        tag = re.sub(r"[^\w\s]", " ", _TAG_QUESTION.search(text).group()).strip()
        try:
            intent = self.parse_exact(tag)
        except ParseError:
            return None
        if intent.kind != "correction" or intent.direction is None:
            return None
        return Candidate(tag, intent, spelling.distance(norm, tag))

    # ------------------------------------------------------------------ readings (readings.py)
    def _readings(self) -> Readings:
        """The readings of refused utterances over this grammar's words (made on first use)."""
        if self._readings_made is None:
            from fbcli.language.readings import Readings      # lazy: only once something is refused
            self._readings_made = Readings(self._vocab, self._parses, self._kind_of)
        return self._readings_made

    def _kind_of(self, text: str) -> str | None:
        """The kind of what the grammar parses `text` as (no readings), else None."""
        try:
            return self._parse(normalise(text)).kind
        except (UnexpectedInput, _Refused):
            return None

    def _parses(self, text: str) -> bool:
        """Whether the grammar parses `text` as typed (no readings, no fallback)."""
        try:
            self._parse(normalise(text))
            return True
        except (UnexpectedInput, _Refused):
            return False

    def _parse_reading(self, reading: Reading) -> Intent | None:
        """The intent of `reading` (or of its alternatives, or of a repair spliced into its first
        part) when one parses and may stand; None otherwise."""
        texts = [reading.text]
        first_part_ok = self._repair_stands(reading, "correction")    # what a non-command needs
        if reading.repaired_from and first_part_ok:
            # spliced only into a first part about the robot's work: "in the fridge, no, on the
            # left" may refine the fridge, not replace it
            texts += self._spliced(reading.repaired_from, reading.text)
        dropped = reading.dropped
        if reading.thanks:        # the thanks left out goes back as the grammar's trailer (one word fewer dropped)
            lang = "es" if reading.thanks == "gracias" else "en"
            dropped = {**dropped, lang: max(0, dropped[lang] - 1)}
        for t in texts:
            norm = normalise(t)
            if not norm.strip():
                continue
            try:
                intent = self._parse(norm + (" " + reading.thanks if reading.thanks else ""), dropped)
            except (UnexpectedInput, _Refused):
                continue
            if lower_case_name(intent) or (reading.danger and not _self_standing(intent)):
                continue
            if intent.kind in ("command", "meta") or first_part_ok:
                return intent
        return None

    def _clause_words(self, clause: str, lang: str) -> list[str]:
        """The words of one clause without its edge material in the utterance's language `lang`
        (folded; [] when it is all edge material: "um", «hijo», "sorry"), its words of a direction or a
        turn always ("left, right": "right" is no tag here)."""
        tokens = tokenise(clause)
        edges = self._readings().edges
        danger = [fold(t) for t in tokens if fold(t) in DANGER_ES]   # "right", "no", "back": never edge here
        if edges.edge_phrases(tokens, lang) is not None:
            return danger
        return [fold(t) for t in edges.strip(tokens, lang).tokens if _WORD_CHAR.match(t)] + danger

    def _by_clauses(self, text: str) -> Intent | None:
        """What the clauses of a refused `text` say together (agreement.py), each clause parsed once:
        one correction said twice ("too fast, slower"), one request echoed or explained ("pick up
        the cube. the CUBE."); raises for two requests ("put it on the shelf, but slowly"); else None."""
        said: dict[str, Intent | None] = {}

        def intent(clause: str) -> Intent | None:
            if clause not in said:
                said[clause] = self._clause_intent(clause)
            return said[clause]

        def amount(clause: str) -> bool:
            return self._bare_amount(normalise(clause)) is not None

        def request(clause: str) -> Intent | None:    # an amount alone stands for no request
            return None if amount(clause) else intent(clause)  # ("un poco, te lo agradezco")

        def explains(clause: str) -> bool:     # a mistake is an undo's reason ("undo, I made a mistake")
            return self._explains(clause) or (owns_mistake(clause) and any(
                getattr(i, "action", None) == "undo" for i in map(intent, agreement_clauses(text))))

        lang = self._vocab.guess_lang(text)
        same = None if doubted(text) else agreed(text, intent) or one_request(text, request, lambda c: self._clause_words(c, lang),
                                                   explains, amount)
        if same is not None:
            return same
        both = two_requests(text, intent)
        if both is not None:
            raise _two_requests_error(text, *both, intent(both[0]).lang)
        return None

    def _approval_before_thanks(self, text: str) -> Intent | None:
        """"ok, thanks a lot", «vale, muchas gracias»: the approval set apart before the thanks (as
        "okay thanks a lot" already approves), when the words before the last mark ahead of the
        first thanks word parse as one; else None."""
        tokens = tokenise(text)
        first = next((i for i, t in enumerate(tokens) if is_word(t) and fold(t.lower()) in THANKS), None)
        cut = max((i for i in range(first or 0) if not is_word(tokens[i])), default=None)
        if cut is None or not any(is_word(t) for t in tokens[:cut]):
            return None
        try:
            intent = self._parse(normalise(join(tokens[:cut])))
        except (UnexpectedInput, _Refused):
            return None
        return intent if intent.kind == "approval" else None

    def _clause_intent(self, clause: str) -> Intent | None:
        """The exact intent of one clause of a refused utterance (agreement.py), or None (also for
        a name in lower case: "och, I'm knackered" names nobody)."""
        try:
            intent = self._read_text(clause, False, whole=False)
        except ParseError:
            return None
        return None if lower_case_name(intent) else intent

    def _explains(self, clause: str) -> bool:
        """Whether `clause` only explains the request beside it: clauses.explanation (a reason or a
        statement that names nothing of the robot's work), not opening with a negation ("not the
        box"), and no word of the grammar but those an explanation needs ("you're gonna crush it"
        says what to do: less force)."""
        words = [fold(w) for w in tokenise(clause) if _WORD_CHAR.match(w)]
        known = self._vocab.by_spelling
        negated = any(map(negates, words)) and not _TIME & set(words)
        return (explanation(clause, is_verb) and bool(words) and not negated
                and not (_CANCELLING | _HARM) & set(words)
                and not any((w in known or w in SAYS_SOMETHING) and w not in _EXPLAINING for w in words))

    def _bare_thanks(self, reading: Reading) -> Intent | None:
        """The bare amount `reading` is, when it left a thanks out and its text alone is what the
        grammar takes with no thanks after it only (bare_amount in the grammar: "a lot, thanks");
        None when it is anything else, or was refused for another reason ("play some music, no,
        left, thanks": a repair whose first part is no work of the robot's)."""
        if not reading.thanks or not normalise(reading.text).strip():
            return None
        return self._bare_amount(normalise(reading.text))

    def _bare_amount(self, norm: str) -> Intent | None:
        """The intent of `norm` when the grammar reads it as an amount alone (bare_amount: an
        elliptical correction that takes no thanks after it, "a lot", «mucho»), else None."""
        try:
            intent = self._parse(norm)
        except (UnexpectedInput, _Refused):
            return None
        if intent.kind != "correction" or not intent.elliptical or intent.direction is not None:
            return None
        try:
            self._parse(norm + " thanks")
        except (UnexpectedInput, _Refused):
            return intent
        return None

    def _robot_work(self, said: str) -> bool:
        """Whether `said` (a repair's first part) is a request the grammar reads as it is typed."""
        try:
            return not lower_case_name(self.parse_exact(said))
        except ParseError:
            return False

    def _repair_stands(self, reading: Reading, kind: str) -> bool:
        """A repair's second part stands on its own when it is a whole command or meta request, or
        when its first part was about the robot's work too (it parses, or would with its spelling put
        right): "play some music, no, left" is not taken as "left"."""
        x = reading.repaired_from
        if x is None or kind in ("command", "meta") or not normalise(x).strip():
            return True
        try:
            return not lower_case_name(self.parse_exact(x))
        except ParseError as e:
            return e.suggestion is not None      # a misspelling of a sentence it knows ("to the lfet")

    @staticmethod
    def _spliced(before: str, after: str) -> list[str]:
        """A repair that replaces the end of what was said ("put it in the box, sorry, on the
        shelf" -> "put it on the shelf"): the first part up to its last word of the kind the repair
        starts with (the same word, or both prepositions, or both determiners)."""
        x, y = tokenise(before), tokenise(after)
        if not y:
            return []
        first = fold(y[0])
        kind = next((k for k in _SPLICE_KINDS if first in k), {first})
        for k in range(len(x) - 1, 0, -1):
            if fold(x[k]) in kind:
                return [join(x[:k] + y)]
        return []

    def _nearest_reading(self, reading: Reading):
        """The fallback's candidate for a reading (when a repair's second part may stand)."""
        if not normalise(reading.text).strip():
            return None
        found = self.nearest(normalise(reading.text), None, clauses=reading.text)
        if found is None and reading.repaired_from is not None and self._robot_work(reading.repaired_from):
            try:                 # the repair's second part asked about as it would be on its own
                self._read_text(reading.text, True, whole=False)     # ("left, scratch that, rigt")
            except ParseError as e:
                found = e.candidate
        if found is None or not self._repair_stands(reading, found.intent.kind):
            return None
        return found

    def _spelled(self, norm: str, suggestion: str | None) -> Candidate | None:
        """The misspelling did-you-mean as a candidate to confirm (when the search found none)."""
        if not suggestion:
            return None
        try:
            intent = self.parse_exact(suggestion)
        except ParseError:
            return None
        return Candidate(suggestion, intent, spelling.distance(norm, suggestion))

    def nearest(self, text: str, suggestion: str | None = None, clauses: str | None = None):
        """The in-grammar sentence nearest to `text` when close enough and unambiguous, else None;
        `clauses` is the utterance with its punctuation (the clauses slots.py reads; default `text`)."""
        return nearest(self, text, suggestion, clauses)

    def warm(self, texts) -> int:
        """Parse each of `texts` once and drop the results, so that the lexer alternations they
        need are compiled now (each on its first use, per first character: ~1 ms with the `regex`
        module; a first "not so slowly" compiles 4, ~4 ms). Returns how many alternations this
        compiled. Nothing else changes: `parse` stays pure."""
        before = self._grammar.compiled_scanners
        for text in texts:
            try:
                self.parse_exact(text)
            except ParseError:
                pass
        return self._grammar.compiled_scanners - before

    def _fallback(self):
        """The nearest-sentence search over this parser's tables (made on first use)."""
        if self._fallback_search is None:
            self._fallback_search = Fallback(self)
        return self._fallback_search

    def _parse(self, norm: str, dropped: dict | None = None) -> Intent:
        """Parse normalised text; `dropped` counts words per language a reading left out (they
        weigh in the language decision like the words parsed)."""
        ip = self._grammar.parse_interactive(norm)
        en = es = 0
        first = None
        end = len(norm)
        prev = particle = None
        figures = []                         # NUMBER tokens with a mark: read once the language is known
        for tok in ip.iter_parse():
            t = tok.type
            if t == "NUMBER" and not tok.value.isdigit():
                figures.append(tok)
            if particle is not None and t != "NAME":
                raise _WordInName(particle.start_pos)
            if t == "NAME" and prev == "NAME":
                particle = self._name_word(tok)
            elif t == "NAME" and tok.value.islower() and tok.value in self._vocab.by_spelling:
                raise _WordInName(tok.start_pos)   # "this is good", "I'm finished": not names
            if t[:3] == "EN_":
                en += 1
                first = first or "en"
            elif t[:3] == "ES_":
                es += 1
                first = first or "es"
            e = tok.end_pos
            if e < end and t not in PLACEHOLDERS and _WORD_CHAR.match(norm, e):
                raise _Glued(tok.start_pos)
            prev = t
        if particle is not None:
            raise _WordInName(particle.start_pos)
        intent = ip.feed_eof()
        if dropped:
            en, es = en + dropped["en"], es + dropped["es"]
            first = first or ("es" if dropped["es"] > dropped["en"] else "en" if dropped["en"] else None)
        lang = decide_lang(en, es, first)
        intent = intent if lang == "en" else replace(intent, lang=lang)
        return self._figured(norm, intent, figures, lang if en or es else None) if figures else intent

    @staticmethod
    def _figured(norm: str, intent: Intent, figures: list, lang: str | None) -> Intent:
        """`intent` with its amount read in `lang` (numbers.py: "1,000" in English, «1.000» in Spanish
        is a thousand); raises numbers.Unclear, with the one reading as a candidate when there is one."""
        amount = getattr(intent, "amount", None)
        for tok in figures:
            try:
                value = numbers.read(tok.value, lang)
            except numbers.Unclear as err:
                if err.meant is not None and amount is not None and len(figures) == 1:
                    said = collapse(norm[:tok.start_pos] + numbers.shown(err.meant, lang) + norm[tok.end_pos:])
                    meant = replace(amount, value=amount.value - numbers.provisional(tok.value) + err.meant)
                    err.candidate = Candidate(said, replace(intent, amount=meant), spelling.distance(norm, said))
                raise
            if amount is not None and len(figures) == 1:
                intent = replace(intent, amount=replace(amount, value=amount.value - numbers.provisional(tok.value) + value))
        return intent

    def _name_word(self, tok):
        """Check a later word of a name: None if a plain name, `tok` if a particle; else refuse it."""
        terminals = self._vocab.by_spelling.get(tok.value.lower())
        if not terminals:
            return None
        if terminals <= _NAME_PARTICLES:
            return tok
        raise _WordInName(tok.start_pos)

    def _error_pos(self, norm: str, e: Exception) -> int:
        return e.pos              # _Refused, or UnexpectedInput (at $END: the end of the input)

    def _refusal_lang(self, text: str) -> str:
        """The language a refusal answers in: the grammar's words', else the common words' of either
        language («estoy cansado» is Spanish: lexicon.common_lang), else English."""
        return self._vocab.guess_lang(text, default=None) or common_lang(text) or "en"

    def _explain(self, norm: str, e: Exception, depth: int = 0, fixed: tuple = ()) -> ParseError:
        pos = self._error_pos(norm, e)
        if pos >= len(norm.rstrip()):                     # it stops too early
            pos = len(norm)
        while pos > 0 and pos < len(norm) and not norm[pos - 1].isspace():   # back to the word's start
            pos -= 1
        stop = pos
        while stop < len(norm) and not norm[stop].isspace():
            stop += 1
        understood, word = collapse(norm[:pos]), norm[pos:stop]
        lang = self._refusal_lang(norm)
        terminals = self._accepts(norm[:pos])
        expected = self._shown(terminals, lang)
        suggestion = self._suggest(norm, pos, stop, word, terminals, depth, fixed) if word else None
        shown = {x: self._shown({t for t in terminals if lang_of(t) in (x, None)}, x) if terminals else []
                 for x in ("en", "es")}     # each message lists its own language's words only
        return ParseError.not_understood(understood, word, expected, suggestion, lang, shown=shown)

    # ------------------------------------------------------------------ what may come next
    def _accepts(self, prefix: str) -> set[str]:
        """Terminals the grammar accepts after `prefix` (empty set if `prefix` itself fails)."""
        try:
            ip = self._grammar.parse_interactive(prefix)
            for tok in ip.iter_parse():
                pass
            return set(ip.accepts()) - {"$END"}
        except UnexpectedInput:
            return set()

    def _shown(self, terminals: set[str], lang: str | None) -> list[str]:
        names = [t for t in terminals if t not in FILLERS] or list(terminals)
        if lang:
            mine = [t for t in names if lang_of(t) in (lang, None)]
            names = mine or names
        said = lang if lang in ("en", "es") else "en"
        first = [self._vocab.shown(t, said) for t in sorted(names) if t in PLACEHOLDER_WORDS]   # "a number" …
        return first + sorted({w for w in (self._vocab.shown(t) for t in names if t not in PLACEHOLDER_WORDS) if w})

    def expected_next(self, prefix: str) -> list[str]:
        """Words that may follow `prefix`.

        A prefix ending in a space (or empty) gives the possible next words; otherwise its last,
        unfinished word is completed ("more to the le" -> ["left"]). Words of the prefix's language
        come first: the other language's only when none fit. [] if the prefix cannot be parsed.
        """
        norm = normalise(prefix or "")[:MAX_CHARS]
        partial = "" if not norm or norm[-1].isspace() else norm.split()[-1]
        head = norm[: len(norm) - len(partial)]
        terminals = {t for t in self._accepts(head) if t not in PLACEHOLDERS and t not in FILLERS}
        lang = self._vocab.guess_lang(head, default=None)
        if lang:                                          # words of the prefix's language (and both)
            terminals = {t for t in terminals if lang_of(t) in (lang, None)} or terminals
        out = set()
        low = partial.lower()
        for t in terminals:
            spellings = self._vocab.spellings.get(t, ())
            if any(s.startswith(low) for s in spellings):
                out.add(spellings[0])
        return sorted(out)

    def while_correcting(self, text: str, intent: Intent) -> Intent:
        """`intent` as said while a task's correction window is open: a bare "back" (no "go", no
        "home"; courtesies aside) is then the direction, away from the operator like "further back"
        and «atrás»; elsewhere it stays the grammar's "go home" (docs/language.md)."""
        if intent.kind != "command" or intent.task != "home" or not isinstance(text, str):
            return intent
        words = [fold(w) for w in tokenise(text) if is_word(w)]
        said = [w for w in words if not FILLERS.issuperset(self._vocab.by_spelling.get(w, ()) or {w})]
        return replace(self._parse(normalise("further back")), lang=intent.lang) if said == ["back"] else intent

    def language_of(self, text: str) -> str | None:
        """The language the words of `text` mark (the grammar's, and vocab.MARKED_WORDS: "hola"),
        None when none does ("no", "OK", "2 cm"): such an utterance is answered in the conversation's."""
        return self._vocab.guess_lang(normalise(text), default=None) if isinstance(text, str) else None

    def vocabulary(self) -> set[str]:
        """Every word of the grammar, in every spelling it accepts (lower case)."""
        return self._vocab.words()

    # ------------------------------------------------------------------ did you mean
    def _suggest(self, norm: str, pos: int, stop: int, word: str, terminals: set[str], depth: int,
                 fixed: tuple = ()) -> str | None:
        if depth >= _MAX_FIXES or pos in fixed:       # a word put right once is not put right again
            return None
        here = [s for t in terminals for s in self._vocab.spellings.get(t, ())]
        match = spelling.close(word, here, n=1) or spelling.close(word, list(self._vocab.by_spelling), n=1)
        if not match:
            return None
        text = norm[:pos] + match[0][0] + norm[stop:]
        try:
            intent = self._parse(text)
            if intent.kind == "meta" and intent.action == "set_user" and state_not_name(intent.arg or ""):
                return None          # «estoy cansado» is not put right as «soy cansado»
            return collapse(text)
        except (UnexpectedInput, _Refused) as e:
            err = self._explain(text, e, depth + 1, fixed + (pos,))
            return err.suggestion
