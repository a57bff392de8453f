"""The one confirm mechanism: a sentence proposed for an utterance waits for yes / no before acting.

The paraphrase fallback ("Did you mean 'a little more to the left'?") and the voice front end's
middle band ("heard with middling confidence") both make a `Proposal`; `Session.propose` keeps it
pending and asks; the next utterance answers it (`reply`): yes acts on `proposal.intent`, no drops
it, anything else drops it and is handled as an utterance of its own. Nothing moves before the yes.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

SOURCES = ("paraphrase", "voice")

# Answers to a proposal, compared after lower-casing, blanking punctuation and collapsing spaces.
# "" is Enter in the REPL. "ok" / "vale" also answer yes: said to a question, they are a yes.
# Not "right" / "left" …: those are corrections of their own.
YES = frozenset({
    "", "yes", "y", "yeah", "yep", "yup", "yes please", "sure", "exactly", "correct", "that's right",
    "thats right", "that's it", "thats it", "ok", "okay", "yes exactly", "yes that's it",
    "sí", "si", "s", "exacto", "exactamente", "eso", "eso es", "eso mismo", "claro", "correcto", "vale",
    "sí por favor", "si por favor", "sí exacto", "si exacto", "sí eso es", "si eso es",
})
NO = frozenset({
    "no", "n", "nope", "nah", "no thanks", "no thank you", "no not that", "not that", "cancel",
    "no gracias", "no eso no", "eso no", "cancela", "nada",
})
QUESTION = {
    ("paraphrase", "en"): "Did you mean '{text}'? (yes / no)",
    ("paraphrase", "es"): "¿Querías decir «{text}»? (sí / no)",
    ("voice", "en"): "Did you say '{text}'? (yes / no)",
    ("voice", "es"): "¿Has dicho «{text}»? (sí / no)",
}
DROPPED = {"en": "Dropped.", "es": "Descartado."}
_PUNCT = re.compile(r"[^\w'\s]+")


@dataclass(frozen=True)
class Proposal:
    """An in-grammar sentence offered for what the operator said or was heard to say."""

    text: str                        # the in-grammar sentence proposed, e.g. "a little more to the left"
    intent: Any                      # what it means (an Intent, already parsed from `text`)
    source: str                      # "paraphrase" | "voice"
    distance: float | None = None    # paraphrase: how far the input was from `text`
    heard: str | None = None         # voice: what the recogniser heard
    confidence: float | None = None  # voice: the recogniser's confidence

    def __post_init__(self):
        if self.source not in SOURCES:
            raise ValueError(f"Proposal.source must be one of {SOURCES}, not {self.source!r}")

    def understood_as(self) -> dict[str, Any]:
        """The `"understood_as"` object of `fbcli parse --json` and the Turn JSON."""
        return {"text": self.text, "intent": self.intent.to_json(),
                "distance": None if self.distance is None else round(float(self.distance), 3)}

    def voice_json(self, outcome: str = "confirm") -> dict[str, Any]:
        """The Turn JSON's `"voice"` object for a proposal from the recogniser."""
        return {"heard": self.heard if self.heard is not None else self.text,
                "confidence": None if self.confidence is None else round(float(self.confidence), 3),
                "outcome": outcome}

    def turn_keys(self) -> dict[str, Any]:
        """The keys a Turn JSON carries while this proposal is pending."""
        if self.source == "voice":
            return {"voice": self.voice_json(), "understood_as": self.understood_as()}
        return {"understood_as": self.understood_as()}


def question(proposal: Proposal, lang: str) -> str:
    """"Did you mean '…'? (yes / no)" in the operator's language."""
    return QUESTION[(proposal.source, "es" if lang == "es" else "en")].format(text=proposal.text)


def dropped(lang: str) -> str:
    return DROPPED["es" if lang == "es" else "en"]


def reply(text: str) -> str | None:
    """"yes", "no", or None when `text` is not an answer (it is then an utterance of its own).
    Enter alone (a blank line) is yes; a line of nothing but punctuation or symbols ("...",
    "?!", an undecodable byte's "�") is not: it says nothing, and it must not move the arm."""
    if not isinstance(text, str):
        return None
    key = " ".join(_PUNCT.sub(" ", text.lower()).split())
    if not key and text.strip():
        return None
    if key in YES:
        return "yes"
    if key in NO:
        return "no"
    return None
