"""Audio in: read a WAV file of any common PCM/float layout, make it 16 kHz mono 16-bit.

Pure numpy (plus `scipy.signal.resample_poly`, imported only when a file is not at
16 kHz). A small RIFF reader of our own, because the stdlib `wave` module refuses
IEEE-float and some WAVE_FORMAT_EXTENSIBLE files that sox and recorders write.
"""
from __future__ import annotations

import struct
import wave
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np
from scipy.signal import resample_poly

from fbcli.voice.errors import VoiceError

RATE = 16000                     # what the acoustic models were trained on
_PCM, _FLOAT, _EXTENSIBLE = 0x0001, 0x0003, 0xFFFE


@dataclass(frozen=True)
class Audio:
    """Mono 16-bit samples at `rate` Hz."""

    samples: np.ndarray          # int16, shape (n,)
    rate: int

    @property
    def seconds(self) -> float:
        return len(self.samples) / float(self.rate)

    def raw(self) -> bytes:
        """Little-endian 16-bit PCM bytes, what pocketsphinx's `process_raw` takes."""
        return self.samples.astype("<i2", copy=False).tobytes()


def _bad(path: str, en: str, es: str) -> VoiceError:
    return VoiceError(f"{path}: {en}", f"{path}: {es}")


def read_wav(path: str | Path) -> tuple[np.ndarray, int]:
    """Samples as float64 in [-1, 1], shape (frames, channels), and the sample rate."""
    p = str(path)
    try:
        data = Path(p).read_bytes()
    except FileNotFoundError:
        raise _bad(p, "no such file", "no existe el fichero") from None
    except OSError as e:
        raise _bad(p, f"cannot read it ({e.strerror})", f"no se puede leer ({e.strerror})") from None
    if len(data) < 12 or data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        raise _bad(p, "not a WAV file (no RIFF/WAVE header)", "no es un fichero WAV (falta la cabecera RIFF/WAVE)")
    fmt = None
    body = None
    pos = 12
    while pos + 8 <= len(data):
        cid, size = data[pos:pos + 4], struct.unpack("<I", data[pos + 4:pos + 8])[0]
        chunk = data[pos + 8:pos + 8 + size]
        if cid == b"fmt ":
            fmt = chunk
        elif cid == b"data":
            body = chunk            # a truncated data chunk keeps what is there
            break
        pos += 8 + size + (size & 1)
    if fmt is None or len(fmt) < 16 or body is None:
        raise _bad(p, "a WAV file without its 'fmt ' or 'data' chunk", "un WAV sin bloque 'fmt ' o 'data'")
    tag, channels, rate, _, align, bits = struct.unpack("<HHIIHH", fmt[:16])
    if tag == _EXTENSIBLE and len(fmt) >= 26:
        tag = struct.unpack("<H", fmt[24:26])[0]
    if channels < 1 or rate < 1000 or bits not in (8, 16, 24, 32, 64):
        raise _bad(p, f"unsupported WAV layout ({channels} channels, {rate} Hz, {bits} bits)",
                   f"formato WAV no admitido ({channels} canales, {rate} Hz, {bits} bits)")
    width = bits // 8
    n = len(body) // (width * channels)
    body = body[:n * width * channels]
    if tag == _FLOAT and bits in (32, 64):
        x = np.frombuffer(body, dtype="<f4" if bits == 32 else "<f8").astype(np.float64)
    elif tag == _PCM and bits == 8:
        x = (np.frombuffer(body, dtype=np.uint8).astype(np.float64) - 128.0) / 128.0
    elif tag == _PCM and bits == 16:
        x = np.frombuffer(body, dtype="<i2").astype(np.float64) / 32768.0
    elif tag == _PCM and bits == 24:
        b = np.frombuffer(body, dtype=np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        x = np.where(v >= 1 << 23, v - (1 << 24), v).astype(np.float64) / float(1 << 23)
    elif tag == _PCM and bits == 32:
        x = np.frombuffer(body, dtype="<i4").astype(np.float64) / float(1 << 31)
    else:
        raise _bad(p, f"unsupported WAV encoding (format tag {tag:#06x}, {bits} bits)",
                   f"codificación WAV no admitida (formato {tag:#06x}, {bits} bits)")
    return np.clip(x.reshape(-1, channels), -1.0, 1.0), rate


def to_mono(frames: np.ndarray) -> np.ndarray:
    """The mean of the channels (frames x channels -> frames)."""
    return frames.mean(axis=1) if frames.ndim == 2 else frames


def resample(x: np.ndarray, rate: int, target: int = RATE) -> np.ndarray:
    """Polyphase resampling from `rate` to `target` Hz (scipy.signal.resample_poly, anti-aliased)."""
    if rate == target or len(x) == 0:
        return x
    ratio = Fraction(target, rate).limit_denominator(1000)
    return resample_poly(x, ratio.numerator, ratio.denominator)


def to_int16(x: np.ndarray) -> np.ndarray:
    """Float samples in [-1, 1] to 16-bit integers (clipped, rounded; exact for 16-bit input)."""
    return np.clip(np.round(x * 32768.0), -32768, 32767).astype(np.int16)


def load(path: str | Path, rate: int = RATE) -> Audio:
    """A WAV file as 16 kHz mono 16-bit `Audio` (other rates resampled, channels averaged)."""
    frames, r = read_wav(path)
    return Audio(to_int16(resample(to_mono(frames), r, rate)), rate)


def from_int16(samples: np.ndarray, rate: int) -> Audio:
    """Recorded 16-bit samples (any channel count as frames x channels) as 16 kHz mono `Audio`."""
    x = np.asarray(samples)
    if x.dtype != np.int16:
        raise ValueError("expected int16 samples")
    f = x.astype(np.float64) / 32768.0
    if f.ndim == 2:
        f = to_mono(f)
    return Audio(to_int16(resample(f, rate, RATE)), RATE)


def frame_power(audio: Audio, frame: int = RATE // 100) -> np.ndarray:
    """Mean square of each whole `frame`-sample frame (10 ms at 16 kHz); a tail shorter than one is left out."""
    x = audio.samples.astype(np.float64)
    n = len(x) // frame
    return np.mean(x[:n * frame].reshape(n, frame) ** 2, axis=1) if n else np.zeros(0)


def speech_power(x: np.ndarray) -> float:
    """Mean square over the samples louder than -40 dB of the peak (leading and trailing
    silence do not lower it)."""
    peak = np.max(np.abs(x)) if len(x) else 0.0
    active = x[np.abs(x) > peak * 0.01] if peak > 0 else x
    return float(np.mean(active ** 2)) if len(active) else 0.0


def _with_noise(audio: Audio, noise: np.ndarray, snr_db: float) -> Audio:
    """`audio` plus `noise` scaled to SNR = 10 log10(P_speech / P_noise) = `snr_db`."""
    x = audio.samples.astype(np.float64)
    p_noise = float(np.mean(noise ** 2)) if len(noise) else 0.0
    gain = np.sqrt(speech_power(x) / (10.0 ** (snr_db / 10.0)) / p_noise) if p_noise > 0 else 0.0
    noisy = x + gain * noise
    return Audio(np.clip(np.round(noisy), -32768, 32767).astype(np.int16), audio.rate)


def add_white_noise(audio: Audio, snr_db: float, rng: np.random.Generator) -> Audio:
    """The same audio plus Gaussian white noise at `snr_db` dB below the speech power (speech_power)."""
    x = audio.samples.astype(np.float64)
    sigma = np.sqrt(speech_power(x) / (10.0 ** (snr_db / 10.0)))
    noisy = x + rng.normal(0.0, sigma, size=x.shape)
    return Audio(np.clip(np.round(noisy), -32768, 32767).astype(np.int16), audio.rate)


def babble(others: list[Audio], length: int, rng: np.random.Generator, voices: int = 4) -> np.ndarray:
    """Babble-like noise: `voices` of the `others` (drawn by `rng`), each looped from a random
    offset to `length` samples and brought to one speech power, summed."""
    out = np.zeros(length)
    picks = rng.choice(len(others), size=min(voices, len(others)), replace=False)
    for i in picks:
        y = others[int(i)].samples.astype(np.float64)
        if not len(y) or speech_power(y) == 0:
            continue
        y = np.roll(np.resize(y, length), int(rng.integers(0, max(len(y), 1))))
        out += y / np.sqrt(speech_power(y))
    return out


def add_babble(audio: Audio, snr_db: float, others: list[Audio], rng: np.random.Generator) -> Audio:
    """The same audio plus babble of other utterances (`babble`) at `snr_db` dB SNR."""
    return _with_noise(audio, babble(others, len(audio.samples), rng), snr_db)


def write_wav(path: str | Path, audio: Audio) -> None:
    """A 16-bit mono PCM WAV (used by the recorder and the tests)."""
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(audio.rate)
        w.writeframes(audio.raw())
