"""The nearest in-grammar sentence to an utterance the grammar rejects ("did you mean …?")."""
from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Any

from fbcli.language.normalise import normalise


@dataclass(frozen=True)
class Candidate:
    """An in-grammar sentence, its intent and how far the utterance was from it."""

    text: str
    intent: Any
    distance: float

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "intent": self.intent.to_json(), "distance": round(float(self.distance), 3)}


def _spelling_distance(a: str, b: str) -> float:
    """Sum over the words that differ of 1 - their similarity ratio (a misspelling costs < 1)."""
    wa, wb = a.lower().split(), b.lower().split()
    if len(wa) != len(wb):
        return float(abs(len(wa) - len(wb)))
    return sum(1.0 - difflib.SequenceMatcher(None, x, y).ratio() for x, y in zip(wa, wb) if x != y)


def nearest(parser, text: str, suggestion: str | None = None) -> Candidate | None:
    """The sentence to propose for `text`: for now the spelling suggestion, when it parses."""
    if not suggestion:
        return None
    try:
        intent = parser.parse_exact(suggestion)
    except Exception:  # noqa: BLE001 - a candidate the grammar rejects is no candidate
        return None
    return Candidate(suggestion, intent, _spelling_distance(normalise(text), suggestion))
