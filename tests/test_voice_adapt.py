"""The MLLR adaptation of the en-us model (scripts/adapt_voice.py) and how the recogniser loads it."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
DATA = Path(__file__).parent / "data" / "voice"


@pytest.fixture(scope="module")
def adapt():
    pytest.importorskip("pocketsphinx")
    import adapt_voice
    return adapt_voice


def test_the_solution_recovers_a_known_transform(adapt):
    """Statistics whose first-order sums are exactly occ * (A mu + b) give back A and b."""
    rng = np.random.default_rng(3)
    means = rng.normal(size=(4, 3, 16, 13))
    var = rng.uniform(0.5, 2.0, size=means.shape)
    A = np.stack([np.eye(13) + 0.1 * rng.normal(size=(13, 13)) for _ in range(3)])
    b = rng.normal(size=(3, 13))
    occ = rng.uniform(1.0, 5.0, size=means.shape[:3])
    first = occ[..., None] * adapt.transform_means(means, A, b)
    A2, b2 = adapt.estimate((occ, first), means, var)
    assert np.allclose(A2, A, atol=1e-4) and np.allclose(b2, b, atol=1e-4)


def test_features_are_pocketsphinx_s_own(adapt):
    """The front end through ctypes (fbcli/voice/features.py) makes the cepstra the decoder makes:
    decoding them gives the same hypothesis and path score as a fresh decoder decoding the audio.
    Primed, the noise statistics are those the decoder has after hearing the recording once."""
    import warnings

    from fbcli.voice import audio, decoder, denoise
    from fbcli.voice.engine import open_recognizer
    from fbcli.voice.features import Cepstra
    rec = open_recognizer("en")
    d = rec._dec
    d.activate_search(decoder.GRAMMAR_SEARCH)

    def decode(cep=None, raw=None):
        d.start_utt()
        d.process_cep(cep.tobytes(), full_utt=True) if cep is not None else d.process_raw(raw, full_utt=True)
        d.end_utt()
        return d.hyp().hypstr, d.hyp().score, d.n_frames()

    for name in ("cmd_store_hammer_near.wav", "pos_x_l2.wav"):
        a = denoise.prepare(audio.load(DATA / name))[0]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            d.start_stream()                    # the noise statistics as a fresh decoder has them
        from_raw = decode(raw=a.raw())
        assert decode(Cepstra.of(d)(a.samples)) == from_raw, name
        assert decode(Cepstra.of(d, prime=True)(a.samples)) == decode(raw=a.raw()), name   # after hearing it
    feats = adapt.features(Cepstra.of(d)(a.samples))
    assert feats.shape[1] == 39 and np.allclose(feats[:, 13:].mean(axis=0), 0.0, atol=0.5)


def test_an_identity_transform_changes_nothing_and_the_shipped_one_is_loaded(adapt, tmp_path):
    """pocketsphinx reads the file written (an identity transform decodes exactly as no transform);
    the bundled model carries fbcli's transform, and the recogniser hands it to the decoder."""
    from fbcli.voice import audio, decoder, denoise
    from fbcli.voice.engine import open_recognizer
    from fbcli.voice.models import BUNDLED_MLLR, find_model
    ident = tmp_path / "identity.mllr"
    adapt.write_mllr(ident, np.stack([np.eye(13)] * 3), np.zeros((3, 13)))
    plain = open_recognizer("en", settings={"mllr": None})
    raw = plain._cepstra(denoise.prepare(audio.load(DATA / "pos_x_l2.wav"))[0].samples)
    same = open_recognizer("en", settings={"mllr": str(ident)})
    assert plain._decode(decoder.GRAMMAR_SEARCH, raw)[:2] == same._decode(decoder.GRAMMAR_SEARCH, raw)[:2]
    assert BUNDLED_MLLR.is_file() and find_model("en").mllr == str(BUNDLED_MLLR)
    shipped = open_recognizer("en")
    assert shipped.mllr == str(BUNDLED_MLLR) and not shipped.mllr_noisy
    assert shipped._decode(decoder.GRAMMAR_SEARCH, raw, adapted=True)[1] != plain._decode(decoder.GRAMMAR_SEARCH, raw)[1]


def test_the_transform_adapts_clean_recordings_only(tmp_path):
    """A recording the front end cleans is decoded by the model as it is: the same as with no transform;
    a clean one by the adapted model."""
    pytest.importorskip("pocketsphinx")
    from fbcli.voice import audio
    from fbcli.voice.engine import open_recognizer
    clean = audio.load(DATA / "pos_x_l2.wav")
    noisy = audio.add_white_noise(clean, 10.0, np.random.default_rng(0))
    shipped, plain = open_recognizer("en"), open_recognizer("en", settings={"mllr": None})
    a, b = shipped.recognise(noisy), plain.recognise(noisy)
    assert a.denoised and (a.heard, a.ratio, a.evidence) == (b.heard, b.ratio, b.evidence)
    a, b = shipped.recognise(clean), plain.recognise(clean)
    assert not a.denoised and a.ratio != b.ratio


def test_a_model_directory_s_own_transform_is_used(tmp_path):
    """A user's model directory (models.from_directory) may carry an MLLR transform beside the model."""
    from fbcli.voice import models
    (tmp_path / "acoustic").mkdir()
    (tmp_path / "acoustic" / "mdef").write_text("x")
    (tmp_path / "en.dict").write_text("hello h eh l ow\n")
    assert models.from_directory("en", tmp_path, "test").mllr is None
    (tmp_path / "speaker.mllr").write_text("1\n3\n")
    assert models.from_directory("en", tmp_path, "test").mllr == str(tmp_path / "speaker.mllr")
