"""Readings of an utterance the grammar refused as typed: the same request without what carries no
meaning, in the forms the grammar knows. Tried by `Parser` only after the utterance itself failed,
so in-grammar text never pays for them; none at all when a clause retracts it ("…, jk", edges.py).

One reading, built in this order from the words and punctuation (tokens.py):
1. a self-repair (repair.py): only the part after the last marker, "X, I mean Y" -> Y;
2. emoji left out (one that approves, alone: "ok"), courtesy inside the request left out, an
   utterance said two or three times over as said once;
3. spoken and written variants (variants.py): elisions, homophones, word boundaries, a dropped
   copula, a learner's comparative, demonstratives, words said twice, expletives left out, amount
   words beside a request word as the grammar's hedges;
4. edge material (edges.py): vocatives, interjections, discourse markers, tags, courtesy clauses;
5. unknown words (morph.py): chat spellings (u, pls, gimme), drawn-out letters (waaay), Spanish
   diminutives (poquitico, toquecito), voseo / usted verb forms (poné, subilo, pare, póngalo) -> the
   grammar's own forms;
6. request frames (frames.py): "I should like you to …", «¿me harías el favor de pasarme …?»;
   a modal before a perfect ("you might have gone" -> "you have gone"), "to" for "too" before a
   word of manner; and a request put as a tú present («¿me lo pasas?» -> «pásamelo»);
7. edge material again (a frame may have hidden a "please"), «te pasaste» alone with «de largo».
Then, for an exact parse only (`Reading.exact_only`): the same without a first clause that is one
unknown capitalised name (edges.unknown_edge_clauses: "Robbie, …"), and with "it is", "do not" as
the grammar's contractions; and after an approval or edge material, the request after the last
"but" / «pero» / «sino» (`_contrast`). Each step only removes words that carry no meaning here or
replaces words by the grammar's words for the same thing; what is left must still parse, so the
meaning is always the grammar's.
"""
from __future__ import annotations

import unicodedata
from dataclasses import dataclass, field, replace

from fbcli.language import repair
from fbcli.language import lexicon, spelling
from fbcli.language.edges import Edges, retracts, unknown_edge_clauses
from fbcli.language.frames import Frames
from fbcli.language.normalise import apostrophes, normalise
from fbcli.language.morph import CHAT_EN, CHAT_ES, Morphology, diminutive_bases, undrawn
from fbcli.language.tokens import fold, is_word, join, match_at, phrase_index, tokenise
from fbcli.language.variants import Variants, contracted, overshoot_alone, signed_axes


# epistemic modals before a perfect the grammar has without them ("you might have gone too far" =
# "you have gone too far"; not "must be": "must be nice" would become the approval "should be nice")
_SWAPS = {"might have": "have", "may have": "have", "must have": "have", "could have": "have",
          "probably have": "have", "might've": "have", "must've": "have", "could've": "have"}


@dataclass(frozen=True)
class Reading:
    """A reworked utterance: its text, the dropped edge words per language, and the repair's first
    part (X, reworked the same way) when the reading is a repair's second part."""

    text: str
    dropped: dict = field(default_factory=lambda: {"en": 0, "es": 0})
    repaired_from: str | None = None
    danger: bool = False     # a word that may mean a direction was dropped at the start ("right, …")
    exact_only: bool = False  # taken only if it parses: the fallback never searches from it (an
                              # unknown word it left out is the fallback's own stray to judge)
    respelt: bool = False     # the utterance in its variety's spelling (lexicon.respell), or a
                              # reading of that: never acted on, only asked about (Fallback.respelt)
    thanks: str | None = None  # a thanks left out at an edge, as the grammar's courtesy trailer
                               # ("thanks" / "gracias"): parsed back after the text (Parser), so that
                               # the grammar judges it ("thanks a lot" is no bare amount)


class Readings:
    """The steps above over one grammar's vocabulary (a `Vocabulary`, vocab.py)."""

    def __init__(self, vocab, parses, kind=None):
        """`parses(text)`: whether the grammar parses `text` as it is (no readings); `kind(text)`:
        the kind of its intent ("approval" …) or None."""
        self._kind = kind
        self._vocab = vocab
        self._by_fold: dict[str, dict[str, str]] = {"en": {}, "es": {}, None: {}}
        for spelling, terminals in vocab.by_spelling.items():
            for t in terminals:
                lang = "en" if t.startswith("EN_") else "es" if t.startswith("ES_") else None
                self._by_fold[lang].setdefault(fold(spelling), spelling)
        self._known = frozenset(vocab.by_spelling)
        self._spellings = sorted(self._known)
        # a list's phrase that is an utterance by itself is set apart by punctuation only
        known = set().union(*self._by_fold.values())
        self.edges = Edges(lambda p: any(w in known for w in p.split()) and parses(p))
        self.morph = Morphology(lambda w: self._by_fold["es"].get(fold(w)),
                                lambda w: self._by_fold["en"].get(fold(w)), lexicon.is_verb)
        self.frames = Frames(self.morph)
        self.respell = lexicon.Respeller(vocab)
        self.variants = Variants(lambda w: self._by_fold["es"].get(fold(w)) or self._by_fold[None].get(fold(w)),
                                 lambda w: self._by_fold["en"].get(fold(w)) or self._by_fold[None].get(fold(w)))

    def known(self, word: str) -> bool:
        return word.lower() in self._known

    def read(self, text: str, respelt: bool = True, plain: bool = True) -> list[Reading]:
        """The readings of `text` to try in turn: the self-repair's second part when there is a
        repair marker; the whole utterance reworked when there is none, or when the marker is only
        an apology after a sentence ("…? Sorry, I'm being picky" is no repair). None that would be
        `text` itself. Last (`respelt`), the utterance in the grammar's spelling of its speaker's
        variety and that text's own readings (`Reading.respelt`: asked about, never acted on);
        `plain=False`: those only."""
        out = self._read(text) if plain else []
        if respelt:
            out += self._respelt(text)
        return out

    def _respelt(self, text: str) -> list[Reading]:
        """The respelt utterance (lexicon.respell), then its readings that the fallback may search
        from; [] when no word is respelt."""
        other = self.respell(apostrophes(text))
        if other is None or not normalise(other).strip():
            return []
        return [Reading(other, respelt=True)] + [replace(r, respelt=True) for r in self._read(other)
                                                  if not r.exact_only]

    def _read(self, text: str) -> list[Reading]:
        if "\ufffd" in text:       # a byte that could not be decoded: never read around it
            return []
        tokens = tokenise(text)
        if retracts(tokens):       # "move it left, jk", «…, es broma»: taken back, or not; never read
            return []
        lang = self._vocab.guess_lang(" ".join(tokens), default=None)
        out = []
        rep = repair.split(tokens)
        if rep is not None:
            x = self._rework(rep.before, lang)
            y = self._rework(rep.after, lang)
            only_edges = self.edges.edge_phrases(rep.before, lang) is not None     # "oh, sorry, …"
            out.append(Reading(join(y[0]), y[1], "" if only_edges else join(x[0]), y[2], thanks=y[3]))
        if rep is not None and not rep.apology:
            return out
        whole, dropped, danger, thanks = self._rework(tokens, lang)
        if _content(whole) != _content(tokens):
            out.append(Reading(join(whole), dropped, None, danger, thanks=thanks))
        # for an exact parse only (the fallback's search keeps the words as typed): "Robbie, …";
        # "it is good", "do not squeeze it so hard" as the grammar's contractions
        bare = unknown_edge_clauses(whole, self._says_nothing)
        for alt in (bare, contracted(bare, self.variants.english) if lang != "es" else bare):
            if alt != whole and all(alt != r.text.split() for r in out):
                out.append(Reading(join(alt), dropped, None, danger, exact_only=True, thanks=thanks))
        out += self._contrast(tokens, lang)
        return out

    def _contrast(self, tokens: list[str], lang: str | None) -> list[Reading]:
        """"perfect, but a tad slower", «bien, pero más despacio»: after an approval (or only edge
        material) the request after the last "but" / «pero» / «sino» is what is asked; exact only.
        After a command or a correction "but" adds to it ("put it on the shelf, but slowly"), so
        nothing is read."""
        cut = max((k for k, t in enumerate(tokens) if (fold(t),) in repair.markers().contrasts), default=None)
        if cut is None or self._kind is None:
            return []
        before, after = tokens[:cut], tokens[cut + 1:]
        if not any(is_word(t) for t in before) or not any(is_word(t) for t in after):
            return []
        x = self._rework(before, lang)[0]
        if self.edges.edge_phrases(x, lang) is None and self._kind(join(x)) != "approval":
            return []
        y, dropped, danger, thanks = self._rework(after, lang)
        return [Reading(join(y), dropped, None, danger, exact_only=True, thanks=thanks)]

    def _rework(self, tokens: list[str], lang: str | None) -> tuple[list[str], dict, bool, str | None]:
        """The reworked tokens, the dropped edge words per language, whether a DANGER word was
        dropped at the start, and the courtesy trailer for a thanks dropped at an edge (or None)."""
        tokens = self.variants.rework(_once(_without_courtesy(_without_symbols(signed_axes(tokens, lang)))), lang)
        s = self.edges.strip(tokens, lang or "en")
        toks = [self._word(t, lang) for t in s.tokens]
        toks = [w for t in toks for w in (t.split() if " " in t else [t])]
        toks = self.frames.strip(toks)
        toks = _too(_swapped(toks))
        if lang != "en":
            toks = self.frames.present_request(toks) or toks
        s2 = self.edges.strip(toks, lang or "en")
        if lang != "en":
            s2.tokens = overshoot_alone(s2.tokens)        # «te pasaste, mae»: its vocative gone now
        dropped = {k: s.dropped[k] + s2.dropped[k] for k in s.dropped}
        thanked = s.thanks or s2.thanks
        return s2.tokens, dropped, s.danger or s2.danger, _TRAILER.get(thanked)

    def _says_nothing(self, word: str) -> bool:
        """Whether `word` is no word of the grammar nor of the lexicon (a synonym, a verb, a word
        that turns a meaning), nor a misspelling of a word of the grammar: a name or a vocative."""
        low = word.lower()
        if self.known(low) or fold(low) in self._by_fold[None] or fold(low) in self._by_fold["en"] \
                or fold(low) in self._by_fold["es"]:
            return False
        if low in lexicon.SYNONYMS or lexicon.is_verb(low) or low in lexicon.MEANING_WORDS:
            return False
        if low in CHAT_EN or low in CHAT_ES or any(self.known(f) for f in undrawn(low)):
            return False
        return not spelling.close(low, self._spellings, n=1)

    def _word(self, tok: str, lang: str | None) -> str:
        """An unknown word as the grammar spells it (chat, drawn-out letters, verb forms), else itself."""
        if not is_word(tok) or self.known(tok) or tok.isdigit():
            return tok
        low = tok.lower()
        for table in (CHAT_EN, CHAT_ES):
            rep = table.get(low)
            if rep and all(self.known(w) for w in rep.split()):
                return rep
        for form in undrawn(low):
            if self.known(form):
                return form
        if lang != "es":                  # an apostrophe left out: thats, dont, youre, im, whats
            for k in (1, 2):
                form = low[:-k] + "'" + low[-k:]
                if len(low) > k and self._by_fold["en"].get(form):
                    return form
        if lang != "en" and (len(tok) >= 4 or tok[-1:] in "áéí"):      # usá, da: voseo of short verbs
            for form in diminutive_bases(tok):
                if self._by_fold["es"].get(fold(form)):
                    return self._by_fold["es"][fold(form)]
            return self.morph.spanish(tok) or tok
        return tok


_SWAP_INDEX = phrase_index(_SWAPS)
# the grammar's courtesy trailer per language of a thanks dropped at an edge (grammar: _thanks)
_TRAILER = {"en": "thanks", "es": "gracias"}


def _swapped(tokens: list[str]) -> list[str]:
    """`tokens` with each modal phrase of _SWAPS in the form the grammar has."""
    out, i = [], 0
    while i < len(tokens):
        k = match_at(tokens, i, _SWAP_INDEX)
        if k:
            out += _SWAPS[" ".join(fold(t) for t in tokens[i:i + k])].split()
            i += k
        else:
            out.append(tokens[i])
            i += 1
    return out


# courtesy that means nothing wherever it stands ("move it please to the left", «pon por favor el cubo …»)
_COURTESY_INDEX = phrase_index(["please", "pls", "plz", "kindly", "por favor", "porfa", "porfi", "porfis", "xfa"])


def _without_courtesy(tokens: list[str]) -> list[str]:
    """`tokens` without courtesy words inside them (the first and last words are the edges' to judge)."""
    out, i = [], 0
    while i < len(tokens):
        k = match_at(tokens, i, _COURTESY_INDEX) if 0 < i else 0
        if k and i + k < len(tokens) and any(is_word(t) for t in tokens[i + k:]):
            i += k
            continue
        out.append(tokens[i])
        i += 1
    return out


# chat symbols: a thumbs-up alone is an approval; any other pictograph means nothing here
_OK_SYMBOLS = frozenset("👍👌✅✔☑🆗")


def _without_symbols(tokens: list[str]) -> list[str]:
    """`tokens` without emoji and other symbols ("move it left 🙏"); one that approves, alone, is "ok"."""
    def symbol(t: str) -> bool:
        return t != "%" and all(unicodedata.category(c) in ("So", "Sk", "Sm", "Mn", "Cf") for c in t)
    kept = [t for t in tokens if not symbol(t)]
    if not any(is_word(t) for t in kept) and any(c in _OK_SYMBOLS for t in tokens for c in t):
        return ["ok"]
    return kept


def _once(tokens: list[str]) -> list[str]:
    """An utterance said twice or three times over ("left left", "slower, slower", "a bit more, a bit
    more") as said once; anything else as it is."""
    words = [t for t in tokens if is_word(t)]
    n = len(words)
    folded = [fold(w) for w in words]
    for size in range(1, n // 2 + 1):
        if n % size == 0 and n // size in (2, 3) and folded == folded[:size] * (n // size):
            return words[:size]
    return tokens


_MARKS = frozenset("¡¿!?;:\"“”„«»()[]{}…*/\\|_~^`´<>=+#@&$€£·•–—.,'-") | {"..."}


def _content(tokens: list[str]) -> list[str]:
    """The tokens the parser sees (words, numbers, %, symbols), not the marks it blanks."""
    return [t for t in tokens if t not in _MARKS and not set(t) <= _MARKS]


# "to" written for "too" before a word of manner that no preposition takes ("to fast", "it's still to
# far right"): "far" only after a word that makes it a complaint ("to far left" may be "to the far left")
_TOO_BEFORE = frozenset("fast slow slowly high low much hard strong quick quickly tight soft rough big".split())
_TOO_FAR_AFTER = frozenset("still it's is was way bit much went gone that's you're".split())


def _too(tokens: list[str]) -> list[str]:
    out = list(tokens)
    for i in range(len(out) - 1):
        if fold(out[i]) == "to":
            nxt = fold(out[i + 1])
            if nxt in _TOO_BEFORE or (nxt == "far" and i and fold(out[i - 1]) in _TOO_FAR_AFTER):
                out[i] = "too"
    return out
