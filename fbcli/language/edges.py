"""Edge material: words at the start or end of an utterance (or a clause of their own) that carry
no meaning for the robot — vocatives, interjections and discourse markers, hedges of the speaker's
own certainty, greetings and courtesy, tags — in the varieties of English and Spanish people use.

`Edges.strip(tokens)` drops them: whole clauses made only of them, then phrases at the start and at
the end. A phrase with a word that means something to the grammar ("right", "ok", "bueno", "vale",
"over") is dropped only where punctuation sets it apart ("right, put it …", "… a la izquierda,
¿vale?"), so "right a bit" keeps its direction. Nothing else is ever dropped.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from fbcli.language.repair import markers
from fbcli.language.tokens import fold, is_word, match_at, match_before, phrase_index, tokenise

# Each list: phrases separated by "|" (a phrase is matched whole, case and accents aside).
VOCATIVES = {
    "en": """mate|mates|matey|buddy|bud|buddy boy|pal|man|dude|dudes|bro|bruh|bruv|brah|fam|hoss|chief|boss|
        champ|sport|mister|sir|ma'am|madam|miss|love|luv|dear|darling|hun|honey|sweetie|friend|my friend|son|
        lad|lads|laddie|lassie|mucker|cobber|sunshine|big guy|fella|fellas|fellow|partner|pardner|cuz|dawg|
        homie|robot|robot arm|little robot|machine|computer|little guy|old chap|chap|old boy|old bean|guv|
        guvnor|gov|captain|cap|skipper|amigo|compadre|bestie|yaar|bhai|bhaiya|ji|sahib|buster|kiddo|pet|hen|
        duck|ducky|me duck|flower|petal|my love|big man|boyo|butty|our kid|bossman|boss man|gaffer|squire|
        chum|old friend|robo|bot|you guys|guys|folks|y'all|yall|boet|bru|bra|china|oga|my guy|my man|
        dear robot|good robot|young man|big fella|bredren|padre""",
    "es": """tío|tía|tíos|güey|guey|wey|we|pana|panita|panas|mae|maje|bro|brother|brody|illo|quillo|chaval|
        chavala|chavalín|colega|compa|compadre|compañero|compañera|compi|amigo|amiga|amiguito|amigazo|
        hermano|hermana|manito|carnal|cuate|parce|parcero|parcera|chamo|chama|mijo|mija|m'hijo|mijito|mijita|
        cariño|corazón|cielo|mi amor|amor|guapo|guapa|jefe|jefa|jefecito|maestro|boludo|boluda|loco|loca|
        flaco|flaca|chabón|nene|nena|weón|huevón|hueón|cumpa|socio|mi rey|mi reina|viejo|vieja|chico|chica|
        chiquillo|robot|robotito|brazo|máquina|señor|señora|caballero|crack|fiera|campeón|chamaco|pibe|
        piba|chamigo|ñaño|ñaña|causa|cuñao|cuñado|tronco|tron|nano|neno|mi pana|mi hermano|manín|primo|prima|
        vato|papi|mami|chato|chata|majo|maja|asere|acere|consorte|mano|compai|compay|chamaquito|cuñis|
        hija|hijo|mijín|bróder|broder|reina|rey|tesoro|hermanito|mi vida|querido|querida|jovencito|joven|
        don robot|robotcito""",
}
# at the start: interjections, discourse markers, greetings, hedges of the speaker's own certainty
LEADS = {
    "en": """uh|uhh|uhm|um|umm|erm|er|ehm|hmm|hmmm|hm|mm|mmm|och|ach|oh|ooh|ah|aah|ahh|eh|well|so|and|and then|
        then|but|now|now then|okay so|ok so|alright so|all right so|right so|right then|right okay|okay|ok|
        alright|all right|right|righto|right o|yes|yeah|yep|yup|sure|cool|great|good|nice|fine|perfect|oi|oy|
        yo|hey|hi|hello|hiya|howdy|g'day|gday|hey there|hi there|hello there|good morning|good afternoon|
        good evening|morning|listen|look|see|say|whoa|woah|wow|oops|whoops|uh oh|oh dear|gosh|jeez|geez|damn|
        blimey|crikey|strewth|golly|oh boy|come on|c'mon|hang on|hold on|wait|wait a sec|one sec|one second|
        just a sec|let's see|let me see|you know|i guess|i think|i reckon|reckon|i suppose|i'd say|
        i feel like|i believe|i figure|maybe|perhaps|probably|basically|honestly|like|just|kinda|sort of|
        kind of|actually|anyway|anyways|alrighty|okey dokey|okie dokie|sorry|so sorry|i'm sorry|
        i'm so sorry|excuse me|pardon me|pardon|my apologies|sorry to bother you|sorry to bother you but|
        if you don't mind|if you please|please|pls|plz|ok then|okay then|alright then|and now|also|next|
        no|nope|nah|no no|bye|goodbye|
        first of all|oh and|and oh|oh yeah|oh right|well then|so then|so now|cheers|thanks|abeg|biko|aiyo|
        aiyah|alamak|wah|arre|acha|achha|haan|ji|c'mere|listen here|look here|i say|ey|ja|sure look|ach|
        och aye|well now|now now|okay um|ok um|um so|uh so|so um|okay okay|ok ok|i was thinking|
        i'm thinking|i feel|in my opinion|if you ask me|to be honest|tbh|quick question|one more thing|
        eish|ag|ag man|nobbut|ag no man|ja|jo|yoh|haibo|hayi|yeah nah|nah yeah|yeah no|eh up|ey up|now then then|
        ayan|ayan na|sige|sige na|hay naku|naku|ay|aray|yalla|yallah|wallah|habibi|davai|nu|nu ok|
        hang about|half a mo|bless|oh my days|bruh moment|dude|well well|
        ugh|urgh|argh|gah|bah|pfft|phew|yikes|welp|sheesh|shoot|dang it|darn it|oh man|oh god|oh gosh|
        oh my|oh my god|omg|ahem|mhm|uh huh|beauty|oya|ehen|haba|chai|kai|sasa|basi|haya|aki|poa|chalo|
        arey|aiya|aiyoh|oy vey|ayo|yoo|ecco|allora|dai|ok allora|bene|mamma mia|voilà|voila|alors|bon|
        na ja|no dobra|dobra|no to|tak|nu dobre|ja ja|genau|also gut""",
    "es": """eh|ehm|em|emm|este|ah|ay|uy|oh|ohh|bueno|pues|pos|venga|vale|oye|oiga|oigan|mira|mire|fíjate|
        a ver|haber|hola|holi|buenas|buenos días|buenas tardes|buenas noches|ojo|vaya|hombre|mujer|joder|
        jo|ostras|hostia|caray|caramba|órale|ándale|ándele|híjole|chale|ey|epa|épale|upa|che|bo|ya|ok|okey|
        bien|listo|entonces|y|y ahora|y luego|ahora|luego|después|bueno pues|pues nada|pues bueno|
        vamos a ver|perdona|perdón|perdone|disculpa|disculpe|disculpá|perdoná|con permiso|si no es molestia|
        por favor|porfa|porfis|porfi|creo que|yo creo que|me parece que|igual|quizás|quizá|tal vez|capaz|
        de pronto|como que|tipo|o sea|sabes|no sé|hmm|mmm|ajá|sí|claro|claro que sí|dale|va|ea|hala|hale|
        anda|qué pena|qué pena contigo|también|además|primero|gracias|no|no no|chau|chao|adiós|fíjese|
        óyeme|escucha|escúchame|dígame|a ver a ver|bueno bueno|vale vale|venga venga|ehh|emmm|mmmm|aver|
        ahora bien|pues bien|o sea que|digamos|la verdad|la verdad es que|yo diría que|diría que|me da que|
        pienso que|supongo que|parece que|ya sabes|acho|pijo|chacho|ta|uay|ombe|wepa|ea|jolín|jolines|
        ño|ñó|mano|oye mano|mira mano|ay bendito|bendito|diantre|caracho|epale|ps|pos sí|
        chuta|chuta madre|chucha|pucha|aupa|aúpa|vinga|uf|uff|buah|bua|puf|ayayay|carajo|
        caracoles|rayos|cónchale|asu|atatay|jope|mecachis|córcholis|ostia|anda ya|venga ya|ay dios|
        dios mío|madre mía|uy madre|chispas|no manches|huy|ups|de ley|ñoo|ve y|ves y|anda y|vete y|vaya y""",
}
# at the end: tags, thanks, please, urgency, radio procedure
TAGS = {
    "en": """please|pls|plz|thanks|thx|ty|tq|thank you|thank you so much|thank you very much|thanks a lot|
        thanks so much|many thanks|cheers|ta|would you|would ya|would ye|will you|will ya|will ye|could you|
        can you|won't you|
        yeah|ok|okay|alright|right|eh|huh|yes|innit|lah|la|leh|lor|hor|ah|oh|for me|for us|if you can|
        if you could|if possible|if you would|if you please|if you don't mind|if that's ok|if that's okay|
        if that's alright|if that's alright with you|if that's all right|if that's fine|if that makes sense|
        if it's not too much trouble|when you can|when you get a chance|when you're ready|
        whenever you're ready|now|then|over|over and out|roger|sorry|you know|ya know|right now|right away|
        asap|at once|straight away|immediately|real quick|much appreciated|appreciate it|there you go|sure|
        for now|now please|thanks in advance|only|just|that's all|is all|innit|init|isn't it|ain't it|
        you know what i mean|ya feel me|k|kay|m'kay|mkay|itself|na|sha|jare|o|ja|so|yeah no|pretty please|
        if that's not too much trouble|
        if it's no trouble|if it isn't too much trouble|if you have a moment|if that's possible|
        if that's ok with you|if that's okay with you|when you have a moment|whenever you can|
        in your own time|no rush|no hurry|when you get a sec|if you get a chance|
        pa|lang|na|naman|muna|ha|nga|talaga|ar|leh|meh|wor|ga|ge|mun|butt|is it|that is|so it is|
        so it does|go on|go on then|duw|duw duw|there's a good boy|there's a good girl|there's a good lad|
        there's a good lass|there's a good robot|good lad|good boy|good girl|shame|hey|now now|just now|
        inshallah|yalla|yallah|habibi|first|first of all|if you will|for once|will ya now|
        b'y|abi|abeg|biko|shey|sef|ehn|bana|bwana|yaar|na|ji|grazie|grazie mille|per favore|prego|merci|
        merci beaucoup|s'il vous plaît|danke|danke schön|bitte|obrigado|obrigada|dziękuję|dzięki|proszę|
        spasibo|mamma mia""",
    "es": """vale|sí|no|eh|ok|okey|ya|va|sale|bueno|verdad|de acuerdo|me oyes|me entiendes|sabes|listo|dale|
        por favor|porfa|porfi|porfis|xfa|gracias|muchas gracias|mil gracias|te lo agradezco|
        se lo agradezco|please|pues|po|ya po|nomás|no más|ahora|ya mismo|ahorita|cuando puedas|si puedes|
        si no es molestia|si es posible|si te parece|si no te importa|o|o no|o qué|cambio|cambio y fuera|
        de una|al tiro|enseguida|en seguida|rapidito|venga|ándale|órale|o sea|por fa|gracias de antemano|
        sin prisa|con calma no|cuando tengas un momento|si no es mucha molestia|si se puede|si es que se puede|
        si me haces el favor|si eres tan amable|si fueras tan amable|pe|ya pe|pues pe|oye|hombre|mujer|
        me explico|estamos|de una vez|ahorita mismo|porfiss|plis|che|boludo|loco|cachai|no crees|
        verdad que sí|vos|tú|quieres|puedes|podrías|quiere|puede|podría|sí porfa|
        acho|pijo|mano|manito|chico|ps|pue|oíste|me oíste|mi niño|mi niña|niño|niña|mijo|ve pues|pues sí|
        primero|de primero|si me hace el favor|si es tan amable|por favor se lo pido|se lo pido|te lo pido|
        no ve|oe|viste|ché|pues mano|manín|de ley|se lo ruego|te lo ruego|inmediatamente|de inmediato|
        grazie|obrigado|obrigada|merci|ideay|idiay""",
}
# words of an edge phrase that are also a direction, a sequence or a turn in the grammar: never a
# clause dropped on its own ("move it left, right"), at the end only as a tag question ("…, right?"),
# and at the start the reading is taken only when what is left is a command or a correction with a
# direction of its own ("right, a bit more": more to the right?; "no, thanks" is no approval)
DANGER = frozenset(fold(w) for w in "right left then no nope nah back up down more again".split())
DANGER_ES = DANGER | {"o"}          # «o» = or; the English tag "o" (Nigerian "move it left o") is none
# tags that doubt what precedes them ("it's too far left, is it?", "move it left meh?"): dropped
# only when no "?" follows and the utterance is no statement (a complaint: "it's too far left, is it")
_DOUBT = frozenset({"meh", "is it"})
_STATEMENT = frozenset(fold(w) for w in "it's its it that's thats that this you're youre".split())


def doubted(text: str) -> bool:
    """Whether `text` ends in a tag that doubts the rest (see _DOUBT)."""
    toks = tokenise(text)
    words = [fold(t) for t in toks if is_word(t)]
    for tag in _DOUBT:
        n = len(tag.split())
        if len(words) > n and " ".join(words[-n:]) == tag:
            end = max(i for i, t in enumerate(toks) if is_word(t))
            return _doubts(tag.split(), toks, toks[end + 1:])
    return False


def _doubts(seg: list[str], tokens: list[str], after: list[str]) -> bool:
    """Whether the tag `seg` of `tokens` (marks `after` it) doubts them and must stay."""
    if " ".join(fold(w) for w in seg) not in _DOUBT:
        return False
    first = next((fold(t) for t in tokens if is_word(t)), "")
    return "?" in "".join(after) or first in _STATEMENT


# lead words that are also a verb of the utterance («va» = OK in Mexico, and "it goes": «va un poco
# lento» is a complaint, faster, never «un poco lento»): dropped at the start only where punctuation
# sets them apart (at the end, «demasiado rápido va», a tag as before)
BOUND = frozenset({"va"})
# phrases with a DANGER word that turn nothing: Latin-American «no más» = "just"
_JUST = frozenset({"no mas"})
# words that say something alone (thanks = an approval) but only courtesy or urgency at an edge
COURTESY = frozenset(fold(w) for w in "please thanks thank cheers gracias now ahora porfa ya favor".split())
# words of a thanks, in either language (the one table: parser.py and the tests import it, and the
# grammar's `_thanks` terminals are all in it, tests/test_readings_safety.py): a phrase with one,
# dropped at an edge, comes back as the grammar's courtesy trailer (Stripped.thanks), which may not
# follow a bare amount ("thanks a lot" is no correction); a thanks is never a correction
THANKS = frozenset(fold(w) for w in """thanks thank thx ty tq ta cheers appreciated appreciate obliged
    gracias agradezco grazie merci danke obrigado obrigada dziękuję dzięki spasibo""".split())


def _split(block: str) -> list[str]:
    return [p.strip() for p in block.split("|") if p.strip()]


# each language's thanks phrases (its TAGS with a THANKS word), also dropped at an edge of the other
# language's utterance: "a lot, gracias", «mucho, thanks» are a thanks as much as "a lot, thanks"
THANKS_PHRASES = {lang: [p for p in _split(TAGS[lang]) if {fold(w) for w in p.split()} & THANKS]
                  for lang in ("en", "es")}
_ACROSS = {"en": "|".join(THANKS_PHRASES["es"]), "es": "|".join(THANKS_PHRASES["en"])}


def _punct(tok: str | None) -> bool:
    return tok is None or not is_word(tok)


@dataclass
class Stripped:
    """The tokens left, and how many dropped words were of each language (for the lang decision)."""

    tokens: list[str]
    dropped: dict[str, int]
    danger: bool = False      # a DANGER word was dropped at the start
    thanks: str | None = None  # the language of a thanks phrase dropped ("en" / "es"), if any


class Edges:
    """The lists above, indexed. `means(phrase)`: whether a phrase (folded, one space between words)
    means something said alone ("right", "ok", «vale», "wait": readings.py asks the grammar), so that
    it needs punctuation around it; so does any phrase with a DANGER word. Courtesy never does."""

    def __init__(self, means: Callable[[str], bool]):
        self._means = means
        self._meaningful: dict[str, bool] = {}
        self._danger = DANGER
        self._lang: dict[tuple[str, ...], str] = {}
        for lang, phrases in THANKS_PHRASES.items():      # a thanks counts in its own language
            for p in phrases:
                self._lang[tuple(fold(w) for w in tokenise(p) if is_word(w))] = lang
        self._lists = {lang: (self._index(lang, LEADS, VOCATIVES, _ACROSS), self._index(lang, TAGS, VOCATIVES, _ACROSS),
                              self._index(lang, LEADS, TAGS, VOCATIVES, _ACROSS)) for lang in ("en", "es")}
        self.lead, self.tail, self.any = self._lists["en"]

    def _index(self, lang: str, *lists):
        phrases = []
        for lst in lists:
            for p in _split(lst[lang]):
                phrases.append(p)
                key = tuple(fold(w) for w in tokenise(p) if is_word(w))
                self._lang.setdefault(key, lang)
        return phrase_index(phrases)

    def _droppable_clause(self, phrases: list[list[str]], clause: list[str]) -> bool:
        """A clause made of edge phrases is dropped whole when they are all free of meaning, or it
        is one phrase of meaning that is no DANGER word ("ok", «vale», "thank you")."""
        if all(not self._bound(p) for p in phrases):
            return True
        return len(phrases) == 1 and not any(fold(w) in self._danger for w in phrases[0])

    def _bound(self, seg: list[str]) -> bool:
        """Whether the phrase `seg` must be set apart by punctuation (it means something alone)."""
        words = [fold(w) for w in seg]
        if any(w in self._danger for w in words) and " ".join(words) not in _JUST:
            return True
        if set(words) & COURTESY:
            return False
        key = " ".join(words)
        if key not in self._meaningful:
            self._meaningful[key] = self._means(key)
        return self._meaningful[key]

    def _count(self, seg: list[str], acc: Stripped) -> None:
        """Count the dropped phrase `seg` in `acc` (its language, and whether it thanks)."""
        words = tuple(fold(w) for w in seg)
        lang = self._lang.get(words)
        if lang:
            acc.dropped[lang] += 1
        if acc.thanks is None and set(words) & THANKS:
            acc.thanks = lang or "en"

    def edge_phrases(self, tokens: list[str], lang: str | None = None) -> list[list[str]] | None:
        """The edge phrases `tokens` is made of (in `lang`'s lists; default: the last strip's), when
        every word belongs to one (a clause to drop whole); None otherwise."""
        if lang is not None:
            self.lead, self.tail, self.any = self._lists[lang]
        i, n, out = 0, len(tokens), []
        while i < n:
            if not is_word(tokens[i]):
                i += 1
                continue
            k = match_at(tokens, i, self.any)
            if not k:
                return None
            out.append(tokens[i:i + k])
            i += k
        return out

    def strip(self, tokens: list[str], lang: str = "en") -> Stripped:
        """`tokens` without the edge material of language `lang` (never all of it: then `tokens`
        as they were). One language's lists at a time: the English vocative "pal" is the Spanish
        «pa'l» (para el)."""
        self.lead, self.tail, self.any = self._lists[lang]
        self._danger = DANGER_ES if lang == "es" else DANGER
        acc = Stripped([], {"en": 0, "es": 0})
        kept = []
        for c in _clauses(tokens):
            phrases = self.edge_phrases(c)
            if (phrases is None or not self._droppable_clause(phrases, c)
                    or any(_doubts(seg, tokens, c) for seg in phrases)):
                kept.append(c)
            else:
                for seg in phrases:
                    self._count(seg, acc)
        rest = [t for c in kept for t in c]
        if not kept:
            # every clause edge material ("mate, ok"): only the lead and tail rules below apply
            rest, acc = list(tokens), Stripped([], {"en": 0, "es": 0})
        elif self.edge_phrases(rest) and any(fold(w) in self._danger for w in rest):
            # a direction word left alone ("right, good morning"): no request
            return Stripped(list(tokens), {"en": 0, "es": 0})
        out = rest
        out, acc.danger = self._strip_lead(out, acc)
        acc.tokens = self._strip_tail(out, acc)
        return acc

    def _strip_lead(self, toks: list[str], acc: Stripped) -> tuple[list[str], bool]:
        danger = False
        while True:
            while toks and not is_word(toks[0]):
                toks = toks[1:]
            k = match_at(toks, 0, self.lead)
            if not k or not any(is_word(t) for t in toks[k:]):
                return toks, danger
            seg = toks[:k]
            if (self._bound(seg) or {fold(w) for w in seg} & BOUND) and not _punct(toks[k]):
                # a meaningful word: only when a mark follows it ("right, …")
                k2 = 0
                for n in sorted(self.lead, reverse=True):
                    if n < k and tuple(fold(t) for t in toks[:n]) in self.lead[n] and _punct(toks[n]):
                        k2 = n
                        break
                if not k2:
                    return toks, danger
                k, seg = k2, toks[:k2]
            danger = danger or any(fold(w) in self._danger for w in seg)
            self._count(seg, acc)
            toks = toks[k:]

    def _strip_tail(self, toks: list[str], acc: Stripped) -> list[str]:
        while True:
            end = len(toks)
            while end and not is_word(toks[end - 1]):
                end -= 1
            k = match_before(toks, end, self.tail)
            if not k or not any(is_word(t) for t in toks[:end - k]):
                return toks
            seg = toks[end - k:end]
            if self._bound(seg) and not _punct(toks[end - k - 1]):
                return toks
            words = [fold(w) for w in seg]
            if any(w in self._danger for w in words) and " ".join(words) not in _JUST and "?" not in toks[end:]:
                return toks
            if _doubts(seg, toks, toks[end:]):
                return toks
            self._count(seg, acc)
            toks = toks[:end - k] + toks[end:]


def _clauses(tokens: list[str]) -> list[list[str]]:
    """`tokens` cut after each run of marks (the marks stay with the clause they end)."""
    out, cur = [], []
    for i, t in enumerate(tokens):
        cur.append(t)
        if not is_word(t) and (i + 1 == len(tokens) or is_word(tokens[i + 1])):
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return out


# Retractions: a clause of these takes back what it stands beside ("move it left, jk", «…, es broma»);
# no reading acts on an utterance with one (`retracts`), and their words are never dropped as names.
RETRACTIONS = """jk|j k|just kidding|only kidding|kidding|jking|nvm|nm|never mind|nevermind|nevermind that|
    sike|psych|disregard|disregard that|ignore that|ignore me|forget it|forget that|cancel|
    cancel that|mentira|mentiras|es broma|era broma|broma|de broma|es coña|
    nanai|naranjas|olvídalo|olvidalo|olvida eso|déjalo|dejalo|déjalo así|cancela|cancélalo|
    ni caso|ignóralo|ignoralo|no me hagas caso"""
# … and the self-repair markers that take back what was said with nothing after them ("…, scratch that")
_RETRACTION_PHRASES = [p.strip() for p in RETRACTIONS.replace("\n", " ").split("|") if p.strip()] + [
    " ".join(p) for p in markers().take_back]
_RETRACTION_INDEX = phrase_index(_RETRACTION_PHRASES)


# Words fbcli does not know that still say something when they stand alone at an edge: a negation or
# refusal in any variety ("never, …", «nunca, …», Jamaican "nuh", Mexican «nel», Scots "nae"), a
# time that is not now ("tomorrow, put …"), a question, a manner or direction the grammar has no word
# for ("…, sideways", "…, clockwise"). Such a word is never left out as a name or a vocative.
SAYS_SOMETHING = frozenset(fold(w) for w in """
never nunca jamás jamas tampoco nope nah naw nae nay nuh nuhn nel nop nopes nones negative negativo
nein non nee niet nay-nay incorrect incorrecto wrong equivocado mal cancel cancela abort undo
tomorrow tonight yesterday afterwards afterward eventually someday sometime soon later tmrw tmr
ayer anoche después despues luego antes mañana manana pronto
why whoever whatever porqué porque qué que quién quien cuándo cuando cómo como dónde donde
except unless instead otherwise sino salvo excepto aunque although though however but pero
twice thrice again twice-over dos veces
sideways sidewise clockwise anticlockwise counterclockwise widdershins diagonal diagonally upside upright
vertical vertically horizontal horizontally parallel perpendicular rotate rotated turn turned flip flipped
diagonalmente vertical horizontal girado gira voltea volteado boca abajo arriba abajo
upstairs downstairs outside inside underneath beneath behind beyond
fuera dentro debajo detrás encima
""".split()) | frozenset(fold(w) for p in _RETRACTION_PHRASES for w in p.split())


def retracts(tokens: list[str]) -> bool:
    """Whether a clause of `tokens` (set apart by punctuation) is only a retraction ("…, jk")."""
    for clause in _clauses(tokens):
        words = [t for t in clause if is_word(t)]
        i = 0
        while words and i < len(words):
            k = match_at(words, i, _RETRACTION_INDEX)
            if not k:
                break
            i += k
        if words and i == len(words):
            return True
    return False


# words that refer back to a thing already named: "Red, put it on the shelf" may name the thing ("the
# red one"), not the robot, so an unknown first word before one is not dropped
_BACK = frozenset("it them lo los la las le les".split())
_CLITIC_ENDS = ("lo", "los", "la", "las", "le", "les")


def _refers_back(words: list[str]) -> bool:
    return any(fold(w) in _BACK or (len(w) > 4 and fold(w).endswith(_CLITIC_ENDS) and w.islower())
               for w in words)


def unknown_edge_clauses(tokens: list[str], meaningless: Callable[[str], bool]) -> list[str]:
    """`tokens` without a first clause that is one capitalised word fbcli does not know and that says
    nothing by itself (`meaningless(word)`, none of SAYS_SOMETHING): a name or a vocative ("Robbie, a
    bit more to the left"), only set apart by punctuation, only when the rest does not refer back
    ("it", «lo»: "Red, put it on the shelf" may name the thing). A clause at the end is never dropped
    ("…, jk", "…, halfway", «…, mentira» may take back or change the request). For an exact parse
    only; the caller still has to parse what is left."""
    cl = _clauses(tokens)
    if len(cl) < 2:
        return tokens
    words = [t for t in cl[0] if is_word(t)]
    rest = [t for c in cl[1:] for t in c if is_word(t)]
    if len(words) != 1 or is_word(cl[0][-1]) or not rest:
        return tokens
    w = words[0]
    if not (w.isalpha() and w[:1].isupper() and fold(w) not in SAYS_SOMETHING
            and not fold(w).endswith(("ly", "mente")) and meaningless(w)) or _refers_back(rest):
        return tokens
    return [t for c in cl[1:] for t in c]
