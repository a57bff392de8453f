"""The seed task library (taskdb/library.json): tasks, their programs, parameters and priors."""
from __future__ import annotations

import copy
import functools
import json
import math
from dataclasses import dataclass
from importlib import resources
from types import MappingProxyType
from typing import Any, Mapping

from fbcli.domain import FAMILIES, PARAM_IDS, REGIONS, TASKS
from fbcli.errors import FbcliError, TaskDBError
from fbcli.program import Program

TASK_IDS = TASKS
PARAM_NAMES = PARAM_IDS
SHRINKS = ("halve", "sqrt")
TASK_ARGS = ("object", "place", "button")      # names a program may use besides parameters
SYMBOLIC_CENTRES = ("away_from_object", "near_object")
SHAPES = {"triangular": 3, "trapezoidal": 4}


def _bad(en: str, es: str) -> TaskDBError:
    return TaskDBError(f"Task library: {en}", f"Biblioteca de tareas: {es}")


def _finite(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class ParamDef:
    """One task parameter's default model and its mapping to the world (docs/interfaces.md)."""

    name: str
    family: str                          # "fuzzy" | "beta"
    center: float                        # normalised
    dispersion: float | None             # None: the family's default
    world: tuple[float, float] | str     # [lo, hi] or "destination" (from Robot.extent)
    unit: str
    constants: tuple[float, ...]         # c_1 < ... < c_n (eq. 5)
    shrink: str                          # "halve" | "sqrt"
    floor: float
    domain: tuple[float, float] = (0.0, 1.0)

    def to_dict(self) -> dict[str, Any]:
        return {"family": self.family, "center": self.center, "dispersion": self.dispersion,
                "world": self.world if isinstance(self.world, str) else list(self.world),
                "unit": self.unit, "constants": list(self.constants), "shrink": self.shrink,
                "floor": self.floor, "domain": list(self.domain)}

    @staticmethod
    def from_dict(name: str, d: Any) -> "ParamDef":
        where = f"parameter {name!r}"
        if not isinstance(d, dict):
            raise _bad(f"{where} is not an object", f"el parámetro {name!r} no es un objeto")
        missing = [k for k in ("family", "center", "world", "unit", "constants", "shrink", "floor")
                   if k not in d]
        if missing:
            raise _bad(f"{where} lacks {', '.join(missing)}", f"al parámetro {name!r} le falta {', '.join(missing)}")
        dom = d.get("domain", [0.0, 1.0])
        if not (isinstance(dom, list) and len(dom) == 2 and all(map(_finite, dom)) and dom[0] < dom[1]):
            raise _bad(f"{where}: domain must be [lo, hi]", f"{name!r}: el dominio debe ser [lo, hi]")
        if d["family"] not in FAMILIES:
            raise _bad(f"{where}: family must be fuzzy or beta", f"{name!r}: la familia debe ser fuzzy o beta")
        if not _finite(d["center"]) or not dom[0] <= d["center"] <= dom[1]:
            raise _bad(f"{where}: center must lie in the domain", f"{name!r}: el centro debe estar en el dominio")
        disp = d.get("dispersion")
        if disp is not None and not (_finite(disp) and disp > 0):
            raise _bad(f"{where}: dispersion must be null or > 0", f"{name!r}: la dispersión debe ser null o > 0")
        world = d["world"]
        if world != "destination":
            if not (isinstance(world, list) and len(world) == 2 and all(map(_finite, world))
                    and world[0] < world[1]):
                raise _bad(f"{where}: world must be \"destination\" or [lo, hi]",
                           f"{name!r}: world debe ser \"destination\" o [lo, hi]")
            world = (float(world[0]), float(world[1]))
        c = d["constants"]
        if not (isinstance(c, list) and len(c) >= 2 and all(_finite(x) and x > 0 for x in c)
                and all(a < b for a, b in zip(c, c[1:]))):
            raise _bad(f"{where}: constants must be positive and increasing (eq. 5)",
                       f"{name!r}: las constantes deben ser positivas y crecientes (ec. 5)")
        if d["shrink"] not in SHRINKS:
            raise _bad(f"{where}: shrink must be halve or sqrt", f"{name!r}: shrink debe ser halve o sqrt")
        if not (_finite(d["floor"]) and d["floor"] > 0):
            raise _bad(f"{where}: floor must be > 0", f"{name!r}: floor debe ser > 0")
        if not isinstance(d["unit"], str) or not d["unit"]:
            raise _bad(f"{where}: unit must be a string", f"{name!r}: unit debe ser un texto")
        return ParamDef(name, d["family"], float(d["center"]), None if disp is None else float(disp),
                        world, d["unit"], tuple(float(x) for x in c), d["shrink"], float(d["floor"]),
                        (float(dom[0]), float(dom[1])))


@dataclass(frozen=True)
class TaskDef:
    """A task: its id, the words that invoke it, its low-level program and its parameters."""

    id: str
    words: Mapping[str, tuple[str, ...]]       # language -> verbs ("en", "es")
    program_text: str                          # one instruction a line (docs/interfaces.md)
    params: Mapping[str, ParamDef]
    args: tuple[str, ...] = ()                 # task arguments the command supplies
    place: str | None = None                   # a fixed destination place (give: "operator")

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"words": {k: list(v) for k, v in self.words.items()},
                             "args": list(self.args), "program": self.program_text.splitlines(),
                             "params": {k: p.to_dict() for k, p in self.params.items()}}
        if self.place is not None:
            d["place"] = self.place
        return d


def _check_program(task: str, lines: Any, params: Mapping[str, ParamDef]) -> str:
    """The program's text, parsed by the one program parser (fbcli/program.py); every name it uses is
    a defined parameter or a task argument, and every defined parameter is used."""
    if not (isinstance(lines, list) and lines and all(isinstance(s, str) for s in lines)):
        raise _bad(f"task {task!r}: program must be a list of lines",
                   f"tarea {task!r}: el programa debe ser una lista de líneas")
    text = "\n".join(lines)
    try:
        program = Program.parse(text)
    except FbcliError as exc:
        raise _bad(f"task {task!r}: {exc.message_en}", f"tarea {task!r}: {exc.message_es}") from None
    used: set[str] = set()
    for name in program.parameters():
        if name in PARAM_NAMES:
            if name not in params:
                raise _bad(f"task {task!r}: the program uses {name!r}, which has no definition",
                           f"tarea {task!r}: el programa usa {name!r}, que no está definido")
            used.add(name)
        elif name not in TASK_ARGS:
            raise _bad(f"task {task!r}: unknown name {name!r} in the program",
                       f"tarea {task!r}: nombre desconocido {name!r} en el programa")
    unused = sorted(set(params) - used)
    if unused:
        raise _bad(f"task {task!r}: parameters {unused} are not used by its program",
                   f"tarea {task!r}: el programa no usa los parámetros {unused}")
    return text


def _check_prior(where: str, p: Any) -> dict[str, Any]:
    if not isinstance(p, dict):
        raise _bad(f"prior {where} is not an object", f"la prior {where} no es un objeto")
    if "shape" in p:
        n = SHAPES.get(p["shape"])
        pts = p.get("points")
        if n is None or not (isinstance(pts, list) and len(pts) == n and all(map(_finite, pts))
                             and all(0.0 <= x <= 1.0 for x in pts)
                             and all(a <= b for a, b in zip(pts, pts[1:])) and pts[0] < pts[-1]):
            raise _bad(f"prior {where}: shape needs triangular (3) or trapezoidal (4) increasing points in [0, 1]",
                       f"prior {where}: la forma necesita 3 (triangular) o 4 (trapezoidal) puntos crecientes en [0, 1]")
    elif "center" in p:
        c = p["center"]
        if c in SYMBOLIC_CENTRES:
            ends = p.get("ends")
            if not (isinstance(ends, list) and len(ends) == 2 and all(_finite(x) and 0 <= x <= 1 for x in ends)):
                raise _bad(f"prior {where}: {c} needs \"ends\": [left, right]",
                           f"prior {where}: {c} necesita \"ends\": [izquierda, derecha]")
        elif not (_finite(c) and 0.0 <= c <= 1.0):
            raise _bad(f"prior {where}: center must be in [0, 1] or one of {SYMBOLIC_CENTRES}",
                       f"prior {where}: el centro debe estar en [0, 1] o ser uno de {SYMBOLIC_CENTRES}")
    else:
        raise _bad(f"prior {where} needs a center or a shape", f"la prior {where} necesita centro o forma")
    d = p.get("dispersion")
    if d is not None and not (_finite(d) and d > 0):
        raise _bad(f"prior {where}: dispersion must be > 0", f"prior {where}: la dispersión debe ser > 0")
    return p


@dataclass(frozen=True)
class Library:
    """The task library: tasks by id and destination priors by place and region."""

    version: int
    tasks: Mapping[str, TaskDef]
    priors: Mapping[str, Mapping[str, Mapping[str, dict[str, Any]]]]   # place|"*" -> region|"null" -> param

    def task(self, task_id: str) -> TaskDef:
        """The task `task_id`; TaskDBError if the library has none."""
        try:
            return self.tasks[task_id]
        except KeyError:
            raise TaskDBError(f"There is no task {task_id!r} in the task library.",
                              f"No hay ninguna tarea {task_id!r} en la biblioteca de tareas.") from None

    def prior(self, place: str | None, region: str | None, param: str) -> dict[str, Any] | None:
        """The destination prior of `param` for (place, region): the place's own, else any place's ("*").

        A prior is {"center": c | "away_from_object" | "near_object", ["ends": [l, r]], ["dispersion": d]}
        or {"shape": "triangular" | "trapezoidal", "points": [...]}; None when the defaults apply.
        """
        key = region if region is not None else "null"
        for p in ((place or "*"), "*"):
            found = self.priors.get(p, {}).get(key, {}).get(param)
            if found is not None:
                return copy.deepcopy(dict(found))
        return None

    def to_dict(self) -> dict[str, Any]:
        return {"format": "fbcli-task-library", "version": self.version,
                "tasks": {k: t.to_dict() for k, t in self.tasks.items()},
                "priors": {p: {r: {n: dict(v) for n, v in rd.items()} for r, rd in pd.items()}
                           for p, pd in self.priors.items()}}

    @staticmethod
    def from_dict(data: Any) -> "Library":
        """Validate a library document (the format of taskdb/library.json) and build it."""
        if not isinstance(data, dict) or data.get("format") != "fbcli-task-library":
            raise _bad("not an fbcli task library", "no es una biblioteca de tareas de fbcli")
        version = data.get("version")
        if not (isinstance(version, int) and not isinstance(version, bool) and version >= 1):
            raise _bad("version must be a positive integer", "la versión debe ser un entero positivo")
        raw = data.get("tasks")
        if not isinstance(raw, dict):
            raise _bad("tasks must be an object", "tasks debe ser un objeto")
        missing = [t for t in TASK_IDS if t not in raw]
        if missing:
            raise _bad(f"missing tasks {missing}", f"faltan las tareas {missing}")
        tasks: dict[str, TaskDef] = {}
        for tid, t in raw.items():
            if not isinstance(t, dict):
                raise _bad(f"task {tid!r} is not an object", f"la tarea {tid!r} no es un objeto")
            words = t.get("words")
            if not (isinstance(words, dict) and set(words) >= {"en", "es"}
                    and all(isinstance(v, list) and v and all(isinstance(w, str) and w for w in v)
                            for v in words.values())):
                raise _bad(f"task {tid!r}: words must list English and Spanish verbs",
                           f"tarea {tid!r}: words debe dar verbos en inglés y en español")
            rawp = t.get("params")
            if not isinstance(rawp, dict) or not rawp:
                raise _bad(f"task {tid!r}: params must be an object", f"tarea {tid!r}: params debe ser un objeto")
            bad = [n for n in rawp if n not in PARAM_NAMES]
            if bad:
                raise _bad(f"task {tid!r}: unknown parameters {bad}", f"tarea {tid!r}: parámetros desconocidos {bad}")
            params = {n: ParamDef.from_dict(n, p) for n, p in rawp.items()}
            program = _check_program(tid, t.get("program"), params)
            args = t.get("args", [])
            if not (isinstance(args, list) and all(a in ("object", "place") for a in args)):
                raise _bad(f"task {tid!r}: args must be a list of object/place",
                           f"tarea {tid!r}: args debe ser una lista de object/place")
            place = t.get("place")
            if place is not None and not isinstance(place, str):
                raise _bad(f"task {tid!r}: place must be a string", f"tarea {tid!r}: place debe ser un texto")
            tasks[tid] = TaskDef(tid, MappingProxyType({k: tuple(v) for k, v in words.items()}), program,
                                 MappingProxyType(params), tuple(args), place)
        rawpri = data.get("priors", {})
        if not isinstance(rawpri, dict):
            raise _bad("priors must be an object", "priors debe ser un objeto")
        priors: dict[str, Any] = {}
        for place, regions in rawpri.items():
            if not isinstance(regions, dict):
                raise _bad(f"priors of {place!r} must be an object", f"las priors de {place!r} deben ser un objeto")
            pd: dict[str, Any] = {}
            for region, per_param in regions.items():
                if region not in REGIONS and region != "null":
                    raise _bad(f"unknown region {region!r}", f"región desconocida {region!r}")
                if not isinstance(per_param, dict) or any(n not in PARAM_NAMES for n in per_param):
                    raise _bad(f"priors {place}/{region} must map parameter names",
                               f"las priors {place}/{region} deben dar nombres de parámetro")
                pd[region] = MappingProxyType({n: MappingProxyType(_check_prior(f"{place}/{region}/{n}", p))
                                               for n, p in per_param.items()})
            priors[place] = MappingProxyType(pd)
        return Library(version, MappingProxyType(tasks), MappingProxyType(priors))


@functools.lru_cache(maxsize=1)
def load_library() -> Library:
    """The seed task library, read with importlib.resources from the installed package and validated."""
    try:
        text = resources.files("taskdb").joinpath("library.json").read_text(encoding="utf-8")
        data = json.loads(text)
    except (OSError, ValueError) as exc:
        raise _bad(f"cannot read taskdb/library.json ({exc})", f"no se puede leer taskdb/library.json ({exc})") from None
    return Library.from_dict(data)
