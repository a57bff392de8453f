"""The recogniser's grammar is derived from grammars/spanish_english.lark, and says only what it parses."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from fbcli.errors import ParseError
from fbcli.language import parse
from fbcli.voice import fsg, jsgf

DATA = Path(__file__).parent / "data" / "voice"
ROOT = Path(__file__).resolve().parent.parent
LARK = (ROOT / "grammars" / "spanish_english.lark").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def en_words():
    pytest.importorskip("pocketsphinx")
    from fbcli.voice.models import find_model
    return find_model("en").words()


@pytest.fixture(scope="module")
def gram(en_words):
    return jsgf.generate(LARK, "en", known_word=en_words.__contains__)


@pytest.fixture(scope="module")
def dfa(gram):
    return fsg.compile_jsgf(gram)


def _manifest():
    with open(DATA / "manifest.tsv", encoding="utf-8") as f:
        return list(csv.DictReader(f, delimiter="\t"))


def test_packaged_grammar_is_the_checkout_file():
    assert jsgf.grammar_text() == LARK


@pytest.mark.audio
def test_english_side_only(gram):
    vocab = jsgf.vocabulary(gram)
    g = jsgf.load_lark(LARK)
    spanish = {w for name, ph in g.terminals.items() if name.startswith("ES_") and ph for p in ph for w in p}
    english = {w for name, ph in g.terminals.items() if not name.startswith("ES_") and ph for p in ph for w in p}
    assert vocab <= english
    assert not (vocab & (spanish - english))          # "mesa", "pon", "mas" are in cmudict, yet left out
    assert {"screwdriver", "left", "slower", "okay"} <= vocab


def test_regex_terminals_enumerated():
    assert sorted(jsgf.regex_strings(r"m[aá]s")) == ["mas", "más"]
    assert jsgf.regex_strings(r"that'?s\s+right") == ["thats right", "that's right"]
    assert jsgf.regex_strings(r"\d+") is None                      # infinite: not speakable


@pytest.mark.audio
def test_fixture_sentences_are_in_the_grammar_and_out_of_grammar_ones_are_not(dfa, wide_dfa):
    """Out-of-grammar fixtures are in neither grammar; in-grammar ones are all typed, the calibration
    part's all spoken, and the held part's — sentences the spoken forms were not derived from — at
    least 90 % spoken (measured: 28 of 29; "undo" alone is not a form the tables' other rows use)."""
    held, lost = 0, []
    for row in _manifest():
        words = row["utterance"].split()
        if row["expected"] == "REJECT":
            assert not fsg.accepts(wide_dfa, words), row["utterance"]
            continue
        assert fsg.accepts(wide_dfa, words), row["utterance"]
        if row["part"] == "calib":
            assert fsg.accepts(dfa, words), row["utterance"]
        else:
            held += 1
            lost += [] if fsg.accepts(dfa, words) else [row["utterance"]]
    assert held >= 25 and len(lost) <= 0.1 * held, lost


def test_no_held_voice_fixture_is_a_row_the_spoken_forms_come_from():
    """scripts/spoken_forms.py leaves out every row that says what a held-out fixture of any set
    says (by normalised text), and the held sentences it knows are the manifests' held rows."""
    script = _script()
    held = script.held_keys()
    for manifest in (DATA / "manifest.tsv", DATA / "people" / "manifest.tsv", DATA / "natural" / "manifest.tsv"):
        if not manifest.exists():           # natural: generated (make voice-fixtures)
            continue
        with open(manifest, encoding="utf-8") as f:
            rows = [r for r in csv.DictReader(f, delimiter="\t") if not r["utterance"].startswith("(piece")]
        assert {script.text_key(r["utterance"]) for r in rows if r["part"] == "held"} <= held, manifest
    sources = {script.text_key(u) for name, _ in script.SOURCES for u in script.english_rows(name)}
    everything = {script.text_key(u) for name, _ in script.SOURCES for u in script.english_rows(name, held=True)}
    assert len(everything & held) >= 10            # the tables do say some of them ("go home", "undo" ...)
    assert not sources & held


def test_spoken_forms_module_is_current():
    """fbcli/voice/spoken_forms.py is what scripts/spoken_forms.py writes from the grammar and the
    tables as they are (`scripts/spoken_forms.py --check`): run the script after either changes."""
    script = _script()
    assert script.OUT.read_text(encoding="utf-8") == script.render(jsgf.grammar_text()), \
        "fbcli/voice/spoken_forms.py is out of date: run scripts/spoken_forms.py"


@pytest.mark.audio
def test_every_sentence_the_recogniser_can_say_parses(dfa):
    """Random walks through the FSG: each sentence must parse (the JSGF is a subset of the .lark)."""
    rng = np.random.default_rng(11)
    for _ in range(300):
        q, words = 0, []
        while True:
            out = sorted(dfa.arcs[q].items())
            stop = q in dfa.finals and (not out or rng.random() < 0.3)
            if stop or len(words) > 14:
                break
            w, q = out[rng.integers(len(out))]
            words.append(w)
        if q not in dfa.finals:
            continue
        try:
            parse(" ".join(words))
        except ParseError as e:
            pytest.fail(f"recogniser sentence not parseable: {' '.join(words)!r}: {e}")


def test_the_recogniser_cannot_hear_a_thanks_after_a_bare_amount(dfa):
    """The parser refuses a thanks after a bare amount (it is never a bare correction), so the spoken
    grammar, derived from it, has no such path; with a comparative or a unit the thanks stays."""
    for heard in ("much thanks", "a lot thanks", "a lot thank you", "very much cheers", "a bit thanks"):
        assert not fsg.accepts(dfa, heard.split()), heard
    assert fsg.accepts(dfa, "a little more to the left thank you".split())


def test_fixture_expectations_agree_with_the_parser():
    """The manifest's expected intents are what the typed parser says of the same words."""
    for row in _manifest():
        if row["expected"] == "REJECT":
            continue
        exp = json.loads(row["expected"])
        got = parse(row["utterance"]).to_json()
        assert {k: got.get(k) for k in exp} == exp, row["utterance"]


@pytest.mark.audio
def test_fsg_is_small_and_deterministic(dfa):
    assert dfa.n < 1000
    text = fsg.to_fsg_text(dfa)
    assert text.startswith("FSG_BEGIN") and text.rstrip().endswith("FSG_END")
    assert f"NUM_STATES {dfa.n + 1}" in text


ZEBRA = LARK.replace("(EN_HAMMER | ES_MARTILLO)", "(EN_HAMMER | EN_ZEBRA | ES_MARTILLO)") + '\nEN_ZEBRA: "zebra"i\n'


@pytest.mark.audio
def test_a_word_added_to_the_lark_appears_in_the_grammar_and_the_cache_follows(tmp_path, gram):
    """compile_grammar writes the generated JSGF once per .lark content; a word added to the .lark
    is in the next one's JSGF and FSG (and can be said where the .lark allows it)."""
    from fbcli.voice.engine import compile_grammar
    from fbcli.voice.models import find_model
    model = find_model("en")
    assert ZEBRA != LARK
    first = compile_grammar(model, LARK, directory=tmp_path)
    again = compile_grammar(model, LARK, directory=tmp_path)
    assert not first.cached and again.cached and again.fsg_path == first.fsg_path
    assert (again.states, again.arcs, again.words) == (first.states, first.arcs, first.words)  # read back
    assert Path(first.jsgf_path).read_text(encoding="utf-8") == gram and "zebra" not in jsgf.vocabulary(gram)
    other = compile_grammar(model, ZEBRA, directory=tmp_path)
    assert not other.cached and other.fsg_path != first.fsg_path
    after = Path(other.jsgf_path).read_text(encoding="utf-8")
    assert "zebra" in jsgf.vocabulary(after)
    assert fsg.accepts(fsg.compile_jsgf(after), "put the zebra on the shelf".split())
    assert " zebra" in Path(other.fsg_path).read_text() and " zebra" not in Path(first.fsg_path).read_text()


@pytest.fixture(scope="module")
def wide_dfa(en_words):
    """The spoken grammar without its narrowing (what typing tolerates)."""
    return fsg.compile_jsgf(jsgf.generate(LARK, "en", known_word=en_words.__contains__, narrow=False))


def _words(text: str) -> list[str]:
    import re
    return re.sub(r"[^\w'\s]", " ", text.lower()).split()


def test_spoken_grammar_drops_the_paths_other_speech_was_heard_as(dfa, wide_dfa):
    """Real speech saying other things was heard as these; the typed grammar keeps them, the spoken one not."""
    # "okay so right now": no longer typed either since session 9 (a temporal "right now" is no move)
    assert wide_dfa is not None and not fsg.accepts(dfa, _words("okay so right now"))
    for heard in ("then upwards", "fine fine", "seven m closer", "robot robot more to the left",
                  "so and then a little more to the left now", "four mm upwards",
                  # heard in the fourth session's decodes, on the grammar before spoken_forms.py (no one says them)
                  "four metre upwards", "massively more care", "to the left a pinch", "a hint nearer",
                  "it needs to go hammer onto table", "fine by me", "yup that looks right well"):
        parse(heard)                                              # still typed
        assert wide_dfa is not None and not fsg.accepts(dfa, _words(heard)), heard
    for said in ("please a little more to the left", "could you put the cube on the shelf please",
                 "four millimetres up", "thanks", "a little more to the left thank you", "can you go home"):
        assert fsg.accepts(dfa, _words(said)), said


@pytest.fixture(scope="module")
def fillers_dfa(en_words):
    """The spoken grammar with only its narrowing of fillers (not the forms of spoken_forms.py)."""
    return fsg.compile_jsgf(jsgf.generate(LARK, "en", known_word=en_words.__contains__, forms=False))


def _english(name: str, column: int) -> list[list[str]]:
    lines = (ROOT / "tests" / "data" / name).read_text(encoding="utf-8").splitlines()
    rows = [ln.split("\t") for ln in lines if ln.strip() and not ln.startswith("#")]
    return [_words(r[column]) for r in rows if ('"lang": "en"' in "\t".join(r) if column == 0 else r[0] == "en")]


def _lost(dfa, wide_dfa, said: list[list[str]]) -> tuple[list[list[str]], list[str]]:
    wide = [w for w in said if fsg.accepts(wide_dfa, w)]
    return wide, [" ".join(w) for w in wide if not fsg.accepts(dfa, w)]


def _script():
    import sys
    sys.path.insert(0, str(ROOT / "scripts"))
    import spoken_forms as script
    return script


def test_each_spoken_form_dropped_is_rare_in_what_people_say(fillers_dfa, wide_dfa):
    """The spoken grammar keeps what people say.

    The fillers it drops: of the English utterances of tests/data/utterances.tsv (the paper's and
    users' examples) the unnarrowed spoken grammar takes, the one without fillers takes at least
    95 %. (The forms are measured on the writers, below: spoken_forms.py is written for one state
    of the grammar and of the tables, and the tables grow.)

    The forms only what people say keeps (fbcli/voice/spoken_forms.py), each writer left out in
    turn (the three writers of paraphrases_fresh / _w1 / _w2.tsv never saw the grammar): a form
    that only the writer left out uses — one the spoken grammar would not have without them — is in
    at most 5 % of their sentences (measured: 2 of 71 at most). Together such forms cost 10-29 %
    of a writer's sentences (docs/voice.md; the test fails above 40 %): the long tail of how people
    put things, asked about or refused, not acted on.
    """
    wide, dropped = _lost(fillers_dfa, wide_dfa, _english("utterances.tsv", 0))
    assert len(wide) >= 150
    assert len(dropped) <= 0.05 * len(wide), dropped
    script = _script()
    text = jsgf.grammar_text()
    g = jsgf.load_lark(text)
    closed = jsgf.closed_terminals(g)

    def open_forms(forms):
        alts, phrases = forms
        return ({a for a in alts if a[0] not in jsgf.SPOKEN_CLOSED and not a[0].startswith("__")}
                | {p for p in phrases if p[0] not in closed})

    parser = script.FormParser(text)
    said = {name: [f for f in (parser.forms(u) for u in script.english_rows(name)
                               if fsg.accepts(wide_dfa, _words(u))) if f] for name, _ in script.SOURCES}
    for writer in script.WRITERS:
        others = set().union(*(open_forms(f) for name, rows in said.items() if name != writer for f in rows))
        rows = [open_forms(f) for f in said[writer]]
        assert len(rows) >= 60, writer
        only_theirs = {x for r in rows for x in r - others}
        for form in only_theirs:
            assert sum(form in r for r in rows) <= 0.05 * len(rows), (writer, form)
        lost = sum(not r <= others for r in rows)
        assert lost <= 0.4 * len(rows), (writer, lost, len(rows))


TINY = """
start: _lead? cmd
_lead: EN_PLEASE | EN_HEY
cmd: EN_GO _dir | EN_STOP
_dir: EN_LEFT | EN_RIGHT | EN_LEFTWARDS
EN_PLEASE: "please"i
EN_HEY: "hey"i
EN_GO: /go|move/i
EN_STOP: "stop"i
EN_LEFT: "left"i
EN_RIGHT: "right"i
EN_LEFTWARDS: "leftwards"i
%ignore " "
"""


def test_spoken_forms_are_the_ones_people_use():
    """scripts/spoken_forms.py records the alternatives and phrases the parses use; said_forms keeps
    those and drops the rest (a filler, a synonym, a form of a rule nobody said)."""
    script = _script()
    alts, phrases = script.forms_used(TINY, ["please go left", "go right", "hey", "stop"])
    assert {("_lead", ("EN_PLEASE",)), ("cmd", ("EN_GO", "_dir")), ("_dir", ("EN_LEFT",)), ("_dir", ("EN_RIGHT",)),
            ("start", ("_lead", "cmd")), ("start", ("cmd",))} <= alts
    assert ("_lead", ("EN_HEY",)) not in alts and ("cmd", ("EN_STOP",)) in alts   # "hey" alone does not parse
    assert ("EN_GO", ("go",)) in phrases and ("EN_GO", ("move",)) not in phrases
    g = jsgf.load_lark(TINY)
    narrowed = jsgf.said_forms(g, {r: tuple(" ".join(a) for n, a in alts if n == r) for r, _ in alts},
                               {t: tuple(" ".join(p) for n, p in phrases if n == t) for t, _ in phrases})
    rules, terms = jsgf.speakable(narrowed, "en")
    dfa = fsg.compile_jsgf(jsgf.emit(rules, terms, g.start))
    for said in ("please go left", "go right", "stop", "please stop"):
        assert fsg.accepts(dfa, said.split()), said
    for unsaid in ("hey go left", "move left", "go leftwards"):
        assert not fsg.accepts(dfa, unsaid.split()), unsaid
