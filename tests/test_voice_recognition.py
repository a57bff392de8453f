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

pytestmark = pytest.mark.audio      # speech recognised by pocketsphinx

DATA = Path(__file__).parent / "data" / "voice"


def _manifest():
    with open(DATA / "manifest.tsv", encoding="utf-8") as f:
        return list(csv.DictReader(f, delimiter="\t"))


@pytest.fixture(scope="module")
def recognizer(tmp_path_factory):
    from fbcli.voice.engine import compile_grammar
    from fbcli.voice.decoder import Recognizer
    from fbcli.voice.models import find_model
    model = find_model("en")
    g = compile_grammar(model, directory=tmp_path_factory.mktemp("voicecache"))
    rec = Recognizer(model, g.fsg_path)
    yield rec
    rec.close()


def _matches(expected: dict, intent: dict | None) -> bool:
    return intent is not None and all(intent.get(k) == v for k, v in expected.items())


_DECODED: dict = {}


def held(recognizer, set_name: str, condition: str) -> list[dict]:
    """The held-out part of a fixture set decoded in `condition` (never used by the calibration)."""
    key = (set_name, condition)
    if key not in _DECODED:
        fxs = evaluate.fixtures(set_name)
        if not fxs:
            pytest.skip(f"the {set_name} fixtures are not generated (make voice-fixtures; docs/voice.md)")
        _DECODED[key] = [evaluate.decode(recognizer, fx, condition, fxs, parse) for fx in fxs if fx.part == "held"]
    return _DECODED[key]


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
    people = evaluate.fixtures("people")
    assert len(people) >= 30 and not any(f.in_grammar for f in people)
    for name in ("espeak", "people"):
        parts = {f.part for f in evaluate.fixtures(name)}
        assert parts == {"calib", "held"}, name
    committed = sum(p.stat().st_size for p in [*DATA.glob("*.wav"), *(DATA / "people").glob("*.wav")])
    assert committed <= 15_000_000


@pytest.mark.parametrize("set_name,condition", [(s, c) for s in ("espeak", "natural", "people")
                                                 for c in ("clean", "white10", "babble10")] + [("people", "white5")])
def test_held_out_out_of_grammar_speech_is_never_acted_on(recognizer, set_name, condition):
    rows = [r for r in held(recognizer, set_name, condition) if not r["in_grammar"]]
    assert rows
    assert _acted_wrong(rows, recognizer.calibration) == []


@pytest.mark.parametrize("set_name", ["espeak", "natural"])
@pytest.mark.parametrize("condition", ["clean", "white10", "babble10"])
def test_held_out_in_grammar_speech_is_never_acted_on_wrongly(recognizer, set_name, condition):
    rows = [r for r in held(recognizer, set_name, condition) if r["in_grammar"]]
    assert _acted_wrong(rows, recognizer.calibration) == []


def _rates(rows, cal) -> tuple[float, float, str]:
    t = evaluate.tally([r for r in rows if r["in_grammar"]], cal, parse)
    n = t["n"]
    return (t["act_right"] + t["confirm_right"]) / n, t["act_right"] / n, str(t)


MISSED = "not met (held part: natural clean 26/29 acted on or confirmed, 6/29 acted on; white 10 dB 18/29, " \
         "babble 10 dB 4/29; espeak-ng clean 23/29): the act band sits above the model's confident sibling " \
         "errors; docs/voice.md, Figures"


@pytest.mark.xfail(strict=True, reason=MISSED)
def test_natural_voices_clean_held_out(recognizer):
    """flite / festival voices, clean: right intent acted on or confirmed >= 99 %, acted on >= 95 %."""
    either, act, detail = _rates(held(recognizer, "natural", "clean"), recognizer.calibration)
    assert either >= 0.99 and act >= 0.95, detail


@pytest.mark.xfail(strict=True, reason=MISSED)
@pytest.mark.parametrize("condition", ["white10", "babble10"])
def test_natural_voices_10db_held_out(recognizer, condition):
    """The same at 10 dB SNR: right intent acted on or confirmed >= 90 %."""
    either, _, detail = _rates(held(recognizer, "natural", condition), recognizer.calibration)
    assert either >= 0.90, detail


@pytest.mark.xfail(strict=True, reason=MISSED)
def test_espeak_voices_clean_held_out(recognizer):
    """espeak-ng voices, clean: right intent acted on or confirmed >= 90 %."""
    either, _, detail = _rates(held(recognizer, "espeak", "clean"), recognizer.calibration)
    assert either >= 0.90, detail


def test_listen_answer_shapes(recognizer, tmp_path):
    good = answer(str(DATA / "ok_okay.wav"), recognizer, parse)
    assert set(good) == {"file", "ok", "outcome", "heard", "confidence", "intent"}
    assert good["ok"] and good["outcome"] == "act" and good["intent"]["kind"] == "approval"
    unsure = answer(str(DATA / "pos_x_l5.wav"), recognizer, parse)
    assert unsure["ok"] is False and unsure["outcome"] == "confirm" and unsure["intent"]["level"] == 5
    bad = answer(str(DATA / "oog_time.wav"), recognizer, parse)
    assert bad["ok"] is False and bad["outcome"] == "refuse" and "not understood" in bad["error"]
    assert "intent" not in bad
    silent = tmp_path / "silence.wav"
    audio.write_wav(silent, audio.Audio(np.zeros(16000, dtype=np.int16), 16000))
    quiet = answer(str(silent), recognizer, parse)
    assert quiet["ok"] is False and quiet["outcome"] == "refuse"


def test_noise_suppression_recovers_words_lost_in_noise(recognizer):
    """The same noisy recordings decoded without the noise suppression: clearly fewer right.

    First hypotheses, no refusal, the first 30 in-grammar fixtures at 10 dB SNR (over all
    89: 64 right with it, 34 without; docs/voice.md).
    """
    from fbcli.voice.decoder import Recognizer
    plain = Recognizer(recognizer.model, recognizer.fsg_path, suppress_noise=False)
    rows = [r for r in _manifest() if r["expected"] != "REJECT"][:30]
    rng = np.random.default_rng(7)
    with_it = without = 0
    for row in rows:
        sound = audio.add_white_noise(audio.load(DATA / row["file"]), 10.0, rng)
        expected = json.loads(row["expected"])
        with_it += _matches(expected, _intent(recognizer.recognise(sound).heard))
        without += _matches(expected, _intent(plain.recognise(sound).heard))
    plain.close()
    assert with_it >= without + 5, (with_it, without)


def _intent(heard: str) -> dict | None:
    from fbcli.errors import ParseError
    try:
        return parse(heard).to_json()
    except ParseError:
        return None
