"""Grammar-constrained recognition with pocketsphinx, and a confidence that can say "no".

A grammar search always finds *some* sentence of the grammar, even for "what time
is it". So each utterance is decoded twice: once with the JSGF generated from the
.lark, once with a free phone loop (the model's phone language model). What the two
searches say of the same audio — their per-frame score ratio, how far the phones they
heard differ, the worst word, the speaking rate, the speech left uncovered — is the
evidence (fbcli/voice/confidence.py) a calibrated logistic turns into the confidence.
Without a phone LM (a model that ships none) the hypothesis posterior stands in.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from fbcli.voice import confidence as conf_mod
from fbcli.voice.audio import RATE, Audio, frame_power
from fbcli.voice.calibration import CALIBRATION
from fbcli.voice.denoise import FrontEnd, prepare
from fbcli.voice.errors import VoiceError, extra_missing
from fbcli.voice.features import Cepstra
from fbcli.voice.models import AcousticModel

MAX_UNCOVERED = 0.25  # seconds of speech outside every recognised word: heard only in part
GRAMMAR_SEARCH, PHONE_SEARCH = "fbcli_grammar", "fbcli_phones"
# bestpath off: its lattice rescoring preferred a path of silence over a final word (the
# grammar's final state then unreached). topn 4, senones computed only where the search needs
# them, beams 1e-60 / 1e-40: a CPU real-time factor of ~0.08 against 0.31 with topn 16, every
# senone scored and 1e-80 beams (the earlier settings; the confidence was recalibrated for
# these, docs/voice.md).
DECODER_SETTINGS = {"bestpath": False, "topn": 4, "compallsen": False, "beam": 1e-60, "pbeam": 1e-60,
                    "wbeam": 1e-40}
# Over those, for the decoder of recordings the front end cleans (measured on the calib part; docs/voice.md)
NOISY_SETTINGS: dict = {}
# Bump when what recognise() computes changes (evidence, noise suppression, coverage): the
# calibration's cache of decoded fixtures (scripts/calibrate_voice.py) is keyed by it.
EVIDENCE_VERSION = "5"          # 5: the features made once from one state (features.Cepstra); 3: log_phones
# A recording whose loudest sample is under -40 dBFS holds no speech: nothing is heard (the
# grammar search would still return a sentence, and the confidence would not always refuse it).
SILENCE_PEAK = 328
NOISE_PRIME = True    # features.Cepstra settles the noise statistics on the utterance first (docs/voice.md)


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
    evidence: conf_mod.Evidence | None = None   # what the confidence was computed from

    @property
    def truncated(self) -> bool:
        """Speech went on where no word was recognised: a partial or forced hypothesis."""
        return self.uncovered > MAX_UNCOVERED

    @property
    def rtf(self) -> float:
        """Real-time factor: decode time over audio time."""
        return self.decode_seconds / self.audio_seconds if self.audio_seconds else 0.0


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


def default_calibration() -> conf_mod.Calibration:
    """The calibration shipped with fbcli (fbcli/voice/calibration.py)."""
    return conf_mod.Calibration.from_json(CALIBRATION)


def _ln(x: float) -> float:
    return math.log(x) if x > 0 else float("-inf")


class Recognizer:
    """One pocketsphinx decoder, with the grammar search and the phone-loop search loaded."""

    def __init__(self, model: AcousticModel, fsg_path: str, *,
                 calibration: conf_mod.Calibration | None = None, suppress_noise: bool = True,
                 settings: dict | None = None):
        try:
            from pocketsphinx import Decoder    # lazy: the optional voice extra
        except ImportError:
            raise extra_missing() from None
        self.model = model
        self.fsg_path = fsg_path
        self.calibration = calibration or default_calibration()
        self.suppress_noise = suppress_noise   # clean noisy recordings first (denoise.prepare)
        self.grammar = None          # engine.CompiledGrammar, when built by engine.open_recognizer
        # `settings`: front-end options (denoise.FrontEnd's fields) and pocketsphinx options over
        # DECODER_SETTINGS (scripts/voice_levers.py measures them)
        self.front, options = FrontEnd.split(settings)
        # The model's MLLR transform (unless `settings` name another; "mllr": None: none) adapts it to
        # clean recordings: those the front end cleans are decoded by the model as it is, unless
        # "mllr_noisy" (the transform was estimated on clean speech and lost natural voices at white
        # 10 dB on the calib part: docs/voice.md, "Adaptation").
        self.mllr = options.pop("mllr", model.mllr)
        self.mllr_noisy = bool(options.pop("mllr_noisy", False))
        # a transform of its own for the recordings the front end cleans ("mllr_denoised": None: none)
        self.mllr_denoised = options.pop("mllr_denoised", model.mllr_denoised)
        # the noise statistics of pocketsphinx's front end settled on the utterance before its features
        # are made (features.Cepstra); off: from their initial state
        prime = bool(options.pop("noise_prime", NOISE_PRIME))
        # "noisy_<option>": a pocketsphinx option for the decoder of cleaned recordings only
        noisy = {k[6:]: options.pop(k) for k in [k for k in options if k.startswith("noisy_")]}
        self.settings = {**DECODER_SETTINGS, **options}
        self.noisy_settings = {**self.settings, **NOISY_SETTINGS, **noisy}
        t0 = time.perf_counter()
        self._dec = self._open(Decoder, model, fsg_path, self.mllr_denoised, self.noisy_settings)  # cleaned ones
        self._adapted = self._open(Decoder, model, fsg_path, self.mllr, self.settings) \
            if self.mllr or self.noisy_settings != self.settings else self._dec
        self._lnbase = math.log(float(self._dec.config["logbase"]))
        self._cepstra = Cepstra.of(self._dec, prime)       # both decoders' front end (the transform is not in it)
        self.startup_seconds = time.perf_counter() - t0

    def _open(self, Decoder, model: AcousticModel, fsg_path: str, mllr: str | None, settings: dict):
        """A pocketsphinx decoder with the grammar search and the phone loop (and `mllr` applied)."""
        try:
            dec = Decoder(hmm=model.hmm, dict=model.dictionary, lm=None, samprate=RATE, logfn="/dev/null",
                          **settings, **({"mllr": mllr} if mllr else {}))
            dec.add_fsg(GRAMMAR_SEARCH, dec.read_fsg(fsg_path))
            if model.phone_lm:
                dec.add_allphone_file(PHONE_SEARCH, model.phone_lm)
        except (RuntimeError, ValueError) as e:
            raise VoiceError(f"the speech recogniser cannot start with the model from {model.source}: {e}",
                             f"el reconocedor de voz no arranca con el modelo de {model.source}: {e}") from None
        return dec

    def _decode(self, search: str, cep: np.ndarray, adapted: bool = False
                ) -> tuple[str, float, float, int, list[tuple[str, int, int, float]]]:
        """(hypothesis, ln path score, posterior, frames, [(word or phone, start, end, ln acoustic score)])
        of the utterance's cepstra (features.Cepstra) — segments without silence and fillers;
        `adapted`: by the decoder with the MLLR transform."""
        d = self._adapted if adapted else self._dec
        d.activate_search(search)
        d.start_utt()
        d.process_cep(cep.tobytes(), full_utt=True)   # a copy each time: pocketsphinx normalises it in place
        d.end_utt()
        h = d.hyp()
        n = d.n_frames()
        if h is None:
            return "", float("-inf"), 0.0, n, []
        segs = [(sg.word, sg.start_frame, sg.end_frame, sg.ascore * self._lnbase) for sg in (d.seg() or [])
                if not sg.word.startswith(("<", "[", "+")) and sg.word != "SIL"]
        return h.hypstr.strip(), _ln(h.score), h.prob, n, segs

    def _phones(self, word: str) -> list[str]:
        return (self._dec.lookup_word(word) or "").split()

    def phone_count(self, text: str) -> int:
        """Phones of the words of `text` (each word's first pronunciation in the dictionary)."""
        return sum(len(self._phones(w)) for w in text.split())

    def recognise(self, audio: Audio) -> Recognition:
        """Decode one utterance (16 kHz mono)."""
        if audio.rate != RATE:
            raise VoiceError(f"audio must be {RATE} Hz", f"el audio debe estar a {RATE} Hz")
        t0 = time.perf_counter()
        if not len(audio.samples) or int(np.max(np.abs(audio.samples.astype(np.int32)))) < SILENCE_PEAK:
            return Recognition("", 0.0, None, 0, 0.0, audio.seconds, time.perf_counter() - t0)
        audio, snr, denoised = prepare(audio, None if self.suppress_noise else float("-inf"), self.front)
        cep = self._cepstra(audio.samples)      # once, from one state, for both searches
        adapted = self.mllr_noisy or not denoised
        heard, s_g, post, frames, words = self._decode(GRAMMAR_SEARCH, cep, adapted)
        speech = speech_frames(audio)
        covered = np.zeros(len(speech), dtype=bool)
        for _, a, b, _ in words:
            covered[a:b + 1] = True
        uncovered = float(np.count_nonzero(speech & ~covered)) / 100.0
        ratio, evidence = None, None
        if not heard or frames == 0 or uncovered > MAX_UNCOVERED:
            conf = 0.0      # refused whatever the phone loop would say (understand): not searched
        elif self.model.phone_lm:
            _, s_p, _, _, phones = self._decode(PHONE_SEARCH, cep, adapted)
            n_speech = max(int(np.count_nonzero(speech)), 1)
            ratio = (s_g - s_p) / (n_speech * self._lnbase) if math.isfinite(s_g) and math.isfinite(s_p) else float("-inf")
            hyp_phones = [p for w, *_ in words for p in self._phones(w)]
            loop_phones = [p for p, *_ in phones]
            wr = conf_mod.word_ratios([(a, b, sc / self._lnbase) for _, a, b, sc in words],
                                      [(a, b, sc / self._lnbase) for _, a, b, sc in phones], frames)
            evidence = conf_mod.Evidence(
                ratio=ratio if math.isfinite(ratio) else -40.0,
                phone_error=conf_mod.edit_distance(hyp_phones, loop_phones) / max(len(hyp_phones), 1),
                word_ratio_min=min(wr) if wr else -40.0,
                frames_per_phone=n_speech / max(len(hyp_phones), 1),
                uncovered=uncovered, log_phones=math.log(max(self.phone_count(heard), 1)), snr_db=snr)
            conf = self.calibration.confidence(evidence) if math.isfinite(ratio) else 0.0
        else:
            conf = float(post)
        return Recognition(heard, round(conf, 4), ratio, frames, uncovered, audio.seconds,
                           time.perf_counter() - t0, snr, denoised, evidence)

    def close(self) -> None:
        self._dec = self._adapted = None
        self._cepstra.close()
