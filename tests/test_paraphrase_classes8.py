"""Session 8's general classes of how people talk (docs/language.md, "Session 8"): each understood
exactly in both languages, each with the forms that must not change; a test here fails when its
class breaks."""
from __future__ import annotations

import pytest

from fbcli.language import ParseError, Parser
from fbcli.language.agreement import agreed, clauses
from fbcli.language.intent import Correction


@pytest.fixture(scope="module")
def parser():
    return Parser()


def _same(parser, typed, meant):
    """`typed` parses exactly, to what the in-grammar `meant` means (its lang included)."""
    assert parser.parse(typed) == parser.parse_exact(meant), typed


def _not_acted(parser, text):
    with pytest.raises(ParseError):
        parser.parse(text)


# ---------------------------------------------------------------- a correction said twice (agreement.py)
@pytest.mark.parametrize("typed,meant", [
    ("too fast, slower", "slower"), ("too high, bring it down", "lower"), ("you're going too fast, slow down", "slower"),
    ("way too far from me, bring it nearer", "much closer"), ("lower, very very much lower", "very very much lower"),
    ("too slow, faster", "faster"), ("es demasiado rápido, más lento por favor", "más lento"),
    ("está muy alto, más abajo", "más abajo"), ("faster, a lot faster", "a lot faster"),
    ("not so hard, softer", "softer"), ("go easy on it, softer", "softer"),     # a turned form's level is no size
])
def test_a_complaint_and_its_remedy_are_one_correction(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("text", ["left, right", "a bit lower, a lot lower", "too fast, faster", "slower, higher",
                                  "más a la izquierda, más a la derecha", "too high, the other way"])
def test_clauses_that_disagree_are_not_acted_on(parser, text):
    _not_acted(parser, text)


def test_agreement_needs_every_clause_to_be_a_correction_with_a_direction():
    said = {"too fast": Correction("accuracy", "speed", -1, 3), "slower": Correction("accuracy", "speed", -1, 3),
            "ok": None, "more": Correction(None, None, None, 3, elliptical=True)}
    assert agreed("too fast, slower", said.get) == said["slower"]
    assert agreed("ok, slower", said.get) is None and agreed("more, slower", said.get) is None
    assert agreed("slower", said.get) is None                                  # one clause: nothing to agree
    assert clauses("too fast... slower!") == ["too fast", "slower"]


# ---------------------------------------------------------------- obligation before the request
@pytest.mark.parametrize("typed,meant", [
    ("it must go a bit more to the right", "a bit more to the right"), ("it has to go further back", "further back"),
    ("it ought to go a little lower", "a little lower"), ("you must move it to the left", "move it to the left"),
    ("you've got to go faster", "go faster"), ("you need to put the cube on the shelf", "put the cube on the shelf"),
    ("tienes que ir más despacio", "ir más despacio"), ("deberías ir más rápido", "ir más rápido"),
])
def test_obligation_is_the_request(parser, typed, meant):
    _same(parser, typed, meant)


# ---------------------------------------------------------------- complaints: «es …», "you've put it …", "already"
@pytest.mark.parametrize("typed,meant", [
    ("es demasiado rápido", "está demasiado rápido"), ("es muy lento", "está muy lento"),
    ("you've put it too far to the left", "too far to the left"), ("too far left already", "too far left"),
    ("it's too high already", "it's too high"), ("está muy bajo todavía", "está muy bajo"),
    ("se ha pasado usted hacia la izquierda", "te pasaste hacia la izquierda"),
])
def test_complaint_subjects_and_tails(parser, typed, meant):
    _same(parser, typed, meant)


# ---------------------------------------------------------------- «atrás», «arrímalo»
def test_atras_is_away_like_back(parser):
    assert parser.parse("un poco más atrás") == parser.parse_exact("un poco más al fondo")
    assert parser.parse("vuelve atrás").kind == "meta"                        # «vuelve atrás» is still undo


def test_arrimalo_alone_is_closer(parser):
    c = parser.parse("arrímalo un poquito")
    assert (c.axis, c.direction, c.level, c.elliptical) == ("y", -1, 1, False)
    assert parser.parse("arrímalo a la izquierda").axis == "x"                # a direction said wins
    assert parser.parse("muévelo un poquito").elliptical                     # other verbs stay elliptical


# ---------------------------------------------------------------- comparative standards, dialect elisions
@pytest.mark.parametrize("typed,meant", [
    ("much more to the left than that", "much more to the left"), ("a bit quicker than before", "a bit faster"),
    ("más rápido que antes", "más rápido"), ("put t'hammer on t'shelf", "put the hammer on the shelf"),
    ("put the cube at the left end o' the table", "put the cube at the left end of the table"),
    ("bit 'igher", "bit higher"), ("'elp", "help"), ("can tha put the cube on the shelf", "put the cube on the shelf"),
    ("a gnat's whisker to the right", "a tiny bit to the right"),
])
def test_standards_and_elisions(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("typed,asked", [
    ("about 5 mil further away", "about 5 mm further away"), ("three mil to the right", "three mm to the right"),
    ("move it left 5 mil", "move it left 5 mm")])
def test_a_mil_is_only_asked_about(parser, typed, asked):
    """A US machinist's mil is a thousandth of an inch: "mil" for mm is asked, never acted on."""
    with pytest.raises(ParseError) as e:
        parser.parse(typed)
    assert e.value.candidate is not None and e.value.candidate.text == asked


@pytest.mark.parametrize("text", ["mil gracias", "than that", "dos mil"])
def test_elision_classes_leave_the_rest_alone(parser, text):
    _not_acted(parser, text)


# ---------------------------------------------------------------- particles and interjections of varieties
@pytest.mark.parametrize("typed,meant", [
    ("move it a little bit to the left pa", "move it a little bit to the left"), ("wait stop muna", "wait stop"),
    ("a bit too far to the right ar", "a bit too far to the right"), ("just a tiny bit to the left lang", "a tiny bit to the left"),
    ("pass me the hammer, mun", "pass me the hammer"), ("a bit too low that is", "a bit too low"),
    ("put the wrench on the shelf, is it", "put the wrench on the shelf"), ("eish, a bit more to the left", "a bit more to the left"),
    ("yeah nah, bit more to the right", "bit more to the right"), ("pick up the cube first", "pick up the cube"),
    ("muchísimo más a la derecha, acho", "muchísimo más a la derecha"), ("poné na el martillo en el estante", "pon el martillo en el estante"),
    ("mové na un poco a la izquierda", "mueve un poco a la izquierda"), ("vaya usted más despacio", "más despacio"),
])
def test_particles_of_varieties_are_left_out(parser, typed, meant):
    _same(parser, typed, meant)


def test_yeah_nah_is_no_approval(parser):
    _not_acted(parser, "yeah nah")                   # a "no" alone: nothing to act on
    assert parser.parse("yeah nah, that's too far right").direction == -1


# ---------------------------------------------------------------- usted imperatives, formal frames
@pytest.mark.parametrize("typed,meant", [
    ("coloque el cubo en el extremo derecho de la mesa", "coloca el cubo en el extremo derecho de la mesa"),
    ("acérquelo un poco", "acércalo un poco"), ("deténgase, por favor", "detente"),
    ("tenga la bondad de poner el martillo en el centro de la mesa", "pon el martillo en el centro de la mesa"),
    ("colóquelo en el estante", "colócalo en el estante"),
])
def test_usted_forms_and_frames(parser, typed, meant):
    _same(parser, typed, meant)


# ---------------------------------------------------------------- approvals of varieties
@pytest.mark.parametrize("text", ["sweet as", "good as gold", "that's champion", "lush", "lekker", "sorted", "joya",
                                  "bárbaro", "chévere", "bacán", "impecable", "guay", "de lujo", "quedó bárbaro"])
def test_approvals_of_varieties(parser, text):
    assert parser.parse(text).kind == "approval"


# ---------------------------------------------------------------- one request, echoed or explained
@pytest.mark.parametrize("typed,meant", [
    ("pick up the cube. the CUBE.", "pick up the cube"), ("slightly to the right. slightly.", "slightly to the right"),
    ("stop. just stop.", "stop"), ("um, press the button? the button", "press the button"),
    ("put the hammer on the left side of the table. the LEFT side", "put the hammer on the left side of the table"),
    ("más rápido, que no tenemos todo el día", "más rápido"),
    ("mucho más, hijo, mucho más", "mucho más"),
])
def test_a_request_echoed_or_explained_is_that_request(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("text", ["put it on the shelf. the table.", "more to the left. not left",
                                  "ease off, you're gonna crush it",     # the reason says what to ease: asked
                                  "och, I'm knackered", "move it left. right",
                                  # session 8 review: a negation, a take-back or a harm is no explanation
                                  "coge el cubo, que no lo cojas", "muévelo a la izquierda, ya no",
                                  "muévelo a la izquierda, que no", "muévelo a la izquierda, que no es necesario",
                                  "move it left, my mistake", "move it left, it was a prank",
                                  "move it left, it's unnecessary", "muévelo a la izquierda, me equivoqué",
                                  "grip it harder, it's crushing", "grip it less, it's slipping",
                                  "grip it harder, it's slipping"])   # a harm word: at most asked
def test_an_echo_or_a_reason_that_says_more_is_not_acted_on(parser, text):
    _not_acted(parser, text)


# ---------------------------------------------------------------- two requests: refused, with what to say
@pytest.mark.parametrize("text,first,second", [
    ("put it on the shelf, but slowly", "put it on the shelf", "slowly"),
    ("move it left and up", "move it left", "up"),
    ("pon el cubo en la mesa, pero despacio", "pon el cubo en la mesa", "despacio"),
])
def test_two_requests_are_refused_saying_how_to_ask(parser, text, first, second):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None                  # a yes would do half of it
    assert f"'{first}'" in e.value.message_en and f"'{second}'" in e.value.message_en
    assert f"«{first}»" in e.value.message_es


def test_one_request_joined_to_itself_is_not_two(parser):
    with pytest.raises(ParseError) as e:
        parser.parse("más y más a la izquierda")
    assert "dos cosas" not in e.value.message_es


# ---------------------------------------------------------------- signed axes, read exactly
@pytest.mark.parametrize("typed,meant", [
    ("+x 2 cm", "to the right 2 cm"), ("x minus", "to the left"), ("jog +x", "jog to the right"),
    ("nudge +y", "nudge further"), ("minus y, just a touch", "closer just a touch"), ("x+ a bit", "to the right a bit"),
    ("eje z positivo", "arriba"), ("en el eje x negativo", "a la izquierda"), ("z negativo un poquito", "abajo un poquito"),
])
def test_signed_axes_are_read_in_the_world_frame(parser, typed, meant):
    _same(parser, typed, meant)


@pytest.mark.parametrize("text", ["move along the x-axis", "x is a variable", "z is way too high"])
def test_an_axis_without_a_sign_is_not_read(parser, text):
    _not_acted(parser, text)


# ---------------------------------------------------------------- conventions: the writers' majority
@pytest.mark.parametrize("text,level", [("a wee bit more", 2), ("un toque más", 2), ("un cachito más", 1),
                                        ("una miaja más", 2), ("a touch more", 1), ("a tad more", 1),
                                        ("slightly more", 2), ("te pasaste un toque", 2)])
def test_hedge_levels_follow_the_writers_majority(parser, text, level):
    assert parser.parse(text).level == level
