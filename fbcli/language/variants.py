"""Spoken and written variants of the grammar's words, for the readings (readings.py): what people
type or dictate for a word the grammar has, in classes that hold across varieties, not sentences.

* Elisions written with an apostrophe or left out — Spanish as spoken in Andalusia, the Canaries,
  the Caribbean, Chile, Argentina …: a final s or d dropped («má'» más, «ve'» vez, «verdá»
  verdad), the -ado participle («pasao» pasado, «demasiao» demasiado), «pa'» / «pa» para, «pa'l»
  al, «pa'cá» acá, «pa'trás» atrás, «'tá» está, «mu'» muy, «na'» nada; English g-dropping
  ("goin'" going, "slippin" slipping).
* Homophones and word boundaries of dictation and fast typing: "write" right, "two" to / too,
  "hire" higher, "a weigh" away, "slow her" slower (a comparative split in two), "screw driver"
  screwdriver, "abit" a bit, "alot" a lot.
* Contractions spelt out ("it is good", "do not squeeze it so hard"): the grammar's "it's", "don't".
* A dropped copula (Caribbean, West African, Singaporean, African-American English, learners):
  "it too high" it's too high, "you going too fast" you're going too fast.
* A learner's comparative and prepositions: "more far" farther, "more slow" slower, "at left" to
  the left, "more right side" more to the right, "near of me" near to me.
* Demonstratives and a learner's bare nouns: "mash that button", «pulsa ese botón», «el botón ese», "bring
  cube to table" (the article the grammar has).
* A word said twice for more of it ("quick quick", «poquito poquito»), US "real slow" (very), and
  "not so fast" with a variety's negation ("nuh so fast", "nae sae fast" stays a negation: "not so").
* Expletives as intensifiers ("too dang fast", «el pinche botón»): left out.
* Everyday and regional amount words as the grammar's hedges: "… some" (US: a bit), "plenty" / "a
  bunch" (a lot), «mazo» (Madrid), «burda» (Venezuela), «un huevo», «un
  chingo», «una pila», «un resto», «cantidad» (much), «una jartá» (Andalusia, very much) — only
  beside a word of the request, never alone or with only courtesy ("thanks a bunch", «¿mazo?»),
  never after a determiner («el mazo»: a mallet).

Each step replaces words by the grammar's words for the same thing, drops words that add only
feeling (expletives, a side word after "left side"), or adds what the grammar's form needs (an
article before a bare noun, "to" after "near of", «de largo» after «te pasaste»); what is left must
still parse (readings.py), so the meaning is always the grammar's. A negation is never touched.
"""
from __future__ import annotations

from typing import Callable

from fbcli.language import lexicon
from fbcli.language.tokens import fold, is_word, match_at, phrase_index

# «pa'X»: para + a direction adverb or an article, as the grammar says it
_PA = {"l": "al", "cá": "acá", "ca": "acá", "llá": "allá", "lla": "allá", "lante": "adelante", "delante": "adelante",
       "trás": "atrás", "tras": "atrás", "trá": "atrás", "tra": "atrás", "rriba": "arriba", "arriba": "arriba",
       "bajo": "abajo", "abajo": "abajo", "dentro": "adentro", "fuera": "afuera", "lado": "al lado",
       "quí": "aquí", "ahí": "ahí", "llí": "allí", "rrib": "arriba"}
_USTED = frozenset({"usted", "ustedes"})
# «ala» written for «a la» before a direction or a place (not the interjection «¡ala!»)
_ALA_BEFORE = frozenset(fold(w) for w in "derecha izquierda mesa caja estantería estanteria balda repisa otra".split())
# «bien» as "very" between a complaint's verb and its adjective (never «está bien» alone: an approval)
_BIEN_BEFORE = frozenset(fold(w) for w in "lento rápido rapido despacio alto bajo lejos cerca fuerte duro recio".split())
_BIEN_AFTER = frozenset(fold(w) for w in "vas va está esta estás estas es quedó quedo".split())
# «va» (it goes) before what a complaint says of it: the grammar's «vas» (you go)
_VA_COMPLAINT = frozenset(fold(w) for w in "muy demasiado tan un algo bastante super súper lento rápido despacio".split())
_EN_NUMBERS = frozenset("one two three four five six seven eight nine ten eleven twelve fifteen twenty half couple".split())
# English words written cut with an apostrophe after them ("o' the table", "wi' it", "an' then")
_EN_CUT = lexicon.ENGLISH_CUTS
_GLUED_FIRST = ("a", "to", "the", "more", "too")     # "abit", "alot", "tothe", "moreleft"
_MANNER = frozenset("fast slow slowly high low far close much hard strong soft tight quick quickly rough big "
                    "little loose gentle near heavy long".split())
_TO_BEFORE = frozenset("the left right me you it my your a".split())
# "slow her" -> slower: a comparative heard as a word and "her" (or "er")
_HER = frozenset({"her", "er", "a"})
# the machine as "her" / "him" / "'em" after a verb ("slow 'er down", "bring her up")
_PRONOUN_IT = frozenset({"her", "him", "them", "em", "'em", "'er", "er"})
_PARTICLES = frozenset("down up over back out in a to toward towards left right forward forwards".split())
# a copula dropped before what a complaint or an approval says of it
_AFTER_IT = frozenset("too way still much so a bit kinda pretty very not good fine perfect great right".split())
_SUBJECT_BEFORE = frozenset({None, "and", "but", "so", "now", "oh", "well", "because", "cause", "cos", "cuz",
                             "coz", "since", "still", "ok", "okay", "e", "man", "yeah", "no", "nope", "and", "then"})
_AFTER_YOU = frozenset("too way still going goin moving movin pushing squeezing pressing holding gripping".split())
# US "real slow", "real quick": very
_REAL_BEFORE = frozenset("slow slowly quick quickly fast gentle gently hard soft softly careful carefully easy light".split())
# a learner's "more X": the grammar's comparative
_COMPARATIVE = {"far": "farther", "near": "nearer", "close": "closer", "high": "higher", "low": "lower",
                "fast": "faster", "slow": "slower", "quick": "quicker", "strong": "stronger", "soft": "softer",
                "hard": "harder", "tight": "tighter", "light": "lighter", "gentle": "gentler", "loose": "looser",
                "firm": "firmer", "rapid": "faster"}
# expletives used as intensifiers inside a request ("too dang fast", "the bloody button", «el pinche
# botón», «más puto rápido»): they add feeling, not an amount, and are left out
_EXPLETIVES = frozenset(fold(w) for w in """dang darn damn damned danged dern durn bloody blooming flipping
    freaking freakin frickin fricking frigging friggin fucking fuckin effing f'ing goddamn goddamned gosh-darn
    bleeding sodding ruddy heckin hecking stupid dumb silly blasted confounded
    pinche puto puta puñetero puñetera jodido jodida maldito maldita condenado condenada dichoso dichosa
    mugroso mugrosa cochino cochina chingado chingada""".split())
_SOME = frozenset({"some"})           # "bring it up some": US, a small amount, at the end only
_SOME_AFTER = frozenset("up down left right over back forward forwards further farther closer higher lower "
                        "faster slower harder softer out in away".split())


# the one table of amount words and their hedges, each word tuple folded (lexicon.AMOUNT_HEDGES)
_AMOUNTS = {lg: {tuple(fold(w) for w in k.split()): v for k, v in table.items()}
            for lg, table in lexicon.AMOUNT_HEDGES.items()}
_AMOUNT_INDEX = {lg: phrase_index(" ".join(k) for k in table) for lg, table in _AMOUNTS.items()}


class Variants:
    """The steps above over one grammar's words: `spanish(w)` / `english(w)` give the grammar's
    spelling of a word (folded look-up) or None."""

    def __init__(self, spanish: Callable[[str], str | None], english: Callable[[str], str | None]):
        self._es = spanish
        self._en = english

    def english(self, word: str) -> str | None:
        """The grammar's English spelling of `word`, or None."""
        return self._en(word)

    def _known(self, word: str, lang: str | None) -> str | None:
        if lang == "es":
            return self._es(word)
        if lang == "en":
            return self._en(word)
        return self._en(word) or self._es(word)

    def rework(self, tokens: list[str], lang: str | None) -> list[str]:
        """`tokens` with the variants of the classes above in the grammar's words."""
        tokens = [t for t in tokens if fold(t) not in _EXPLETIVES or self._known(t, None)]
        tokens = _without_than(tokens)
        if lang != "es":
            tokens = _pidgin(_learner(tokens))   # before a word said twice is read once ("small small")
        tokens = _reduplicated(_dialect_not_so(_determiners(tokens, lang)), lang)
        if lang != "en":                 # «vaya usted más despacio»: the courteous subject says nothing more
            tokens = overshoot_alone(self._spanish([t for t in tokens if fold(t) not in _USTED]))
        if lang != "es":
            tokens = self._english(tokens)
        for lg in ("en", "es"):
            if lang in (lg, None):
                tokens = _amounts(tokens, lg)
        return tokens

    # ---------------------------------------------------------------- Spanish elisions
    def _spanish(self, tokens: list[str]) -> list[str]:
        out: list[str] = []
        i = 0
        while i < len(tokens):
            t = tokens[i]
            nxt = tokens[i + 1] if i + 1 < len(tokens) else None
            if t == "'" and nxt is not None and is_word(nxt) and not self._es(nxt):     # «'tá» está
                rep = lexicon.SPANISH_CUTS.get(fold(nxt)) or self._es("es" + nxt)
                if rep:
                    out.append(rep)
                    i += 2
                    continue
            if fold(t) == "ala" and nxt is not None and fold(nxt) in _ALA_BEFORE:
                out += ["a", "la"]         # «a la» run together: «más ala derecha»
                i += 1
                continue
            if fold(t) == "bien" and nxt is not None and fold(nxt) in _BIEN_BEFORE and out and \
                    fold(out[-1]) in _BIEN_AFTER:
                out.append("muy")          # «vas bien rápido», «está bien alto»: very (Latin America)
                i += 1
                continue
            if fold(t) == "va" and nxt is not None and fold(nxt) in _VA_COMPLAINT:
                out.append("vas")          # «va muy rápido», «va un poco lento»: it goes (a complaint) = vas
                i += 1
                continue
            if fold(t) == "na" and i and is_word(tokens[i - 1]) and nxt != "'" and _verb_like(tokens[i - 1]) \
                    and (nxt is None or fold(nxt) not in ("mas", "de", "que")):
                i += 1                     # Paraguayan «poné na el martillo», «mové na un poco»: a softener
                continue
            if fold(t) == "na" and nxt == "'" and i + 2 < len(tokens) and fold(tokens[i + 2]) == "mas":
                out.append("nomás")                      # «na' más» = nada más = nomás: "just"
                i += 3
                continue
            if is_word(t) and (not self._es(t) or nxt == "'" or "'" in t):
                rep = self._spanish_word(t, nxt == "'")
                if rep:
                    out += rep.split()
                    i += 2 if nxt == "'" else 1
                    continue
            out.append(t)
            i += 1
        return out

    def _spanish_word(self, word: str, apostrophe: bool) -> str | None:
        low = word.lower()
        if "'" in low:
            head, _, tail = low.partition("'")
            if head in ("pa", "p") and tail:
                return _PA.get(tail) or _PA.get(fold(tail)) or (self._es("a" + tail) and "a" + tail) or None
            return None
        if low in lexicon.SPANISH_CUTS and (apostrophe or not self._es(low)):
            return lexicon.SPANISH_CUTS[low] if low not in ("to", "ta") or apostrophe else None
        cands = []
        if apostrophe:
            cands += [low + "s", low + "z", low + "d"]
        if low.endswith("ao"):
            cands.append(low[:-2] + "ado")
        if low.endswith("ío"):
            cands.append(low[:-2] + "ido")
        if low[-1:] in "áéí" and len(low) >= 2:          # «má» más, «verdá» verdad
            cands += [low + "d", low + "s"]
        elif low[-1:] == "o" and len(low) >= 4:           # a final s dropped unwritten: «lejo» lejos (not
            cands.append(low + "s")                       # -a / -e: «coloque» is usted, not «coloques»
        for c in cands:
            if c and self._es(c):
                return self._es(c)
        return None

    # ---------------------------------------------------------------- English
    def _elided(self, t: str, prev: str | None, nxt: str | None, nxt_tok: str | None) -> tuple[str, int] | None:
        """Northern English and other eye dialect (the words, and how many tokens they stand for):
        the article reduced to t' ("put t'hammer on t'shelf" the), o' of, wi' with, an' and; a
        dropped h after an apostrophe ("bit 'igher", "'elp"), "tha" (Yorkshire you)."""
        low = fold(t)
        if low[:2] in ("t'", "th") and "'" in low[:3]:
            rest = t[low.index("'") + 1:]
            if rest and self._en(rest):
                return f"the {self._en(rest)}", 1
        if nxt_tok == "'" and low in _EN_CUT:
            return _EN_CUT[low], 2
        if t == "'" and nxt is not None and not self._en(nxt) and self._en("h" + nxt):
            return self._en("h" + nxt), 2
        if low == "tha" and nxt is not None:
            return "you", 1
        return None

    def _english(self, tokens: list[str]) -> list[str]:
        toks = list(tokens)
        out: list[str] = []
        i = 0
        while i < len(toks):
            t = toks[i]
            low = fold(t) if is_word(t) else t
            nxt = fold(toks[i + 1]) if i + 1 < len(toks) and is_word(toks[i + 1]) else None
            prev = fold(out[-1]) if out and is_word(out[-1]) else None
            if not is_word(t):
                if t == "'" and nxt in ("em", "er") and prev is not None:        # "slow 'er down"
                    out.append("it")
                    i += 2
                    continue
                elided = self._elided(t, prev, nxt, toks[i + 1] if i + 1 < len(toks) else None)
                if elided:                                                      # "bit 'igher"
                    out += elided[0].split()
                    i += elided[1]
                    continue
                out.append(t)
                i += 1
                continue
            known = self._en(t)
            elided = None if known else self._elided(t, prev, nxt, toks[i + 1] if i + 1 < len(toks) else None)
            if elided:
                out += elided[0].split()
                i += elided[1]
                continue
            # g-dropping: goin' / goin -> going
            if not known and low.endswith("in") and self._en(low + "g"):
                out.append(self._en(low + "g"))
                i += 2 if i + 1 < len(toks) and toks[i + 1] == "'" else 1
                continue
            # a comparative in two words ("slow her" slower) or the machine as "her" after a verb
            if low in _HER and prev is not None and (nxt is None or nxt == "to" or nxt not in _PARTICLES):
                comp = self._en(prev + "er") or self._en(prev + "r")
                if comp and low != "a":
                    out[-1] = comp
                    i += 1
                    continue
            if low in _PRONOUN_IT and not known and prev is not None and (nxt is None or nxt in _PARTICLES):
                out.append("it")
                i += 1
                continue
            if low == "two" and nxt is not None and not _number_follows(toks, i):
                if nxt == "far":           # "two far left": "too far left" or "to (the) far left"; not read
                    out.append(t)
                    i += 1
                    continue
                if nxt in _MANNER:
                    out.append("too")
                    i += 1
                    continue
                if nxt in _TO_BEFORE:
                    out.append("to")
                    i += 1
                    continue
            if low in ("real", "mighty", "awful", "awfully") and nxt in _REAL_BEFORE:   # "real slow" very slow
                out.append("very")
                i += 1
                continue
            if low == "a" and nxt == "weigh":                                   # "a weigh" away
                out.append("away")
                i += 2
                continue
            if not known and low in lexicon.HOMOPHONES:
                out.append(lexicon.HOMOPHONES[low])
                i += 1
                continue
            # word boundaries: "screw driver" -> screwdriver, "abit" -> a bit
            if nxt is not None and (not known or not self._en(toks[i + 1])) and self._en(low + nxt):
                out.append(self._en(low + nxt))
                i += 2
                continue
            if not known and len(low) >= 4:
                split = self._split(low)
                if split:
                    out += split
                    i += 1
                    continue
            # a dropped copula: "it too high", "you going too fast"
            if low in ("it", "that", "this") and nxt in _AFTER_IT and prev in _SUBJECT_BEFORE:
                out.append({"it": "it's", "that": "that's", "this": "this"}[low])
                if low == "this":
                    out.append("is")
                i += 1
                continue
            if low in ("you", "u") and nxt in _AFTER_YOU and prev in _SUBJECT_BEFORE:
                out.append("you're")
                i += 1
                continue
            # a learner's comparative: "more far" farther (not "more to the …")
            if low == "more" and nxt in _COMPARATIVE and self._en(_COMPARATIVE[nxt]):
                out.append(_COMPARATIVE[nxt])
                i += 2
                if i + 1 < len(toks) and fold(toks[i]) == "of" and fold(toks[i + 1]) == "me":   # "more near of me"
                    out.append("to")
                    i += 1
                continue
            # "at left", "at the right" -> to the left (not a region: "at the left end of")
            if low in ("at", "on", "to", "towards", "toward") and nxt is not None:
                j = i + 1
                if fold(toks[j]) == "the":
                    j += 1
                if low == "at" and j < len(toks) and fold(toks[j]) in ("left", "right") \
                        and not _region_follows(toks, j + 1):
                    out += ["to", "the", toks[j]]
                    i = j + 1
                    continue
            if low == "side" and prev in ("left", "right") and nxt != "of" \
                    and (len(out) < 3 or fold(out[-2]) != "the" or fold(out[-3]) == "to"):  # "more right side"
                i += 1
                continue
            if low in ("near", "close") and nxt == "of":                          # "near of me"
                out += [t, "to"]
                i += 2
                continue
            out.append(t)
            i += 1
        return _some(out)

    def _split(self, low: str) -> list[str] | None:
        """An unknown word that is two words of the grammar run together ("abit", "alot", "tothe")."""
        for a in _GLUED_FIRST:
            b = low[len(a):]
            if low.startswith(a) and len(b) >= 3 and self._en(b):
                return [a, self._en(b)]
        return None


def _verb_like(word: str) -> bool:
    """A Spanish imperative as people write it: a verb of the lexicon, or a voseo form (an accented
    last vowel: «deshacé», «apretá»)."""
    return lexicon.is_verb(word.lower()) or (len(word) > 3 and word[-1] in "áéí")


def _number_follows(toks: list[str], i: int) -> bool:
    """"two" as the number: a unit or a number word after it ("two centimetres", "two more cm")."""
    nxt = [fold(t) for t in toks[i + 1:i + 3] if is_word(t)]
    return bool(nxt) and (nxt[0][:2] in ("cm", "mm", "mi", "ce", "me", "in") or nxt[0] in ("more", "of", "percent"))


def _region_follows(toks: list[str], j: int) -> bool:
    """A part word of a region next ("at the left end of the table", "the left corner")."""
    return j < len(toks) and fold(toks[j]) in ("end", "part", "half", "edge", "corner", "hand")


# after one of these an amount word is a noun («el mazo»: a mallet, "the plenty")
_DETERMINERS = frozenset(fold(w) for w in "the this that my your el la los las un una ese esa este esta mi tu su".split())


# the scene's things: a demonstrative before one is the grammar's article ("mash that button", «pulsa
# ese botón», «el botón ese»), and a learner's bare noun gets one ("bring cube to table")
_NOUNS_EN = frozenset("cube block hammer screwdriver wrench spanner pliers shelf table box bin button".split())
_NOUNS_ES = frozenset(fold(w) for w in "cubo bloque martillo destornillador llave alicates tenazas estante "
                      "estantería repisa balda mesa caja botón".split())
_DEMONSTRATIVE_EN = frozenset("that this those these yonder dat dis".split())
_DEMONSTRATIVE_ES = {"ese": "el", "este": "el", "aquel": "el", "esa": "la", "esta": "la", "aquella": "la",
                     "esos": "los", "estos": "los", "esas": "las", "estas": "las"}
# what follows the copula «está» in a statement of where or how something is
_LOCATIVE_ES = frozenset(fold(w) for w in """en sobre encima dentro debajo bajo junto cerca lejos al a arriba
    abajo aquí aqui ahí ahi allí alli allá alla acá aca bien mal listo lista""".split())
_BARE_BEFORE = frozenset("to on in at into onto from of near by with under over onto inside".split())


# what dictation, learners and formal writers spell out: the grammar's contraction when it has it
_CONTRACTIONS = {("it", "is"): "it's", ("that", "is"): "that's", ("you", "are"): "you're", ("i", "am"): "i'm",
                 ("do", "not"): "don't", ("that", "will"): "that'll", ("you", "have"): "you've", ("it", "has"): "it's",
                 ("what", "is"): "what's", ("let", "us"): "let's", ("i", "would"): "i'd", ("that", "has"): "that's",
                 ("we", "are"): "we're", ("it", "will"): "it'll", ("there", "is"): "there's", ("you", "will"): "you'll"}


def contracted(tokens: list[str], english: Callable[[str], str | None]) -> list[str]:
    """`tokens` with "it is", "do not" … as the grammar's "it's", "don't" (when it has the word)."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        pair = (fold(tokens[i]), fold(tokens[i + 1])) if i + 1 < len(tokens) else None
        rep = _CONTRACTIONS.get(pair) if pair else None
        if rep and english(rep):
            out.append(english(rep))
            i += 2
            continue
        out.append(tokens[i])
        i += 1
    return out


# «te pasaste» with nothing after it: «te pasaste de largo», the grammar's overshoot with no direction
# (LALR cannot tell «te pasaste» + «por favor» from «te pasaste por la izquierda» by one word)
_OVERSHOOT = frozenset({("te", "pasaste"), ("te", "has", "pasado"), ("te", "fuiste"), ("te", "has", "ido"),
                        ("te", "pasastes")})     # not «se te fue» ("it slipped": of the grip, or a slip?)


_OVERSHOOT_HEDGES = frozenset({(), ("un", "poco"), ("un", "poquito"), ("un", "pelin"), ("un", "pelito"), ("tantito",),
                               ("un", "tantito"), ("un", "toque"), ("algo",), ("mucho",), ("bastante",),
                               ("un", "monton")})


def overshoot_alone(tokens: list[str]) -> list[str]:
    """`tokens` with «de largo» after an overshoot (and its hedge) that ends the utterance."""
    words = [fold(t) for t in tokens if is_word(t)]
    for n in (2, 3):
        for h in range(0, 3):
            if len(words) >= n + h and tuple(words[len(words) - n - h:len(words) - h]) in _OVERSHOOT \
                    and tuple(words[len(words) - h:]) in _OVERSHOOT_HEDGES:
                k = max(i for i, t in enumerate(tokens) if is_word(t))
                return tokens[:k + 1] + ["de", "largo"] + tokens[k + 1:]
    return tokens


# "not so fast" with the negation of a variety (Jamaican "nuh", Scots "nae", "nah", a learner's "no"):
# the negation is kept, in the grammar's word
_NOT_SO_NEXT = frozenset("so too as that".split())


def _dialect_not_so(tokens: list[str]) -> list[str]:
    out = list(tokens)
    for i in range(len(out) - 2):
        if fold(out[i]) in lexicon.VARIETY_NOT and fold(out[i + 1]) in _NOT_SO_NEXT and is_word(out[i + 2]) \
                and not fold(out[i + 2]).startswith(("tan", "rap", "lent")):     # «no tan rápido» is Spanish
            out[i] = "not"
    return out


# a word said twice for more of it (West African, Caribbean, South and Southeast Asian English, Spanish
# «poquito poquito»): a small word stays as small (said once), a manner word is "very" / «muy» it
_SMALL_TWICE = frozenset(fold(w) for w in "tiny little small wee bit touch poquito poquitito poco tantito chin pelín".split())
_MANNER_TWICE = {"en": frozenset("quick quickly slow slowly fast hard soft softly gently tight tightly strong".split()),
                 "es": frozenset(fold(w) for w in "rápido lento despacio fuerte suave suavecito despacito".split())}


def _reduplicated(tokens: list[str], lang: str | None) -> list[str]:
    out: list[str] = []
    for t in tokens:
        if out and is_word(t) and fold(out[-1]) == fold(t):
            w = fold(t)
            if w in _SMALL_TWICE:
                continue
            for lg, very in (("en", "very"), ("es", "muy")):
                if lang in (lg, None) and w in _MANNER_TWICE[lg]:
                    out[-1:] = [very, t]
                    break
            else:
                out.append(t)
            continue
        out.append(t)
    return out


def _determiners(tokens: list[str], lang: str | None) -> list[str]:
    out: list[str] = []
    for i, t in enumerate(tokens):
        low = fold(t)
        nxt = fold(tokens[i + 1]) if i + 1 < len(tokens) else ""
        prev = fold(out[-1]) if out else ""
        if lang != "es" and low in _DEMONSTRATIVE_EN and nxt in _NOUNS_EN:
            out.append("the")
            continue
        if lang != "en" and low in _DEMONSTRATIVE_ES and nxt in _NOUNS_ES:
            out.append(_DEMONSTRATIVE_ES[low])
            continue
        if lang != "en" and low in _DEMONSTRATIVE_ES and prev in _NOUNS_ES and len(out) >= 2 \
                and fold(out[-2]) == _DEMONSTRATIVE_ES[low] and t.lower() != "está" and nxt not in _LOCATIVE_ES:
            continue                                              # «el botón ese»; never the verb «está»
            #                                                       («el martillo está / esta en el estante»)
        if lang != "es" and low in _NOUNS_EN and (not prev or prev in _BARE_BEFORE or lexicon.is_verb(prev)) \
                and prev not in ("the", "a", "my", "your"):
            out += ["the", t]                                     # "bring cube to table"
            continue
        out.append(t)
    return out


# what an amount word needs beside it to be a hedge: a word of the request before or after it (a verb,
# a direction, a comparative: "move it left a bunch", «más a la izquierda, mazo», "a bunch more",
# «una jartá pa' la izquierda»), not only courtesy or a filler ("thanks a bunch", «mazo, por favor»)
_NOT_BESIDE_AMOUNT = frozenset(fold(w) for w in """thanks thank thx ta cheers please pls plz just only oh ah um
    er uh well ok okay yeah yes no so and mate gracias por favor porfa vale sí si bueno pues oye ya y o""".split())


# the standard a comparative is measured against, said after it ("much more to the left than that",
# "quicker than before", «más rápido que antes»): what the comparative already means
_THAN = phrase_index("""than that|than this|than before|than now|than last time|than you did|than it is|than it was|
    than you are|than you're going|than that one|than the last one|than the last time|que eso|que antes|que ahora|
    que la última vez|que la otra vez|que así""".replace("\n", " ").split("|"))
_COMPARED = frozenset(fold(w) for w in """more less further farther closer nearer higher lower faster slower quicker
    harder softer gentler firmer tighter looser lighter stronger weaker left right up down back away
    más menos izquierda derecha arriba abajo lejos cerca rápido despacio lento suave fuerte alto bajo""".split())


# a sign that names a direction only where it cannot be a word of the request ("y más" is «and more»,
# "increase the speed" no axis): the signs of lexicon.AXIS_SIGNS but these
_LOOSE_SIGNS = frozenset({"más", "menos", "increment", "increase", "decrement", "decrease"})
_SIGNS = {lg: {fold(w): s for w, s in signs.items() if w not in _LOOSE_SIGNS} for lg, signs in lexicon.AXIS_SIGNS.items()}
_AXES = frozenset("xyz")
_AXIS_NOUNS = frozenset(fold(w) for w in "axis direction eje dirección".split())


def signed_axes(tokens: list[str], lang: str | None) -> list[str]:
    """Each signed axis as the direction it names in the world frame (docs/architecture.md: x to the
    operator's right, y away, z up): "+x 2 cm" to the right 2 cm, "x minus", "jog in negative z",
    «eje z positivo», «en el eje y negativo» (lexicon.AXIS_WORDS); the axis words before it ("along",
    «en el eje») and after it ("direction") go with it. Not "x-axis" nor a Spanish «y» (and) beside
    «más» / «menos»."""
    low = [fold(t) for t in tokens]
    if lang is None:               # no language said yet: the sign's own («z positivo», "positive z")
        lang = "es" if any(w in _SIGNS["es"] and w not in _SIGNS["en"] or w == "eje" for w in low) else "en"
    signs = _SIGNS[lang if lang in _SIGNS else "en"]
    words = lexicon.AXIS_WORDS[lang if lang in lexicon.AXIS_WORDS else "en"]
    out: list[str] = []
    i, n = 0, len(tokens)
    while i < n:
        j = i
        while j < n and low[j] in lexicon.AXIS_LEAD:
            j += 1
        found = None
        if j + 1 < n and low[j] in signs and low[j + 1] in _AXES:
            found = (low[j + 1], signs[low[j]], j + 2)
        elif j + 1 < n and low[j] in _AXES and low[j + 1] in signs and \
                not (low[j + 1] == "-" and j + 2 < n and is_word(tokens[j + 2]) and not tokens[j + 2].isdigit()):
            found = (low[j], signs[low[j + 1]], j + 2)          # "x-axis", "x-ray": a hyphen, no sign
        if found is None or (found[0] == "y" and lang == "es" and "eje" not in low[i:j]
                             and low[j] in ("+", "-") and low[j + 1] == "y"):
            out.append(tokens[i])
            i += 1
            continue
        axis, sign, k = found
        if any(low[m] in ("+", "-") and tokens[m + 1][:1].isdigit() and signs[low[m]] != sign
               for m in range(n - 1)):
            return list(tokens)                  # "+x -2 cm": the signs disagree, no direction read
        while k < n and low[k] in _AXIS_NOUNS:
            k += 1
        out += words[(axis, sign)]
        i = k
    return out


def _without_than(tokens: list[str]) -> list[str]:
    """`tokens` without a "than that" / «que antes» at a clause's end after a comparative or a direction."""
    out, i = [], 0
    while i < len(tokens):
        k = match_at(tokens, i, _THAN) if out and fold(out[-1]) in _COMPARED else 0
        if k and (i + k == len(tokens) or not is_word(tokens[i + k])):
            i += k
            continue
        out.append(tokens[i])
        i += 1
    return out


def _amounts(tokens: list[str], lang: str) -> list[str]:
    """`tokens` with each amount word of `lang` as the grammar's hedge, where it hedges a request:
    not after a determiner, and beside a word of the request (not only courtesy or a filler); an
    amount word alone ("plenty", «¿mazo?», "thanks a bunch") is left as it is (no reading acts on it)."""
    out: list[str] = []
    i = 0
    while i < len(tokens):
        k = 0 if out and fold(out[-1]) in _DETERMINERS else match_at(tokens, i, _AMOUNT_INDEX[lang])
        if k:
            prev = next((fold(t) for t in reversed(out) if is_word(t)), None)
            nxt = next((fold(t) for t in tokens[i + k:] if is_word(t)), None)
            if (prev is None or prev in _NOT_BESIDE_AMOUNT) and (nxt is None or nxt in _NOT_BESIDE_AMOUNT):
                k = 0
        if k:
            out += _AMOUNTS[lang][tuple(fold(t) for t in tokens[i:i + k])].split()
            i += k
        else:
            out.append(tokens[i])
            i += 1
    return out


def _some(tokens: list[str]) -> list[str]:
    """"bring it up some", "drop it down some" (US): a small amount, as the last word after a
    direction or a particle."""
    words = [k for k, t in enumerate(tokens) if is_word(t)]
    if len(words) >= 2 and fold(tokens[words[-1]]) in _SOME and fold(tokens[words[-2]]) in _SOME_AFTER:
        k = words[-1]
        return tokens[:k] + ["a", "bit"] + tokens[k + 1:]
    return tokens


# West African Pidgin and Indian English: "am" for "it" after a verb ("put am on the shelf", "press am
# harder"; never after "I"), "small" for a little and "small small" for a tiny bit after a verb, "it"
# or a direction ("lift it up small", "move am small small to the right"; never before a noun)
_SMALL_AFTER = frozenset("it am up down left right closer nearer further farther higher lower faster slower "
                         "harder softer back over me forward".split())
_SMALL_BEFORE = frozenset({None, "to", "up", "down", "left", "right", "closer", "nearer", "further", "farther",
                           "higher", "lower", "faster", "slower", "harder", "softer", "more", "back", "please"})


def _pidgin(tokens: list[str]) -> list[str]:
    out: list[str] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        low = fold(t) if is_word(t) else t
        prev = next((fold(w) for w in reversed(out) if is_word(w)), None)
        if low == "am" and prev is not None and prev != "i" and lexicon.is_verb(prev):
            out.append("it")
            i += 1
            continue
        if low == "small" and prev is not None and (prev in _SMALL_AFTER or lexicon.is_verb(prev)):
            twice = i + 1 < len(tokens) and fold(tokens[i + 1]) == "small"
            j = i + 2 if twice else i + 1
            nxt = next((fold(w) for w in tokens[j:j + 1] if is_word(w)), None)
            if nxt in _SMALL_BEFORE:
                out += ["a", "tiny", "bit"] if twice else ["a", "little"]
                i = j
                continue
        out.append(t)
        i += 1
    return out


# a learner's prepositions and adverbs (Romance, Slavic speakers' English): "of" before an amount after
# a verb or a direction ("move it of 2 centimeters", "go down of 1.5 cm": by), "yet" for "still" before
# more of it ("yet a little to the left", "yet more": ancora)
_OF_AFTER = frozenset("it down up left right back forward forwards over closer further farther higher lower "
                      "faster slower move go".split())
_YET_BEFORE = frozenset({"more", "a", "a little", "little", "bit"})


def _learner(tokens: list[str]) -> list[str]:
    out: list[str] = []
    for i, t in enumerate(tokens):
        low = fold(t) if is_word(t) else t
        nxt = next((fold(w) for w in tokens[i + 1:i + 2]), None)
        prev = next((fold(w) for w in reversed(out) if is_word(w)), None)
        if low == "of" and prev in _OF_AFTER and nxt is not None and (nxt[:1].isdigit() or nxt in _EN_NUMBERS):
            out.append("by")
        elif low == "yet" and nxt in _YET_BEFORE and (prev is None or not is_word(out[-1])):
            out.append("still")
        else:
            out.append(t)
    return out
