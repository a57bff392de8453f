"""Grammar-constrained recognition with pocketsphinx, and a confidence that can say "no".

A grammar search always finds *some* sentence of the grammar, even for "what time
is it". So each utterance is decoded twice: once with the JSGF generated from the
.lark, once with a free phone loop (the model's phone language model). Speech the
grammar explains scores about as well per frame as the phone loop; speech outside
it scores much worse. The ratio is taken per frame of speech (by energy), so that
pauses and background noise, which both searches explain alike, do not dilute it. The per-frame log-likelihood ratio

    r = (log_b S_grammar - log_b S_phones) / speech frames
        (S: pocketsphinx path scores; b: its log base, 1.0001 — r is in its native units)

is mapped to a confidence in [0, 1] by a logistic calibrated on the fixtures
(docs/voice.md): c = 1 / (1 + exp(-(r - R0) / SCALE)), with R0 for clean recordings
and a stricter R0_NOISY for noisy ones (estimated SNR under denoise.NOISY_BELOW_DB:
those are cleaned first, and in noise out-of-grammar speech reaches higher ratios). All senones are scored in every frame, so both searches'
path scores are normalised by the same per-frame best score and can be compared.
Without a phone LM (a model that ships none) the hypothesis posterior stands in.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from fbcli.voice.audio import RATE, Audio, frame_power
from fbcli.voice.denoise import NOISY_BELOW_DB, prepare
from fbcli.voice.errors import VoiceError, extra_missing
from fbcli.voice.models import AcousticModel

R0 = -3.5           # ratio at confidence 0.5, clean recordings (calibrated on the fixtures, docs/voice.md)
R0_NOISY = 2.0      # the same for noisy recordings (after noise suppression; docs/voice.md)
SCALE = 1.5         # logistic width
THRESHOLD = 0.5     # below it: not understood
MAX_UNCOVERED = 0.25  # seconds of speech outside every recognised word: heard only in part
GRAMMAR_SEARCH, PHONE_SEARCH = "fbcli_grammar", "fbcli_phones"


@dataclass(frozen=True)
class Recognition:
    """What the recogniser heard in one utterance."""

    heard: str                   # "" when nothing was recognised
    confidence: float            # 0..1
    ratio: float | None          # per-frame log-likelihood ratio grammar : phone loop
    frames: int                  # 10 ms frames decoded
    uncovered: float             # seconds of speech (by energy) that no recognised word covers
    audio_seconds: float
    decode_seconds: float        # wall time of noise suppression and both searches
    snr_db: float = float("inf")  # estimated SNR of the recording (denoise.estimate_snr_db)
    denoised: bool = False       # cleaned by denoise.suppress_noise before decoding

    @property
    def truncated(self) -> bool:
        """Speech went on where no word was recognised: a partial or forced hypothesis."""
        return self.uncovered > MAX_UNCOVERED

    @property
    def rtf(self) -> float:
        """Real-time factor: decode time over audio time."""
        return self.decode_seconds / self.audio_seconds if self.audio_seconds else 0.0


def confidence_from_ratio(r: float, r0: float = R0, scale: float = SCALE) -> float:
    """The logistic map from the per-frame ratio to [0, 1]."""
    z = (r - r0) / scale
    if z < -60:
        return 0.0
    return 1.0 / (1.0 + math.exp(-z))


def speech_frames(audio: Audio) -> np.ndarray:
    """Which 10 ms frames hold speech: energy 6 dB over the noise floor and within 35 dB of the peak.

    The floor is the 10th percentile of the frame energies (the pauses around an utterance).
    """
    power = frame_power(audio)
    if len(power) == 0:
        return np.zeros(0, dtype=bool)
    e = 10.0 * np.log10(power + 1e-9)
    floor, peak = np.percentile(e, 10), e.max()
    return e > max(floor + 6.0, peak - 35.0)


def _ln(x: float) -> float:
    return math.log(x) if x > 0 else float("-inf")


class Recognizer:
    """One pocketsphinx decoder, with the grammar search and the phone-loop search loaded."""

    def __init__(self, model: AcousticModel, fsg_path: str, *, threshold: float = THRESHOLD,
                 suppress_noise: bool = True):
        try:
            from pocketsphinx import Decoder    # lazy: the optional voice extra
        except ImportError:
            raise extra_missing() from None
        self.model = model
        self.fsg_path = fsg_path
        self.threshold = threshold
        self.suppress_noise = suppress_noise   # clean noisy recordings first (denoise.prepare)
        self.grammar = None          # engine.CompiledGrammar, when built by engine.open_recognizer
        t0 = time.perf_counter()
        try:
            # bestpath off: its lattice rescoring preferred a path of silence over a final
            # word (the grammar's final state then unreached); topn 16: more exact Gaussians;
            # compallsen: every senone scored, so the two searches' scores share one scale;
            # wide beams: at 10 dB SNR the default ones pruned the right sentence away
            # (54 of 89 fixtures' first hypothesis right against 63; docs/voice.md).
            self._dec = Decoder(hmm=model.hmm, dict=model.dictionary, lm=None, samprate=RATE,
                                logfn="/dev/null", bestpath=False, topn=16, compallsen=True,
                                beam=1e-80, pbeam=1e-80, wbeam=1e-60, maxhmmpf=-1)
            self._dec.add_fsg(GRAMMAR_SEARCH, self._dec.read_fsg(fsg_path))
            if model.phone_lm:
                self._dec.add_allphone_file(PHONE_SEARCH, model.phone_lm)
        except (RuntimeError, ValueError) as e:
            raise VoiceError(f"the speech recogniser cannot start with the model from {model.source}: {e}",
                             f"el reconocedor de voz no arranca con el modelo de {model.source}: {e}") from None
        self._lnbase = math.log(float(self._dec.config["logbase"]))
        self.startup_seconds = time.perf_counter() - t0

    def _decode(self, search: str, raw: bytes) -> tuple[str, float, float, int, list[tuple[int, int]]]:
        d = self._dec
        d.activate_search(search)
        d.start_utt()
        d.process_raw(raw, full_utt=True)
        d.end_utt()
        h = d.hyp()
        n = d.n_frames()
        if h is None:
            return "", float("-inf"), 0.0, n, []
        spans = [(sg.start_frame, sg.end_frame) for sg in (d.seg() or [])
                 if not sg.word.startswith(("<", "[", "+"))]
        return h.hypstr.strip(), _ln(h.score), h.prob, n, spans

    def recognise(self, audio: Audio) -> Recognition:
        """Decode one utterance (16 kHz mono)."""
        if audio.rate != RATE:
            raise VoiceError(f"audio must be {RATE} Hz", f"el audio debe estar a {RATE} Hz")
        t0 = time.perf_counter()
        audio, snr, denoised = prepare(audio, NOISY_BELOW_DB if self.suppress_noise else float("-inf"))
        raw = audio.raw()
        heard, s_g, post, frames, spans = self._decode(GRAMMAR_SEARCH, raw)
        speech = speech_frames(audio)
        covered = np.zeros(len(speech), dtype=bool)
        for a, b in spans:
            covered[a:b + 1] = True
        uncovered = float(np.count_nonzero(speech & ~covered)) / 100.0
        ratio = None
        if not heard or frames == 0:
            conf = 0.0
        elif self.model.phone_lm:
            _, s_p, _, _, _ = self._decode(PHONE_SEARCH, raw)
            n_speech = max(int(np.count_nonzero(speech)), 1)
            ratio = (s_g - s_p) / (n_speech * self._lnbase) if math.isfinite(s_g) and math.isfinite(s_p) else float("-inf")
            r0 = R0_NOISY if snr < NOISY_BELOW_DB else R0
            conf = confidence_from_ratio(ratio, r0) if math.isfinite(ratio) else 0.0
        else:
            conf = float(post)
        return Recognition(heard, round(conf, 4), ratio, frames, uncovered, audio.seconds,
                           time.perf_counter() - t0, snr, denoised)

    def close(self) -> None:
        self._dec = None
