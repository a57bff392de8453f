"""From what was heard to what may be acted on: refuse rather than guess (no audio, no decoder)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from fbcli.errors import ParseError


@dataclass(frozen=True)
class Understanding:
    """The verdict on one utterance: an intent to act on, or why there is none."""

    ok: bool
    heard: str
    confidence: float
    intent: Any = None                 # fbcli.language Intent when ok
    error_en: str | None = None
    error_es: str | None = None

    def error(self, lang: str = "en") -> str | None:
        return self.error_es if lang == "es" else self.error_en


def understand(heard: str, confidence: float, threshold: float, parse: Callable[[str], Any],
               truncated: bool = False) -> Understanding:
    """Accept only a complete hypothesis, confident enough, that the parser accepts."""
    heard = heard.strip()
    if not heard:
        return Understanding(False, "", confidence, None, "not understood: nothing recognised",
                             "no entendido: no se reconoció nada")
    if truncated:
        return Understanding(False, heard, confidence, None,
                             f"not understood: part of the speech matched nothing fbcli knows (best guess '{heard}')",
                             f"no entendido: parte de lo dicho no corresponde a nada que fbcli conozca "
                             f"(lo más parecido: '{heard}')")
    if confidence < threshold:
        return Understanding(False, heard, confidence, None,
                             f"not understood: '{heard}' was heard with too low a confidence ({confidence:.2f})",
                             f"no entendido: se oyó '{heard}' con una confianza demasiado baja ({confidence:.2f})")
    try:
        intent = parse(heard)
    except ParseError:
        return Understanding(False, heard, confidence, None,
                             f"not understood: heard '{heard}', which is not something fbcli can do",
                             f"no entendido: se oyó '{heard}', que no es nada que fbcli sepa hacer")
    return Understanding(True, heard, confidence, intent)
