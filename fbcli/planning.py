"""Planning: a command becomes a TaskRun — the task's program and this user's parameter models."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

from fbcli.errors import DialogueError

DEFAULT_PLACE = {"store": "shelf", "give": "operator"}
DEFAULT_OBJECT = {"press": "button"}
NEEDS_OBJECT = ("store", "pick", "give")


@dataclass
class TaskRun:
    """One execution of a task: what it is, its models, the values in use, and where it stands."""

    task: str
    args: dict[str, Any]                 # object, place, region
    args_key: str
    program: Any                         # fbcli.robot.Program
    program_text: str
    specs: dict[str, Any]                # name -> ParamSpec
    models: dict[str, Any]               # name -> Model
    values: dict[str, float] = field(default_factory=dict)   # name -> normalised value in use
    phase: str = "window"                # "window" (feedback window) | "done"

    def world(self, name: str) -> float:
        return float(self.specs[name].to_world(self.values[name]))

    def robot_values(self) -> dict[str, float]:
        """World values for the executor; speed goes as a fraction of the velocity limits."""
        out = {}
        for name in self.values:
            w = self.world(name)
            out[name] = w / 100.0 if self.specs[name].unit == "%" else w
        return out

    def task_json(self) -> dict[str, Any]:
        return {"name": self.task, "args": dict(self.args)}


def args_key(args: dict[str, Any]) -> str:
    """The key of learned parameters for these task arguments (docs/interfaces.md)."""
    return json.dumps({k: args.get(k) for k in ("object", "place", "region")}, sort_keys=True)


def task_args(command) -> dict[str, Any]:
    """Object, place and region of a command, with the task's defaults filled in."""
    obj = command.object or DEFAULT_OBJECT.get(command.task)
    if command.task in NEEDS_OBJECT and obj is None:
        raise DialogueError(*_need_object())
    dest = command.destination
    place = dest.place if dest else DEFAULT_PLACE.get(command.task)
    region = dest.region if dest else None
    return {"object": obj, "place": place, "region": region}


def _need_object() -> tuple[str, str]:
    from fbcli.messages import MESSAGES
    return MESSAGES["need_object"]


def build_spec(name: str, pdef: dict[str, Any], extent: dict[str, tuple[float, float]] | None):
    """The ParamSpec of a library parameter; place.* take their world range from the destination."""
    from fbcli.params import ParamSpec
    world = pdef.get("world")
    if world == "destination":
        axis = name.split(".", 1)[1]
        lo, hi = extent[axis]
    else:
        lo, hi = world
    kw = {k: pdef[k] for k in ("shrink", "floor") if pdef.get(k) is not None}
    if pdef.get("constants"):
        kw["constants"] = tuple(float(c) for c in pdef["constants"])
    return ParamSpec(name=name, world_lo=float(lo), world_hi=float(hi), unit=pdef.get("unit", ""), **kw)


def prior_center(prior: dict[str, Any] | None, object_x: float | None) -> float | None:
    """The centre a destination phrase asks for; "the other end" is away from where the object lies."""
    if not prior or "center" not in prior:
        return None
    c = prior["center"]
    if c in ("away_from_object", "near_object"):
        left = object_x is None or object_x < 0.5
        away = 0.85 if left else 0.15
        return away if c == "away_from_object" else 1.0 - away
    return float(c)


def default_model(pdef: dict[str, Any], family: str, prior: dict[str, Any] | None, object_x: float | None):
    """A parameter's model the first time a user runs the task: the prior, else the library default."""
    from fbcli.params import model_from_dict, new_model
    if prior and prior.get("model"):
        return model_from_dict(prior["model"])
    center = prior_center(prior, object_x)
    if center is None:
        center = float(pdef.get("center", 0.5))
    return new_model(family or pdef.get("family", "fuzzy"), center=center, dispersion=pdef.get("dispersion"))
