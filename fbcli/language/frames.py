"""Request frames: the ways of asking that wrap an instruction without adding to it — "I should
like you to …", "would you be so kind as to …", "could I ask you to …", "go ahead and …", "would you
mind …ing", «¿me harías el favor de + infinitive?», «¿serías tan amable de …?», «necesito / quiero
que + subjunctive», «hazme el favor y …», «¿podrías / puedes + infinitive?» (clitics before the
frame go to the verb: «¿me lo puedes pasar?» -> «pásamelo»).

`Frames.strip(tokens)` removes one frame (or a chain: "please could you just go ahead and …") at the
start and puts the verb after it in the grammar's form (morph.py); a frame whose verb cannot be put
so is left as it was.
"""
from __future__ import annotations

from itertools import product

from fbcli.language.morph import PROCLITICS, Morphology
from fbcli.language.tokens import fold, is_word, match_at, phrase_index

_MODAL = ["could", "would", "can", "will", "might", "may", "cud", "wud"]
_YOU = ["you", "ya", "u", "ye", "yous", "youse"]
# the instruction's verb stays as it is (a base form)
EN_BASE = [" ".join(p) for p in product(_MODAL, _YOU)] + [
    f"{m} {y} {a}" for m, y, a in product(_MODAL, _YOU, ["please", "just", "possibly", "perhaps", "maybe",
                                                         "kindly", "now", "also", "then"])] + """
    i should like you to|i would like you to|i'd like you to|i'd love you to|i would love you to|
    i'd love it if you could|i want you to|i need you to|i'm going to need you to|i'll need you to|
    i'm asking you to|could i ask you to|can i ask you to|may i ask you to|might i ask you to|
    could i get you to|can i get you to|would you be so kind as to|would you be kind enough to|
    could you be so kind as to|be so kind as to|be a dear and|be a love and|do me a favour and|
    do me a favor and|do you think you could|do you think you can|i was wondering if you could|
    i wonder if you could|i was hoping you could|i'd appreciate it if you could|
    i would appreciate it if you could|it would be great if you could|it'd be great if you could|
    would it be possible to|would it be possible for you to|is it possible to|is it possible for you to|
    any chance you could|any chance you can|if you could|if you would|you should|you need to|
    you have to|you must|you might want to|you want to|you wanna|you gotta|you got to|try to|try and|
    go ahead and|go and|please go ahead and|just go ahead and|i'd like to ask you to|i must ask you to|
    i'm going to ask you to|i want ya to|time to|please|kindly|just|now|then|and|so|please just|
    you can|you could|i'd like ya to|would ya be so kind as to|please would you|please could you|
    would you kindly|could you kindly|would you please|could you please|can you please|will you please|
    i'd be grateful if you could|i'd be grateful if you would|would you care to|care to|
    why don't you|how about you|maybe you could|perhaps you could|you may|feel free to|
    i need ya to|need you to|want you to|gonna need you to|help me|help me to|can you help me|assist me to|
    assist me in|kindly assist me to|please assist me to|
    could you help me|we need to|we should|we have to|we're going to|we gotta|we must|let us|
    now we need to|next we need to|then we need to|we can|we could""".replace("\n", " ").split("|")
EN_ING = """would you mind|do you mind|would you mind terribly|would ya mind|mind|how about|what about|
    try|could you try|would you consider|how's about""".replace("\n", " ").split("|")
# Spanish: an infinitive follows (clitics may stand before the frame: «¿me puedes pasar…?»)
ES_MODAL = """puedes|podrías|podés|puede|podría|pudieras|pudiera|podrías por favor|puedes por favor|
    te importaría|le importaría|intenta|trata de|tienes que|tenés que|tiene que|hay que|debes|deberías|
    vas a|a ver si puedes|serías capaz de|me ayudas a|ayúdame a|quieres|querés|te animas a|vamos a|
    tenemos que|podemos|debemos|hay que|ahora hay que|ahora vamos a|
    te molestaría|le molestaría|podrías tú|puedes tú|sería posible|es posible|se puede""".replace("\n", " ").split("|")
ES_FIXED = """me harías el favor de|me haces el favor de|me haz el favor de|hazme el favor de|hágame el favor de|haz el favor de|
    haga el favor de|me hace el favor de|me haría el favor de|serías tan amable de|sería tan amable de|
    sería usted tan amable de|serías tan amable que|me haces un favor y|hazme un favor y|
    me puedes hacer el favor de|me podrías hacer el favor de|me hacés el favor de|haceme el favor de|
    tenga la bondad de|ten la bondad de|tendría la bondad de|tendrías la bondad de|sea tan amable de|
    sé tan amable de|si fuera tan amable de|si fueras tan amable de|si es tan amable de|
    le importaría|haga usted el favor de|procure|procura|
    por favor""".replace("\n", " ").split("|")
# a subjunctive follows
ES_QUE = """quiero que|necesito que|te pido que|le pido que|quisiera que|me gustaría que|me encantaría que|
    te agradecería que|le agradecería que|prefiero que|haz que|quería que|querría que|
    necesitaría que|ocupo que|por favor que|le ruego que|te ruego que|le rogaría que|le suplico que|
    le solicito que|le encarezco que|quisiera pedirle que|quiero pedirle que|le voy a pedir que|
    te voy a pedir que|me gustaría pedirle que""".replace("\n", " ").split("|")
# an imperative follows
ES_IMP = """hágame el favor y|hazme el favor y|haz el favor y|hazme un favor y|haceme el favor y|
    ve y|vete y|anda y|ándale y|venga y|oye y""".replace("\n", " ").split("|")
# "I'd like / I want / I need + object + participle + place": the participle as the imperative
EN_WANT = """i'd like|i would like|i want|i need|i'd want|i'd prefer|i would prefer|i'd love|can i have|
    could i have|can we have|could we have|let's have|let's get|i'd like to have|i want to have""".replace("\n", " ").split("|")
_PARTICIPLES = {"placed": "place", "put": "put", "moved": "move", "set": "set", "stored": "store",
                "left": None, "brought": "bring", "dropped": "drop", "returned": "return", "stuck": "stick",
                "popped": "pop", "taken": "take", "handed": "hand", "given": "give", "shifted": "shift",
                "slid": "slide", "pushed": "push", "pressed": "press", "lifted": "lift", "picked": "pick"}
_PARTICIPLES = {k: v for k, v in _PARTICIPLES.items() if v}     # "left" is a direction, not "leave"
_SOFT = phrase_index(["please", "just", "kindly", "por favor", "porfa", "tú", "usted"])


class Frames:
    """The frames above over one grammar's words (morph: the verb forms; `english(w)` /
    `spanish(w)`: the grammar's spelling of an English / Spanish word, or None)."""

    def __init__(self, morph: Morphology):
        self._morph = morph
        self._en_base = phrase_index(EN_BASE)
        self._en_ing = phrase_index(EN_ING)
        self._es_modal = phrase_index(ES_MODAL)
        self._es_fixed = phrase_index(ES_FIXED)
        self._es_que = phrase_index(ES_QUE)
        self._es_imp = phrase_index(ES_IMP)
        self._en_want = phrase_index(EN_WANT)

    def strip(self, tokens: list[str]) -> list[str]:
        """`tokens` with the request frames at their start taken away (the verb rewritten)."""
        for _ in range(4):
            out = self._once(tokens)
            if out is None:
                return tokens
            tokens = out
        return tokens

    def _once(self, toks: list[str]) -> list[str] | None:
        i = 0
        while i < len(toks) and not is_word(toks[i]):
            i += 1
        head = toks[:i]
        # English -ing frames
        k = match_at(toks, i, self._en_ing)
        if k:
            j = self._soft(toks, i + k)
            if j < len(toks) and is_word(toks[j]):
                base = self._morph.base_of_ing(toks[j])
                if base:
                    return head + [base] + toks[j + 1:]
        # Spanish: a frame that starts with its own clitic («me harías el favor de …»)
        k = match_at(toks, i, self._es_fixed)
        if k:
            j = self._soft(toks, i + k)
            verb = toks[j] if j < len(toks) and is_word(toks[j]) else None
            new = verb and self._morph.imperative_of_infinitive(verb)
            if new:
                return head + [new] + toks[j + 1:]
        # Spanish: proclitics, then a frame
        pro, p = self._proclitics(toks, i)
        for index, kind in ((self._es_fixed, "inf"), (self._es_que, "subj"), (self._es_imp, "imp"),
                            (self._es_modal, "inf")):
            if kind != "inf" and pro:
                continue
            k = match_at(toks, p, index)
            if not k or (index is self._es_fixed and pro):
                continue
            j = self._soft(toks, p + k)
            if kind == "subj":
                pro2, j = self._proclitics(toks, j)
                verb = toks[j] if j < len(toks) and is_word(toks[j]) else None
                new = verb and self._morph.imperative_of_subjunctive(verb, pro2)
            elif kind == "imp":
                verb = toks[j] if j < len(toks) and is_word(toks[j]) else None
                new = verb
            else:
                verb = toks[j] if j < len(toks) and is_word(toks[j]) else None
                new = verb and self._morph.imperative_of_infinitive(verb, pro)
            if new:
                return head + [new] + toks[j + 1:]
        # "I'd like the cube placed in the centre": the participle's verb first
        k = match_at(toks, i, self._en_want)
        if k:
            for j in range(i + k + 1, min(len(toks), i + k + 5)):
                base = _PARTICIPLES.get(fold(toks[j]))
                if base:
                    return head + [base] + toks[i + k:j] + toks[j + 1:]
        # English frames before a base form
        k = match_at(toks, i, self._en_base)
        if k:
            j = self._soft(toks, i + k)
            if j < len(toks) and is_word(toks[j]):
                return head + toks[j:]
        return None

    def _soft(self, toks: list[str], j: int) -> int:
        """Past commas and softeners ("please", "just", «por favor») between a frame and its verb."""
        while j < len(toks):
            if not is_word(toks[j]):
                j += 1
                continue
            k = match_at(toks, j, _SOFT)
            if not k:
                break
            j += k
        return j

    @staticmethod
    def _proclitics(toks: list[str], i: int) -> tuple[str, int]:
        """The clitics before a verb («me lo puedes …»: "melo") and the index after them."""
        pro = ""
        while i < len(toks) and is_word(toks[i]) and fold(toks[i]) in PROCLITICS and len(pro) < 6:
            pro += fold(toks[i])
            i += 1
        return pro, i

    def present_request(self, toks: list[str]) -> list[str] | None:
        """«¿lo pones en la mesa?», «¿me lo pasas?»: proclitics and a tú present at the start of a
        request, as the imperative with its clitics («ponlo en la mesa», «pásamelo»); None if not."""
        i = 0
        while i < len(toks) and not is_word(toks[i]):
            i += 1
        pro, j = self._proclitics(toks, i)
        if j >= len(toks) or not is_word(toks[j]):
            return None
        new = self._morph.imperative_of_present(toks[j], pro)
        if not new:
            return None
        return toks[:i] + [new] + toks[j + 1:]
