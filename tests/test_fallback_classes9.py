"""Session 9's fallback classes (issue 20): each a class of how people talk, in both languages where it
exists in both, pinned with examples that are not the writers' rows, and each with out-of-domain probes
in the same shape that must stay refused. Everything here is only ever asked about, never acted on."""
from __future__ import annotations

import pytest

from fbcli.language import ParseError, Parser


@pytest.fixture(scope="module")
def parser():
    return Parser()


def _asked(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    return e.value.candidate


ASKED = [
    # Swahili, Hindi / Urdu and Tagalog words of amount and manner in the Englishes that use them
    ("nudge it right kidogo", {"axis": "x", "direction": 1, "level": 2}),
    ("polepole please", {"axis": "speed", "direction": -1}),
    ("haraka haraka", {"axis": "speed", "direction": 1, "level": 4}),
    ("thoda sa left", {"axis": "x", "direction": -1, "level": 2}),
    ("konti pa", {"elliptical": True, "level": 2}),
    # Pidgin: the perfect ("e don do"), "dey" + a verb, serial verbs, "add small"
    ("e don reach", {"kind": "approval"}),
    ("you dey press am too much", {"axis": "force", "direction": -1}),
    ("take the wrench go put am on the table", {"task": "store", "object": "wrench"}),
    ("bring the pliers come", {"task": "give", "object": "pliers"}),
    ("add am small", {"elliptical": True, "level": 2}),
    # a posture or progressive verb in a complaint, both languages
    ("it's looking too far left", {"axis": "x", "direction": 1}),
    ("you're being too quick", {"axis": "speed", "direction": -1}),
    ("se ve demasiado alto", {"axis": "z", "direction": -1}),
    ("you're gripping it too much", {"axis": "force", "direction": -1}),
    ("lo tienes demasiado apretado", {"axis": "force", "direction": -1}),
    # "in": toward the speaker after a verb that brings, away in «más adentro»
    ("reel it in", {"axis": "y", "direction": -1}),
    ("más adentro", {"axis": "y", "direction": 1}),
    # a very small amount; regional amount words before «más»
    ("a really small bit to the left", {"axis": "x", "direction": -1, "level": 1}),
    ("burrada más rápido", {"axis": "speed", "direction": 1, "level": 4}),
    ("una miajita a la izquierda", {"axis": "x", "direction": -1, "level": 1}),
    # request frames: usted's, and "assist me to" / "help me to"
    ("kindly assist me to put the cube in the box", {"task": "store", "object": "cube"}),
    ("¿me hace el favor de guardar el cubo en la caja?", {"task": "store", "object": "cube"}),
    # a purpose after the request
    ("hand me the hammer so I can fix it", {"task": "give", "object": "hammer"}),
    ("dame el martillo, que lo necesito", {"task": "give", "object": "hammer"}),
    # a tool named alone: hand it over
    ("pliers, please", {"task": "give", "object": "pliers"}),
    ("las tenazas, porfa", {"task": "give", "object": "pliers"}),
    # a give with where to hand it
    ("dame las tenazas ahí", {"task": "give", "object": "pliers"}),
    ("give me the cube there", {"task": "give", "object": "cube"}),
    # the arm sent home; again from the top
    ("send it back home", {"task": "home"}),
    ("llévalo a casa", {"task": "home"}),
    ("do it from the top", {"action": "repeat"}),
    ("repítelo desde el principio", {"action": "repeat"}),
    # easing the grip
    ("let up on the pressure a little", {"axis": "force", "direction": -1, "level": 2}),
    # the other way and a hedge said apart, where the grammar has the hedged reverse (Spanish)
    ("un pelín para el otro lado", {"reverse": True, "level": 1}),
    ("al revés, un poco", {"reverse": True, "level": 2}),
    # from w20-w21's classes: "yet", "come to me", "keep coming", nautical words, usted's, «no … tanto»
    ("yet a bit to the left", {"axis": "x", "direction": -1, "level": 2}),
    ("come over to me a bit", {"axis": "y", "direction": -1}),
    ("keep it coming", {"elliptical": True, "level": 3}),
    ("avast there", {"action": "stop"}),
    ("belay that order", {"action": "undo"}),
    ("no lo estrujes tanto", {"axis": "force", "direction": -1, "level": 2}),
    ("no corra tanto", {"axis": "speed", "direction": -1, "level": 2}),
    ("tráigame el cubo, se lo ruego", {"task": "give", "object": "cube"}),
    ("put the hammer at the bottom of the table", {"task": "store", "object": "hammer"}),
    ("esatto", {"kind": "approval"}),
    # glued Spanish
    ("un poco mas enla caja", None),
]


@pytest.mark.parametrize("text,expected", [a for a in ASKED if a[1] is not None], ids=[a[0] for a in ASKED if a[1]])
def test_class_is_asked_never_acted_on(parser, text, expected):
    """Asked about (the fallback's), or read exactly where the grammar reads the class itself now (the
    grammar's own session-9 work, e.g. "it's looking too far left"): either way with the class's meaning."""
    try:
        got = parser.parse(text).to_json()
    except ParseError as e:
        c = e.candidate
        assert c is not None, text
        got = c.intent.to_json()
        assert parser.parse_exact(c.text) == c.intent
    assert {k: got.get(k) for k in expected} == expected, (text, got)


def test_spanish_tool_named_alone_gets_its_article(parser):
    """When the fallback asks (the grammar reads some of these itself since session 9), the article is the noun's."""
    for text, asked in (("tenazas, porfa", "dame las tenazas"), ("llave inglesa, por favor", "dame la llave inglesa"),
                        ("alicates porfa", "dame los alicates")):
        try:
            assert parser.parse(text).to_json()["task"] == "give"
        except ParseError as e:
            assert e.candidate is not None and e.candidate.text == asked


def test_english_reverse_with_a_hedge_is_not_asked_at_another_level(parser):
    """The grammar has no English "the other way" with a hedge: asking "the other way" for "a bit the
    other way" would move by another amount than the user said, so nothing is asked."""
    for text in ("a bit the other way", "the other way a little", "a tiny bit in the other direction"):
        try:
            got = parser.parse(text).to_json()            # the grammar reads it itself since session 9
        except ParseError as e:
            got = e.candidate.intent.to_json() if e.candidate is not None else {"level": 1}
        assert got.get("level") in (1, 2), (text, got)


REFUSED = [
    "coffee, please", "the bill, please", "la cuenta, por favor", "un café, porfa", "the table please",
    "carry the kettle go put am on the stove", "bring the coffee come", "send the kids home",
    "send the email", "me hace el favor de pasarme la sal", "kindly assist me to book a flight",
    "help me to find my keys", "dame la sal ahí", "kidogo coffee", "it's sitting on the sofa",
    "you're being silly", "play music so I can dance", "the other team, a bit", "un poco el otro equipo",
    "pick up the kids so I can rest", "a very small bit of sugar", "se ve muy bonito", "lo tienes muy claro",
"sawa, call me later", "tráeme un café, que lo necesito",
]


@pytest.mark.parametrize("text", REFUSED)
def test_same_shapes_out_of_domain_stay_refused(parser, text):
    assert _asked(parser, text) is None, text
