"""From what was heard to what may be done: act, ask, or refuse — never guess (no audio, no decoder).

Three outcomes (fbcli/voice/confidence.py decides between them from the confidence, the
estimated SNR and how risky the intent is): "act" on a complete, confident hypothesis the
parser accepts; "confirm" — ask "Did you say '…'?" — when it is in the middle band (or risky
and not confident enough to act on); "refuse", saying what was heard, otherwise.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from fbcli.errors import ParseError
from fbcli.numerals import number
from fbcli.voice.confidence import is_risky


@dataclass(frozen=True)
class Understanding:
    """The verdict on one utterance: an intent to act on or to confirm, or why there is none."""

    outcome: str                       # "act" | "confirm" | "refuse"
    heard: str
    confidence: float
    intent: Any = None                 # fbcli.language Intent for act and confirm
    error_en: str | None = None
    error_es: str | None = None

    @property
    def ok(self) -> bool:
        """Only "act" may move the robot."""
        return self.outcome == "act"

    def error(self, lang: str = "en") -> str | None:
        return self.error_es if lang == "es" else self.error_en

    def voice_json(self) -> dict[str, Any]:
        """The Turn JSON's `"voice"` object."""
        return {"heard": self.heard, "confidence": round(float(self.confidence), 3), "outcome": self.outcome}


def _refuse(heard: str, confidence: float, en: str, es: str) -> Understanding:
    return Understanding("refuse", heard, confidence, None, en, es)


def understand(heard: str, confidence: float, parse: Callable[[str], Any], *,
               decide: Callable[[float, bool], str], truncated: bool = False,
               risky: Callable[[Any], bool] = lambda intent: False) -> Understanding:
    """Act, confirm or refuse one hypothesis. `decide(confidence, risky)` is the calibration's
    band for this recording (Calibration.decide with its SNR); `risky(intent)` says whether
    the intent moves far or fast (confidence.is_risky)."""
    heard = heard.strip()
    if not heard:
        return _refuse("", confidence, "not understood: nothing recognised", "no entendido: no se reconoció nada")
    if truncated:
        return _refuse(heard, confidence,
                       f"not understood: part of the speech matched nothing fbcli knows (best guess '{heard}')",
                       f"no entendido: parte de lo dicho no corresponde a nada que fbcli conozca "
                       f"(lo más parecido: «{heard}»)")
    try:
        intent = parse(heard)
    except ParseError:
        return _refuse(heard, confidence, f"not understood: heard '{heard}', which is not something fbcli can do",
                       f"no entendido: se oyó «{heard}», que no es nada que fbcli sepa hacer")
    outcome = decide(confidence, bool(risky(intent)))
    if outcome == "refuse":
        return _refuse(heard, confidence,
                       f"not understood: '{heard}' was heard with too low a confidence ({confidence:.2f})",
                       f"no entendido: se oyó «{heard}» con una confianza demasiado baja ({number(confidence, '.2f', 'es')})")
    return Understanding(outcome, heard, confidence, intent)


def understand_recognition(rec, calibration, parse: Callable[[str], Any], holding: bool = False) -> Understanding:
    """`understand` for a decoder.Recognition under `calibration` (its SNR picks the band)."""
    return understand(rec.heard, rec.confidence, parse, truncated=rec.truncated,
                      decide=lambda c, r: calibration.decide(c, rec.snr_db, r),
                      risky=lambda intent: is_risky(intent, holding))
