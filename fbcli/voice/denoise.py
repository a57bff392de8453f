"""Noise suppression before recognition: an SNR estimate, and an MMSE log-spectral amplitude filter.

The en-us acoustic model was trained on clean read speech; stationary background noise
(fans, white noise) fills the upper filterbank channels and the recogniser loses the
words. When the estimated SNR of a recording is low, its short-time spectrum is
cleaned first, by the MMSE log-spectral amplitude estimator of Ephraim and Malah (1985)
with the decision-directed a-priori SNR. The noise spectrum is the mean power of the
quietest frames, so it needs some pause in the recording (push-to-talk and the fixtures
have lead-in and lead-out); clean recordings are passed through unchanged.
"""
from __future__ import annotations

import numpy as np
from scipy.special import exp1

from fbcli.voice.audio import Audio, frame_power

NOISY_BELOW_DB = 30.0   # estimated SNR under which a recording is cleaned (docs/voice.md)
FFT, HOP = 512, 128     # 32 ms windows, 8 ms hop at 16 kHz (square-root Hann: perfect reconstruction)
QUIET_FRACTION = 0.15   # the quietest 15 % of the frames estimate the noise spectrum
ALPHA = 0.98            # decision-directed smoothing of the a-priori SNR
GAIN_FLOOR_DB = -25.0   # never attenuate more than this (less musical noise)


def estimate_snr_db(audio: Audio) -> float:
    """Loud frames' power over quiet frames' power, in dB (10 ms frames).

    Loud: the top 3/7 of the frames by energy; quiet: the bottom 1/7. Digital silence
    gives a very large value; a recording with no pause underestimates the SNR.
    """
    e = np.sort(frame_power(audio)) + 1e-3
    if len(e) < 7:
        return float("inf")
    k = len(e) // 7
    return float(10.0 * np.log10(e[-3 * k:].mean() / e[:k].mean()))


def _frames(x: np.ndarray, window: np.ndarray) -> np.ndarray:
    padded = np.concatenate([np.zeros(FFT), x, np.zeros(FFT)])
    m = 1 + (len(padded) - FFT) // HOP
    idx = np.arange(FFT)[None, :] + HOP * np.arange(m)[:, None]
    return np.fft.rfft(padded[idx] * window, axis=1)


def _overlap_add(spec: np.ndarray, window: np.ndarray, length: int) -> np.ndarray:
    frames = np.fft.irfft(spec, n=FFT, axis=1) * window
    out = np.zeros(HOP * (len(spec) - 1) + FFT)
    norm = np.zeros_like(out)
    for i, f in enumerate(frames):
        out[i * HOP:i * HOP + FFT] += f
        norm[i * HOP:i * HOP + FFT] += window ** 2
    return (out / np.maximum(norm, 1e-12))[FFT:FFT + length]


def lsa_gains(power: np.ndarray, noise: np.ndarray) -> np.ndarray:
    """Per-frame, per-bin MMSE-LSA gains: G = xi/(1+xi) * exp(E1(v)/2), v = xi/(1+xi) * gamma.

    gamma = |Y|^2 / N (a-posteriori SNR); xi (a-priori SNR) by the decision-directed rule
    xi_t = ALPHA * |G_{t-1} Y_{t-1}|^2 / N + (1 - ALPHA) * max(gamma_t - 1, 0).
    """
    floor = 10.0 ** (GAIN_FLOOR_DB / 20.0)
    gains = np.empty_like(power)
    previous = np.zeros(power.shape[1])
    for t in range(power.shape[0]):
        gamma = power[t] / noise
        xi = np.maximum(ALPHA * previous / noise + (1.0 - ALPHA) * np.maximum(gamma - 1.0, 0.0), 1e-3)
        ratio = xi / (1.0 + xi)
        g = np.clip(ratio * np.exp(0.5 * exp1(np.maximum(ratio * gamma, 1e-8))), floor, 1.0)
        gains[t] = g
        previous = g * g * power[t]
    return gains


def suppress_noise(audio: Audio) -> Audio:
    """The recording with its stationary noise attenuated (same length and rate)."""
    x = audio.samples.astype(np.float64)
    if len(x) < 2 * FFT:
        return audio
    window = np.sqrt(np.hanning(FFT + 1)[:-1])
    spec = _frames(x, window)
    power = np.abs(spec) ** 2
    inner = power[FFT // HOP:len(x) // HOP + 1]          # frames wholly inside the recording
    quiet = np.argsort(inner.sum(axis=1))[:max(int(len(inner) * QUIET_FRACTION), 1)]
    noise = inner[quiet].mean(axis=0) + 1e-10
    y = _overlap_add(spec * lsa_gains(power, noise), window, len(x))
    return Audio(np.clip(np.round(y), -32768, 32767).astype(np.int16), audio.rate)


def dither(audio: Audio, seed: int = 0) -> Audio:
    """Add +-1 LSB triangular dither (fixed seed: the same file always decodes the same).

    Digital silence (synthesised or edited files) has zero energy, whose logarithm
    drags the cepstral mean of the whole utterance: the recogniser lost a third of the
    fixtures' sentences on undithered files (docs/voice.md).
    """
    rng = np.random.default_rng(seed)
    n = len(audio.samples)
    noise = rng.integers(0, 2, n) - rng.integers(0, 2, n)
    y = audio.samples.astype(np.int32) + noise
    return Audio(np.clip(y, -32768, 32767).astype(np.int16), audio.rate)


def prepare(audio: Audio, below_db: float = NOISY_BELOW_DB) -> tuple[Audio, float, bool]:
    """(audio to decode, estimated SNR in dB, whether it was cleaned), dithered either way."""
    snr = estimate_snr_db(audio)
    if snr < below_db:
        return dither(suppress_noise(audio)), snr, True
    return dither(audio), snr, False
