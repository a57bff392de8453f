"""Speech fixtures through the real recogniser (pocketsphinx, generated grammar) and the real parser."""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pocketsphinx")

from fbcli.language import parse  # noqa: E402
from fbcli.voice import audio, evaluate  # noqa: E402
from fbcli.voice.listen import answer  # noqa: E402

import voice_shared  # noqa: E402

pytestmark = pytest.mark.audio      # speech recognised by pocketsphinx

DATA = Path(__file__).parent / "data" / "voice"


def _manifest():
    with open(DATA / "manifest.tsv", encoding="utf-8") as f:
        return list(csv.DictReader(f, delimiter="\t"))


@pytest.fixture(scope="module")
def recognizer():
    return voice_shared.recognizer()


def held(recognizer, set_name: str, condition: str) -> list[dict]:
    """The held-out part of a fixture set decoded in `condition` (never used by the calibration)."""
    rows = voice_shared.held(set_name, condition)
    if not rows:
        pytest.skip(f"the {set_name} fixtures are not generated (make voice-fixtures; docs/voice.md)")
    return rows


def _acted_wrong(rows, cal) -> list[str]:
    return [f"{r['file']} heard as {r['heard']!r}" for r in rows
            if evaluate.outcome_of(r, cal, parse) == "act" and not r["right"]]


def test_enough_fixtures_of_every_kind():
    rows = _manifest()
    inside = [r for r in rows if r["expected"] != "REJECT"]
    assert len(inside) >= 60 and len(rows) - len(inside) >= 5
    kinds = {json.loads(r["expected"])["kind"] for r in inside}
    assert kinds == {"command", "correction", "approval", "meta"}
    levels = {json.loads(r["expected"]).get("level") for r in inside}
    assert {1, 2, 3, 4, 5} <= levels
    assert len({r["voice"] for r in rows}) >= 4 and len({r["wpm"] for r in rows}) >= 3
    people = evaluate.fixtures("people")      # other things, but for one the grammar has since learnt
    assert len(people) >= 30 and [f.utterance for f in people if f.in_grammar] == ["go forward ten meters"]
    for name in ("espeak", "people"):
        parts = {f.part for f in evaluate.fixtures(name)}
        assert parts == {"calib", "held"}, name
    committed = sum(p.stat().st_size for p in [*DATA.glob("*.wav"), *(DATA / "people").glob("*.wav")])
    assert committed <= 15_000_000


@pytest.mark.parametrize("set_name,condition", voice_shared.HELD_RUNS)
def test_held_out_out_of_grammar_speech_is_never_acted_on(recognizer, set_name, condition):
    rows = [r for r in held(recognizer, set_name, condition) if not r["in_grammar"]]
    assert rows
    assert _acted_wrong(rows, recognizer.calibration) == []


@pytest.mark.parametrize("set_name", ["espeak", "natural", "people"])
@pytest.mark.parametrize("condition", ["clean", "white10", "babble10"])
def test_held_out_in_grammar_speech_is_never_acted_on_wrongly(recognizer, set_name, condition):
    rows = [r for r in held(recognizer, set_name, condition) if r["in_grammar"]]
    assert _acted_wrong(rows, recognizer.calibration) == []


def _rates(rows, cal) -> tuple[float, float, str]:
    t = evaluate.tally([r for r in rows if r["in_grammar"]], cal, parse)
    n = t["n"]
    return (t["act_right"] + t["confirm_right"]) / n, t["act_right"] / n, str(t)


# Measured on the held part with the shipped calibration (docs/voice.md, Figures). What caps each:
# the first hypothesis — no threshold can act on or confirm a sentence the recogniser did not hear.
MISSED_CLEAN = "not met: natural clean 25/29 acted on or confirmed (every right first hypothesis but one), " \
    "7/29 acted on: the act band sits above the model's most confident out-of-grammar sentence"
MISSED_10DB = "not met: natural at 10 dB white 15/29, babble 9/29 acted on or confirmed: the first hypothesis " \
    "is right and complete for 15 and 10 (babble is other speech under the speech; the suppression " \
    "takes out what is stationary)"


@pytest.mark.xfail(strict=True, reason=MISSED_CLEAN)
def test_natural_voices_clean_held_out(recognizer):
    """flite / festival voices, clean: right intent acted on or confirmed >= 99 %, acted on >= 95 %."""
    either, act, detail = _rates(held(recognizer, "natural", "clean"), recognizer.calibration)
    assert either >= 0.99 and act >= 0.95, detail


@pytest.mark.xfail(strict=True, reason=MISSED_10DB)
@pytest.mark.parametrize("condition", ["white10", "babble10"])
def test_natural_voices_10db_held_out(recognizer, condition):
    """The same at 10 dB SNR: right intent acted on or confirmed >= 90 %."""
    either, _, detail = _rates(held(recognizer, "natural", condition), recognizer.calibration)
    assert either >= 0.90, detail


def test_espeak_voices_clean_held_out(recognizer):
    """espeak-ng voices, clean: right intent acted on or confirmed >= 90 % (met since the eighth
    session's MLLR transform, estimated on the calib part: 27/29 held)."""
    either, _, detail = _rates(held(recognizer, "espeak", "clean"), recognizer.calibration)
    assert either >= 0.90, detail


# Floors under the targets above, a row below the held figures (docs/voice.md): the strict xfails
# say the targets are not met; these fail when recognition drops below today's. Every utterance decodes
# from one state (fbcli/voice/features.py), so the tests' decode is the bench's.
HELD_FLOORS = {("natural", "clean"): (24, 6), ("natural", "white10"): (14, 0), ("natural", "babble10"): (8, 0),
               ("espeak", "clean"): (26, 0)}


@pytest.mark.parametrize("set_name,condition", sorted(HELD_FLOORS))
def test_held_out_recognition_keeps_its_floor(recognizer, set_name, condition):
    rows = [r for r in held(recognizer, set_name, condition) if r["in_grammar"]]
    either, act, detail = _rates(rows, recognizer.calibration)
    least_either, least_act = HELD_FLOORS[(set_name, condition)]
    assert round(either * len(rows)) >= least_either and round(act * len(rows)) >= least_act, detail


def test_every_utterance_decodes_from_one_state(recognizer):
    """A recording decodes the same in a fresh recogniser and in one that has decoded other speech
    first (clean and noisy, adapted and not): nothing an utterance leaves in the decoder (its noise
    statistics) reaches the next, as for each push-to-talk utterance, each `listen` file, each bench
    and calibration row."""
    from fbcli.voice.engine import open_recognizer
    clean = audio.load(DATA / "pos_x_l2.wav")
    noisy = audio.add_white_noise(clean, 10.0, np.random.default_rng(1))
    fresh = [open_recognizer("en").recognise(a) for a in (clean, noisy)]
    for other in ("cmd_store_hammer_near.wav", "oog_weather.wav"):
        o = audio.load(DATA / other)
        recognizer.recognise(o)
        recognizer.recognise(audio.add_babble(o, 10.0, [clean], np.random.default_rng(2)))
    after = [recognizer.recognise(a) for a in (clean, noisy)]
    assert [(r.heard, r.ratio, r.evidence) for r in after] == [(r.heard, r.ratio, r.evidence) for r in fresh]


def test_listen_answer_shapes(recognizer, tmp_path):
    good = answer(str(DATA / "ok_ok.wav"), recognizer, parse)
    assert set(good) == {"file", "ok", "outcome", "heard", "confidence", "intent"}
    assert good["ok"] and good["outcome"] == "act" and good["intent"]["kind"] == "approval"
    unsure = answer(str(DATA / "pos_x_l5.wav"), recognizer, parse)
    assert unsure["ok"] is False and unsure["outcome"] == "confirm" and unsure["intent"]["level"] == 5
    bad = answer(str(DATA / "oog_weather.wav"), recognizer, parse)
    assert bad["ok"] is False and bad["outcome"] == "refuse" and "not understood" in bad["error"]
    assert "intent" not in bad
    silent = tmp_path / "silence.wav"
    audio.write_wav(silent, audio.Audio(np.zeros(16000, dtype=np.int16), 16000))
    quiet = answer(str(silent), recognizer, parse)
    assert quiet["ok"] is False and quiet["outcome"] == "refuse"


def test_noise_suppression_recovers_words_lost_in_noise(recognizer):
    """The same noisy recordings decoded without the noise suppression: clearly fewer right.

    First hypotheses, no refusal: the held-out in-grammar espeak-ng fixtures at 10 dB SNR white
    noise (over all 89 of an earlier grammar: 64 right with it, 34 without; docs/voice.md).
    """
    rows = [r for r in held(recognizer, *voice_shared.PLAIN_RUN) if r["in_grammar"]]
    pairs = [(voice_shared.fixture("espeak", r["file"]), voice_shared.PLAIN_RUN[1]) for r in rows]
    plain = voice_shared.decoded(pairs, suppress_noise=False)
    with_it, without = sum(r["right"] for r in rows), sum(r["right"] for r in plain)
    assert with_it >= without + 5, (with_it, without)
