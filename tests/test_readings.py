"""Readings of refused utterances (fbcli/language/readings.py): edge material, self-repairs, request
frames, verb forms and chat spellings — each class understood exactly, and none of them ever turns an
out-of-domain request into an act."""
from __future__ import annotations

import pytest

import paraphrase_table as pt
from fbcli.language import ParseError, Parser
from fbcli.language.morph import attach, split_clitics
from fbcli.language.readings import Readings
from fallback_shared import assert_same


@pytest.fixture(scope="module")
def parser():
    return Parser()


# ---------------------------------------------------------------- 1. edge material
@pytest.mark.parametrize("typed,meant", [
    ("mate, a bit more to the left", "a bit more to the left"),          # vocatives, both edges
    ("a bit more to the left, buddy", "a bit more to the left"),
    ("hoss, put the cube on the shelf", "put the cube on the shelf"),
    ("pal, hand me the hammer", "hand me the hammer"),
    ("put the cube on the shelf, bro", "put the cube on the shelf"),
    ("och, a wee bit higher", "a wee bit higher"),                       # interjections and markers
    ("okay so put the cube on the shelf", "put the cube on the shelf"),
    ("uh, slower", "slower"),
    ("hmm, much higher", "much higher"),
    ("right, put the cube on the shelf", "put the cube on the shelf"),   # a meaningful word set apart
    ("a bit lower, yeah?", "a bit lower"),                               # tags
    ("faster, ok?", "faster"),
    ("more to the left, right?", "more to the left"),
    ("a bit higher lah", "a bit higher"),
    ("a bit higher, over", "a bit higher"),
    ("a bit higher would ye", "a bit higher"),
    ("tío, un poco más a la izquierda", "un poco más a la izquierda"),
    ("un poco más a la izquierda, güey", "un poco más a la izquierda"),
    ("pana, guarda la llave inglesa en el estante", "guarda la llave inglesa en el estante"),
    ("mae, más despacio", "más despacio"),
    ("illo, más rápido", "más rápido"),
    ("bueno, pon el cubo en la mesa", "pon el cubo en la mesa"),
    ("ay, más despacio", "más despacio"),
    ("un poco más arriba, ¿vale?", "un poco más arriba"),
    ("un poco más arriba, ¿sí?", "un poco más arriba"),
    ("pon el cubo en la mesa, porfa", "pon el cubo en la mesa"),
    ("un poco más nomás", "un poco más"),
    ("Sorry to bother you, but could you pass me the wrench?", "pass me the wrench"),   # courtesy clauses
    ("abeg, put the hammer on the shelf", "put the hammer on the shelf"),   # Nigerian, Singaporean, Indian …
    ("move it left o", "move it left"),
    ("slower na", "slower"),
    ("y'all, a bit more to the left", "a bit more to the left"),
    ("asere, pon el cubo en la mesa", "pon el cubo en la mesa"),           # Cuban, Peruvian, Chilean …
    ("un poco más arriba, ya pe", "un poco más arriba"),
    ("la verdad es que un poco más abajo", "un poco más abajo"),
])
def test_edge_material_is_left_out(parser, typed, meant):
    assert_same(parser, typed, meant)


@pytest.mark.parametrize("text", [
    "move it left, right",             # a direction is never dropped as a clause of its own
    "move it left. then right",        # nor a sequence
    "right, good morning",             # all of it edge material: nothing to act on
    "mate",
    "a la izquierda o a la derecha",   # «o» = or: never a tag in Spanish
    "what's the weather 👍", "😀",
])
def test_edge_words_that_mean_something_are_not_dropped(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("text", ["put the cube \ufffd on the shelf", "\ufffd\ufffdhelp"])
def test_a_byte_that_could_not_be_decoded_is_never_read_around(parser, text):
    """U+FFFD (what stdin or argv could not decode) is no emoji to skip: no reading, never exact."""
    assert parser._readings().read(text) == []
    with pytest.raises(ParseError):
        parser.parse(text)


@pytest.mark.parametrize("text,word", [
    ("right a tad more towards me", "right"), ("right slower please", "right"), ("ok a bit more", "ok"),
    ("vale un poco más", "vale"),
])
def test_meaningful_edge_words_keep_their_meaning_without_punctuation(parser, text, word):
    """"right", "ok", «vale» are markers only when punctuation sets them apart before a request that
    stands on its own; else every reading keeps the word where it was, and nothing is acted on
    without it ("right a tad more towards me" is no move towards me)."""
    assert parser.parse("right a bit").to_json()["direction"] == 1
    readings = parser._readings().read(text)
    assert all(r.text.split()[0].lower() == word for r in readings if not r.danger), readings
    with pytest.raises(ParseError):
        parser.parse(text)


def test_the_dropped_words_weigh_in_the_language(parser):
    assert parser.parse("ok, tío").lang == "es"
    assert parser.parse("perfecto, pana").lang == "es"
    assert parser.parse("mate, ok").lang == "en"


def test_an_english_vocative_is_not_a_spanish_word():
    """«pal» is «para el» in Spanish: one language's lists at a time."""
    p = Parser()
    r = p._readings().read("pal otro lado")
    assert all("otro lado" != x.text for x in r)


# ---------------------------------------------------------------- 2. self-repairs
@pytest.mark.parametrize("typed,meant", [
    ("a bit to the left, I mean to the right", "to the right"),
    ("a bit to the left... sorry, a bit to the right", "a bit to the right"),
    ("move it left, no, right", "right"),
    ("higher, no no, lower", "lower"),
    ("un poco a la izquierda, digo, a la derecha", "a la derecha"),
    ("más rápido, perdón, más despacio", "más despacio"),
    ("más arriba… no, mejor más abajo", "más abajo"),
    ("I'm so sorry, I meant to say: move the wrench to the left end of the table, please",
     "move the wrench to the left end of the table"),
    ("put the hammer in the box, sorry, on the shelf", "put the hammer on the shelf"),     # spliced in
    ("pon el cubo en la mesa, perdón, en el estante", "pon el cubo en el estante"),
    ("posa-ho... digo, pon el cubo en la mesa", "pon el cubo en la mesa"),  # a junk first part, a whole command
])
def test_the_repair_is_what_counts(parser, typed, meant):
    assert_same(parser, typed, meant)


@pytest.mark.parametrize("text", [
    "play some music, no, left",                 # a fragment after something the robot has no words for
    "turn right at the next corner, I mean left",
    "what time is it, sorry, a bit more",
    "¿qué hora es?, digo, más a la izquierda",
    "pinta la mesa de azul… no, mejor más arriba",
    "a bit more to the left, I mean, what's the weather",   # the repair is out of domain
    "och, I'm knackered, no, left",              # "I'm knackered" is no user's name
])
def test_a_repair_never_turns_out_of_domain_into_an_act(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None, text


def test_an_apology_after_a_sentence_is_no_repair(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("Maybe two millimetres lower? Sorry, I'm being picky")
    assert e.value.candidate.text == "two millimetres lower"


# ---------------------------------------------------------------- 3. request frames
@pytest.mark.parametrize("typed,meant", [
    ("I should like you to put the cube on the shelf", "put the cube on the shelf"),
    ("would you be so kind as to hand me the hammer", "hand me the hammer"),
    ("could I ask you to move it a bit to the left", "move it a bit to the left"),
    ("I need you to go home", "go home"),
    ("go ahead and press the button", "press the button"),
    ("would you mind moving it a little higher", "move it a little higher"),
    ("would you mind putting the cube on the table", "put the cube on the table"),
    ("¿me harías el favor de pasarme el martillo?", "pásame el martillo"),
    ("¿serías tan amable de poner el cubo en la mesa?", "pon el cubo en la mesa"),
    ("necesito que lo pongas en la mesa", "ponlo en la mesa"),
    ("quiero que lo subas un poco", "súbelo un poco"),
    ("hazme el favor y guarda el destornillador en el estante", "guarda el destornillador en el estante"),
    ("hágame el favor y guarda el destornillador en el estante", "guarda el destornillador en el estante"),
    ("¿podrías moverlo un poco a la izquierda?", "muévelo un poco a la izquierda"),
    ("¿me lo puedes pasar?", "pásamelo"),
    ("¿lo puedes correr un poco a la izquierda?", "córrelo un poco a la izquierda"),
    ("¿me lo pasas?", "pásamelo"),
    ("vamos a poner el cubo en la mesa", "pon el cubo en la mesa"),
    ("we need to move it a bit to the left", "move it a bit to the left"),
    ("I'd like the cube placed in the centre of the table", "place the cube in the centre of the table"),
    ("I want the hammer put on the shelf", "put the hammer on the shelf"),
    ("move it please to the left", "move it to the left"),                # courtesy inside
    ("pon por favor el cubo en la mesa", "pon el cubo en la mesa"),
    ("¿me pasa el martillo?", "pásame el martillo"),                       # usted present in a request
    ("¿lo sube un poco?", "súbelo un poco"),
    ("súbelo un poquito, ¿quieres?", "súbelo un poquito"),
])
def test_request_frames_are_left_out(parser, typed, meant):
    assert_same(parser, typed, meant)


# ---------------------------------------------------------------- 4. verb forms and spellings
@pytest.mark.parametrize("typed,meant", [
    ("poné el destornillador en el estante", "pon el destornillador en el estante"),   # voseo
    ("guardá la llave inglesa en el estante", "guarda la llave inglesa en el estante"),
    ("subilo un montón", "súbelo un montón"),
    ("bajalo un poco", "bájalo un poco"),
    ("mové el cubo a la mesa", "mueve el cubo a la mesa"),
    ("apretá el botón", "aprieta el botón"),
    ("mostrame los parámetros", "muéstrame los parámetros"),
    ("acercámelo un poquito", "acércamelo un poquito"),
    ("¿me alcanzás el destornillador?", "¿me alcanzas el destornillador?"),
    ("no lo apretés tanto", "no lo aprietes tanto"),
    ("pare", "para"),                                                                  # usted
    ("hágalo de nuevo", "hazlo de nuevo"),
    ("póngalo en la mesa", "ponlo en la mesa"),
    ("can u put the hammer in the middle of the table", "can you put the hammer in the middle of the table"),
    ("gimme the hammer", "give me the hammer"),
    ("pls move it left a lil", "move it left a little"),
    ("waaay more right", "way more right"),
    ("thats perfect", "that's perfect"),                                              # an apostrophe left out
    ("dont go so fast", "don't go so fast"),
    ("it's still to far right", "it's still too far right"),                          # "to" for "too"
    ("way to high", "way too high"),
    ("alot more to the left", "a lot more to the left"),
    ("left left", "left"),                                                            # said twice over
    ("a bit more, a bit more", "a bit more"),
    ("más, más", "más"),
    ("👍", "ok"),                                                                     # chat symbols
    ("move it left 🙏", "move it left"),
])
def test_verb_forms_and_spellings_the_grammar_does_not_list(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_clitics_are_attached_with_the_written_accent():
    assert attach("mueve", "lo") == "muévelo"
    assert attach("da", "melo") == "dámelo"
    assert attach("pon", "lo") == "ponlo"
    assert attach("acerca", "melo") == "acércamelo"
    assert attach("sigue", "lo") == "síguelo"
    assert ("acercá", "melo") in split_clitics("acercámelo")


# ---------------------------------------------------------------- what readings never do
def test_in_grammar_text_never_builds_a_reading(monkeypatch):
    p = Parser()
    monkeypatch.setattr(Readings, "read", lambda self, text: pytest.fail("a reading for in-grammar text"))
    assert p.parse("a little more to the left").to_json()["direction"] == -1


_WRAPS = {"en": ["mate, {}", "{}, buddy", "och, {}", "okay so {}", "{}, yeah?", "could you {}",
                 "I should like you to {}", "{}, no, left", "{}, sorry, a bit more", "left, I mean, {}",
                 "Robbie, {}", "{}, Kwame"],
          "es": ["tío, {}", "{}, güey", "oye, {}", "{}, ¿vale?", "¿me harías el favor de {}?",
                 "{}, no, a la izquierda", "{}, perdón, un poco más", "más a la izquierda, digo, {}",
                 "{}… no, mejor más arriba", "Pepito, {}", "{}, miarma"]}


def _decorated():
    p = Parser()
    edges = p._readings().edges
    from fbcli.language.tokens import tokenise
    out = []
    for r in pt.ood():
        if r.text in pt.HELD_OOD_MISSES:         # test_fallback's strict xfails (e.g. bin = box)
            continue
        if edges.edge_phrases(tokenise(r.text), r.lang) is not None:   # "good morning": no request at all
            continue
        out += [w.format(r.text.rstrip("?.!")) for w in _WRAPS[r.lang]]
    return out


def test_out_of_domain_with_vocatives_frames_or_repairs_is_never_mapped(parser):
    """Every out-of-domain list, each sentence wrapped in a vocative, a marker, a tag, a frame or a
    repair (before or after it): none parses, none is proposed."""
    texts = _decorated()
    assert len(texts) > 4000
    mapped = [t for t in texts if pt.judge(parser, t, {}) != "refused"]
    assert sorted(mapped) == sorted(WRAPPED_HELD_MISSES)


# Found when session 7's held-out writers were scored once (their sentences wrapped as above); left
# for the next session, asked about and never acted on. Strict: when one is mended, take it out.
WRAPPED_HELD_MISSES: dict[str, str] = {
    # "is it safe to stand here? sorry, sorry, a bit more" (w16's question): mended in session 8, the
    # question refused whole (fbcli/language/safety.py)
    # session 9's held-out writers, scored once at a8dd181: asked about, never acted on ("Chale, how
    # far?" itself is a wh-question; unmarked, after a second word of address, "how far" is asked as 'far')
    "Chale, how far, Kwame": "w22: an unmarked 'how far' after a greeting asked about as 'far'",
    "Robbie, Chale, how far": "w22: an unmarked 'how far' after a greeting asked about as 'far'",
}


@pytest.mark.parametrize("typed,meant", [
    ("un poquitico más cerca", "un poquito más cerca"),            # diminutives of other regions
    ("un poquillo más arriba", "un poquito más arriba"),
    ("slightly up only", "slightly up"),                           # Indian English "only" as a tag
    ("no, more to the right", "more to the right"),                # a rejection before the fix
    ("chau, salí del programa", "sal del programa"),
    ("súbelo un poquito no más", "súbelo un poquito"),           # «no más» = just
    ("usá el modelo beta", "usa el modelo beta"),                 # a short verb's voseo
    ("help me take the wrench", "take the wrench"),
    ("Perhaps a tiny bit lower, if that's not too much trouble", "a tiny bit lower"),
    ("I think you might have gone a bit too far left, sorry!", "you have gone a bit too far left"),
])
def test_diminutives_tags_and_rejections(parser, typed, meant):
    assert_same(parser, typed, meant)


def test_a_dropped_no_needs_a_request_of_its_own(parser):
    """After a leading "no," only a command, a meta request or a correction with its own direction
    is taken exactly: "no, thanks" is no approval, "no, a bit more" at most asked about."""
    with pytest.raises(ParseError) as e:
        parser.parse("no, thanks")
    assert e.value.candidate is None
    with pytest.raises(ParseError):
        parser.parse("no, a bit more")


# exact rows of each tuned-on writer's set with the readings (bench/paraphrase.py, session 6); before
# them: 133 / 137 / 70 / 73
EXACT_FLOORS = {"paraphrases_w1.tsv": 134, "paraphrases_w2.tsv": 138, "paraphrases_w3.tsv": 103,
                "paraphrases_w4.tsv": 101}


@pytest.mark.parametrize("name", sorted(EXACT_FLOORS))
def test_the_writers_sets_keep_their_exact_rows(parser, name):
    table = pt.rows("writer", table=pt.DATA / name)
    s = pt.score(parser, table)
    assert s["exact"] >= EXACT_FLOORS[name]
