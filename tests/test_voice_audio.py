"""Audio in: WAV layouts, channel mixing, resampling, noise at a given SNR (numpy only, no decoder)."""
from __future__ import annotations

import struct

import numpy as np
import pytest

from fbcli.voice import audio
from fbcli.voice.errors import VoiceError


def _wav(path, data: bytes, *, rate: int, channels: int, bits: int, tag: int = 1) -> str:
    fmt = struct.pack("<HHIIHH", tag, channels, rate, rate * channels * bits // 8, channels * bits // 8, bits)
    body = b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", len(data)) + data
    path.write_bytes(b"RIFF" + struct.pack("<I", 4 + len(body)) + b"WAVE" + body)
    return str(path)


def _tone(rate: int, hz: float = 440.0, seconds: float = 0.5, amp: float = 0.5) -> np.ndarray:
    t = np.arange(int(rate * seconds)) / rate
    return amp * np.sin(2 * np.pi * hz * t)


def _peak_hz(a: audio.Audio) -> float:
    spec = np.abs(np.fft.rfft(a.samples.astype(float)))
    return float(np.fft.rfftfreq(len(a.samples), 1 / a.rate)[np.argmax(spec)])


def test_16k_mono_16bit_is_read_exactly(tmp_path):
    x = (np.arange(-2000, 2000, 7)).astype("<i2")
    a = audio.load(_wav(tmp_path / "a.wav", x.tobytes(), rate=16000, channels=1, bits=16))
    assert a.rate == 16000 and np.array_equal(a.samples, x)


@pytest.mark.parametrize("bits,tag", [(8, 1), (24, 1), (32, 1), (32, 3)])
def test_other_sample_formats(tmp_path, bits, tag):
    x = _tone(16000)
    if tag == 3:
        data = x.astype("<f4").tobytes()
    elif bits == 8:
        data = np.round(x * 127 + 128).astype(np.uint8).tobytes()
    elif bits == 24:
        v = np.round(x * (2 ** 23 - 1)).astype(np.int32)
        data = b"".join(int(s).to_bytes(3, "little", signed=True) for s in v)
    else:
        data = np.round(x * (2 ** 31 - 1)).astype("<i4").tobytes()
    a = audio.load(_wav(tmp_path / "f.wav", data, rate=16000, channels=1, bits=bits, tag=tag))
    assert np.max(np.abs(a.samples.astype(float) / 32768 - x)) < 0.01


def test_stereo_44k1_becomes_16k_mono(tmp_path):
    left, right = _tone(44100, 440.0), _tone(44100, 440.0)
    st = np.stack([left, right], axis=1)
    data = np.round(st * 32767).astype("<i2").tobytes()
    a = audio.load(_wav(tmp_path / "s.wav", data, rate=44100, channels=2, bits=16))
    assert a.rate == 16000
    assert abs(a.seconds - 0.5) < 0.01
    assert abs(_peak_hz(a) - 440.0) < 5.0


def test_opposite_channels_cancel_in_the_mix(tmp_path):
    x = _tone(16000)
    data = np.round(np.stack([x, -x], axis=1) * 32767).astype("<i2").tobytes()
    a = audio.load(_wav(tmp_path / "c.wav", data, rate=16000, channels=2, bits=16))
    assert np.max(np.abs(a.samples)) <= 1


def test_not_a_wav_and_missing_file(tmp_path):
    p = tmp_path / "x.wav"
    p.write_bytes(b"hello, not audio")
    with pytest.raises(VoiceError) as e:
        audio.load(p)
    assert "not a WAV" in e.value.message("en") and "WAV" in e.value.message("es")
    with pytest.raises(VoiceError, match="no such file"):
        audio.load(tmp_path / "missing.wav")


def test_white_noise_at_10_db_snr():
    x = audio.Audio(np.round(_tone(16000, seconds=1.0) * 20000).astype(np.int16), 16000)
    noisy = audio.add_white_noise(x, 10.0, np.random.default_rng(3))
    noise = noisy.samples.astype(float) - x.samples.astype(float)
    snr = 10 * np.log10(np.mean(x.samples.astype(float) ** 2) / np.mean(noise ** 2))
    assert abs(snr - 10.0) < 0.3
    again = audio.add_white_noise(x, 10.0, np.random.default_rng(3))
    assert np.array_equal(noisy.samples, again.samples)          # seeded: reproducible


def test_babble_is_other_speech_at_the_asked_snr_and_seeded():
    from fbcli.voice.audio import Audio, add_babble, speech_power
    rng = np.random.default_rng(1)
    t = np.arange(16000) / 16000.0
    speech = Audio((8000 * np.sin(2 * np.pi * 220 * t)).astype(np.int16), 16000)
    others = [Audio((3000 * np.sin(2 * np.pi * f * t[: 8000 + 1000 * i])).astype(np.int16), 16000)
              for i, f in enumerate((310.0, 450.0, 520.0, 700.0, 90.0))]
    noisy = add_babble(speech, 10.0, others, np.random.default_rng(5))
    noise = noisy.samples.astype(float) - speech.samples.astype(float)
    snr = 10 * np.log10(speech_power(speech.samples.astype(float)) / np.mean(noise ** 2))
    assert abs(snr - 10.0) < 0.3
    again = add_babble(speech, 10.0, others, np.random.default_rng(5))
    assert np.array_equal(noisy.samples, again.samples)
    assert not np.array_equal(noisy.samples, add_babble(speech, 10.0, others, rng).samples)
