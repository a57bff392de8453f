"""The nearest in-grammar sentence to an utterance the grammar rejects ("did you mean …?").

A uniform-cost search over the LALR automaton: a configuration is (words read, parser state
stack); from it a word may be matched (one of its terminals, cost 0), substituted (a near-synonym
from lexicon.py, or a close spelling: today's did-you-mean, now inside the search), deleted, or a
function word inserted. Each move is checked against the tables (lalr.LalrParser.step), so every
path the search completes is a sentence of the grammar; the candidate's text is parsed again to
build its intent. The nearest candidate is offered only when it is close enough (absolute and per
word) and unambiguous (no other meaning within `MARGIN`); otherwise there is none.

`Fallback.nearest` tries, in order: a question tag left out (clauses.py), a self-repair's last
part, clauses that agree (a complaint and its instruction, the same said twice), the search, a
sentence of the grammar inside a request frame (`_from_span`), the correction the meaning words
name (slots.py), the one clause that is not courtesy, a request and its explanation, and last the
utterance without its unknown words that ask nothing of the robot (strays.py).
"""
from __future__ import annotations

import heapq
import json
import re
from dataclasses import dataclass
from typing import Any

from fbcli.language import clauses as clause_rules
from fbcli.language import slots, spelling, strays
from fbcli.language.build import NUMBER_WORDS
from fbcli.language.normalise import apostrophes, collapse, normalise
from fbcli.language.lexicon import (CHAT_SYNONYMS, FILLERS, MEANING_WORDS, RESPELLINGS, SYNONYM_COST, SYNONYMS,
                                    WORD, is_verb)
from fbcli.language.intent import lower_case_name
from fbcli.language.tokens import fold
from fbcli.language.vocab import lang_of

# Thresholds calibrated on the tuning part of tests/data/paraphrases.tsv and the tuning half of
# tests/data/out_of_domain.tsv (bench/paraphrase.py --calibrate; docs/language.md).
MAX_DISTANCE = 1.4          # the candidate's total cost
MAX_PER_WORD = 0.35         # … divided by the number of words typed
MARGIN = 0.2                # a candidate with another meaning this close makes it ambiguous
SLOTS_DISTANCE = MAX_DISTANCE  # a correction rebuilt from its meaning words (slots.py): as far as
                               # the search reaches, the least sure kind of proposal
STRAY_COST = 0.5            # each unknown word left out where it asks nothing of the robot (strays.py)
REPAIR_COST = 0.5           # reading only what follows a self-repair ("left, no, right")
TAG_COST = 0.3              # a question tag left out ("…, right?", «…, ¿vale?»)
RESPELL_COST = 0.3          # the utterance read in the grammar's spelling of its variety ("di", «má'»)
SHORT_TYPO = 4              # words this long get a one-letter-off reading (at SWAP_COST)
SWAP_COST = 0.3             # a word with two neighbouring letters swapped ("teh"): spelling.py's ratio
                            # rule misses them in short words ("dwon" / "down" is 0.75 < 0.85)
MAX_EXPANSIONS = 6000       # search effort bound (a count, not a time)
MIN_SPAN = 1                # the sentence found inside a framed request: at least this many words …
MIN_SPAN_SHARE = 0.4        # … and this share of the utterance's words that are not its frame
MAX_SPAN_WORDS = 24         # utterances longer than this are not searched for one
MAX_ASIDE = 3               # an aside beside an approval ("ahí, perfecto", "irie, dat right deh so"): at most

DELETE_FILLER = 0.3         # "um", "just", "pues"
DELETE_KNOWN = 0.7          # a word of the grammar that does not fit here
DELETE_UNKNOWN = 2.0        # any other word: more than MAX_DISTANCE, so an utterance with a word
                            # fbcli does not know (not a filler, synonym or close spelling) is refused
INSERT_COST = 0.45          # a function word the utterance left out
OTHER_LANGUAGE = 0.4        # … more when it is a word of the other language
INSERTABLE = frozenset({"EN_THE", "EN_TO", "A", "EN_IT", "EN_OF", "EN_MORE", "ES_LA", "ES_EL", "ES_DE",
                        "ES_AL", "ES_MAS", "ES_LO"})
_AMOUNT_WORDS = frozenset(NUMBER_WORDS) | {"EN_HALF", "ES_MEDIO", "EN_COUPLE", "ES_PAR"}
_WORD = WORD                # lexicon.py's one word pattern
_NUMBER = re.compile(r"\d+(?:[.,]\d+)?$")


@dataclass(frozen=True)
class Candidate:
    """An in-grammar sentence, its intent and how far the utterance was from it."""

    text: str
    intent: Any
    distance: float

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "intent": self.intent.to_json(), "distance": round(float(self.distance), 3)}


class Fallback:
    """The search, over one Parser's tables and vocabulary (built once per Parser)."""

    def __init__(self, parser):
        self._parser = parser
        self._lalr = parser._grammar.lalr
        self._vocab = parser._vocab
        self._spellings = sorted(self._vocab.by_spelling)
        self._options_cache: dict[str, tuple] = {}
        self._known_cache: dict[str, bool] = {}
        self._noun_cache: dict[str, bool] = {}
        self._by_gap: dict[str, list[str]] | None = None   # four-letter spellings by a letter left blank
        self._respelling = False                            # reading a respelled utterance now
        self._accents: dict[str, set[str]] | None = None     # folded spelling -> its accented spellings

    # ------------------------------------------------------------------ what a word may be
    def _terminals(self, spelling: str) -> frozenset[str]:
        return self._vocab.by_spelling.get(spelling, frozenset())

    def options(self, word: str) -> tuple:
        """(terminal, shown word, cost) for each way `word` may be read; deletion is separate."""
        low = word.lower()
        cached = self._options_cache.get(word)     # keyed as typed: a match is shown as typed
        if cached is not None:
            return cached
        out: dict[tuple[str, str], float] = {}
        for t in self._terminals(low):
            out[(t, word)] = 0.0
        if _NUMBER.match(low):
            out[("NUMBER", word)] = 0.0
        if low == "%":
            out[("PERCENT_SIGN", "%")] = 0.0
        for target in SYNONYMS.get(low, ()) or CHAT_SYNONYMS.get(low, ()):
            for t in self._terminals(target):
                out.setdefault((t, target), SYNONYM_COST)
        if not out:                     # two letters typed the wrong way round ("teh", "dwon", "lfet")
            for s in _swapped(low):
                for t in self._terminals(s):
                    out.setdefault((t, s), SWAP_COST)
        if not out:                     # a misspelling (spelling.py: the did-you-mean's rule)
            for s, ratio in spelling.close(low, self._spellings):
                for t in self._terminals(s):
                    out.setdefault((t, s), spelling.cost(ratio))
        if not out:                     # one letter wrong in a short word ("goor", "thaa", «aubo»)
            for s in self._one_letter_off(low):
                for t in self._terminals(s):
                    out.setdefault((t, s), SWAP_COST)
        result = tuple((t, w, c) for (t, w), c in out.items())
        if len(self._options_cache) < 4096:
            self._options_cache[word] = result
        return result

    def _delete_cost(self, word: str) -> float:
        low = word.lower()
        if low in FILLERS:
            return DELETE_FILLER
        if low in MEANING_WORDS or _NUMBER.match(low) or self._terminals(low) & NUMBER_WORDS.keys():
            return DELETE_UNKNOWN        # dropping it would turn the meaning or the amount around
        if low in self._vocab.by_spelling:
            return DELETE_KNOWN
        return DELETE_UNKNOWN

    # ------------------------------------------------------------------ the search
    def candidates(self, text: str, limit: int = 2):
        """Up to `limit` (cost, words) sentences of the grammar nearest to `text`, nearest first,
        with distinct word sequences; [] when none within MAX_DISTANCE."""
        words = _WORD.findall(text)
        if not words:
            return []
        lalr = self._lalr
        n = len(words)
        lang = self._vocab.guess_lang(" ".join(words))
        insert_cost = {t: INSERT_COST + (0.0 if (lang_of(t) or lang) == lang
                                         else OTHER_LANGUAGE) for t in INSERTABLE}
        start = (lalr.start,)
        heap = [(0.0, 0, 0, start, (), False)]        # ... and whether the last move inserted a word
        best: dict[tuple[int, tuple, bool], float] = {}
        found, seen_words = [], set()
        tie = 1
        expansions = 0
        while heap and expansions < MAX_EXPANSIONS:
            cost, _, i, stack, path, inserted = heapq.heappop(heap)
            if cost > MAX_DISTANCE:
                break
            key = (i, stack, inserted)
            if best.get(key, 1e9) < cost:
                continue
            expansions += 1
            if i == n and lalr.step(stack, "$END") is not None:
                if path not in seen_words:
                    seen_words.add(path)
                    found.append((cost, path))
                    if len(found) >= limit:
                        break
            moves = []
            if i < n:
                moves.append((cost + self._delete_cost(words[i]), i + 1, stack, path, False))
                for t, shown, c in self.options(words[i]):
                    nxt = lalr.step(stack, t)
                    if nxt is not None:
                        moves.append((cost + c, i + 1, nxt, path + (shown,), False))
            # never two inserted words in a row: "move the table" is not "move it to the table"
            for t in () if inserted else lalr.terminals_of(stack[-1]):
                if t in INSERTABLE:
                    nxt = lalr.step(stack, t)
                    if nxt is not None:
                        moves.append((cost + insert_cost[t], i, nxt, path + (self._vocab.shown(t),), True))
            for c, j, st, p, ins in moves:
                if c <= MAX_DISTANCE and best.get((j, st, ins), 1e9) > c:
                    best[(j, st, ins)] = c
                    heapq.heappush(heap, (c, tie, j, st, p, ins))
                    tie += 1
        return found

    def ranked(self, text: str, limit: int = 4) -> list[Candidate]:
        """The nearest sentences (each re-parsed for its intent), nearest first; none whose amount
        needs a number the utterance did not have ("unos milímetros" is not "unos a milímetros": 1 mm),
        none that left out a direction it does not itself say ("más cerca otra vez" is not "otra vez")."""
        found = []
        words = _WORD.findall(text)
        typed = sum(self._is_number(w) for w in words)
        for cost, path in self.candidates(text, limit=limit):
            sentence = " ".join(path)
            try:
                intent = self.exact(sentence)
            except Exception:  # noqa: BLE001 - a path the parser's own checks refuse is no candidate
                continue
            if getattr(intent, "amount", None) is not None and sum(map(self._is_number, path)) > typed:
                continue
            if not slots.keeps_directions(words, path, intent.to_json()):
                continue
            found.append(Candidate(sentence, intent, cost))
        return found

    def _is_number(self, word: str) -> bool:
        """A number, or a word that may be one ("two", «dos», "a", «un», "half", «medio», "couple")."""
        low = word.lower()
        return bool(_NUMBER.match(low)) or bool(self._terminals(low) & _AMOUNT_WORDS)

    def nearest(self, text: str, clauses: str | None = None, whole: bool = True) -> Candidate | None:
        """The candidate to ask about, or None (too far, ambiguous, or nothing near). When the
        search finds nothing, the correction its meaning-bearing words name (slots.py), at
        distance `SLOTS_DISTANCE`, read from `clauses` (`text` with its punctuation) when given.
        A self-repair is read first, unknown words outside the request are left out last (both
        only for the `whole` utterance, not for the part of it they leave). Never a user name in
        lower case ("och, I'm knackered" logs no one in as "knackered")."""
        n = len(_WORD.findall(text))
        if not n:
            return None
        raw = apostrophes(text if clauses is None else clauses)
        if whole and self._taken_back(raw):
            return None                          # "move it left, my mistake": nothing to ask about
        chosen = self._chosen(text, raw, n, whole)
        if chosen is not None and whole:
            chosen = self._with_typed_hedge(text, chosen)
        if chosen is not None and self.unknown_verb_approved(text, chosen):
            return None
        return None if chosen is None or lower_case_name(chosen.intent) else chosen

    def cut_and_mixed(self, text: str, chosen: Candidate) -> bool:
        """Whether `chosen` respells an unknown word of `text` into a word cut from it ("chale" into
        «che») and mixes that word's language with another's ("Chale, how far" is never «che far»)."""
        typed = {w.lower() for w in _WORD.findall(text)}
        shown = [w.lower() for w in _WORD.findall(chosen.text)]
        langs = {self._vocab.guess_lang(w, default=None) for w in shown} - {None}
        if len(langs) < 2:
            return False
        for c in shown:
            if c in typed:
                continue
            for t in typed:
                if len(t) - len(c) >= 2 and t[0] == c[0] and not self.known_exactly(t) and _within(c, t):
                    return True
        return False

    def known_exactly(self, word: str) -> bool:
        """Whether `word` is a word of the grammar, the lexicon or slots.py as typed (no respelling)."""
        return (word in self._vocab.by_spelling or word in SYNONYMS or word in CHAT_SYNONYMS
                or word in FILLERS or slots.knows(word))

    def unknown_verb_approved(self, text: str, chosen: Candidate) -> bool:
        """Whether `chosen` approves or stops where `text` asks for an unknown verb in a request frame
        ("can you cook jollof" is never 'can you cool', «¿puedes cocinar …?» never a stop): the verb
        only spelt near a word of the grammar, not one of it."""
        kind = chosen.intent.kind
        if kind != "approval" and not (kind == "meta" and getattr(chosen.intent, "action", None) == "stop"):
            return False
        words = [w.lower() for w in _WORD.findall(text)]
        for i, w in enumerate(words[:-1]):
            if i and words[i - 1] in _NOT_ASKED:          # «que se puede caer»: it may fall, no request
                continue
            if w in _REQUEST_FRAME or (w in _ASKING and words[i + 1] in _YOU):
                verb = words[i + 2] if w in _ASKING and i + 2 < len(words) else words[i + 1]
                if verb in _YOU or verb in _REQUEST_FRAME:
                    continue
                shown = [w.lower() for w in _WORD.findall(chosen.text)]
                typo = any(verb.startswith(c) and len(verb) - len(c) <= 1 for c in shown)   # "stopp"
                if not (typo or verb in self._vocab.by_spelling or verb in SYNONYMS or verb in CHAT_SYNONYMS
                        or verb in FILLERS or slots.knows(verb)):
                    return True
        return False

    def _reversed_with_hedge(self, text: str):
        """"The other way" and a hedge said apart ("a bit the other way", «para el otro lado, un poco»,
        «te pasaste, pa'l otro lao un chin»): every clause (or its two halves) the grammar reads as a
        reverse or as a bare hedge, one hedge level: the grammar's reverse at that level («te pasaste
        un poco»); False when the grammar has none in that language (nothing is asked), None when the
        rule does not apply."""
        said = [w.lower() for w in _WORD.findall(text)]
        if not _REVERSE_MARKS & set(said):
            return None                          # no "other" / «pasaste»: not this rule
        kinds: list[tuple[str, Any]] = []
        for part in slots.pieces(text):
            words = _WORD.findall(collapse(normalise(part)))
            read = self._reverse_or_hedge(" ".join(words))
            if read is None:
                read = next((pair for k in range(1, len(words))
                             if (pair := self._halves(words[:k], words[k:])) is not None), None)
                if read is None:
                    return None
                kinds += read
            else:
                kinds.append(read)
        levels = {i.level for kind, i in kinds if kind == "hedge"}
        reverse = [i for kind, i in kinds if kind == "reverse"]
        if not reverse or len(levels) != 1:
            return None
        (level,) = levels
        found = self._hedged_reverse(reverse[0].lang, level)
        return False if found is None else Candidate(found.text, found.intent, SLOTS_DISTANCE)

    def _hedged_reverse(self, lang: str, level: int) -> Candidate | None:
        """The reverse correction of `lang` at hedge `level` as the parser reads it («te pasaste un
        poco»: the readings' hedge after a reverse), else None (English has none)."""
        for sentence in _REVERSED.get(lang, ()):
            hedged = slots.hedged_sentence(sentence, level, lang)
            try:
                found = self._parser.parse_exact(hedged)
            except Exception:  # noqa: BLE001 - not a sentence fbcli reads: the next
                continue
            if getattr(found, "reverse", False) and found.level == level:
                return Candidate(hedged, found, SLOTS_DISTANCE)
        return None

    def _halves(self, left: list[str], right: list[str]):
        """[(kind, intent)] of a clause's two halves when each is a reverse or a bare hedge, else None."""
        a, b = self._reverse_or_hedge(" ".join(left)), self._reverse_or_hedge(" ".join(right))
        return None if a is None or b is None else [a, b]

    def _reverse_or_hedge(self, sentence: str):
        """("reverse", intent) for "the other way" / «te pasaste», ("hedge", intent) for an amount
        alone ("a bit", «un chin»), else None."""
        if not sentence:
            return None
        try:
            intent = self._parser.parse_exact(sentence)      # with the readings: «pa'l otro lado»
        except Exception:  # noqa: BLE001 - not read: neither
            return None
        if intent.kind != "correction" or not intent.elliptical:
            return None
        if getattr(intent, "reverse", False):
            return "reverse", intent
        if intent.direction is None and intent.feedback is None and intent.level is not None:
            return "hedge", intent
        return None

    def well_spelt(self, candidate: Candidate | None) -> Candidate | None:
        """A Spanish candidate in well-spelt Spanish: each word typed without its accent as the
        grammar's accented spelling of the same word («mas a la izquierda» -> «más a la izquierda»,
        «rapido» -> «rápido»), never a word whose two spellings are two words («si» / «sí», «esta vez»);
        the candidate itself when nothing changes or the respelt text would read otherwise."""
        if candidate is None or getattr(candidate.intent, "lang", None) != "es":
            return candidate
        words = [self._spanish(w) for w in candidate.text.split(" ")]
        text = " ".join("está" if w.lower() == "esta" and _copula_next(words[k + 1:]) else self._accented(w)
                        for k, w in enumerate(words))          # «esta muy alto», not «esta vez»
        if text == candidate.text:
            return candidate
        try:
            intent = self._parser.parse_exact(text)
        except Exception:  # noqa: BLE001 - the accented text does not read: keep the candidate
            return candidate
        return Candidate(text, intent, candidate.distance) if intent == candidate.intent else candidate

    def _spanish(self, word: str) -> str:
        """An English word of the grammar in a Spanish candidate as its Spanish word ("too" demasiado,
        "left" izquierda: lexicon.RESPELLINGS' Spanish table, `_ES_FOR_EN`), else `word`."""
        low = word.lower()
        if "'" in low and low in RESPELLINGS["es"]:
            return " ".join(RESPELLINGS["es"][low])      # «pa'l» para el, «pa'» para
        ts = self._terminals(low)
        if not ts or any(lang_of(t) != "en" for t in ts):
            return word
        said = _ES_FOR_EN.get(low) or " ".join(RESPELLINGS["es"].get(low, ())) or word
        return said

    def _accented(self, word: str) -> str:
        low = word.lower()
        if low in _DIACRITIC_PAIRS or not low.isalpha() or fold(low) != low:
            return word
        if self._accents is None:
            self._accents = {}
            for s in self._vocab.by_spelling:
                if fold(s) != s and s.isalpha() and any(lang_of(t) in ("es", None) for t in self._terminals(s)):
                    self._accents.setdefault(fold(s), set()).add(s)
        found = self._accents.get(low, set())
        if len(found) != 1:
            return word
        (accented,) = found
        if low in self._vocab.by_spelling and self._terminals(low) != self._terminals(accented):
            return word                          # two words of the grammar, not one spelt two ways
        return accented[:1].upper() + accented[1:] if word[:1].isupper() else accented

    def _taken_back(self, text: str) -> bool:
        """Whether a clause after the request owns a mistake (clauses.owns_mistake: "move it left, my
        mistake", «más a la izquierda, me equivoqué»), with nothing but courtesy after it: the request
        is taken back. An undo is never taken back by one ("undo, I made a mistake": its reason)."""
        parts = slots.pieces(text)
        last = next((k for k in range(len(parts) - 1, 0, -1) if clause_rules.owns_mistake(parts[k])), None)
        if last is None or last != len(parts) - 1:
            return False
        for part in parts[:last]:
            try:
                if getattr(self.exact(collapse(normalise(part))), "action", None) == "undo":
                    return False
            except Exception:  # noqa: BLE001 - not read: no undo
                continue
        return True

    def _with_typed_hedge(self, text: str, chosen: Candidate) -> Candidate | None:
        """A "the other way" candidate at the level the user's hedge names ("a bit the other way",
        «para el otro lado, un poco», «te pasaste, pa'l otro lao un chin»): the grammar's reverse with
        that hedge («te pasaste un poco»), None when the grammar has no such sentence (English: asked
        at another level it would move by another amount than the user said)."""
        intent = chosen.intent
        if not getattr(intent, "reverse", False) or not getattr(intent, "elliptical", False):
            return chosen
        level = slots.hedge_level([w.lower() for w in _WORD.findall(text)])
        if level is None or level == intent.level:
            return chosen
        found = self._hedged_reverse(intent.lang, level)
        return None if found is None else Candidate(found.text, found.intent, max(chosen.distance, SLOTS_DISTANCE))

    # ------------------------------------------------------------------ respellings (readings.py)
    def respelt(self, readings) -> Candidate | None:
        """What the readings' respelling step found (`Reading.respelt`: the utterance as the grammar
        spells the words of its variety, lexicon.respell: "put di cube pon di shelf", «un poquito má'
        pa' la izquierda», then that text's own readings): the respelt text parsed, else the nearest
        sentence of its readings (a repair's second part must stand), else of the respelt text itself;
        asked about at `RESPELL_COST` at least, never acted on. None when there is no respelling or
        nothing is found. `Parser.parse` asks this first, before the other readings' nearest."""
        respelt = [r for r in readings if r.respelt]
        if not respelt:
            return None
        other = respelt[0].text
        sentence = collapse(normalise(other))
        self._respelling = True
        try:
            try:
                intent = self._parser.parse_exact(other)
                if lower_case_name(intent):
                    return None
                repaired = clause_rules.repair(other)     # "X, scratch that, Y": Y is shown, not X
                shown_forms = (() if repaired is None else (collapse(normalise(repaired[1])), _tidy(repaired[1])))
                for shown in shown_forms + (sentence, _tidy(other)):     # it must read the same
                    try:
                        if self._parser.parse_exact(shown) == intent:
                            return Candidate(shown, intent, RESPELL_COST)
                    except Exception:  # noqa: BLE001 - this form does not read: the next
                        continue
            except Exception:  # noqa: BLE001 - not read as it is: the fallback's rules on it
                pass
            # as Parser.parse does: from its readings when there are some (the noise they drop would
            # only let the search stretch an out-of-domain request; a repair's second part must
            # stand, "play some music, no, left" is not "left"), else from the respelt text
            for reading in respelt[1:]:
                found = self._parser._nearest_reading(reading)
                if found is not None:
                    return Candidate(found.text, found.intent, max(found.distance, RESPELL_COST))
            found = None if respelt[1:] else self.nearest(sentence, other)
            return None if found is None else Candidate(found.text, found.intent, max(found.distance, RESPELL_COST))
        finally:
            self._respelling = False

    def _chosen(self, text: str, raw: str, n: int, whole: bool) -> Candidate | None:
        """`nearest`'s rules in their order (the module docstring); `raw` has the punctuation and
        the normaliser's one apostrophe."""
        if whole:
            untagged = clause_rules.without_tag(raw)
            if untagged != raw:                  # "way faster, right?": the tag asks nothing
                found = self._part(untagged, 0.0)
                return None if found is None else Candidate(found.text, found.intent,
                                                            max(found.distance, TAG_COST))
            repaired = self._from_repair(raw)
            if repaired is not None:
                return repaired
        agreed = self._from_agreeing_clauses(raw)
        if agreed is not None:
            return agreed or None
        emphasised = self._emphasised(raw)
        if emphasised is not None:
            return emphasised
        reversed_ = self._reversed_with_hedge(raw)
        if reversed_ is not None:
            return reversed_ or None
        chosen = self._searched(text, n)
        if chosen is None:                   # the user's own words first, then a rebuilt sentence
            chosen = self._from_span(text)
        if chosen is None:
            chosen = self._from_slots(raw)
        if chosen is None:
            chosen = self._from_main_clause(raw)
        if chosen is None:
            chosen = self._explained(raw)
        if chosen is None:
            chosen = self._approved(raw)
        if chosen is None:
            chosen = self._help_asked(raw)
        if chosen is None:
            chosen = self._object_asked(raw)
        if chosen is None and whole and not self._respelling:   # a respelled word is no licence to drop more
            chosen = self._without_strays(raw)
        return chosen

    def _part(self, text: str, extra: float) -> Candidate | None:
        """A part of the utterance (with its punctuation) parsed, else its nearest sentence (not
        looking for repairs or strays again); `extra` added to the distance."""
        sentence = collapse(normalise(text))
        if not sentence:
            return None
        try:
            return Candidate(sentence, self.exact(sentence), extra)
        except Exception:  # noqa: BLE001 - not a sentence of the grammar: look near it
            pass
        found = self.nearest(sentence, text, whole=False)
        return None if found is None else Candidate(found.text, found.intent, found.distance + extra)

    def _from_repair(self, text: str) -> Candidate | None:
        """What follows the last self-repair marker (clauses.repair: "move it left, no, right",
        "no, further left", «más arriba, digo, más abajo»), when every word said before it is one
        fbcli knows (a repaired request, not "turn right at the lights, no wait, left")."""
        found = clause_rules.repair(text)
        if found is None:
            return None
        before, after = found
        said = _WORD.findall(before)
        if not all(self.known(w.lower()) for w in said):
            return None
        asked = before.rsplit("?", 1)[0] if "?" in before else ""
        if _WORD.search(asked) and self._part(asked, 0.0) is None:
            return None      # a question of its own before the repair, not a request ("is it safe here? sorry, no, left")
        return self._part(after, REPAIR_COST)

    def _noun_like(self, word: str) -> bool:
        """Whether `word` may head or modify a noun phrase: an object, a place or a region word of
        the grammar, a direction, a colour or a size (lexicon FILLERS' adjectives), or unknown."""
        if word in _NOUN_MODIFIERS or word in FILLERS or not self.known(word):
            return True
        cached = self._noun_cache.get(word)
        if cached is None:
            cached = False
            for frame in ("pick up the {}", "put it on the {}", "coge el {}", "coge la {}", "ponlo en la {}",
                          "ponlo en el {}"):
                try:
                    if self.exact(frame.format(word)).to_json().get("kind") == "command":
                        cached = True
                        break
                except Exception:  # noqa: BLE001 - not a noun of the grammar in that frame
                    continue
            self._noun_cache[word] = cached
        return cached

    def is_object(self, word: str) -> bool:
        """Whether `word` (lower case) names a thing the robot handles ("hammer", «martillo»)."""
        return word not in _NOUN_MODIFIERS and self.known(word) and self._noun_like(word)

    def _swaps_to(self, word: str) -> list[str]:
        return [s for s in _swapped(word) if s in self._vocab.by_spelling] or self._one_letter_off(word)

    def _one_letter_off(self, word: str) -> list[str]:
        """The grammar's spellings of four letters that `word` (four letters, not one of them)
        differs from in one letter: spelling.py's ratio rule misses them (0.75 < 0.85). Never a
        verb or a filler: an unknown verb one letter off one of the grammar's is another verb
        ("jump higher" is not "bump higher", «gira a la izquierda» not «mira …»); nor a word that
        names or turns a meaning ("can you hear me" is not "… near me")."""
        if len(word) != SHORT_TYPO or not word.isalpha():
            return []
        if self._by_gap is None:
            self._by_gap = {}
            for s in self._vocab.by_spelling:
                if (len(s) == SHORT_TYPO and s.isalpha() and not is_verb(s) and s not in FILLERS
                        and s not in MEANING_WORDS and not slots.names_direction(s)):
                    for i in range(SHORT_TYPO):
                        self._by_gap.setdefault(s[:i] + "_" + s[i + 1:], []).append(s)
        found = []
        for i in range(SHORT_TYPO):
            found += [s for s in self._by_gap.get(word[:i] + "_" + word[i + 1:], ()) if s not in found]
        return found

    def exact(self, sentence: str):
        """The intent of `sentence` (an in-grammar candidate or a part of the utterance), as
        `Parser.parse_exact` reads it, without building the explanation of a failure (the rules
        below try many parts that fail); raises when the grammar does not read it."""
        return self._parser._parse(normalise(sentence))

    def known(self, word: str) -> bool:
        """Whether fbcli knows `word` (lower case): a word of the grammar, the lexicon or slots.py,
        a number, or a close spelling of a word of the grammar."""
        if (word in self._vocab.by_spelling or word in SYNONYMS or word in CHAT_SYNONYMS or word in FILLERS
                or slots.knows(word)
                or _NUMBER.match(word) or word == "%"):
            return True
        cached = self._known_cache.get(word)
        if cached is None:
            cached = bool(self._swaps_to(word) or spelling.close(word, self._spellings, n=1))
            if len(self._known_cache) < 4096:
                self._known_cache[word] = cached
        return cached

    def _without_strays(self, text: str) -> Candidate | None:
        """The utterance read without its unknown words that sit outside the request (strays.py):
        the rest parsed, else its nearest sentence; each word left out adds `STRAY_COST`."""
        spans = strays.find(text, self.known, is_verb, lambda w: w in FILLERS or slots.is_courtesy(w),
                            self._noun_like, self._aside)
        if not spans:
            return None
        return self._part(strays.without(text, spans), STRAY_COST * len(spans))

    def _aside(self, word: str) -> bool:
        """Whether `word` (lower case) is no word fbcli knows as it is typed (the grammar's, the
        lexicon's, slots.py's, a number), at most a close spelling of one that names, turns or
        orders nothing ("eish" is not a misspelt direction): what a clause beside the request may
        be made of (strays.py)."""
        if (word in self._vocab.by_spelling or word in SYNONYMS or word in CHAT_SYNONYMS or word in MEANING_WORDS
                or slots.knows(word) or _NUMBER.match(word) or is_verb(word)):
            return False
        if not self.known(word):
            return True
        near = set(self._swaps_to(word)) | {s for s, _ in spelling.close(word, self._spellings, n=3)}
        return not any(self._orders(s) for s in near)

    def _from_agreeing_clauses(self, text: str):
        """A complaint and an instruction that say the same correction ("too much up, go down a
        little", "too close, push it back"): every clause that is not courtesy parses (or has a
        nearest sentence: "eso está muy rápido, más lento") as a correction of one feedback, axis
        and direction, and the instruction is proposed, before
        the search (which would join the clauses into one sentence). Clauses that each parse
        but disagree ("too fast, faster", "higher, lower"): False, nothing is proposed. None: the
        rule does not apply (one clause, a clause the grammar does not read, or one that is no
        correction with an axis)."""
        parts = slots.pieces(text)
        if len(parts) < 2:
            return None
        said = {}
        for part in parts:
            sentence = collapse(normalise(part))
            try:
                said[sentence] = self.exact(sentence)
            except Exception:  # noqa: BLE001 - a clause the grammar does not read: its nearest sentence
                near = self._searched(sentence, len(_WORD.findall(sentence)))
                if near is None:
                    return None
                said[near.text] = near.intent
        if len({json.dumps(i.to_json(), sort_keys=True) for i in said.values()}) == 1:
            chosen = list(said)[-1]              # the same said twice: "put it here, put it here"
            return Candidate(chosen, said[chosen], SLOTS_DISTANCE)
        kinds = {(j.get("kind"), j.get("feedback"), j.get("axis"), j.get("direction"))
                 for j in (intent.to_json() for intent in said.values())}
        if any(k[0] != "correction" or None in k for k in kinds):
            return None                  # an approval, a command, an elliptical "more": not this rule
        if len(kinds) != 1:
            return False
        chosen = slots.instruction(list(said))
        return Candidate(chosen, said[chosen], SLOTS_DISTANCE)

    def _emphasised(self, text: str) -> Candidate | None:
        """A request and clauses after it that only stress it: a part of it said again ("put the
        hammer on the left side of the table. the LEFT side", "…? the other end") or the opposite
        direction denied ("more to the right, not left", «más arriba, no abajo»). The request as the
        grammar reads it (or its nearest sentence), else None."""
        parts = slots.pieces(text)
        if len(parts) < 2:
            return None
        first = collapse(normalise(parts[0]))
        said = {w.lower() for w in _WORD.findall(first)}
        try:
            found = Candidate(first, self.exact(first), SLOTS_DISTANCE)
        except Exception:  # noqa: BLE001 - not read as it is: its nearest sentence
            found = self._searched(first, len(said))
        if found is None:
            return None
        meaning = found.intent.to_json()
        for part in parts[1:]:
            words = {w.lower() for w in _WORD.findall(part)}
            denied = slots.denied_direction(part)
            if denied is not None:
                turn = meaning.get("direction") if meaning.get("kind") == "correction" else None
                if turn is None or (meaning.get("axis"), -turn) != denied:
                    return None
            elif not words <= said:
                return None
        return Candidate(found.text, found.intent, max(found.distance, SLOTS_DISTANCE))

    def _explained(self, text: str) -> Candidate | None:
        """A request with clauses that only explain it ("not so strong, the cube is not made of
        steel", «más despacio, que se cae», "it's fragile, so gentler please", "that's great, it's
        a bit fragile": clauses.explanation, and not read by the grammar): the other clause (without
        a leading "so" / «así que»), when the grammar reads it, or the last of several that say
        the same («listo, así, que se puede caer»); never when a self-repair is there."""
        parts = slots.pieces(text)
        if len(parts) == 1:                      # «más suave que lo vas a romper»: no comma before the reason
            parts = clause_rules.reason_split(parts[0]) or parts
        if len(parts) < 2 or clause_rules.repair(text) is not None:
            return None
        said = []
        for part in parts:
            sentence = " ".join(w for w in collapse(normalise(clause_rules.without_so(part))).split()
                                if w.lower() not in FILLERS or w.lower() in self._vocab.by_spelling)
            try:
                intent = self.exact(sentence)
                if lower_case_name(intent):
                    raise ValueError(sentence)     # "I'm scared" names no user "scared"
                said.append((sentence, intent))
            except Exception:  # noqa: BLE001 - not read: an explanation, or its nearest sentence
                if clause_rules.explanation(part, is_verb):
                    continue
                near = self._searched(sentence, len(_WORD.findall(sentence)))
                if near is None:
                    return None
                said.append((near.text, near.intent))
        if not said or len(said) == len(parts) or len({json.dumps(i.to_json(), sort_keys=True) for _, i in said}) != 1:
            return None
        sentence, intent = said[-1]
        if not clause_rules.frame_words(sentence.lower().split()):
            return None                          # "what time is it, that would be great": a frame only
        return Candidate(sentence, intent, SLOTS_DISTANCE)

    def _approved(self, text: str) -> Candidate | None:
        """An approval beside clauses of interjections and pointing words only ("ahí, perfecto",
        "voilà, perfect", "irie, dat right deh so", «flipa, ha quedado perfecto»): the approval, when
        every other clause is at most `MAX_ASIDE` words, none a verb, a direction, a number or a word
        that turns a meaning (unknown words may be there: an interjection fbcli does not know)."""
        return self._beside(text, lambda j: j["kind"] == "approval",
                            lambda words: len(words) <= MAX_ASIDE and not any(self._orders(w) for w in words))

    def _help_asked(self, text: str) -> Candidate | None:
        """A request for help beside a question about what one may say or do ("what are the controls?
        help", "how to use ah? help", «¿qué puedo decir? ayuda»): the help, when every other clause is a
        question about using fbcli (a question word and a word of use: say, talk, use, controls …)."""
        return self._beside(text, lambda j: j.get("action") == "help",
                            lambda words: bool(set(words) & _QUESTION_WORDS and set(words) & _USE_WORDS))

    def _beside(self, text: str, wanted, aside) -> Candidate | None:
        """The last clause (slots.pieces) the grammar reads with an Intent JSON `wanted` accepts, when
        there are others and every other clause is one the grammar does not read and whose words
        (lower case) `aside` accepts; else None."""
        parts = slots.pieces(text)
        if len(parts) < 2:
            return None
        found = []
        for part in parts:
            sentence = collapse(normalise(part))
            try:
                intent = self.exact(sentence)
            except Exception:  # noqa: BLE001 - not read: it may be the aside
                intent = None
            if intent is not None and wanted(intent.to_json()):
                found.append((sentence, intent))
            elif intent is not None or not aside([w.lower() for w in _WORD.findall(part)]):
                return None
        return Candidate(*found[-1], SLOTS_DISTANCE) if found else None

    def _object_asked(self, text: str) -> Candidate | None:
        """A tool named alone, with or without a courtesy word ("Screwdriver, please.", "the hammer",
        «el martillo, por favor», «martillo, porfa»; the readings have often left the courtesy out
        already): a request to be handed it, as a surgeon asks ("give me the screwdriver", «dame el
        martillo»), when the grammar reads that as a give of that tool; never for a word that is no
        tool of the grammar ("coffee, please")."""
        words = [w.lower() for w in _WORD.findall(text)]
        said = [w for w in clause_rules.frame_words(words) if not (slots.is_courtesy(w) or w in FILLERS)]
        if not 1 <= len(said) <= 3:
            return None                          # more than a tool's name
        article = said[0] if said[0] in _ARTICLES else None
        said = said[1:] if article else said
        if not said or any(self._orders(w) or not self.known(w) for w in said):
            return None
        lang = self._vocab.guess_lang(" ".join(words))
        if lang == "en":
            frames = ("give me the {}",)
        else:                                    # the article typed, else the noun's («dame las tenazas»)
            frames = (f"dame {article if article in _ES_DEFINITE else _es_article(said[0])} {{}}",)
        for frame in frames:
            sentence = frame.format(" ".join(said))
            try:
                intent = self.exact(sentence)
            except Exception:  # noqa: BLE001 - not a tool of the grammar in this frame
                continue
            j = intent.to_json()
            if j.get("kind") == "command" and j.get("task") == "give" and j.get("object"):
                return Candidate(sentence, intent, SLOTS_DISTANCE)
        return None

    def _orders(self, word: str) -> bool:
        """Whether `word` asks or turns something (a verb, a direction or manner, a number, a word that
        turns a meaning); pointing words ("ahí", "there", "that") do not."""
        if word in _POINTING:
            return False
        return (is_verb(word) or word in MEANING_WORDS or slots.names_direction(word) or bool(_NUMBER.match(word))
                or word in slots.TURNS or bool(self._terminals(word) & NUMBER_WORDS.keys()))

    def _from_span(self, text: str) -> Candidate | None:
        """The longest run of the utterance's words that is a sentence of the grammar, when every
        word around it only frames the request (clauses.is_frame: "would you be so kind as to [put
        the hammer on the shelf] for me", "[tráeme el martillo] cuando puedas"); never a verb, a
        word fbcli does not know, a number, an object pronoun ("hit me" is not "hit") or a word
        that turns or names a meaning around it.
        Runs are found on the tables (`_runs`, the words as they are spelt), then parsed."""
        words = _WORD.findall(text)
        n = len(words)
        if n < 2 or n > MAX_SPAN_WORDS:
            return None
        low = [w.lower() for w in words]
        said = sum(1 for w in clause_rules.frame_words(low) if not clause_rules.is_frame(w))   # words beyond the frame
        if not said:
            return None                          # nothing but a frame: "that would be great"
        shortest = max(MIN_SPAN, int(MIN_SPAN_SHARE * said + 0.999))
        runs = sorted(((j - i, i, j) for i, j in self._runs(words) if j - i >= shortest), reverse=True)
        for _, i, j in runs:
            outside = clause_rules.frame_words(low[:i]) + clause_rules.frame_words(low[j:])
            framed = all(clause_rules.is_frame(w) and not is_verb(w) for w in outside)
            if not framed and not all(clause_rules.is_frame(w) or w in _HERE for w in outside):
                continue
            sentence = " ".join(words[i:j])
            try:
                intent = self.exact(sentence)
            except Exception:  # noqa: BLE001 - the parser's own checks refuse it: a shorter run
                continue
            j_ = intent.to_json()
            if framed or (j_.get("task") == "give" and low[j:] and all(w in _HERE for w in low[j:])):
                return Candidate(sentence, intent, SLOTS_DISTANCE)   # «dame la llave ahí»: where to hand it
        return None

    def _runs(self, words: list[str]):
        """(start, end) of every run of `words`, at least `MIN_SPAN` long and shorter than all of them,
        that the tables accept as a whole sentence, each word read as one of its own terminals."""
        lalr = self._lalr
        n = len(words)
        for i in range(n):
            stacks = {(lalr.start,)}
            for j in range(i, n):
                nxt = set()
                for t, _, c in self.options(words[j]):
                    if c == 0.0:
                        for st in stacks:
                            shifted = lalr.step(st, t)
                            if shifted is not None:
                                nxt.add(shifted)
                stacks = nxt
                if not stacks:
                    break
                if j - i + 1 >= MIN_SPAN and j - i + 1 < n and any(
                        lalr.step(st, "$END") is not None for st in stacks):
                    yield i, j + 1

    def _searched(self, text: str, n: int) -> Candidate | None:
        """The nearest sentence to `text` (of `n` words) worth asking about, by the search alone."""
        return decide(self.ranked(text), n, MAX_DISTANCE, MAX_PER_WORD, MARGIN)

    def _from_main_clause(self, text: str) -> Candidate | None:
        """The request in `text` without its courtesy clauses (slots.main_clause): the clause
        itself when it parses, else its nearest sentence or its meaning words' correction."""
        clause = slots.main_clause(text)
        if clause is None:
            return None
        try:
            sentence = collapse(normalise(clause))
            return Candidate(sentence, self.exact(sentence), SLOTS_DISTANCE)
        except Exception:  # noqa: BLE001 - not a sentence of the grammar: look near it
            return self._searched(clause, len(_WORD.findall(clause))) or self._from_slots(clause)

    def _from_slots(self, text: str) -> Candidate | None:
        sentence = slots.propose(apostrophes(text), self._vocab.guess_lang(text))
        if sentence is None:
            return None
        try:
            return Candidate(sentence, self.exact(sentence), SLOTS_DISTANCE)
        except Exception:  # noqa: BLE001 - a sentence the grammar refuses is never proposed
            return None


# A question about using fbcli, beside a request for help ("what are the controls? help").
_QUESTION_WORDS = frozenset("what how which wetin wah wat qué que cómo como cuál cuáles".split())
_USE_WORDS = frozenset("""say talk tell use used using controls commands command words options allowed do type
speak work works decir digo hablar usar uso usa comandos órdenes ordenes opciones palabras puedo funciona
escribir hacer va""".split())

# Where a tool is handed, said after a give («dame la llave inglesa ahí», "give me the hammer here").
_HERE = frozenset("here there ahí ahi aquí aqui acá aca allí alli".split())

# Words of a reverse ("the other way", «te pasaste», «al revés»): `_reversed_with_hedge` looks no further without one.
_REVERSE_MARKS = frozenset("""other opposite overshot overshoot reverse otro otra pasaste pasado pasó paso revés reves
contrario""".split())

# The grammar's reverse corrections that take a hedge after them, by language (`_with_typed_hedge`).
_REVERSED = {"es": ("te pasaste",), "en": ("you overshot it",)}

# English words of the grammar a code-switched Spanish candidate may hold, in Spanish (`_spanish`).
_ES_FOR_EN = {"too": "demasiado", "far": "lejos", "near": "cerca", "close": "cerca", "more": "más", "less": "menos",
              "much": "mucho", "little": "poco", "higher": "más arriba", "lower": "más abajo"}

# Spanish words whose spelling with and without an accent are two words (`well_spelt` leaves them).
_DIACRITIC_PAIRS = frozenset("""si el tu mi se de te que como donde cuando cual cuales quien quienes cuanto
cuanta cuantos cuantas esta este ese esa esto eso estas estos aun solo porque porques""".split())

def _copula_next(rest: list[str]) -> bool:
    """Whether the word after «esta» makes it the verb «está» (a manner, an amount, a place word)."""
    return bool(rest) and rest[0].lower() in _AFTER_ESTA


_AFTER_ESTA = frozenset("""muy bien mal demasiado demasiada un una algo bastante lejos cerca alto alta bajo baja
perfecto perfecta genial listo lista ahí ahi aquí aqui así asi apretado flojo suave fuerte rápido lento
torcido torcida""".split())

# Articles before a tool named alone ("the hammer, please", «el martillo, porfa»).
_ARTICLES = frozenset("the a an that this el la los las un una ese esa este esta".split())

# Pointing words an aside beside an approval may hold ("ahí, perfecto", "that one, fine").
_POINTING = frozenset("ahí ahi así asi there that dat this it one so e eso esto".split())

# Words that modify a noun in a place phrase ("the left burner", "the far drawer", «la mesa grande»).
_NOUN_MODIFIERS = frozenset("""
left right far near top bottom middle centre center front back other end side corner edge upper lower
izquierda derecha izquierdo derecho fondo centro medio lado borde esquina otro otra
""".split())


_ES_DEFINITE = frozenset("el la los las".split())
_FEMININE_E = frozenset("llave llaves base bases".split())     # feminine nouns not in -a


def _es_article(noun: str) -> str:
    """The Spanish definite article of `noun` by its ending («la llave», «las tenazas», «los alicates»)."""
    plural = noun.endswith("s") and len(noun) > 3
    stem = noun[:-1] if plural else noun
    feminine = stem.endswith(("a", "ción", "dad")) or noun in _FEMININE_E
    return ("las" if feminine else "los") if plural else ("la" if feminine else "el")


def _tidy(text: str) -> str:
    """A respelt text as it may be shown: no control characters, one space, none before a mark."""
    return re.sub(r"\s+([,.;:!?…])", r"\1", collapse(_CONTROL_CHARS.sub(" ", text))).rstrip(" ,;:")


_CONTROL_CHARS = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def _swapped(word: str) -> list[str]:
    """`word` (of at least three letters) with each pair of neighbouring letters swapped."""
    if len(word) < 3 or not word.isalpha():
        return []
    return [word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)
            if word[i] != word[i + 1]]


def decide(found: list[Candidate], n_words: int, max_distance: float, max_per_word: float,
           margin: float) -> Candidate | None:
    """The first candidate if close enough (in total and per word typed) and unambiguous."""
    if not found:
        return None
    first = found[0]
    if first.distance > max_distance or first.distance > max_per_word * n_words:
        return None
    meaning = first.intent.to_json()
    for other in found[1:]:
        if other.intent.to_json() != meaning and other.distance - first.distance < margin:
            return None
    return first


# Letting go of what the gripper holds (session 9): the domain has no open-the-gripper task (fbcli lets go
# when it puts a thing down: the store task), so a release said alone ("let go", "release it", "open the
# gripper", «suéltalo», «abre la pinza») is answered with what to say, never asked about as another
# request («suelta» had been asked as «súbela», up). With a place it is a store ("release it on the
# table"), which the grammar and the search read as they do.
_RELEASE = [("let", "go"), ("let", "it", "go"), ("let", "go", "of"), ("release",), ("open", "the", "gripper"),
            ("open", "your", "gripper"), ("open", "the", "claw"), ("open", "your", "hand"), ("open", "the", "hand"),
            ("open", "the", "grip"), ("open", "up"), ("ungrip",), ("unclamp",), ("unclench",), ("drop", "it", "now"),
            ("suéltalo",), ("suéltala",), ("sueltalo",), ("sueltala",), ("suelta",), ("suéltelo",), ("sueltelo",),
            ("libéralo",), ("liberalo",), ("libéralo",), ("libera",), ("abre", "la", "pinza"), ("abre", "la", "mano"),
            ("abre", "la", "garra"), ("abre", "las", "pinzas"), ("déjalo", "caer"), ("dejalo", "caer")]
_RELEASE_REST = frozenset("""it of the a that this my your him her them thing one now please already go
lo la el eso esto ya ahora porfa favor por""".split())
RELEASE_MESSAGE = (
    "fbcli has no command to open the gripper on its own: it lets go when it puts a thing down. Say where to "
    "put it ('put it on the table', 'put it on the shelf'), or 'stop' to stop the arm.",
    "fbcli no tiene una orden para abrir la pinza sola: suelta el objeto al dejarlo. Di dónde dejarlo "
    "(«ponlo en la mesa», «ponlo en el estante»), o «para» para detener el brazo.")


def release_asked(text: str, is_object) -> str | None:
    """The language ("en" / "es") of `text` when it asks only to let go of what is held (`_RELEASE`,
    then at most "it", "of it", the name of a tool (`is_object(word)`) and courtesy), with no place:
    "let go", "let go of the hammer", "release it", «suéltalo», «abre la pinza por favor»; else None."""
    words = [w.lower() for w in _WORD.findall(apostrophes(text))]
    words = [w for w in words if not slots.is_courtesy(w) and w not in FILLERS] or words
    for lead in _RELEASE:
        if tuple(words[:len(lead)]) == lead and all(w in _RELEASE_REST or is_object(w) for w in words[len(lead):]):
            return "en" if lead[0] in _RELEASE_EN else "es"
    return None


# a request frame before its verb: "can you / could you / would you / will you VERB", "please VERB",
# «¿puedes / podrías / puede / podés VERB?»
_ASKING = frozenset("can could would will".split())
_YOU = frozenset("you u ya".split())
def _within(short: str, long: str) -> bool:
    """Whether the letters of `short` appear in `long` in order (a word cut from it)."""
    it = iter(long)
    return all(ch in it for ch in short)


_NOT_ASKED = frozenset("se que lo la le no it that this which".split())
_REQUEST_FRAME = frozenset("please pls plz puedes podrias podrías puede podria podría podes podés pueden".split())

_RELEASE_EN = frozenset("let release open ungrip unclamp unclench drop".split())


def nearest(parser, text: str, suggestion: str | None = None, clauses: str | None = None) -> Candidate | None:
    """The nearest in-grammar sentence to `text` worth asking about, else None (see Fallback)."""
    fb = parser._fallback()
    return fb.well_spelt(fb.nearest(text, clauses))
