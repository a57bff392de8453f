"""Verb forms the grammar does not list, turned into the forms it does (a class, not a word list).

Spanish: the grammar has the tú imperative (pon, mueve, súbelo, pásamelo) and a few tú presents and
subjunctives (¿me pasas?, no aprietes). People also say, by region and register:
* voseo imperatives, with or without clitics: poné, mové, apretá, subilo, bajalo, mostrame, acercámelo;
* voseo presents and subjunctives: ¿me alcanzás?, ¿podés?, no apretés, no lo movás;
* usted imperatives: pare, baje, póngalo, hágame, muévalo;
* infinitives after a request frame («¿podrías moverlo…?», «hazme el favor de pasarme…»),
  subjunctives after «quiero / necesito que», presents in a request («¿lo pones en la mesa?»).
Each form is analysed (clitics split off, ending removed), the tú forms it can stand for are built
(with the stem's diphthong ie / ue / i or not: mové -> mueve, apretá -> aprieta), and a form is taken
only if it is a Spanish word of the grammar. English: "-ing" after "would you mind" (moving -> move),
chat spellings (u, pls, gimme, lil) and letters drawn out ("waaay"). Nothing here knows a sentence.
"""
from __future__ import annotations

import re
import unicodedata
from typing import Callable

from fbcli.language.tokens import fold

CLITICS = ("me", "te", "se", "nos", "os", "lo", "la", "los", "las", "le", "les")
PROCLITICS = frozenset(CLITICS)
_PAIRS = [a + b for a in ("me", "te", "se", "nos") for b in ("lo", "la", "los", "las", "le", "les")]
_VOWELS = "aeiou"
# imperatives that are not the 3rd person present (from the infinitive, usted or voseo stem)
_SHORT = {"pone": "pon", "hace": "haz", "sale": "sal", "tiene": "ten", "viene": "ven", "dice": "di",
          "va": "ve", "deshace": "deshaz", "mantiene": "mantén", "sali": "sal", "veni": "ven", "deci": "di",
          "tene": "ten"}
_INF_SHORT = {"poner": "pon", "hacer": "haz", "salir": "sal", "tener": "ten", "venir": "ven", "decir": "di",
              "ir": "ve", "deshacer": "deshaz", "mantener": "mantén", "irse": "vete"}
_USTED_SHORT = {"ponga": "pon", "haga": "haz", "salga": "sal", "tenga": "ten", "venga": "ven", "diga": "di",
                "traiga": "trae", "vaya": "ve", "deshaga": "deshaz", "de": "da", "mantenga": "mantén"}


def split_clitics(word: str) -> list[tuple[str, str]]:
    """(verb, clitics) readings of `word`, the bare word first: "acercámelo" -> [("acercámelo", ""),
    ("acercáme", "lo")?, ("acercá", "melo")]; clitics in folded spelling."""
    out = [(word, "")]
    w = fold(word)
    for n in range(len(w) - 2, 1, -1):
        tail = w[n:]
        if tail in CLITICS or tail in _PAIRS:
            out.append((word[:n], tail))
    return out


def _diphthongs(stem: str) -> list[str]:
    """`stem` and its stem-changed forms: the last e -> ie / i, the last o -> ue, u -> ue (jugar)."""
    out = [stem]
    for i in range(len(stem) - 1, -1, -1):
        c = stem[i]
        if c in "eou":
            if c == "e":
                out += [stem[:i] + "ie" + stem[i + 1:], stem[:i] + "i" + stem[i + 1:]]
            elif c == "o":
                out.append(stem[:i] + "ue" + stem[i + 1:])
            elif c == "u" and not (i and stem[i - 1] in "qg"):
                out.append(stem[:i] + "ue" + stem[i + 1:])
            break
        if c in "ai":
            break
    return out


def _groups(w: str) -> list[tuple[int, int]]:
    """Spans of vowel groups of `w` (diphthongs kept together; qu/gu's u is not a vowel)."""
    spans, i = [], 0
    while i < len(w):
        if w[i] in _VOWELS and not (w[i] == "u" and i and w[i - 1] in "qg" and i + 1 < len(w) and w[i + 1] in "ei"):
            j = i
            while j + 1 < len(w) and w[j + 1] in _VOWELS and (w[j + 1] in "iu" or w[j] in "iu"):
                j += 1
            spans.append((i, j + 1))
            i = j + 1
        else:
            i += 1
    return spans


def _accent(w: str, span: tuple[int, int]) -> str:
    a, b = span
    seg = w[a:b]
    strong = [k for k, c in enumerate(seg) if c in "aeo"]
    k = strong[-1] if strong else len(seg) - 1
    ch = unicodedata.normalize("NFC", seg[k] + "\u0301")
    return w[:a + k] + ch + w[a + k + 1:]


def attach(base: str, clitics: str) -> str:
    """The imperative `base` with its enclitics, accented as Spanish writes it (mueve + lo ->
    muévelo, da + me + lo -> dámelo, pon + lo -> ponlo)."""
    if not clitics:
        return base
    b = fold(base)
    groups = _groups(b)
    n_clitics = 2 if clitics in _PAIRS else 1
    if len(groups) >= 2:
        # a bare imperative is stressed on its last group when it ends in a consonant but n/s, else the one before
        stressed = groups[-1] if b[-1] not in _VOWELS + "ns" else groups[-2]
        return _accent(b, stressed) + clitics
    if len(groups) == 1 and n_clitics == 2:
        return _accent(b, groups[0]) + clitics
    return b + clitics                          # ponlo, hazme; mantén + lo -> mantenlo


def _tu_from_theme(stem: str, theme: str) -> list[str]:
    """tú imperatives of a verb whose voseo / infinitive stem is `stem` and theme vowel `theme`."""
    ending = "a" if theme == "a" else "e"
    out = []
    for s in _diphthongs(stem):
        form = s + ending
        out.append(_SHORT.get(form, form))
        if theme == "i":
            out.append(_SHORT.get(s + "i", s + "e"))
    return out


def _usted_to_tu(form: str) -> list[str]:
    """tú imperatives for an usted imperative / the tú subjunctive without its -s (folded)."""
    if form in _USTED_SHORT:
        return [_USTED_SHORT[form]]
    if form.endswith("e"):                          # -ar verb: pare -> para, coloque -> coloca
        stem = form[:-1]              # one spelling change only: coloque -> coloca (not «coloza»), empiece -> empieza
        if stem.endswith("qu"):
            stem = stem[:-2] + "c"
        elif stem.endswith("gu"):
            stem = stem[:-2] + "g"
        elif stem.endswith("c"):
            stem = stem[:-1] + "z"
        return [stem + "a"]
    if form.endswith("a"):                          # -er / -ir: mueva -> mueve, coja -> coge
        stem = form[:-1]
        stem = re.sub(r"j$", "g", stem) if stem.endswith("j") else stem
        stem = re.sub(r"z$", "c", stem)
        stem = re.sub(r"zc$", "c", stem)             # reduzca -> reduce, conduzca -> conduce
        stem = re.sub(r"g$", "gu", stem) if stem.endswith("ig") else stem
        out = [stem + "e"]
        if form.endswith("ga"):
            out.append(_USTED_SHORT.get(form, form[:-2]))
        return out
    return []


class Morphology:
    """The rules above against one grammar's words: `known(spelling)` says whether a Spanish (or,
    for english(), English) word of the grammar is spelt so, and returns its spelling there."""

    def __init__(self, spanish: Callable[[str], str | None], english: Callable[[str], str | None],
                 verb: Callable[[str], bool] = lambda w: False):
        """`verb(word)`: whether a word of the grammar is a verb (a stem change is taken only to one)."""
        self._es = spanish
        self._en = english
        self._verb = verb

    def _first(self, forms) -> str | None:
        for f in forms:
            hit = self._es(f)
            if hit:
                return hit
        return None

    # -- Spanish
    def imperative_of_infinitive(self, word: str, proclitics: str = "") -> str | None:
        """«mover» / «moverlo» (+ proclitics «me» of «me puedes pasar») -> «muévelo», «pásame»."""
        for verb, encl in split_clitics(word):
            v = fold(verb)
            if len(v) < 3 or v[-2:] not in ("ar", "er", "ir") and v not in ("ir",):
                continue
            clitics = _order(proclitics, encl)
            if clitics is None:
                continue
            if v in _INF_SHORT:
                bases = [_INF_SHORT[v]]
            else:
                bases = _tu_from_theme(v[:-2], v[-2])
            hit = self._first(attach(b, clitics) for b in bases)
            if hit:
                return hit
        return None

    def imperative_of_subjunctive(self, word: str, proclitics: str = "") -> str | None:
        """«pongas» / «muevas» / «pases» (+ «lo», «me») after «quiero que» -> «ponlo», «pásame»."""
        v = fold(word)
        if not v.endswith("s") or len(v) < 4:
            return None
        return self._first(attach(b, proclitics) for b in _usted_to_tu(v[:-1]))

    def imperative_of_present(self, word: str, proclitics: str = "") -> str | None:
        """A tú present in a request («¿lo pones …?», «¿me pasas …?») -> «ponlo», «pásame»; with a
        clitic, an usted present too («¿me pasa …?» -> «pásame»)."""
        v = fold(word)
        if v.endswith(("as", "es")) and len(v) >= 4:
            base = v[:-1]
        elif proclitics and v.endswith(("a", "e")) and len(v) >= 2:
            base = v                # usted: «¿me pasa el martillo?», «¿lo sube un poco?»
        else:
            return None
        return self._first([attach(_SHORT.get(base, base), proclitics)])

    def spanish(self, word: str) -> str | None:
        """A Spanish verb form the grammar does not list -> the grammar's word for it, or None:
        voseo imperative (poné, subilo, acercámelo), voseo present / subjunctive (alcanzás, podés,
        apretés), usted imperative (pare, póngalo, hágame)."""
        w = fold(word)
        accented_end = word[-1:] in "áéí"
        # voseo present / subjunctive: -ás / -és / -ís
        if len(w) > 3 and w[-1] == "s" and word[-2:-1] in ("á", "é", "í"):
            # the vowel stays: podés -> puedes (present), apretés -> aprietes (subjunctive); -ís -> -es
            stem, theme = w[:-2], w[-2]
            ending = "es" if theme == "i" else theme + "s"
            hit = self._first(s + ending for s in _diphthongs(stem))
            if hit:
                return hit
        for verb, clitics in split_clitics(word):
            v = fold(verb)
            if len(v) < 2 or v[-1] not in "aei":
                continue
            if clitics or accented_end or v[-1] in "ei":
                hit = self._first(attach(b, clitics) for b in _tu_from_theme(v[:-1], v[-1]))
                if hit:
                    return hit
            # usted: an unaccented ending (pare, póngalo); «dejé» is a preterite, not «deje»
            if v[-1] in "ae" and (clitics or not accented_end):
                # the usted reflexive «se» is the tú «te»: deténgase -> detente, acérquese -> acércate
                own = "te" + clitics[2:] if clitics.startswith("se") else clitics
                hit = self._first(attach(b, c) for c in dict.fromkeys((clitics, own)) for b in _usted_to_tu(v))
                if hit:
                    return hit
            if not clitics and not accented_end:
                # a tú imperative said without its stem's diphthong (apreta -> aprieta)
                hit = self._first(s + v[-1] for s in _diphthongs(v[:-1])[1:])
                if hit and self._verb(fold(hit)):           # never a misspelling: «izquerda» is asked
                    return hit
        return None

    # -- English
    def base_of_ing(self, word: str) -> str | None:
        """moving -> move, putting -> put, passing -> pass (an English verb of the grammar)."""
        w = word.lower()
        if not w.endswith("ing") or len(w) < 5:
            return None
        stem = w[:-3]
        forms = [stem, stem + "e"]
        if len(stem) > 2 and stem[-1] == stem[-2]:
            forms.insert(0, stem[:-1])
        for f in forms:
            hit = self._en(f)
            if hit:
                return hit
        return None


def _parts(clitics: str) -> list[str]:
    """«melo» -> ["me", "lo"], «lo» -> ["lo"], "" -> []."""
    if not clitics:
        return []
    for a in ("me", "te", "se", "nos"):
        if clitics.startswith(a) and clitics[len(a):] in CLITICS:
            return [a, clitics[len(a):]]
    return [clitics]


def _order(proclitics: str, enclitics: str) -> str | None:
    """The clitics of one verb in Spanish order (me/te/se/nos before lo/la/le), or None if two of a kind."""
    flat = _parts(proclitics) + _parts(enclitics)
    first = [c for c in flat if c in ("me", "te", "se", "nos", "os")]
    second = [c for c in flat if c not in first]
    if len(first) > 1 or len(second) > 1:
        return None
    return "".join(first + second)


# chat spellings and informal contractions (English): the spelling -> what the grammar has
CHAT_EN = {"u": "you", "ya": "you", "yu": "you", "ur": "your", "pls": "please", "plz": "please", "plox": "please",
           "pleez": "please", "pleeze": "please", "plse": "please", "thx": "thanks", "thnx": "thanks",
           "tnx": "thanks", "thanx": "thanks", "ty": "thanks", "tq": "thanks", "lil": "little", "abit": "a bit",
           "alil": "a little", "alot": "a lot", "abt": "about", "cm's": "cm", "mins": "minutes", "gimme": "give me", "lemme": "let me", "wanna": "want to", "gonna": "going to",
           "gotta": "got to", "im": "i'm", "thats": "that's", "dont": "don't", "youre": "you're",
           "k": "ok", "kk": "ok", "okie": "ok", "okey": "okay", "yea": "yeah", "yah": "yeah", "r": "are",
           "n": "and", "rite": "right", "rlly": "really", "rly": "really", "tho": "though", "b": "be"}
CHAT_ES = {"xfa": "por favor", "xfavor": "por favor", "porfis": "porfa", "porfi": "porfa", "plis": "por favor",
           "q": "que", "k": "que", "ke": "que", "d": "de", "x": "por", "pal": "para el", "pa'l": "para el",
           "tb": "también", "tmb": "también", "ta": "está", "tá": "está", "toy": "estoy",
           "grazie": "gracias", "obrigado": "gracias", "obrigada": "gracias", "merci": "gracias"}
# a learner's thanks in the first language (Italian, French, German, Portuguese, Polish): the grammar's
CHAT_EN.update({"grazie": "thanks", "merci": "thanks", "danke": "thanks", "obrigado": "thanks",
                "obrigada": "thanks", "dziękuję": "thanks", "dzięki": "thanks", "spasibo": "thanks"})
_DRAWN = re.compile(r"(\w)\1{2,}")
# Spanish diminutives of other regions, the same size: poquitico, poquillo -> the grammar's poquito
# (a doubled one, poquititito or cachitito, is smaller: left to the fallback's lexicon)
_DIMINUTIVE = [(re.compile(p + r"$"), r) for p, r in (
    (r"itic(o|a|os|as)", r"it\1"), (r"ic(o|a|os|as)", r"it\1"), (r"ill(o|a|os|as)", r"it\1"),
    (r"et", r"ito"), (r"eta", r"ita"))]          # Catalan and Valencian -et, -eta: «poquet» poquito


def diminutive_bases(word: str) -> list[str]:
    """The forms a Spanish diminutive may stand for, most alike first (poquitico -> poquito, poquet ->
    poquito)."""
    w = word.lower()
    return [rx.sub(r, w) for rx, r in _DIMINUTIVE if rx.search(w) and len(w) > 5]


def undrawn(word: str) -> list[str]:
    """A word with letters drawn out ("waaay", "pleeease", "sooo") as it may be spelt: runs of three
    or more letters cut to two, then to one."""
    if not _DRAWN.search(word):
        return []
    return [_DRAWN.sub(r"\1\1", word), _DRAWN.sub(r"\1", word)]
