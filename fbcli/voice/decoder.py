"""Grammar-constrained recognition with pocketsphinx, and a confidence that can say "no".

A grammar search always finds *some* sentence of the grammar, even for "what time
is it". So each utterance is decoded twice: once with the JSGF generated from the
.lark, once with a free phone loop (the model's phone language model). Speech the
grammar explains scores about as well per frame as the phone loop; speech outside
it scores much worse. The per-frame log-likelihood ratio

    r = (log_b S_grammar - log_b S_phones) / frames
        (S: pocketsphinx path scores; b: its log base, 1.0001 — r is in its native units)

is mapped to a confidence in [0, 1] by a logistic calibrated on the fixtures
(docs/voice.md): c = 1 / (1 + exp(-(r - R0) / SCALE)). Without a phone LM (a model
that ships none) the hypothesis posterior stands in.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

from fbcli.voice.audio import RATE, Audio
from fbcli.voice.errors import VoiceError, extra_missing
from fbcli.voice.models import AcousticModel

R0 = 0.0            # ratio at confidence 0.5 (calibrated in docs/voice.md)
SCALE = 1.0         # logistic width
THRESHOLD = 0.5     # below it: not understood
GRAMMAR_SEARCH, PHONE_SEARCH = "fbcli_grammar", "fbcli_phones"


@dataclass(frozen=True)
class Recognition:
    """What the recogniser heard in one utterance."""

    heard: str                   # "" when nothing was recognised
    confidence: float            # 0..1
    ratio: float | None          # per-frame log-likelihood ratio grammar : phone loop
    frames: int                  # 10 ms frames decoded
    audio_seconds: float
    decode_seconds: float        # wall time of both searches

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


def _ln(x: float) -> float:
    return math.log(x) if x > 0 else float("-inf")


class Recognizer:
    """One pocketsphinx decoder, with the grammar search and the phone-loop search loaded."""

    def __init__(self, model: AcousticModel, jsgf: str, *, threshold: float = THRESHOLD):
        try:
            from pocketsphinx import Decoder
        except ImportError:
            raise extra_missing() from None
        self.model = model
        self.jsgf = jsgf
        self.threshold = threshold
        t0 = time.perf_counter()
        try:
            self._dec = Decoder(hmm=model.hmm, dict=model.dictionary, lm=None, samprate=RATE,
                                logfn="/dev/null")
            self._dec.add_jsgf_string(GRAMMAR_SEARCH, jsgf)
            if model.phone_lm:
                self._dec.add_allphone_file(PHONE_SEARCH, model.phone_lm)
        except (RuntimeError, ValueError) as e:
            raise VoiceError(f"the speech recogniser cannot start with the model from {model.source}: {e}",
                             f"el reconocedor de voz no arranca con el modelo de {model.source}: {e}") from None
        self._lnbase = math.log(float(self._dec.config["logbase"]))
        self.startup_seconds = time.perf_counter() - t0

    def _decode(self, search: str, raw: bytes) -> tuple[str, float, float, int]:
        d = self._dec
        d.activate_search(search)
        d.start_utt()
        d.process_raw(raw, full_utt=True)
        d.end_utt()
        h = d.hyp()
        n = d.n_frames()
        if h is None:
            return "", float("-inf"), 0.0, n
        return h.hypstr.strip(), _ln(h.score), h.prob, n

    def recognise(self, audio: Audio) -> Recognition:
        """Decode one utterance (16 kHz mono)."""
        if audio.rate != RATE:
            raise VoiceError(f"audio must be {RATE} Hz", f"el audio debe estar a {RATE} Hz")
        raw = audio.raw()
        t0 = time.perf_counter()
        heard, s_g, post, frames = self._decode(GRAMMAR_SEARCH, raw)
        ratio = None
        if not heard or frames == 0:
            conf = 0.0
        elif self.model.phone_lm:
            _, s_p, _, _ = self._decode(PHONE_SEARCH, raw)
            ratio = (s_g - s_p) / (frames * self._lnbase) if math.isfinite(s_g) and math.isfinite(s_p) else float("-inf")
            conf = confidence_from_ratio(ratio) if math.isfinite(ratio) else 0.0
        else:
            conf = float(post)
        return Recognition(heard, round(conf, 4), ratio, frames, audio.seconds, time.perf_counter() - t0)

    def close(self) -> None:
        self._dec = None
