"""Intents: what an utterance means, as frozen values with the Intent JSON of docs/architecture.md."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Union

from fbcli.domain import (ACCURACY_AXES, AXES, META_ACTIONS, OBJECTS, PLACES, POSITION_AXES,  # noqa: F401
                          REGIONS, TASKS, UNITS)
LEVEL_NAMES = {1: "very small", 2: "small", 3: "medium", 4: "big", 5: "very big"}


def _num(v: float) -> int | float:
    return int(v) if float(v).is_integer() else float(v)


@dataclass(frozen=True)
class Destination:
    place: str
    region: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"place": self.place, "region": self.region}


@dataclass(frozen=True)
class Command:
    task: str
    object: str | None
    destination: Destination | None
    lang: str = "en"
    kind: str = "command"

    def to_json(self) -> dict[str, Any]:
        return {"kind": "command", "task": self.task, "object": self.object,
                "destination": self.destination.to_json() if self.destination else None,
                "lang": self.lang}


@dataclass(frozen=True)
class Amount:
    value: float
    unit: str

    def to_json(self) -> dict[str, Any]:
        return {"value": _num(self.value), "unit": self.unit}


@dataclass(frozen=True)
class Correction:
    feedback: str | None          # "position" | "accuracy" | None (elliptical)
    axis: str | None
    direction: int | None         # +1 / -1
    level: int | None             # 1..5 (the paper's c_1..c_5)
    amount: Amount | None = None
    elliptical: bool = False
    lang: str = "en"
    kind: str = "correction"
    reverse: bool = False         # "the other way", «al revés»: the last correction's direction turned round

    def to_json(self) -> dict[str, Any]:
        out = {"kind": "correction", "feedback": self.feedback, "axis": self.axis,
               "direction": self.direction, "level": self.level,
               "amount": self.amount.to_json() if self.amount else None,
               "elliptical": self.elliptical, "lang": self.lang}
        if self.reverse:                  # an added key, present only when true (docs/interfaces.md)
            out["reverse"] = True
        return out

    def resolved(self, previous: "Correction") -> "Correction":
        """Fill an elliptical correction's feedback, axis and direction from the previous one (the
        direction turned round when it says "the other way"), its level too when it has none; "the
        other way" with no level or amount of its own also keeps the previous amount (after "2 cm to
        the left", the same 2 cm back)."""
        direction = previous.direction
        amount = self.amount or None
        if self.reverse and direction is not None:
            direction = -direction
            if amount is None and self.level is None:
                amount = previous.amount
        return replace(self, feedback=previous.feedback, axis=previous.axis, direction=direction,
                       level=self.level if self.level is not None else previous.level,
                       amount=amount, elliptical=False, reverse=False)


@dataclass(frozen=True)
class Approval:
    lang: str = "en"
    kind: str = "approval"

    def to_json(self) -> dict[str, Any]:
        return {"kind": "approval", "lang": self.lang}


@dataclass(frozen=True)
class Meta:
    action: str
    arg: str | None = None
    lang: str = "en"
    kind: str = "meta"

    def to_json(self) -> dict[str, Any]:
        return {"kind": "meta", "action": self.action, "arg": self.arg, "lang": self.lang}


Intent = Union[Command, Correction, Approval, Meta]


def intent_from_json(d: dict[str, Any]) -> Intent:
    """Rebuild an intent from its Intent JSON (the inverse of `to_json`)."""
    kind = d.get("kind")
    if kind == "command":
        dest = d.get("destination")
        return Command(d["task"], d.get("object"),
                       Destination(dest["place"], dest.get("region")) if dest else None, d.get("lang", "en"))
    if kind == "correction":
        am = d.get("amount")
        return Correction(d.get("feedback"), d.get("axis"), d.get("direction"), d.get("level"),
                          Amount(float(am["value"]), am["unit"]) if am else None,
                          bool(d.get("elliptical", False)), d.get("lang", "en"),
                          reverse=bool(d.get("reverse", False)))
    if kind == "approval":
        return Approval(d.get("lang", "en"))
    if kind == "meta":
        return Meta(d["action"], d.get("arg"), d.get("lang", "en"))
    raise ValueError(f"not an intent: {d!r}")


def lower_case_name(intent) -> bool:
    """A user name that starts in lower case ("och, I'm knackered" -> "I'm knackered"): likelier a state than
    a name, so neither a reading nor the fallback logs anyone in on it (typed as is, it still does)."""
    arg = getattr(intent, "arg", None)
    if getattr(intent, "action", None) != "set_user" or not isinstance(arg, str) or not arg.split():
        return False
    first = arg.split()[0]          # "knackered Kwame" (a comma blanked between them): no name either
    return first == first.lower()
