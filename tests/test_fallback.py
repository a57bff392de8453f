"""The nearest-sentence fallback (fbcli/language/fallback.py) and the paraphrase tables it is judged on."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import paraphrase_table as pt
from fbcli.language import ParseError, Parser
from fbcli.language.fallback import decide
from fallback_shared import assert_asks, assert_asks_or_understands, offered

ROWS = pt.rows(table=pt.TABLE)          # session 3's table and its seeded held split


@pytest.fixture(scope="module")
def parser():
    return Parser()


@pytest.fixture(scope="module")
def scores(parser):
    return {"tune": pt.score(parser, pt.rows("tune")), "held": pt.score(parser, pt.rows("held")),
            "held_clean": pt.score(parser, pt.held_clean())}


def _ood(part=None):
    return [(r.lang, r.text) for r in pt.ood(part, source="out_of_domain.tsv")]


def test_tables_are_big_enough_bilingual_and_split_70_30():
    assert len(ROWS) >= 300
    langs = {r.lang for r in ROWS}
    assert langs == {"en", "es"} and min(sum(r.lang == x for r in ROWS) for x in langs) >= 120
    held = [r for r in ROWS if r.part == "held"]
    assert abs(len(held) / len(ROWS) - 0.30) < 0.01
    assert len({r.text for r in ROWS}) == len(ROWS)
    ood = _ood()
    assert all(sum(lang == x for lang, _ in ood) >= 50 for x in ("en", "es"))
    more = pt.rows(table=pt.DATA / "paraphrases_more.tsv")
    assert len(more) >= 300 and {r.part for r in more} == {"tune"}
    assert {r.text.lower() for r in more}.isdisjoint(r.text.lower() for r in ROWS if r.part == "tune")


def test_the_split_is_the_seeded_shuffle():
    import random
    idx = list(range(len(ROWS)))
    random.Random(2020).shuffle(idx)
    held = set(idx[:round(0.3 * len(ROWS))])
    assert [r.part for r in ROWS] == ["held" if i in held else "tune" for i in range(len(ROWS))]


def test_meaning_codes_expand_to_intent_json():
    assert pt.expand("x-2", "en") == {"kind": "correction", "feedback": "position", "axis": "x", "direction": -1,
                                      "level": 2, "amount": None, "elliptical": False, "lang": "en"}
    assert pt.expand("speed+3 10%", "es")["amount"] == {"value": 10, "unit": "%"}
    assert pt.expand("store - shelf", "en")["object"] is None
    assert pt.expand("meta:show program", "es") == {"kind": "meta", "action": "show", "arg": "program", "lang": "es"}


# The writers' sets tuned on (part "writer"), as measured after session 6's fallback rounds: exact, exact or
# right at the first ask, wrong exact (docs/language.md). Floors, not targets: a change that loses
# coverage on a writer's set fails here.
WRITER_FLOORS = {
    "paraphrases_fresh.tsv": (155, 153, 155, 0),
    "paraphrases_w1.tsv": (150, 139, 149, 1),    # its wrong row: "a wee bit" 1 (w6, w12: 2; session 8)
    "paraphrases_w2.tsv": (150, 138, 142, 3),    # w2's minority conventions: "again", «otra vez», "a touch" 2
    # w3 / w4: held out, scored once in session 5 (56b8201), then tuned on; their wrong rows are the
    # writers' own conventions ("a tad", «un toque», «un cachito», "again").
    "paraphrases_w3.tsv": (150, 118, 144, 1),
    "paraphrases_w4.tsv": (150, 112, 138, 2),
    # w5 / w6: held out, scored once in session 5 (39d41e2), tuned on in session 6 (floors at c2d772b)
    "paraphrases_w5.tsv": (150, 120, 141, 2),
    "paraphrases_w6.tsv": (150, 104, 146, 0),
    # w7 … w11: held out in session 6 (paraphrases_fresh_w7.tsv …), scored once at c2d772b, tuned on from
    # session 7; floors at 014906e, one row under its exact and first-ask counts. Session 7's fallback
    # (respellings and the clause classes, tests/test_fallback_respell.py) raised every first-ask floor
    # to one row under what it measured (w3-w11)
    "paraphrases_w7.tsv": (150, 88, 129, 2),     # its second wrong row: «pa'trá'» toward the operator (w7 alone;
    #                                             «atrás» / "back" away for the others, docs/language.md session 8)
    "paraphrases_w8.tsv": (150, 100, 137, 2),
    "paraphrases_w9.tsv": (150, 99, 141, 2),
    "paraphrases_w10.tsv": (150, 53, 140, 0),
    "paraphrases_w11.tsv": (150, 127, 144, 1),
    # w12 … w16: held out in session 7 (paraphrases_fresh_w12.tsv …), scored once at a16f8fe, tuned on from
    # session 8; floors at e70af71, one row under its exact and first-ask counts. Session 8's classes
    # (docs/language.md) raised every floor to one row under what they measured (wrong: as measured)
    "paraphrases_w12.tsv": (150, 129, 146, 0),   # session 8 review: its two "N mil" rows asked, not acted (a US mil is 1/1000 in)
    "paraphrases_w13.tsv": (150, 110, 142, 4),
    "paraphrases_w14.tsv": (150, 110, 144, 0),
    "paraphrases_w15.tsv": (150, 116, 141, 1),
    "paraphrases_w16.tsv": (150, 106, 136, 3),
    # w17 … w21: held out in session 8 (paraphrases_fresh_w17.tsv …), scored once at 3957ebe, tuned on from
    # session 9; floors at 6e7d7a7, one row under its exact and first-ask counts (wrong: as measured, all
    # convention disagreements: hedge levels one step off, "again" as the meta repeat)
    "paraphrases_w17.tsv": (150, 121, 136, 0),
    "paraphrases_w18.tsv": (150, 132, 144, 0),
    "paraphrases_w19.tsv": (150, 133, 145, 3),
    "paraphrases_w20.tsv": (150, 122, 140, 7),
    "paraphrases_w21.tsv": (150, 128, 141, 4),
}


@pytest.mark.parametrize("name", sorted(WRITER_FLOORS))
def test_writers_sets_keep_their_measured_rates(parser, name):
    n, exact, first_ask, wrong = WRITER_FLOORS[name]
    table = pt.rows("writer", table=pt.DATA / name)
    assert len(table) == n and {r.lang for r in table} == {"en", "es"}
    s = pt.score(parser, table)
    assert s["exact"] >= exact and s["exact"] + s["proposed"] >= first_ask and s["exact_wrong"] <= wrong


def test_every_tuned_on_writers_set_has_its_floors():
    assert set(pt.by_source("writer")) == set(WRITER_FLOORS)
    assert not set(pt.by_source("writer")) & {p.name for p in pt.held_tables()}


@pytest.mark.parametrize("path", pt.held_tables(), ids=[p.name for p in pt.held_tables()])
def test_held_out_sets_are_well_formed(parser, path):
    """A held-out writer's set dropped into tests/data (paraphrases_fresh_*.tsv): every row reads
    (lang en/es; JSON object labels with known Intent keys), and it is scored (never tuned on: the
    figures are reported by bench/paraphrase.py, not pinned)."""
    keys = {"kind", "task", "object", "destination", "feedback", "axis", "direction", "level", "amount",
            "elliptical", "action", "arg", "lang", "reverse"}
    table = pt.read(path)
    assert table
    for r in table:
        exp = r.expected
        assert isinstance(exp, dict) and set(exp) <= keys and exp.get("lang", r.lang) == r.lang, r
    assert pt.score(parser, table)["n"] == len(table)


def test_a_dropped_in_held_out_set_is_read_and_reported(tmp_path):
    """The lead drops a writer's files in as written (three and two columns): the tables read them as
    held out ("fresh") and bench/paraphrase.py reports each on its own line, with no code change."""
    import subprocess
    import sys
    from pathlib import Path
    (tmp_path / "paraphrases_fresh_zz.tsv").write_text(
        "# a writer's notes\nen\tmore to the left\t{\"kind\": \"correction\", \"axis\": \"x\", \"direction\": -1}\n"
        "es\tcoge el martillo\t{\"kind\": \"command\", \"task\": \"pick\", \"object\": \"hammer\"}\n",
        encoding="utf-8")
    (tmp_path / "out_of_domain_fresh_zz.tsv").write_text("en\topen the door\nes\tabre la puerta\n", encoding="utf-8")
    assert [r.part for r in pt.rows(data=tmp_path)] == ["fresh", "fresh"]
    assert [(r.text, r.part) for r in pt.ood(data=tmp_path)] == [("open the door", "fresh"), ("abre la puerta", "fresh")]
    root = Path(__file__).resolve().parent.parent
    out = subprocess.run([sys.executable, str(root / "bench" / "paraphrase.py"), "--data", str(tmp_path)],
                         capture_output=True, text=True, check=True, cwd=root).stdout
    line = next(ln for ln in out.splitlines() if ln.startswith("paraphrases_fresh_zz.tsv (HELD OUT)"))
    assert line.split()[3:6] == ["2", "2", "0"]                      # n, exact, wrong
    assert "out_of_domain_fresh_zz.tsv (HELD OUT): 2 utterances (en 1, es 1), 0 mapped, 0 parsed" in out


def test_tuning_rows_are_understood(scores):
    s = scores["tune"]
    assert s["exact_rate"] >= 0.97 and s["exact_or_confirmed_rate"] >= 0.98 and s["exact_wrong"] == 0
    assert s["proposed_wrong"] == 0


@pytest.mark.parametrize("part,first_ask", [("held", 0.95), ("held_clean", 0.95)])
def test_held_out_rows_meet_the_targets(scores, part, first_ask):
    """The issue's targets on rows held aside: exact >= 85 %, wrong exact <= 1 %, exact or right at
    the first ask >= 95 %. "held_clean" leaves out the held rows a row tuned on repeats (session 4's
    tuning rows, the writers' sets); session 5 measured 97.6 % (held) and 97.5 % (held, clean, 79/81)
    at the first ask. These rows were written by the engineer tuning the grammar: the held-out
    writers' sets (paraphrases_fresh_*.tsv, bench/paraphrase.py) are the check that counts."""
    s = scores[part]
    assert s["exact_rate"] >= 0.85
    assert s["wrong_exact_rate"] <= 0.01
    assert s["exact_or_confirmed_rate"] >= first_ask


OOD = pt.ood()        # every list: tuning, held, the writers' (tuned on) and any held-out writer's



def _ood_case(r):
    if r.text in pt.HELD_OOD_MISSES:
        return pytest.param(r.lang, r.text, id=f"{r.source}:{r.text}",
                            marks=pytest.mark.xfail(strict=True, reason=pt.HELD_OOD_MISSES[r.text]))
    return pytest.param(r.lang, r.text, id=f"{r.source}:{r.text}")


@pytest.mark.parametrize("lang,text", [_ood_case(r) for r in OOD])
def test_out_of_domain_is_never_mapped(parser, lang, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("typed,proposed", [
    ("a litle more to the left", "a little more to the left"),          # today's did-you-mean, inside it
    ("un poco mas a la izqierda", "un poco mas a la izquierda"),
    ("a bit er more to the left", "a bit more to the left"),             # a filler dropped (at an edge
                                                                         # it is a reading: test_readings.py)
    ("put the mallet in the crate", "put the hammer in the box"),        # near-synonyms
    ("pon el mazo en la cajita", "pon el martillo en la caja"),
    ("much more the right", "much more to the right"),                  # a function word inserted
    ("un poco más la izquierda", "un poco más a la izquierda"),
    ("súbelo harto", "súbelo mucho"),                                    # a regional intensifier
    ("move it to teh left", "move it to the left"),                      # two letters swapped (session 6):
    ("a bit dwon", "a bit down"),                                        # the ratio rule misses short words
    ("pon el aubo en la caja", "pon el cubo en la caja"),                # one letter off a four-letter word
    ("that's goor", "that's good"),
])
def test_near_misses_are_proposed(parser, typed, proposed):
    c = parser.nearest(typed)
    assert c is not None and c.text == proposed
    assert parser.parse_exact(c.text) == c.intent and c.distance > 0
    with pytest.raises(ParseError) as e:
        parser.parse(typed)
    assert e.value.candidate == c


@pytest.mark.parametrize("text", ["jump higher", "gira a la izquierda", "fold the towel"])
def test_an_unknown_verb_one_letter_off_a_verb_of_the_grammar_is_refused(parser, text):
    """ "jump" is not "bump", «gira» not «mira» (a filler): the one-letter reading never gives a
    verb or a filler."""
    assert parser.nearest(text) is None


def test_ambiguous_or_far_is_refused(parser):
    assert parser.nearest("much more to the sideways") is None        # left or right? ask nothing
    assert parser.nearest("what is the weather") is None
    assert parser.nearest("open the door") is None
    assert parser.nearest("") is None


@pytest.mark.parametrize("text,kept", [
    ("the other way", "other"), ("al revés", "revés"), ("overshot, go back a little", "back"),
    ("ease up on the pressure now", "ease"), ("you went past it", "past"), ("está un poco bajito", "está"),
    ("un poco hacia atrás", "atrás"),        # session 6: had been asked as «un poco» (more of the same)
])
def test_a_word_that_turns_the_meaning_is_never_dropped(parser, text, kept):
    """Dropping "other", "revés", "back", "ease", "past" or a complaint's subject proposed the same
    direction again ("the other way" as "the way": more of the same) or the opposite ("ease up on
    the grip" as "up the grip", "está un poco bajo" as "un poco más bajo"): such an utterance is
    refused, or proposed with that word kept."""
    c = parser.nearest(text)
    assert c is None or kept in c.text.split()


@pytest.mark.parametrize("text", ["milímetros a la izquierda", "unas centímetros más arriba", "centimetres higher"])
def test_an_amount_is_never_invented(parser, text):
    """An inserted "a" / «un» may read as the number 1 ("a milímetros a la izquierda": 1 mm); no
    candidate has an amount whose number was not typed."""
    for c in parser._fallback().ranked(text):
        assert c.intent.amount is None, c


def test_decide_thresholds(parser):
    found = parser._fallback().ranked("a litle more to the left")
    assert decide(found, 6, 1.4, 0.35, 0.2) is found[0]
    assert decide(found, 6, 0.01, 0.35, 0.2) is None
    assert decide([], 3, 1.4, 0.35, 0.2) is None



@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.one_of(st.sampled_from(["the", "a", "more", "left", "to", "la", "más", "izquierda", "put",
                                           "cube", "box", "slower", "um", "tea", "please", "it", "bit", "up",
                                           "pon", "en", "caja", "litle", "mor", "ok", "stop", "3", "cm", "%"]),
                          st.text(max_size=8)), max_size=9))
def test_fallback_never_raises_and_never_proposes_what_the_grammar_rejects(parser, words):
    text = " ".join(words)
    c = parser.nearest(text)
    if c is not None:
        assert parser.parse_exact(c.text) == c.intent
    try:
        parser.parse(text)
    except ParseError as e:
        if e.candidate is not None:
            assert parser.parse_exact(e.candidate.text) == e.candidate.intent


def _misspelt(word: str, i: int, kind: int) -> str:
    i %= len(word)
    if kind == 0:
        return word[:i] + word[i + 1:]                       # a letter dropped
    if kind == 1 and i + 1 < len(word):
        return word[:i] + word[i + 1] + word[i] + word[i + 2:]  # two letters swapped
    return word[:i] + word[i] + word[i:]                      # a letter doubled


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.sampled_from([r.text for r in pt.rows("tune")]), st.data())
def test_the_spelling_step_never_raises_and_never_proposes_what_the_grammar_rejects(parser, text, data):
    """Tuning rows with one or two words misspelt (the did-you-mean's ground): whatever is offered,
    by the search or by the spelling suggestion, is a sentence of the grammar with that intent."""
    words = text.split()
    for _ in range(data.draw(st.integers(1, 2))):
        j = data.draw(st.integers(0, len(words) - 1))
        if len(words[j]) >= 3:
            words[j] = _misspelt(words[j], data.draw(st.integers(0, 20)), data.draw(st.integers(0, 2)))
    typed = " ".join(words)
    try:
        parser.parse(typed)
    except ParseError as e:
        if e.suggestion is not None:
            parser.parse_exact(e.suggestion)                  # a suggestion always parses
        if e.candidate is not None:
            assert parser.parse_exact(e.candidate.text) == e.candidate.intent
            assert e.candidate.distance >= 0


@pytest.mark.parametrize("typed,proposed", [
    ("would it be possible for you to perhaps shift the thing a wee bit more towards the left side",
     "a little more to the left"),
    ("ok now please move the thing downwards a bit", "a little lower"),
    ("make the grip a little bit gentler please", "grip a little bit gentler"),   # "make" a grammar word (session 6)
    ("Maybe a little faster? Only if it's safe, of course", "a little faster"),     # an afterthought
])
def test_meaning_words_rebuild_a_correction_to_ask_about(parser, typed, proposed):
    """When the search finds nothing, the direction and hedge words found are rebuilt into the
    canonical sentence (slots.py): asked about, never acted on."""
    assert_asks(parser, typed, proposed)


@pytest.mark.parametrize("text", [
    "move the chair a little to the left", "could you turn the music a bit lower", "drive a little faster",
    "please speak a little slower", "lift the lid a bit higher", "la música un poco más fuerte por favor",
    "go left a bit, sorry, I mean right", "a little less to the left", "make it higher than the box",
    "it's a little too far to the left now, sorry", "habla más despacio", "move it left then right",
])
def test_meaning_words_with_an_unknown_or_turning_word_are_refused(text):
    """An unknown verb, object or place, two directions, or a word that turns the meaning: the rule
    proposes nothing (the search alone decides)."""
    from fbcli.language import slots
    assert slots.propose(text, "en") is None and slots.propose(text, "es") is None


@pytest.mark.parametrize("typed,proposed", [
    # the request alone parses: understood exactly (readings, tests/test_readings.py); a misspelt one is asked
    ("hola, ¿me pasas el martillo porfavor? gracias", "pásame el martillo porfa"),
])
def test_the_request_is_asked_about_without_its_courtesy_clauses(parser, typed, proposed):
    with pytest.raises(ParseError) as e:
        parser.parse(typed)
    assert e.value.candidate is not None and e.value.candidate.text == proposed


@pytest.mark.parametrize("text", ["Hi! could you open the door please? thanks", "put the hammer in the box. the shelf",
                                  "hola, ¿me traes un café? gracias", "move it left, right"])
def test_a_clause_that_is_not_courtesy_is_never_dropped(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("typed,proposed", [
    ("too much up, go down a little", "go down a little"),       # the instruction decides the level
    ("too close, push it back", "push it back"),
    ("too fast, slow down please", "slow down"),                 # the search alone joined them: "too slow down"
    ("Faster, much faster", "much faster"),                      # people escalate: the last one
    ("eso está muy rápido, más lento", "más lento"),              # a clause read by its nearest sentence
])
def test_a_complaint_and_an_instruction_that_agree_propose_the_instruction(parser, typed, proposed):
    # session 8: when both clauses parse exactly they are read as one correction (agreement.py)
    assert_asks_or_understands(parser, typed, proposed)


@pytest.mark.parametrize("text", ["too fast, faster", "higher, lower", "more to the left, more to the right"])
def test_clauses_that_disagree_propose_nothing(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("typed,proposed", [
    ("move it left, no, right", "right"),                      # a marker clause: "no", "no wait", "sorry"
    ("more to the left, no wait, right", "right"),
    ("no, further left", "further left"),                      # rejecting the last move, then the fix
    ("sorry, left", "left"),
    ("a bit higher, I mean lower", "lower"),                   # a marker phrase inside a clause
    ("left I mean right", "right"),
    ("más a la izquierda, digo, a la derecha", "a la derecha"),
    ("perfect, but a tad slower", "a tad slower"),             # what follows "but" / «pero»
    ("ok but slower", "slower"),
    ("mas o menos ahí, pero un poco más a la derecha", "un poco más a la derecha"),
])
def test_a_self_repair_is_read_as_what_follows_it(parser, typed, proposed):
    """Session 6: the last part after a self-repair marker is what the speaker means, asked about
    (session 5 refused "move it left, no, right": the clauses disagree)."""
    assert_asks_or_understands(parser, typed, proposed)


@pytest.mark.parametrize("text", [
    "turn right at the lights, no wait, left",     # something fbcli does not know was repaired
    "put the hammer in the box. no, the fridge",   # what follows is no request of its own (the
                                                   # shelf would be spliced in: tests/test_readings.py)
    "slow down, no need to rush",                  # a "no" inside a clause is no marker (session 7: the
                                                   # clause explains, "slow down" may be asked: below)
    "the hammer is quite heavy, no?", "no, thanks",
])
def test_a_repair_of_something_unknown_or_of_nothing_is_refused(parser, text):
    from fbcli.language import clauses
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    c = e.value.candidate
    assert c is None or (text == "slow down, no need to rush" and c.text == "slow down")
    assert clauses.repair("slow down, no need to rush") is None


@pytest.mark.parametrize("typed,lang,proposed", [
    ("you need to grip it a little harder than that", "en", "a little harder"),   # a comparison's empty tail
    ("I reckon it could go a little bit higher than where it is right now", "en", "a little higher"),
    ("go a little further left than last time", "en", "a little more to the left"),
    ("it would be better if it were a little lower", "en", "a little lower"),      # evaluative framing
    ("could you try going a bit slower on the next one", "en", "a little slower"),  # a time adjunct
    ("intenta ir un poco más despacio esta vez", "es", "un poco más despacio"),
    ("me gustaría que lo pusieras un poco más a la derecha", "es", "un poco más a la derecha"),
    ("can you make the movement a bit faster", "en", "a little faster"),          # what it is about
    ("make the speed a little lower", "en", "a little slower"),     # a vertical word of an amount
    ("baja un poco la velocidad", "es", "un poco más despacio"),
    ("reduce the pressure a bit", "en", "a little gentler"),
])
def test_meaning_words_read_through_framing_comparisons_and_amount_verbs(typed, lang, proposed):
    """Session 6: framing a person adds around a correction (evaluatives, "I reckon", a time
    adjunct, an empty "than …" tail) carries nothing; a vertical word or an amount verb with what
    the correction is about sets that axis's sign (session 5 refused "make the speed a little lower")."""
    from fbcli.language import slots
    assert slots.propose(typed, lang) == proposed


@pytest.mark.parametrize("typed,proposed", [
    ("would you be so kind as to put the hammer on the shelf for me", "put the hammer on the shelf for me"),
    ("could you hand me the screwdriver when you get a chance", "could you hand me the screwdriver"),
    ("let's put the cube in the box now shall we", "let's put the cube in the box now"),
    ("tráeme el martillo cuando puedas", "tráeme el martillo"),
    ("me haces el favor de poner el martillo en la estantería", "poner el martillo en la estantería"),
    ("way faster if you don't mind", "way faster"),     # the share is of the words beyond the frame
    ("too hard, that would be great", "too hard"),
    ("a ver, bájalo", "bájalo"),                        # a run of one word
])
def test_a_sentence_of_the_grammar_inside_a_request_frame_is_asked_about(parser, typed, proposed):
    """Session 6: the longest run of words the grammar reads, when every word around it only
    frames the request (Fallback._from_span)."""
    assert_asks_or_understands(parser, typed, proposed)


@pytest.mark.parametrize("text", [
    "don't put the hammer on the shelf",                   # a word that turns it, outside the run
    "I never said put the hammer on the shelf",
    "put the hammer on the shelf then pick up the cube",   # a second request: a verb outside
    "put the hammer on the shelf and then paint it",       # a word fbcli does not know
    "put the hammer on the shelf twice",
    "hit me", "hit us",                                    # an object pronoun is no frame
])
def test_a_run_with_anything_but_framing_around_it_is_refused(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


@pytest.mark.parametrize("typed,proposed", [
    ("Not so strong, the cube is not made of steel.", "Not so strong"),       # a statement
    ("slower, because it's fragile", "slower"),                               # a reason word
    ("más despacio, que se cae", "más despacio"),
    ("put the hammer on the shelf, it is heavy", "put the hammer on the shelf"),
    ("the cube is fragile, so gentler please", "gentler please"),            # the explanation first
    ("está caliente, así que más despacio", "más despacio"),
    ("that's great, it's a bit fragile", "that's great"),       # an approval states too: it is read
    ("listo, así, que se puede caer", "así"),                   # several that say the same: the last
    ("move it 1.5 cm to the left, it's a bit fragile", "move it 1.5 cm to the left"),   # no clause at "1.5"
])
def test_a_request_followed_by_its_explanation_is_asked_about(parser, typed, proposed):
    """Session 6: clauses after the request that only explain it (clauses.explanation) are left out."""
    assert_asks_or_understands(parser, typed, proposed)


@pytest.mark.parametrize("text", [
    "put the hammer in the box. no, the fridge",     # a repair, not an explanation
    "slower, because it is too fast",                # names a manner: not only an explanation
    "open the window, it's hot in here",             # the request is none the grammar reads
])
def test_a_clause_that_does_more_than_explain_is_not_left_out(parser, text):
    with pytest.raises(ParseError) as e:
        parser.parse(text)
    assert e.value.candidate is None


def test_an_order_or_a_manner_is_no_explanation():
    from fbcli.language import clauses
    from fbcli.language.lexicon import is_verb
    assert clauses.explanation("because it's fragile", is_verb) and clauses.explanation("the cube is heavy", is_verb)
    assert not clauses.explanation("then put it on the shelf", is_verb)      # no reason word, no statement
    assert not clauses.explanation("put it on the shelf, it is", is_verb)     # an order
    assert not clauses.explanation("it is too fast", is_verb) and not clauses.explanation("it's on the left", is_verb)



@pytest.mark.parametrize("typed,proposed", [
    ("más cerca otra vez", "más cerca"),           # had been asked as «otra vez» (a repeat)
])
def test_a_dropped_direction_is_the_candidates_own(parser, typed, proposed):
    """Session 6: the search may leave out a direction word only when the candidate is that very
    correction ("move it up higher" -> "higher"); otherwise the candidate is dropped."""
    from fbcli.language import slots
    assert_asks(parser, typed, proposed)
    assert not slots.keeps_directions(["más", "cerca", "otra", "vez"], ["otra", "vez"], {"kind": "meta"})
    assert slots.keeps_directions(["up", "higher"], ["higher"], {"kind": "correction", "axis": "z", "direction": 1})


@pytest.mark.parametrize("typed,proposed", [
    ("way faster, right?", "way faster"),                       # a question tag asks nothing
    ("un pelín a la derecha, ¿me entiendes?", "un pelín a la derecha"),
    ("put the hammer here, put the hammer here", "put the hammer here"),   # said twice
    ("way faster when you're ready", "way faster"),             # a time frame
    ("más cerca cuando quieras", "más cerca"),
    ("solo más cerca", "más cerca"),                            # «solo»: "just"
    ("a bit higher, that's all", "a bit higher"),               # "that's all" / «nada más»: "just that"
])
def test_tags_repetitions_and_time_frames_are_asked_about(parser, typed, proposed):
    assert_asks_or_understands(parser, typed, proposed)


def test_right_without_a_question_mark_is_no_tag(parser):
    """ "more to the left, right" may be a self-correction: only "…, right?" is a tag."""
    from fbcli.language import clauses
    assert clauses.without_tag("more to the left, right") == "more to the left, right"
    assert clauses.without_tag("more to the left, right?") == "more to the left"
    with pytest.raises(ParseError) as e:
        parser.parse("more to the left, right")
    assert e.value.candidate is None or e.value.candidate.intent == parser.parse_exact("more to the right")


@pytest.mark.parametrize("text", [
    "what time is it, that would be great",        # a frame is no request of its own
    "good morning, that would be great",
    "zorp, can you hear me",                       # "hear" is no typo of "near": a meaning word
    "och, I'm knackered, och, I'm knackered",      # no user called "knackered"
    "can you dance, that would be great",
    "open the door, right?", "mate, open the door", "would you be so kind as to open the door for me",
    "abre la puerta, que se puede caer", "me haces el favor de abrir la puerta",
])
def test_out_of_domain_wrapped_in_frames_tags_and_repeats_is_never_mapped(parser, text):
    """Session 6: the out-of-domain lists wrapped in the frames, tags, vocatives, reasons and
    repetitions the new rules read (5718 such variants of the 541 sentences: 4 mapped, all of the
    strict expected failure "chuck the hammer in the bin")."""
    assert offered(parser, text) is None


@pytest.mark.parametrize("typed,lang", [("a litle more to the left", "en"), ("fastr", "en"),
                                        ("un poco más a la izquerda", "es")])
def test_the_misspelling_did_you_mean_takes_one_full_stop(parser, typed, lang):
    """The error's did-you-mean after a list of words cut short ("…, gentler, …"): one stop, not
    "…. Did you mean"; after a list that ends in a word, its full stop."""
    with pytest.raises(ParseError) as e:
        parser.parse(typed)
    assert e.value.suggestion
    for x in ("en", "es"):
        message = e.value.message(x)
        assert "…." not in message and ".." not in message, message
        head, _, _ = message.partition(" Did you mean" if x == "en" else " ¿Querías decir")
        assert head.endswith(("…", ".")), message
    with pytest.raises(ParseError) as e:
        parser.parse("put the hamer on the shelf")                    # a short list: a full stop before
    assert e.value.message("en").endswith("wrench. Did you mean 'put the hammer on the shelf'?")


@pytest.mark.parametrize("typed", ["thanks a bunch", "thanks a ton", "thanks a heap", "cheers, a bunch", "thx a bunch",
                                   "muchas gracias", "thanks a lot"])
def test_a_thanks_is_never_asked_about_as_a_correction(parser, typed):
    """A thanks with an amount word ("thanks a bunch") was asked as "a lot": a yes then repeated the
    last correction. It is refused, with what to say to repeat it."""
    with pytest.raises(ParseError) as e:
        parser.parse(typed)
    assert e.value.candidate is None
    assert "'a lot more'" in e.value.message("en") and "«mucho más»" in e.value.message("es")


@pytest.mark.parametrize("typed", ["thanks, a bit more", "thanks a bunch, a bit more to the left"])
def test_a_correction_beside_a_thanks_still_reads(parser, typed):
    assert parser.parse(typed).kind == "correction"


def test_yes_after_a_thanks_does_not_repeat_the_last_correction(tmp_path):
    import numpy as np
    from fake_robot import FakeRobot
    from taskdb import TaskDB, load_library

    from fbcli.dialogue import Session
    robot = FakeRobot()
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(3), robot_factory=lambda: robot, user="ana")
    try:
        s.handle("put the cube in the middle of the table")
        x0 = s.handle("a little more to the left").to_json()["robot"]["object_position"][0]
        t = s.handle("thanks a bunch")
        assert s.pending is None and not t.ok and t.to_json()["robot"] is None
        assert "a lot more" in t.message
        t = s.handle("yes")
        moved = t.to_json()["robot"]
        assert moved is None or moved["object_position"][0] == x0
    finally:
        robot.close()
        db.close()
