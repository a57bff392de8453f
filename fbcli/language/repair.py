"""Self-repairs: "X, I mean Y", "X… sorry, Y", "X, no, Y", «X, digo, Y», «X, perdón, Y», «X… no,
mejor Y». The part after the last repair marker is what the speaker means; `split` returns both
parts, and readings.py decides whether the repair may stand on its own (a fragment such as "left"
after an X the robot has no words for is not taken).

Strong markers ("I mean", "quiero decir", "digo", "mejor dicho", "o sea", "scratch that") repair
wherever they stand; weak ones ("no", "sorry", "wait", "actually", «perdón», «mejor», «espera») only
right after punctuation ("left, no, right"), so "no tan rápido" or "sorry, could you …" are not
repairs. A run of markers ("no, no, I mean", «no, mejor», "no, um, wait") counts as one; a hesitation
("um", «este») is a marker only in such a run. `markers()` is the one marker list: the fallback's
clause reading (clauses.py) takes its words from it too.
"""
from __future__ import annotations

from dataclasses import dataclass

from fbcli.language.tokens import is_word, match_at, phrase_index

# The one list of self-repair markers, for the readings (here) and the fallback (clauses.py, through
# `markers()`): phrases separated by "|".
_STRONG = """i mean|i meant|i meant to say|i mean to say|what i meant was|what i mean is|
    i should say|i should have said|let me rephrase|make that|or rather|correction|
    quiero decir|quise decir|mejor dicho|o sea|digo|rectifico|corrijo|me equivoqué|me confundí|
    qué digo|miento|perdón quise decir"""
_WEAK = """no|no no|no no no|nope|nah|sorry|so sorry|i'm sorry|oops|whoops|my bad|wait|no wait|
    wait no|hang on|actually|actually no|no actually|rather|sorry no|no sorry|uh no|
    perdón|perdona|perdone|disculpa|disculpe|espera|espérate|mejor|no mejor|más bien|bueno no|ay no|
    uy|uy no|ay|no espera|no perdón|perdón no|mmm no|ups|instead"""
_HESITATIONS = "er|erm|um|umm|uh|uhm|eh|este|hmm|hm|mmm|ah|oh"   # markers only beside another one
_OPENINGS = "mejor|más bien|rather|actually|better|instead|digo"
_CONTRASTS = "but|pero|sino"
# strong markers that take back what was said when nothing follows them ("move it left, scratch
# that"): a retraction too (edges.py's retractions are its own list and these)
_TAKE_BACK = "scratch that|strike that|scrap that|borra eso|tacha eso|olvida eso"


def _phrases(block: str) -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(p.split()) for p in (x.strip() for x in block.replace("\n", " ").split("|")) if p)


@dataclass(frozen=True)
class Markers:
    """Self-repair markers (lower case word tuples). `strong` repair wherever they stand ("I mean",
    «o sea»); `weak` only set apart by punctuation ("left, no, right": not "no tan rápido");
    `hesitations` ("um", «este») only in a run with another marker ("no, um, wait"); `openings` lead
    the repair right after another marker or at a clause's start («no, mejor Y», "rather Y");
    `contrasts` ("but", «pero», «sino») put what follows them first (the fallback reads them);
    `take_back`, strong markers too, are retractions when nothing follows them (edges.py)."""

    strong: frozenset
    weak: frozenset
    hesitations: frozenset
    openings: frozenset
    contrasts: frozenset
    take_back: frozenset

    @property
    def words(self) -> frozenset[str]:
        """Every word of a strong or weak marker: a clause made only of them is a marker."""
        return frozenset(w for p in self.strong | self.weak for w in p)

    @property
    def pairs(self) -> frozenset[tuple[str, str]]:
        """The two-word strong and weak markers ("i mean", "no wait", «o sea», «más bien»)."""
        return frozenset(p for p in self.strong | self.weak if len(p) == 2)


_MARKERS = Markers(_phrases(_STRONG) | _phrases(_TAKE_BACK), _phrases(_WEAK), _phrases(_HESITATIONS),
                   _phrases(_OPENINGS), _phrases(_CONTRASTS), _phrases(_TAKE_BACK))


def markers() -> Markers:
    """The one list of self-repair markers (both languages), shared by readings.py and clauses.py."""
    return _MARKERS


def _index(phrases) -> dict[int, set[tuple[str, ...]]]:
    return phrase_index(" ".join(p) for p in phrases)


STRONG = _index(_MARKERS.strong)
WEAK = _index(_MARKERS.weak)
HESITATION = _index(_MARKERS.hesitations)
OPENING = _index(_MARKERS.openings)


@dataclass(frozen=True)
class Repair:
    before: list[str]     # what was said first (X)
    after: list[str]      # the repair (Y): what counts
    apology: bool = False  # only weak markers, after the end of a sentence ("…? Sorry, I'm being
                           # picky"): perhaps an afterthought, not a repair


def split(tokens: list[str]) -> Repair | None:
    """The last self-repair in `tokens`, or None. X and Y both hold a word; Y follows the marker run."""
    best = None
    i = 0
    n = len(tokens)
    while i < n:
        if not is_word(tokens[i]):
            i += 1
            continue
        after_mark = i == 0 or not is_word(tokens[i - 1])
        j = _markers(tokens, i, after_mark)
        if j > i:
            before, after = tokens[:i], tokens[j:]
            if any(is_word(t) for t in before) and any(is_word(t) for t in after):
                strong = any(match_at(tokens, m, STRONG) for m in range(i, j))
                best = Repair(before, after, not strong and before[-1] in (".", "?", "!", "..."))
            i = j
        else:
            i += 1
    return best


def _markers(tokens: list[str], i: int, after_mark: bool) -> int:
    """The index after the run of markers starting at tokens[i] (i itself: none), with the marks
    that close it. A weak marker needs a mark before and after it, except an opening one («mejor»,
    "rather") after another marker («no, mejor Y»)."""
    n, j, count = len(tokens), i, 0
    while True:
        m = j
        while count and m < n and not is_word(tokens[m]):
            m += 1
        if m >= n:
            break
        k = match_at(tokens, m, STRONG)
        if not k and (after_mark or count):
            k = match_at(tokens, m, WEAK) or (match_at(tokens, m, HESITATION) if count else 0)
            if k and m + k < n and is_word(tokens[m + k]) and not (count and match_at(tokens, m, OPENING) == k):
                k = 0
        if not k:
            break
        j, count = m + k, count + 1
    while count and j < n and not is_word(tokens[j]):
        j += 1
    return j
