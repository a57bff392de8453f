"""Audio in: read a WAV file of any common PCM/float layout, make it 16 kHz mono 16-bit.

Pure numpy (plus `scipy.signal.resample_poly`, imported only when a file is not at
16 kHz). A small RIFF reader of our own, because the stdlib `wave` module refuses
IEEE-float and some WAVE_FORMAT_EXTENSIBLE files that sox and recorders write.
"""
from __future__ import annotations

import os
import stat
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


#: What a WAV file may be (refused otherwise, before its samples are read): a spoken command lasts a
#: few seconds; MAX_SECONDS bounds the decode time, and MAX_RATE and MAX_CHANNELS the header values.
MAX_SECONDS = 60.0
MAX_RATE = 192000
MIN_RATE = 1000
MAX_CHANNELS = 32
_CHUNK_BYTES = 1 << 20           # samples are decoded this many bytes at a time (bounded memory)
_MAX_CHUNKS = 1000               # RIFF chunks looked at before 'data' (recorders write 2-5)


def _decoder(tag: int, bits: int):
    """bytes -> float64 samples in [-1, 1] for one sample format; None if it is not supported."""
    if tag == _FLOAT and bits in (32, 64):
        return lambda b: np.frombuffer(b, dtype="<f4" if bits == 32 else "<f8").astype(np.float64)
    if tag == _PCM and bits == 8:
        return lambda b: (np.frombuffer(b, dtype=np.uint8).astype(np.float64) - 128.0) / 128.0
    if tag == _PCM and bits == 16:
        return lambda b: np.frombuffer(b, dtype="<i2").astype(np.float64) / 32768.0
    if tag == _PCM and bits == 24:
        def pcm24(b: bytes) -> np.ndarray:
            u = np.frombuffer(b, dtype=np.uint8).reshape(-1, 3).astype(np.int32)
            v = u[:, 0] | (u[:, 1] << 8) | (u[:, 2] << 16)
            return np.where(v >= 1 << 23, v - (1 << 24), v).astype(np.float64) / float(1 << 23)
        return pcm24
    if tag == _PCM and bits == 32:
        return lambda b: np.frombuffer(b, dtype="<i4").astype(np.float64) / float(1 << 31)
    return None


def _chunks(f, p: str):
    """(id, size, offset of its data) of each RIFF chunk after the WAVE header, reading only headers."""
    pos = 12
    for _ in range(_MAX_CHUNKS):
        f.seek(pos)
        head = f.read(8)
        if len(head) < 8:
            return
        cid, size = head[:4], struct.unpack("<I", head[4:])[0]
        yield cid, size, pos + 8
        pos += 8 + size + (size & 1)
    raise _bad(p, f"more than {_MAX_CHUNKS} RIFF chunks before the samples",
               f"más de {_MAX_CHUNKS} bloques RIFF antes de las muestras")


def read_mono(path: str | Path) -> tuple[np.ndarray, int]:
    """The mean of the channels as float64 in [-1, 1], and the sample rate; VoiceError for a bad file.

    Streamed: only chunk headers and the 'fmt ' chunk are read whole; the samples are decoded
    _CHUNK_BYTES at a time into the mono result, so memory is bounded by MAX_SECONDS * MAX_RATE
    samples whatever the header claims. A missing, empty, unsupported or too long file is refused.
    """
    p = str(path)
    try:
        f = open(p, "rb")
    except FileNotFoundError:
        raise _bad(p, "no such file", "no existe el fichero") from None
    except OSError as e:
        raise _bad(p, f"cannot read it ({e.strerror})", f"no se puede leer ({e.strerror})") from None
    try:
        with f:
            st = os.fstat(f.fileno())
            if not stat.S_ISREG(st.st_mode):
                raise _bad(p, "not a regular file", "no es un fichero normal")
            head = f.read(12)
            if len(head) < 12 or head[:4] != b"RIFF" or head[8:12] != b"WAVE":
                raise _bad(p, "not a WAV file (no RIFF/WAVE header)",
                           "no es un fichero WAV (falta la cabecera RIFF/WAVE)")
            fmt = data = None
            for cid, size, at in _chunks(f, p):
                if cid == b"fmt ":
                    f.seek(at)
                    fmt = f.read(min(size, 64))
                elif cid == b"data":
                    data = (at, max(0, min(size, st.st_size - at)))     # a truncated chunk keeps what is there
                    break
            if fmt is None or len(fmt) < 16 or data is None:
                raise _bad(p, "a WAV file without its 'fmt ' or 'data' chunk", "un WAV sin bloque «fmt » o «data»")
            tag, channels, rate, _, _, bits = struct.unpack("<HHIIHH", fmt[:16])
            if tag == _EXTENSIBLE and len(fmt) >= 26:
                tag = struct.unpack("<H", fmt[24:26])[0]
            if not (1 <= channels <= MAX_CHANNELS and MIN_RATE <= rate <= MAX_RATE) or bits not in (8, 16, 24, 32, 64):
                raise _bad(p, f"unsupported WAV layout ({channels} channels, {rate} Hz, {bits} bits; at most "
                              f"{MAX_CHANNELS} channels, {MIN_RATE}-{MAX_RATE} Hz)",
                           f"formato WAV no admitido ({channels} canales, {rate} Hz, {bits} bits; como mucho "
                           f"{MAX_CHANNELS} canales, {MIN_RATE}-{MAX_RATE} Hz)")
            decode = _decoder(tag, bits)
            if decode is None:
                raise _bad(p, f"unsupported WAV encoding (format tag {tag:#06x}, {bits} bits)",
                           f"codificación WAV no admitida (formato {tag:#06x}, {bits} bits)")
            frame = bits // 8 * channels
            frames = data[1] // frame
            if frames == 0:
                raise _bad(p, "the WAV file holds no audio samples", "el fichero WAV no contiene muestras de audio")
            if frames > MAX_SECONDS * rate:
                raise _bad(p, f"{frames / rate:.0f} s of audio; at most {MAX_SECONDS:.0f} s is read "
                              "(one utterance a file)",
                           f"{frames / rate:.0f} s de audio; se leen como mucho {MAX_SECONDS:.0f} s "
                           "(una frase por fichero)")
            mono = np.empty(frames, dtype=np.float64)
            step = max(1, _CHUNK_BYTES // frame)
            f.seek(data[0])
            done = 0
            while done < frames:
                raw = f.read(min(step, frames - done) * frame)
                n = len(raw) // frame
                if n == 0:
                    break
                x = decode(raw[:n * frame]).reshape(n, channels)
                mono[done:done + n] = x.mean(axis=1) if channels > 1 else x[:, 0]
                done += n
    except OSError as e:
        raise _bad(p, f"cannot read it ({e.strerror})", f"no se puede leer ({e.strerror})") from None
    if done == 0:
        raise _bad(p, "the WAV file holds no audio samples", "el fichero WAV no contiene muestras de audio")
    mono = mono[:done]
    np.nan_to_num(mono, copy=False, nan=0.0, posinf=1.0, neginf=-1.0)      # float WAVs may hold NaN/inf
    return np.clip(mono, -1.0, 1.0, out=mono), rate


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
    x, r = read_mono(path)
    return Audio(to_int16(resample(x, r, rate)), rate)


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
