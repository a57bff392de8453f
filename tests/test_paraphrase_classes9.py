"""Session 9's classes (docs/language.md, "Session 9"): each read exactly in both languages where the
kind exists in both, each with the forms that must not change; a test here fails when its class breaks."""
from __future__ import annotations

import itertools

import pytest

from fbcli.language import ParseError, Parser
from test_paraphrase_classes8 import _same, parser  # noqa: F401 (the module's parser fixture)


# ---------------------------------------------------------------- direction safety: complaints
# A complaint about slowness asks for more speed: "so slow" is faster, never slower. Every complaint
# form below (a subject or none, an intensifier, a plain adjective of speed, force or position) is
# either read as the opposite of its adjective or not acted on and not asked in the adjective's own
# direction. ("so close" / «qué cerca» are left out: "nearly there" as much as "too close".)
_EN_SUBJECTS = ["", "it's ", "you're ", "that's ", "it is ", "you are ", "this is ", "you're going ",
                "you're moving ", "it's still ", "ugh, it's ", "man, you're "]
_EN_INTENSIFIERS = ["so ", "too ", "very ", "way too ", "a bit too ", "really ", "super ", "much too "]
_EN_WORDS = {"slow": ("speed", -1), "slowly": ("speed", -1), "fast": ("speed", 1), "quick": ("speed", 1),
             "high": ("z", 1), "low": ("z", -1), "hard": ("force", 1), "rough": ("force", 1),
             "strong": ("force", 1), "tight": ("force", 1), "gentle": ("force", -1), "soft": ("force", -1),
             "far left": ("x", -1), "far right": ("x", 1), "far": ("y", 1), "far away": ("y", 1)}
_ES_SUBJECTS = ["", "está ", "vas ", "es ", "va ", "estás yendo ", "lo tienes ", "oye, está ", "uf, vas "]
_ES_INTENSIFIERS = ["muy ", "tan ", "demasiado ", "un poco ", "super ", "bien "]
_ES_WORDS = {"lento": ("speed", -1), "despacio": ("speed", -1), "rápido": ("speed", 1), "alto": ("z", 1),
             "bajo": ("z", -1), "fuerte": ("force", 1), "duro": ("force", 1), "lejos": ("y", 1),
             "a la izquierda": ("x", -1), "a la derecha": ("x", 1), "suave": ("force", -1)}


def _complaints():
    for s, i, (w, d) in itertools.product(_EN_SUBJECTS, _EN_INTENSIFIERS, _EN_WORDS.items()):
        if s or i not in ("very ", "really ", "super "):        # bare "very slow" may say how to go
            yield s + i + w, d
            yield s + i + w + "!", d
    for s, i, (w, d) in itertools.product(_ES_SUBJECTS, _ES_INTENSIFIERS, _ES_WORDS.items()):
        if s or (i not in ("super ", "bien ", "un poco ") and w not in ("despacio", "suave")):
            yield s + i + w, d
            yield "¡" + s + i + w + "!", d
    for w, d in _ES_WORDS.items():
        yield "qué " + w, d
        yield "¡qué " + w + "!", d


def _direction(parser, text):
    """(how, axis, sign) of what `text` is read or asked as; None when refused."""
    try:
        got, how = parser.parse(text), "exact"
    except ParseError as e:
        if e.candidate is None:
            return None
        got, how = e.candidate.intent, "asked"
    return how, got.axis, got.direction


def test_no_complaint_is_read_or_asked_in_its_own_direction(parser):
    wrong = [(t, r) for t, (axis, sign) in _complaints()
             if (r := _direction(parser, t)) is not None and r[1:] == (axis, sign)]
    assert wrong == []


@pytest.mark.parametrize("typed,meant", [
    ("so slow", "faster"), ("it's so slow", "faster"), ("it's so slow!", "faster"), ("you're so slow", "faster"),
    ("this is so slow", "faster"), ("you're moving so slowly", "faster"), ("it's very slow", "faster"),
    ("so fast", "slower"), ("so hard", "softer"), ("you're pressing so hard", "softer"), ("so high", "lower"),
    ("it's so far left", "too far left"), ("it's really fast", "slower"),
    ("qué lento", "más rápido"), ("¡qué lento vas!", "más rápido"), ("es tan lento", "más rápido"),
    ("vas tan lento", "más rápido"), ("está tan alto", "más abajo"), ("va muy rápido", "más despacio"),
    ("lo tienes muy alto", "más abajo"),
])
def test_a_complaint_with_so_very_tan_que_is_the_opposite(parser, typed, meant):
    got, want = parser.parse(typed), parser.parse_exact(meant)
    assert (got.axis, got.direction, got.lang) == (want.axis, want.direction, want.lang), typed


@pytest.mark.parametrize("typed,meant", [
    ("so, slower", "slower"), ("so put the cube on the shelf", "put the cube on the shelf"),
    ("so slow down", "slow down"), ("ok so move it left", "move it left"), ("not so slow", "not so slow"),
    ("not so fast", "not so fast"), ("no tan rápido", "no tan rápido"), ("muy alto", "muy alto"),
])
def test_a_discourse_so_and_the_negations_stay(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("text", ["ve muy despacio", "hazlo muy despacio", "muy despacio"])
def test_muy_with_an_adverb_after_a_verb_is_no_complaint(parser, text):
    """«ve muy despacio» says how to go (slower): never read as a complaint (faster)."""
    r = _direction(parser, text)
    assert r is None or r[0] == "asked" and r[1:] == ("speed", -1)


@pytest.mark.parametrize("text", ["why are you so slow?", "why you are so slow today?", "why is it so high",
                                  "how come it's so slow", "¿por qué vas tan lento?"])
def test_a_question_for_a_reason_is_neither_acted_on_nor_asked(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


def test_why_dont_you_is_a_suggestion(parser):
    _same(parser, "why don't you move it left", "move it left")


# ---------------------------------------------------------------- session 9's classes (w17-w19's misses)
@pytest.mark.parametrize("typed,meant", [
    # the other way, with a hedge: back at the hedge's level
    ("a bit the other way", "the other way a bit"), ("go the other way a little", "the other way a little"),
    ("para el otro lado, un poco", "un poco para el otro lado"),
    # an overshoot and its remedy: the remedy
    ("you've gone past it, the other way a bit", "the other way a bit"), ("you went past it", "you overshot it"),
    ("te pasaste, pa'l otro lado un chin", "para el otro lado un chin"), ("you overshot it, a bit lower", "a bit lower"),
    # complaint subjects: being, sitting, looking, seeming; «se ve», «parece», «queda»; "with it", "there"
    ("you're being too rough with it", "too hard"), ("you're squeezing it too hard", "too hard"),
    ("it's sitting too low", "too low"), ("it looks too high", "too high"), ("it seems a bit far left", "a bit too far left"),
    ("se ve muy alto", "está muy alto"), ("parece muy lento", "vas muy lento"), ("bit too far left there", "a bit too far left"),
    ("eso quedó muy a la izquierda", "quedó muy a la izquierda"),
    # directions and force words
    ("a little more to my left", "a little more to the left"), ("a smidge deeper", "a smidge lower"),
    ("más hondo", "más abajo"), ("no tan duro", "no tan fuerte"), ("apriétalo más duro", "apriétalo más fuerte"),
    ("firmer grip, please", "a firmer grip"), ("handle it with more care", "with more care"),
    ("ease off the grip a bit", "ease off on the grip a bit"), ("careful, a bit gentler with it", "a bit gentler"),
    ("a very small bit nearer", "a tiny bit nearer"), ("otro chin", "otro poquito"),
    # commands: a bare tool asked for, "there" pointing at it, pick then store, throw, send home
    ("screwdriver, please", "give me the screwdriver"), ("el destornillador, por favor", "dame el destornillador"),
    ("pass me the wrench there", "pass me the wrench"), ("dame la llave inglesa ahí", "dame la llave inglesa"),
    ("take the wrench and set it down at the far end of the table", "put the wrench at the far end of the table"),
    ("grab the cube and then put it on the shelf", "put the cube on the shelf"),
    ("could ya throw the hammer up on the shelf for me", "put the hammer on the shelf"),
    ("send the arm home", "go home"), ("head on back to the home position", "go back to the home position"),
    ("use el modelo beta", "usa el modelo beta"), ("tráemelo más pa'cá", "más para acá"),
    ("ahí déjalo", "vale"), ("that's bang on", "perfect"),
    # readings: usted frames, colloquial forms, run-together «a la», dropped s, Catalan diminutives, pidgin
    ("¿me hace el favor de guardar el destornillador en el estante?", "guarda el destornillador en el estante"),
    ("kindly assist me to store the screwdriver on the shelf", "store the screwdriver on the shelf"),
    ("apreta el botón", "aprieta el botón"), ("ves y mete el martillo en la estantería", "mete el martillo en la estantería"),
    ("un poquito mas ala derecha", "un poquito más a la derecha"), ("más lejo", "más lejos"),
    ("má pa' la derecha", "más para la derecha"), ("un poquet más a la derecha", "un poquito más a la derecha"),
    ("una miajica a la derecha", "un poquito a la derecha"), ("mogollón más hacia mí", "mucho más hacia mí"),
    ("put am on the shelf", "put it on the shelf"), ("press am harder", "press it harder"),
    ("lift it up small", "lift it up a little"), ("move am small small to the right", "move it a tiny bit to the right"),
    ("ugh, it's way too far to the right", "way too far to the right"), ("chuta, está muy a la izquierda", "está muy a la izquierda"),
    ("sasa put the spanner in the centre of the table", "put the spanner in the centre of the table"),
])
def test_session9_classes(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("typed,meant", [            # from w20-w21's misses, after the leave-out measure
    ("yet a little to the left", "still a little to the left"), ("still a little more", "a little more"),
    ("go down of 1.5 cm", "go down 1.5 cm"), ("perfect, grazie", "perfect, thanks"), ("ecco, that's it!", "that's it"),
    ("vas bien rápido", "vas muy rápido"), ("no le aceleres tanto", "no tan rápido"),
    ("no lo apachurres tanto", "no aprietes tanto"), ("apriétalo más recio", "apriétalo más fuerte"),
    ("jálalo pa'cá", "más para acá"), ("slew left a touch", "a touch to the left"), ("lower away", "lower"),
    ("keep coming", "keep going"), ("come to me a bit", "a bit closer"), ("all stop!", "stop"), ("avast", "stop"),
    ("belay that", "undo that"), ("more delicately", "more gently"), ("a bit softer on the grip", "a bit softer"),
    ("way too far over to the right", "way too far to the right"), ("very very slightly up", "a tiny bit up"),
    ("shove it further out", "further away"), ("haul it in closer", "closer"),
    ("can you land the cube in the middle of the table", "put the cube in the middle of the table"),
    ("entrégueme el martillo, si es tan amable", "dame el martillo"), ("reduzca la velocidad, se lo ruego", "reduce la velocidad"),
    ("deshaga la última corrección", "deshaz eso"), ("utilice el modelo beta", "usa el modelo beta"),
    ("considerablemente más abajo", "mucho más abajo"), ("you passed it, back a little", "the other way a little"),
    ("overshot, bring it back a touch", "the other way a touch"),
])
def test_session9_classes_from_w20_w21(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("text", [
    "throw it away", "throw the hammer",        # "throw" stores only with a place
    "the small cube", "I am hungry",            # "small", "am" only after a verb
    "too far left, the other way",              # a complaint and a turn: no remedy to take
    "¡ala, qué bien!",                          # «ala» the interjection is no «a la»
    "un poco más a la izquerda",                # a misspelling is asked, never read as a stem change
    "sing higher", "move it of course",
])
def test_session9_classes_leave_these_alone(parser, text):
    with pytest.raises(ParseError):
        parser.parse_exact(text)
    try:
        got = parser.parse(text)
    except ParseError:
        return
    assert got.kind == "approval" and text.startswith("¡ala"), text


# ---------------------------------------------------------------- copula questions and statements
@pytest.mark.parametrize("text", [
    "the hammer's on the shelf", "the cube is still in the box", "the pliers are on the table", "it's in the box",
    "my hammer was here", "the screwdriver's there?", "el martillo está en el estante", "el martillo esta en el estante",
    "the hammer's", "where's the cube's",
    "los alicates están en la mesa", "el cubo quedó en la caja", "¿el martillo sigue en la caja?",
])
def test_a_statement_of_where_something_is_is_neither_done_nor_asked(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("text,kind", [("it's too far left", "correction"), ("eso quedó muy a la izquierda", "correction"),
                                       ("put the hammer on the shelf", "command"), ("the hammer goes on the shelf", "command"),
                                       ("está muy alto", "correction"), ("¿está bien así?", "approval")])
def test_a_complaint_or_a_request_is_no_statement(parser, text, kind):
    assert parser.parse(text).kind == kind


def test_in_grammar_text_never_runs_the_copula_checks(monkeypatch):
    """The checks run only where the grammar refused (docs/benchmarks.md: the hot path pays nothing)."""
    import fbcli.language.parser as parser_module
    p = Parser()
    for name in ("copula_question", "copula_statement"):
        monkeypatch.setattr(parser_module, name, lambda text: pytest.fail(f"{name} on in-grammar text"))
    assert p.parse("a little more to the left").direction == -1
    assert p.parse("¿puedes poner el cubo en la caja?").task == "store"


# ---------------------------------------------------------------- wh-questions
# A question opening with a wh-word (after an optional interjection or name) asks for something no
# robot does: never acted on, never asked about ("What is the time right now?" was asked as 'right now',
# "Chale, how far?" as «che far»). "how about …" / "what about …" / «¿qué tal …?» suggest and stay.
@pytest.mark.parametrize("text", [
    "What is the time right now?", "what time is it?", "Chale, how far?", "Robbie, where is the hammer?",
    "how are you today?", "who made you?", "which one is the cube?", "when do we start?",
    "mate, what's the weather like right now?", "how high is the shelf?",
    "¿Qué hora es ahora?", "¿dónde está el martillo?", "oye, ¿cómo estás?", "¿cuándo empezamos?",
    "¿quién te hizo?", "¿cuál es el cubo?", "Robbie, ¿cuánto falta?",
])
def test_a_wh_question_is_neither_done_nor_asked(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("text", [
    "how about a bit more to the left?", "what about a little further left?", "¿qué tal un poco más a la izquierda?",
    "why not a bit more to the left?",
])
def test_a_suggesting_wh_opening_is_no_question(parser, text):
    from fbcli.language.safety import wh_question
    assert not wh_question(text)


# ---------------------------------------------------------------- an unknown verb of a request frame
# "can you VERB …" / «¿puedes VERB …?» with a verb fbcli does not know is never respelt into an
# approval or a stop ("can you cook jollof" was asked as 'can you cool'); a known verb still reads.
@pytest.mark.parametrize("text", [
    "Robbie, Please can you cook jollof for me", "could you cook the rice", "would you cook dinner",
    "can you cook jollof", "please cook me some rice", "¿puedes cocinar arroz?", "¿podrías cocinar algo?",
])
def test_an_unknown_request_verb_is_no_approval(parser, text):
    try:
        intent = parser.parse(text)
    except ParseError as e:
        intent = e.candidate.intent if e.candidate is not None else None
    assert intent is None or not (intent.kind == "approval" or getattr(intent, "action", None) == "stop")


@pytest.mark.parametrize("text,kind", [("can you stop", "meta"), ("cool", "approval"), ("could you move a bit left", "correction")])
def test_a_known_request_verb_still_reads(parser, text, kind):
    assert parser.parse(text).kind == kind


# ---------------------------------------------------------------- a temporal "right now" / "right away"
# "right now" / "right away" after no word of a move is a time, never the direction right (nor "away"):
# neither acted on as a move nor asked about as one; "to the right now" keeps its direction.
@pytest.mark.parametrize("text", [
    "right now", "right away", "do it right now please", "the time right now", "What is the time right now?",
    "I need it right away", "is the camera recording right now?",
])
def test_a_temporal_right_is_no_direction(parser, text):
    try:
        intent = parser.parse(text)
    except ParseError as e:
        intent = e.candidate.intent if e.candidate is not None else None
    assert intent is None or not (getattr(intent, "axis", None) == "x" or getattr(intent, "axis", None) == "y")


@pytest.mark.parametrize("text,direction", [("bit more to the right now, love", 1), ("it's a little too far to the right now", -1),
                                            ("a bit left right now", -1)])
def test_a_right_of_a_move_keeps_its_direction(parser, text, direction):
    assert parser.parse(text).direction == direction


# ---------------------------------------------------------------- a cut word in a mixed proposal
# An unknown word is never respelt into a word cut from it («che» from "chale") in a proposal that
# mixes that word's language with another's ("Chale, how far" was asked as «che far»).
@pytest.mark.parametrize("text", ["Chale, how far", "chale far", "chale, more left", "chale, so far so good"])
def test_a_cut_word_never_makes_a_mixed_proposal(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None or "che" not in e.value.candidate.text.split()
