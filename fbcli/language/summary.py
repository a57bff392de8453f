"""One-line human summaries of intents ("correction · position · x ← · level 2 (small) · es")."""
from __future__ import annotations

from fbcli.language.intent import LEVEL_NAMES, Approval, Command, Correction, Intent, Meta

_DIRECTION = {("x", -1): "x ←", ("x", 1): "x →", ("y", -1): "y closer", ("y", 1): "y farther",
              ("z", -1): "z ↓", ("z", 1): "z ↑", ("speed", -1): "speed slower", ("speed", 1): "speed faster",
              ("force", -1): "force gentler", ("force", 1): "force harder"}
SEP = " · "


def _level(level: int | None) -> str | None:
    return f"level {level} ({LEVEL_NAMES[level]})" if level in LEVEL_NAMES else None


def summary(intent: Intent) -> str:
    """A short, stable, one-line description of `intent` for people (not for programs)."""
    if isinstance(intent, Correction):
        if intent.reverse:
            turned = "la última corrección al revés" if intent.lang == "es" else "the last correction reversed"
            parts = ["correction", turned, _level(intent.level)]
        elif intent.elliptical:
            parts = ["correction", "elliptical (as the last one)", _level(intent.level)]
        else:
            parts = ["correction", intent.feedback, _DIRECTION.get((intent.axis, intent.direction)),
                     _level(intent.level)]
        if intent.amount:
            a = intent.amount.to_json()
            parts.append(f"{a['value']} {a['unit']}")
    elif isinstance(intent, Command):
        parts = ["command", intent.task, intent.object]
        if intent.destination:
            d = intent.destination
            parts.append(f"→ {d.place}" + (f" ({d.region})" if d.region else ""))
    elif isinstance(intent, Approval):
        parts = ["approval"]
    elif isinstance(intent, Meta):
        parts = ["meta", intent.action, intent.arg]
    else:  # pragma: no cover - Intent is a closed union
        parts = [type(intent).__name__]
    return SEP.join([p for p in parts if p] + [intent.lang])
