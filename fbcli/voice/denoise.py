"""Noise suppression before recognition: an SNR estimate, and an MMSE log-spectral amplitude filter.

The en-us acoustic model was trained on clean read speech; background noise fills the
filterbank channels and the recogniser loses the words. When the estimated SNR of a recording
is low, its short-time spectrum is cleaned first, by the MMSE log-spectral amplitude estimator
of Ephraim and Malah (1985) with the decision-directed a-priori SNR, the noise spectrum tracked
by minimum statistics (Martin 2001), and a faint white "comfort" noise (35 dB under the noisy
input's power: speech and noise together, `FrontEnd.comfort_ref`) is added after: the
residue the suppressor leaves (isolated bins of noise or of other voices) is masked by a
stationary floor, which the acoustic model's own noise removal takes out. `FrontEnd` holds how
(and the other ways measured: the mean of the quietest frames as the noise, speech-presence
weighting, band limits, gates and a trim around the speech; docs/voice.md, "Noise"). Clean
recordings are passed through unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
from scipy.ndimage import binary_dilation, median_filter, minimum_filter1d
from scipy.special import exp1

from fbcli.voice.audio import RATE, Audio, frame_power, speech_power

NOISY_BELOW_DB = 30.0   # estimated SNR under which a recording is cleaned (docs/voice.md)
FFT, HOP = 512, 128     # 32 ms windows, 8 ms hop at 16 kHz (square-root Hann: perfect reconstruction)
QUIET_FRACTION = 0.15   # the quietest 15 % of the frames estimate the noise spectrum
ALPHA = 0.98            # decision-directed smoothing of the a-priori SNR
GAIN_FLOOR_DB = -25.0   # never attenuate more than this (less musical noise)


@dataclass(frozen=True)
class FrontEnd:
    """How a recording is cleaned before decoding; the defaults are what fbcli ships (docs/voice.md,
    "Noise"). scripts/voice_levers.py measures other values (`--set field=value`)."""

    noisy_below_db: float = NOISY_BELOW_DB   # clean only recordings whose estimated SNR is under this
    noise: str = "minstats"        # noise spectrum: "minstats" (tracked minimum), "quiet" (mean of the quietest frames)
    quiet_fraction: float = QUIET_FRACTION
    minstats_window_s: float = 1.0  # minimum statistics: the window the smoothed power's minimum is over
    minstats_bias: float = 1.5     # ... and its bias compensation (the minimum underestimates the mean)
    over: float = 1.0              # noise over-estimation factor
    alpha: float = ALPHA
    gain_floor_db: float = GAIN_FLOOR_DB
    absence: float = 0.0           # a-priori speech absence probability q (OM-LSA, Cohen 2001); 0: plain LSA
    band_low_hz: float = 0.0       # bins outside [low, high] get the floor gain
    band_high_hz: float = RATE / 2
    gate_db: float = 0.0           # frames with no speech attenuated by this much more (0: no gate)
    gate_over_db: float = 6.0      # a frame holds speech: its cleaned power this far over the noise's
    gate_peak_db: float = 0.0      # ... and no more than this under the loud frames' (0: no such limit)
    trim_s: float = -1.0           # cut to the speech found +- this many seconds (negative: no cut)
    pitch_gate_db: float = 0.0    # frames away from the dominant voice's pitch track attenuated by this (0: none)
    gain_smooth: int = 0           # median filter of the gains over this many frames x bins (0: none)
    comfort_db: float = 35.0       # white noise this far under the reference power added after (0: none)
    comfort_ref: str = "input"     # the reference: "input" (audio.speech_power of the noisy recording: speech
                                   # and noise, so it rises with the noise) or "cleaned" (of the suppressor's output)

    @classmethod
    def split(cls, options: dict | None) -> tuple["FrontEnd", dict]:
        """(the front end with the options named after its fields, the other options)."""
        default = cls()
        names = {f.name for f in fields(cls)}
        options = options or {}
        mine = {k: type(getattr(default, k))(v) for k, v in options.items() if k in names}   # 35 -> 35.0
        return replace(default, **mine), {k: v for k, v in options.items() if k not in names}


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


def lsa_gains(power: np.ndarray, noise: np.ndarray, *, alpha: float = ALPHA,
              floor_db: float = GAIN_FLOOR_DB, absence: float = 0.0) -> np.ndarray:
    """Per-frame, per-bin MMSE-LSA gains: G = xi/(1+xi) * exp(E1(v)/2), v = xi/(1+xi) * gamma.

    gamma = |Y|^2 / N (a-posteriori SNR); xi (a-priori SNR) by the decision-directed rule
    xi_t = alpha * |G_{t-1} Y_{t-1}|^2 / N + (1 - alpha) * max(gamma_t - 1, 0). `noise`: one
    spectrum, or one a frame. With a speech absence probability q > 0, the OM-LSA gain
    G^p * G_min^(1-p), p = 1 / (1 + q/(1-q) (1+xi) exp(-v)) the speech presence probability.
    """
    floor = 10.0 ** (floor_db / 20.0)
    gains = np.empty_like(power)
    previous = np.zeros(power.shape[1])
    odds = absence / (1.0 - absence) if absence > 0 else 0.0
    for t in range(power.shape[0]):
        n = noise[t] if noise.ndim == 2 else noise
        gamma = power[t] / n
        xi = np.maximum(alpha * previous / n + (1.0 - alpha) * np.maximum(gamma - 1.0, 0.0), 1e-3)
        ratio = xi / (1.0 + xi)
        v = np.maximum(ratio * gamma, 1e-8)
        g = np.clip(ratio * np.exp(0.5 * exp1(v)), floor, 1.0)
        if odds:
            p = 1.0 / (1.0 + odds * (1.0 + xi) * np.exp(-np.minimum(v, 500.0)))
            g = g ** p * floor ** (1.0 - p)
        gains[t] = g
        previous = g * g * power[t]
    return gains


def tracked_noise(power: np.ndarray, window: int, bias: float, smooth: float = 0.85) -> np.ndarray:
    """Minimum statistics (after Martin 2001, offline): each bin's recursively smoothed power, its
    minimum over `window` frames centred on the frame, times `bias`; one spectrum a frame."""
    p = np.empty_like(power)
    p[0] = power[:max(window // 8, 1)].mean(axis=0)
    for t in range(1, len(power)):
        p[t] = smooth * p[t - 1] + (1.0 - smooth) * power[t]
    return minimum_filter1d(p, size=max(window, 1), axis=0, mode="nearest") * bias


def _speech_frames(clean_power: np.ndarray, noise: np.ndarray, over_db: float, peak_db: float = 0.0
                   ) -> np.ndarray:
    """Frames whose cleaned power over the speech band is `over_db` over the noise's (and, with
    `peak_db`, no more than that under the loudest tenth of the frames'), widened by 120 ms."""
    band = slice(int(300 * FFT / RATE), int(4000 * FFT / RATE))
    n = noise[:, band].sum(axis=1) if noise.ndim == 2 else noise[band].sum()
    e = clean_power[:, band].sum(axis=1)
    speech = e > n * 10.0 ** (over_db / 10.0)
    if peak_db:
        speech &= e > np.percentile(e, 90) * 10.0 ** (-abs(peak_db) / 10.0)
    return binary_dilation(speech, iterations=15) if speech.any() else speech


PITCH_WINDOW = 640            # 40 ms: two periods at 50 Hz


def pitch_track(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(F0 in Hz, voicing strength, energy) of each 40 ms frame every HOP samples: the peak of the
    normalised autocorrelation between lags of 400 and 50 Hz."""
    n = 1 + max(len(x) - PITCH_WINDOW, 0) // HOP
    idx = np.arange(PITCH_WINDOW)[None, :] + HOP * np.arange(n)[:, None]
    f = x[np.minimum(idx, len(x) - 1)]
    f = f - f.mean(axis=1, keepdims=True)
    ac = np.fft.irfft(np.abs(np.fft.rfft(f, 2 * PITCH_WINDOW, axis=1)) ** 2, axis=1)
    energy = ac[:, 0].copy()
    ac = ac / np.maximum(ac[:, :1], 1e-9)
    lo, hi = RATE // 400, RATE // 50
    k = lo + np.argmax(ac[:, lo:hi + 1], axis=1)
    return RATE / k, ac[np.arange(n), k], energy


def dominant_voice_frames(x: np.ndarray) -> np.ndarray:
    """Pitch frames of the dominant voice: voiced (strength > 0.45) within half an octave of the
    median F0 of the loud, strongly voiced frames, widened by 160 ms (its unvoiced sounds)."""
    f0, strength, energy = pitch_track(x)
    strong = (strength > 0.6) & (energy > np.percentile(energy, 50))
    if not strong.any():
        return np.ones(len(f0), dtype=bool)
    centre = np.median(np.log2(f0[strong]))
    voice = (strength > 0.45) & (np.abs(np.log2(f0) - centre) < 0.5) & (energy > np.percentile(energy, 30))
    return binary_dilation(voice, iterations=20) if voice.any() else np.ones(len(f0), dtype=bool)


def suppress_noise(audio: Audio, front: FrontEnd | None = None) -> Audio:
    """The recording with its noise attenuated (the same rate; shorter only with `front.trim_s`)."""
    front = front or FrontEnd()
    x = audio.samples.astype(np.float64)
    if len(x) < 2 * FFT:
        return audio
    window = np.sqrt(np.hanning(FFT + 1)[:-1])
    spec = _frames(x, window)
    power = np.abs(spec) ** 2
    lo, hi = FFT // HOP, len(x) // HOP + 1               # frames wholly inside the recording
    inner = power[lo:hi]
    if front.noise == "minstats":
        noise = tracked_noise(power, int(front.minstats_window_s * RATE / HOP), front.minstats_bias)
        noise[:lo], noise[hi:] = noise[lo], noise[hi - 1]
    elif front.noise == "quiet":
        quiet = np.argsort(inner.sum(axis=1))[:max(int(len(inner) * front.quiet_fraction), 1)]
        noise = inner[quiet].mean(axis=0)
    else:
        raise ValueError(f"unknown noise estimate {front.noise!r}")
    noise = noise * front.over + 1e-10
    gains = lsa_gains(power, noise, alpha=front.alpha, floor_db=front.gain_floor_db, absence=front.absence)
    floor = 10.0 ** (front.gain_floor_db / 20.0)
    if front.gain_smooth > 1:            # fewer isolated bins left standing: less musical noise
        gains = median_filter(gains, size=(front.gain_smooth, front.gain_smooth), mode="nearest")
    freqs = np.arange(FFT // 2 + 1) * RATE / FFT
    gains[:, (freqs < front.band_low_hz) | (freqs > front.band_high_hz)] = floor
    speech = None
    if front.gate_db or front.trim_s >= 0:
        speech = _speech_frames(gains ** 2 * power, noise, front.gate_over_db, front.gate_peak_db)
        speech[:lo] = speech[hi:] = False
    if front.gate_db and speech is not None and speech.any():
        gains[~speech] *= 10.0 ** (-abs(front.gate_db) / 20.0)
    if front.pitch_gate_db:
        voice = dominant_voice_frames(_overlap_add(spec * gains, window, len(x)))
        # STFT frame i is centred on sample i*HOP - FFT/2, pitch frame j on j*HOP + PITCH_WINDOW/2
        j = np.clip(np.arange(len(gains)) - (FFT // 2 + PITCH_WINDOW // 2) // HOP, 0, len(voice) - 1)
        gains[~voice[j]] *= 10.0 ** (-abs(front.pitch_gate_db) / 20.0)
    y = _overlap_add(spec * gains, window, len(x))
    if front.trim_s >= 0 and speech is not None and speech.any():
        idx = np.flatnonzero(speech)
        pad = int(front.trim_s * RATE)
        a = max((int(idx[0]) - lo) * HOP - pad, 0)
        b = min((int(idx[-1]) - lo) * HOP + FFT + pad, len(y))
        y = y[a:b]
    if front.comfort_db:
        ref = speech_power(y if front.comfort_ref == "cleaned" else x)
        level = np.sqrt(ref / 10.0 ** (abs(front.comfort_db) / 10.0))
        y = y + np.random.default_rng(len(y)).normal(0.0, level, size=len(y))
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


def prepare(audio: Audio, below_db: float | None = None, front: FrontEnd | None = None
            ) -> tuple[Audio, float, bool]:
    """(audio to decode, estimated SNR in dB, whether it was cleaned), dithered either way.
    `below_db`: clean under this estimated SNR (default: the front end's `noisy_below_db`)."""
    front = front or FrontEnd()
    snr = estimate_snr_db(audio)
    if snr < (front.noisy_below_db if below_db is None else below_db):
        return dither(suppress_noise(audio, front)), snr, True
    return dither(audio), snr, False
