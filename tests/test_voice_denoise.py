"""Noise suppression and dither before recognition (fbcli/voice/denoise.py), on the speech fixtures."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fbcli.voice import audio, denoise

DATA = Path(__file__).parent / "data" / "voice"


def _speech() -> audio.Audio:
    return audio.load(DATA / "cmd_store_screwdriver_shelf.wav")


def _snr(reference: np.ndarray, estimate: np.ndarray) -> float:
    err = estimate.astype(np.float64) - reference.astype(np.float64)
    return 10 * np.log10(np.mean(reference.astype(np.float64) ** 2) / np.mean(err ** 2))


def test_snr_estimate_tells_clean_from_noisy():
    clean = _speech()
    assert denoise.estimate_snr_db(clean) > denoise.NOISY_BELOW_DB
    noisy = audio.add_white_noise(clean, 10.0, np.random.default_rng(1))
    assert 5.0 < denoise.estimate_snr_db(noisy) < denoise.NOISY_BELOW_DB
    assert denoise.estimate_snr_db(audio.Audio(np.zeros(100, dtype=np.int16), 16000)) == float("inf")


def test_suppression_brings_the_signal_closer_to_the_clean_speech():
    clean = _speech()
    noisy = audio.add_white_noise(clean, 10.0, np.random.default_rng(2))
    cleaned = denoise.suppress_noise(noisy)
    assert len(cleaned.samples) == len(noisy.samples) and cleaned.rate == noisy.rate
    before, after = _snr(clean.samples, noisy.samples), _snr(clean.samples, cleaned.samples)
    assert after > before + 3.0, (before, after)


def test_lsa_gains_pass_strong_bins_and_attenuate_noise_alone():
    noise = np.ones(4)
    power = np.array([[1000.0, 1.0, 1000.0, 1.0]] * 20)
    g = denoise.lsa_gains(power, noise)
    assert g[-1, 0] > 0.95 and g[-1, 2] > 0.95
    assert g[-1, 1] < 0.3 and g[-1, 3] >= 10 ** (denoise.GAIN_FLOOR_DB / 20) - 1e-12


def test_prepare_leaves_clean_speech_alone_but_for_the_dither():
    clean = _speech()
    out, snr, cleaned = denoise.prepare(clean)
    assert not cleaned and snr > denoise.NOISY_BELOW_DB
    diff = out.samples.astype(np.int32) - clean.samples.astype(np.int32)
    assert np.abs(diff).max() <= 1 and np.count_nonzero(diff) > 0


def test_prepare_cleans_noisy_speech():
    noisy = audio.add_white_noise(_speech(), 10.0, np.random.default_rng(3))
    out, snr, cleaned = denoise.prepare(noisy)
    assert cleaned and not np.array_equal(out.samples, noisy.samples)


def test_dither_is_repeatable_and_fills_digital_silence():
    silence = audio.Audio(np.zeros(16000, dtype=np.int16), 16000)
    a, b = denoise.dither(silence), denoise.dither(silence)
    assert np.array_equal(a.samples, b.samples)
    assert set(np.unique(a.samples)) <= {-1, 0, 1} and np.count_nonzero(a.samples) > 4000


def test_front_end_options_are_split_from_the_decoder_options():
    front, rest = denoise.FrontEnd.split({"gain_floor_db": -20.0, "noise": "minstats", "topn": 8})
    assert front.gain_floor_db == -20.0 and front.noise == "minstats" and rest == {"topn": 8}
    assert denoise.FrontEnd.split(None) == (denoise.FrontEnd(), {})


def test_tracked_noise_follows_a_noise_that_changes_level():
    rng = np.random.default_rng(4)
    power = rng.exponential(1.0, size=(400, 8))
    power[200:] *= 100.0                                  # the noise 20 dB louder half way
    est = denoise.tracked_noise(power, window=60, bias=1.5)
    assert 0.3 < est[100].mean() < 3.0 and 30.0 < est[300].mean() < 300.0


def test_trim_cuts_the_noise_around_the_speech_and_the_gate_quietens_it():
    speech = _speech()
    pause = np.zeros(16000, dtype=np.int16)
    padded = audio.Audio(np.concatenate([pause, speech.samples, pause]), 16000)
    noisy = audio.add_white_noise(padded, 10.0, np.random.default_rng(5))
    trimmed = denoise.suppress_noise(noisy, denoise.FrontEnd(trim_s=0.1))
    loud = np.flatnonzero(np.abs(speech.samples.astype(np.int32)) > 0.01 * np.abs(speech.samples).max())
    extent = int(loud[-1] - loud[0])                      # the speech itself, without its own pauses
    assert extent < len(trimmed.samples) < extent + 2 * 0.1 * 16000 + 4000, (extent, len(trimmed.samples))
    plain = denoise.suppress_noise(noisy)
    gated = denoise.suppress_noise(noisy, denoise.FrontEnd(gate_db=20.0))
    lead = slice(0, 12000)                                # the pause before the speech

    def power(a):
        return float(np.mean(a.samples[lead].astype(np.float64) ** 2))
    assert power(gated) < power(plain) / 10.0


def test_the_shipped_front_end_tracks_the_noise_and_adds_a_faint_floor():
    front = denoise.FrontEnd()
    assert front.noise == "minstats" and front.comfort_db > 0
    speech = _speech()
    noisy = audio.add_white_noise(speech, 10.0, np.random.default_rng(6))
    bare = denoise.suppress_noise(noisy, denoise.FrontEnd(comfort_db=0.0))
    shipped = denoise.suppress_noise(noisy)
    added = shipped.samples.astype(np.float64) - bare.samples.astype(np.float64)
    level = 10 * np.log10(audio.speech_power(noisy.samples.astype(np.float64)) / np.mean(added ** 2))
    assert abs(level - front.comfort_db) < 1.0, level
    assert np.array_equal(shipped.samples, denoise.suppress_noise(noisy).samples)     # seeded
