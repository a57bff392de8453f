"""Planning: a command becomes a TaskRun — the task's program and this user's parameter models."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from fbcli.domain import NEEDS_OBJECT  # noqa: F401  (re-exported)
from fbcli.errors import DialogueError
from fbcli.messages import MESSAGES
from fbcli.params import ParamSpec, Trapezoidal, Triangular, convert, new_model
from fbcli.params.choose import TAUGHT, value_to_use
from taskdb import args_key as key

DEFAULT_PLACE = {"store": "shelf"}        # give's place ("operator") comes from the library
DEFAULT_OBJECT = {"press": "button"}
PLACE_XY = ("place.x", "place.y")
REDRAWS = 20                  # draws of a place after the first before the nearest free point is taken
MIN_MOVE = 0.001              # m: a position correction (or a move of the held object) with less room than
                              #   this on its way moves nothing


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
    sources: dict[str, str] = field(default_factory=dict)    # name -> "learned" | "lab" | "default"
    uses: dict[str, str] = field(default_factory=dict)       # name -> "sampled" | "taught": how first chosen
    moved: set[str] = field(default_factory=set)             # place coordinates moved off what lay there
    lab_users: int = 0                   # how many other users the lab priors pooled
    object_x: float | None = None        # place.x of the object when planned (decides "the other end")
    placement: "Placement | None" = None # how the place was kept clear of what lay there (free_place)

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
    return key(args.get("object"), args.get("place"), args.get("region"))


def task_args(command, fixed_place: str | None = None) -> dict[str, Any]:
    """Object, place and region of a command, with the task's defaults filled in."""
    obj = command.object or DEFAULT_OBJECT.get(command.task)
    if command.task in NEEDS_OBJECT and obj is None:
        raise DialogueError(*MESSAGES["need_object"])
    dest = command.destination
    place = dest.place if dest else (fixed_place or DEFAULT_PLACE.get(command.task))
    region = dest.region if dest else None
    return {"object": obj, "place": place, "region": region}


def build_spec(name: str, pdef, extent: dict[str, tuple[float, float]] | None):
    """The ParamSpec of a library parameter; place.* take their world range from the destination."""
    if pdef.world == "destination":
        lo, hi = extent[name.split(".", 1)[1]]
    else:
        lo, hi = pdef.world
    return ParamSpec(name=name, world_lo=float(lo), world_hi=float(hi), unit=pdef.unit,
                     constants=tuple(pdef.constants), shrink=pdef.shrink, floor=pdef.floor,
                     domain=tuple(pdef.domain))


def prior_center(prior: dict[str, Any] | None, object_x: float | None) -> float | None:
    """The centre a destination phrase asks for; "the other end" is away from where the object lies."""
    if not prior or "center" not in prior:
        return None
    c = prior["center"]
    if c in ("away_from_object", "near_object"):
        left_end, right_end = prior.get("ends", (0.15, 0.85))
        on_left = object_x is None or object_x < 0.5
        away = right_end if on_left else left_end
        near = left_end if on_left else right_end
        return away if c == "away_from_object" else near
    return float(c)


def shape_model(prior: dict[str, Any]):
    """A triangular or trapezoidal membership from a prior's points (the paper's Figs. 3 and 4)."""
    pts = [float(v) for v in prior["points"]]
    if prior["shape"] == "triangular":
        a, b, c = pts
        return Triangular(center=b, left=max(b - a, 1e-3), right=max(c - b, 1e-3))
    a, b, c, d = pts
    center, core = (b + c) / 2, (c - b) / 2
    return Trapezoidal(center=center, left=max(center - a, core + 1e-3), right=max(d - center, core + 1e-3),
                       core_left=core, core_right=core)


def default_model(pdef, family: str | None, prior: dict[str, Any] | None, object_x: float | None):
    """A parameter's model the first time a user runs the task: the prior, else the library default."""
    family = family or pdef.family
    if prior and prior.get("shape"):
        model = shape_model(prior)
        return convert(model, "beta") if family == "beta" else model
    center = prior_center(prior, object_x)
    dispersion = (prior or {}).get("dispersion", pdef.dispersion)
    if center is None:
        center = pdef.center
    if family == "beta" and dispersion is not None:
        dispersion = dispersion / 6 ** 0.5      # a triangle's half-width -> its sigma
    return new_model(family, center=center, dispersion=dispersion)


@dataclass(frozen=True)
class Placement:
    """How a run's place was made free of what already lay there (Turn JSON "room")."""

    in_the_way: str                  # what lay at the first place drawn
    outcome: str                     # "redrawn" | "nearest" | "no_room"
    draws: int                       # places drawn, the first included
    first: tuple[float, float] | None = None   # world (x, y), m: the first place drawn (or taught)
    to: tuple[float, float] | None = None      # world (x, y), m: the free place used (None: no_room)
    taught: tuple[str, ...] = ()     # the taught coordinates moved to the nearest free point

    def to_json(self) -> dict[str, Any]:
        out = {"in_the_way": self.in_the_way, "outcome": self.outcome, "draws": self.draws}
        if self.first is not None:
            out["from"] = [round(w, 6) for w in self.first]
        if self.to is not None:
            out["to"] = [round(w, 6) for w in self.to]
        if self.taught:
            out["taught"] = list(self.taught)
        return out

    def still_used(self, run: "TaskRun") -> bool:
        """Whether `run`'s place is still the free place this Placement chose: in its feedback window,
        with no correction since (an OK teaches it)."""
        return self.to is not None and run.phase == "window" and all(abs(run.world(n) - w) < 1e-9 for n, w in zip(PLACE_XY, self.to))


def _xy(run: TaskRun) -> tuple[float, float]:
    return run.world("place.x"), run.world("place.y")


def _spans(run: TaskRun) -> list[list[float]]:
    """The world (lo, hi) of place.x's and place.y's domains: where a free spot may be looked for."""
    return [sorted(run.specs[n].to_world(d) for d in run.specs[n].domain) for n in PLACE_XY]


def _way(run: TaskRun, name: str, value: float) -> tuple[tuple[float, float], tuple[float, float]]:
    """World (x, y) now and with `name` (place.x or place.y) set to `value` (normalised): a move's ends."""
    start = _xy(run)
    return start, tuple(run.specs[n].to_world(value) if n == name else w for n, w in zip(PLACE_XY, start))


def free_place(run: TaskRun, room, rng, rules: str, redraws: int = REDRAWS) -> Placement | None:
    """Keep the run's place clear of what already lies there (`room`: fbcli/robot/room.py).

    None when the place drawn is free (nothing changes). Else the sampled ones of place.x / place.y
    are drawn again from their models (III.C, the injected `rng`), up to `redraws` times: the first
    free one is a draw conditioned on free room. A taught coordinate (used at its centre) is never
    drawn again; when nothing can be drawn, or every draw met something, the place becomes the free
    point of the parameters' domains nearest to the first one drawn, and each coordinate it changed
    is in `run.moved` (its `run.uses` stays how it was chosen; the Placement names the taught ones); when there is none, the values
    are left as first drawn and the outcome is "no_room" (the caller moves nothing). `run.values`
    then holds the values the robot will use, which are the ones any later update sees, and
    `run.placement` the Placement returned."""
    if not all(n in run.values for n in PLACE_XY):
        return None
    first = _xy(run)
    in_the_way = room.occupant(*first)
    if in_the_way is None:
        return None
    drawn = dict(run.values)
    again = [n for n in PLACE_XY if run.uses.get(n) != TAUGHT]
    for k in range(redraws if again else 0):
        for n in again:
            run.values[n] = value_to_use(run.models[n], run.specs[n], rng, rules).value
        if room.occupant(*_xy(run)) is None:
            run.placement = Placement(in_the_way, "redrawn", k + 2, first, _xy(run))
            return run.placement
    draws = 1 + (redraws if again else 0)
    near = room.nearest_free(*first, *_spans(run))
    if near is None:
        run.values.update(drawn)
        run.placement = Placement(in_the_way, "no_room", draws, first)
        return run.placement
    taught = []
    for n, w in zip(PLACE_XY, near):
        if abs(w - first[PLACE_XY.index(n)]) < 1e-6:     # this coordinate was free: kept as drawn
            run.values[n] = drawn[n]
            continue
        run.values[n] = run.specs[n].clip(run.specs[n].from_world(w))[0]
        if run.values[n] != drawn[n]:
            taught += [n] if run.uses.get(n) == TAUGHT else []
            run.moved.add(n)
    run.placement = Placement(in_the_way, "nearest", draws, first, _xy(run), tuple(taught))
    return run.placement


def limit_key(key: str, spec, value: float) -> str:
    """The message for a position value at its domain's edge: `key` for place.x / place.y (the place's
    edge), "KEY.low" / "KEY.high" for the height place.z (as low / as high as it goes)."""
    if spec.name != "place.z":
        return key
    lo, hi = sorted(spec.domain)
    return key + (".low" if value - lo <= hi - value else ".high")


def room_to_move(run: TaskRun, room, name: str, value: float) -> tuple[float, str] | None:
    """A position correction of `name` to `value` (normalised) through what lies at the place: None
    when its way is free (or `name` is not place.x / place.y), else (the farthest value it can take
    on its way, beside the first thing in the way, and that thing). A thing whose room begins less
    than MIN_MOVE short of the way's end, on a way of MIN_MOVE or more, is not what stops it: the
    end (the place's edge, say, where the hammer's room begins on the table) is."""
    if name not in PLACE_XY or not all(n in run.values for n in PLACE_XY):
        return None
    start, end = _way(run, name, value)
    hit = room.in_the_way(start, end)
    if hit is None or (math.dist(hit[0], end) < MIN_MOVE <= math.dist(start, hit[0])):
        return None
    point, thing = hit
    return run.specs[name].from_world(point[PLACE_XY.index(name)]), thing


@dataclass(frozen=True)
class WayBack:
    """Where an undo takes the object back to, when something lies at its old spot or on the way
    there (Turn JSON "room"): `values` the place values to use (normalised), empty when refused."""

    in_the_way: str                  # what lies at the old spot, or on the way there
    outcome: str                     # "nearest" | "stopped_beside" (moved) | "no_room" | "blocked" (refused)
    first: tuple[float, float]       # world (x, y), m: the old spot
    to: tuple[float, float] | None = None      # world (x, y), m: where the object goes (None: refused)
    values: dict[str, float] = field(default_factory=dict)

    @property
    def refused(self) -> bool:
        return self.to is None

    def to_json(self) -> dict[str, Any]:
        out = {"in_the_way": self.in_the_way, "outcome": self.outcome, "from": [round(w, 6) for w in self.first]}
        if self.to is not None:
            out["to"] = [round(w, 6) for w in self.to]
        return out


def way_back(run: TaskRun, room, name: str, value: float) -> WayBack | None:
    """An undo that moves the held object back to `name` = `value` (normalised), checked as a
    placement and a correction are: None when the old spot and the straight way to it are free (or
    `name` is not place.x / place.y). An old spot where something lies now becomes the free point of
    the parameters' domains nearest to it (as a taught place: free_place), or "no_room" when there is
    none; a way that meets something stops beside it (as room_to_move), or is "blocked" with less
    than MIN_MOVE of room."""
    if name not in PLACE_XY or not all(n in run.values for n in PLACE_XY):
        return None
    start, end = _way(run, name, value)
    first = end
    there = room.occupant(*end)
    outcome = "nearest" if there is not None else None
    if there is not None:
        end = room.nearest_free(*end, *_spans(run))
        if end is None:
            return WayBack(there, "no_room", first)
    hit = room.in_the_way(start, end)
    if hit is not None:
        end, there = hit
        if math.dist(start, end) < MIN_MOVE:
            return WayBack(there, "blocked", first)
        outcome = "stopped_beside"
    if outcome is None:
        return None
    values = {n: run.specs[n].clip(run.specs[n].from_world(w))[0] for n, w in zip(PLACE_XY, end)}
    return WayBack(there, outcome, first, tuple(run.specs[n].to_world(values[n]) for n in PLACE_XY), values)
