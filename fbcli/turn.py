"""Turn: everything one utterance produced, for the renderer and the Turn JSON."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

#: in a Turn.table cell, a space its words wrap across as one ("(far end)"); laid out as a space
TABLE_KEEP = "\xa0"


@dataclass(frozen=True)
class ParamChange:
    """One parameter sampled, moved or adapted in a turn (normalised units; `spec` maps to world)."""

    name: str
    spec: Any                 # fbcli.params.ParamSpec
    after: Any                # fbcli.params Model in force after the turn
    value: float              # the value in use after the turn
    event: str                # sampled | position | accuracy | approval | undo | reset | convert
    before: Any = None        # the model before (None when only sampled)
    value_before: float | None = None
    delta: float | None = None
    clipped: bool = False
    source: str | None = None # where a run's model came from: "learned" | "lab" | "default"
    use: str | None = None    # how its value was chosen: "sampled" (III.C) | "taught" (the centre)
    moved: bool = False       # then moved to the nearest free spot, off what lay there (planning.free_place)

    def to_json(self) -> dict[str, Any]:
        out = {"model": self.after.kind, "value": round(float(self.value), 6),
               "center": round(float(self.after.center), 6),
               "dispersion": round(float(self.after.dispersion), 6),
               "world": round(float(self.spec.to_world(self.value)), 6), "unit": self.spec.unit}
        if self.source is not None:
            out["source"] = self.source
        if self.use is not None:
            out["use"] = self.use
        if self.moved:
            out["moved"] = True
        steps = getattr(self.after, "steps", None)
        if steps is not None:                        # this user's learned c_1..c_5 (eq. 5)
            out["steps"] = [round(float(c), 6) for c in steps]
        return out


@dataclass(frozen=True)
class Turn:
    """The answer to one input line (docs/architecture.md's Turn JSON is `to_json()`)."""

    input: str
    ok: bool
    message: str
    lang: str = "en"
    error: str | None = None
    suggestion: str | None = None
    intent: Any = None                          # the resolved Intent
    task: dict[str, Any] | None = None          # {"name", "args"} after this turn
    changes: tuple[ParamChange, ...] = ()
    steps: tuple[Any, ...] = ()                 # fbcli.robot StepResult
    robot_state: dict[str, Any] | None = None   # {"object", "object_position", "force"}
    program_text: str | None = None             # printed with a new command
    listing: str | None = None                  # a program's text to list (show program), laid out to the width
    progress: Any = None                        # show progress: a report.progress.Progress, laid out to the width
    lines: tuple[str, ...] = field(default=())  # extra text (help, show)
    table: tuple[tuple[str, ...], ...] = ()     # a table to lay out to the width (header row first;
                                                #   TABLE_KEEP: a space no line breaks at)
    quit: bool = False
    understood_as: dict[str, Any] | None = None  # {"text", "intent", "distance"}: a proposal pending
    voice: dict[str, Any] | None = None          # {"heard", "confidence", "outcome"} (voice front end)
    room: dict[str, Any] | None = None           # {"in_the_way", "outcome"[, "draws"]}: something lay at the place
    next: str | None = None                      # what the operator can do next, when the Session knows it
    expanded: str | None = None                  # what an alias typed as `input` stood for ("?" -> "help")
    at_limit: dict[str, Any] | None = None       # {"param", "value", "world", "unit", "limit", "direction"}:
                                                 #   a correction refused at its parameter's limit

    @property
    def asks(self) -> bool:
        """Whether this turn asks the operator to confirm a proposal (fbcli.confirm)."""
        return not self.ok and (self.understood_as is not None or
                                (self.voice is not None and self.voice.get("outcome") == "confirm"))

    def to_json(self) -> dict[str, Any]:
        robot = None
        if self.robot_state is not None or self.steps:
            st = self.robot_state or {}
            robot = {"steps": [s.to_json() for s in self.steps], "object": st.get("object"),
                     "object_position": st.get("object_position"), "force": st.get("force")}
        out = {"input": self.input, "ok": self.ok, "error": self.error, "message": self.message,
               "intent": self.intent.to_json() if self.intent is not None else None,
               "task": self.task,
               "parameters": {c.name: c.to_json() for c in self.changes},
               "robot": robot}
        if self.understood_as is not None:
            out["understood_as"] = self.understood_as
        if self.voice is not None:
            out["voice"] = self.voice
        if self.room is not None:
            out["room"] = self.room
        if self.expanded is not None:
            out["expanded"] = self.expanded
        if self.at_limit is not None:
            out["at_limit"] = self.at_limit
        if self.lines:                                  # help's other lines, a listing's note
            out["lines"] = list(self.lines)
        if self.listing is not None:                    # show program: the program's text
            out["program"] = self.listing
        return out
