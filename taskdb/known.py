"""What a stored key may name: a task of the task library, one of that task's parameters, and
task arguments (object, place, region) from fbcli's vocabulary (fbcli.domain). An import refuses a
file whose key names anything else; `db check` reports such rows already stored. Pure."""
from __future__ import annotations

import json
from typing import Any

from fbcli.domain import OBJECTS, REGIONS, SCENE_PLACES
from fbcli.sanitise import visible

ARGUMENTS = {"object": OBJECTS, "place": SCENE_PLACES, "region": REGIONS}   # what args_key may hold
ARGUMENTS_ES = {"object": "el objeto", "place": "el lugar", "region": "la zona"}


def args_key(object: str | None = None, place: str | None = None, region: str | None = None) -> str:
    """The key of a task's arguments (docs/interfaces.md): sorted JSON of object, place, region --
    all three, null where unset, as the session builds it (fbcli/planning.py) and looks it up."""
    return json.dumps({"object": object, "place": place, "region": region}, sort_keys=True)


def unknown(task: str, key: str, param: str, library: Any) -> tuple[str, str] | None:
    """Why (English, Spanish) the key (task, key: an args_key, param) names something fbcli does not know
    — the first such name: the task, its parameter, then each argument; None when all are known.
    `library`: taskdb.library.Library."""
    if task not in library.tasks:
        known = ", ".join(library.tasks)
        return (f"there is no task {_q(task)} (the tasks are {known})",
                f"no hay ninguna tarea «{visible(task)}» (las tareas son {known})")
    params = library.tasks[task].params
    if param not in params:
        known = ", ".join(params)
        return (f"task {task} has no parameter {_q(param)} (its parameters are {known})",
                f"la tarea {task} no tiene el parámetro «{visible(param)}» (sus parámetros son {known})")
    try:
        args = json.loads(key)
    except ValueError:
        args = None
    if not isinstance(args, dict):
        return ("its arguments are not a JSON object", "sus argumentos no son un objeto JSON")
    for name, value in args.items():
        if name not in ARGUMENTS:
            return (f"a task has no argument {_q(name)} (only object, place and region)",
                    f"una tarea no tiene el argumento «{visible(name)}» (solo object, place y region)")
        if value is not None and value not in ARGUMENTS[name]:
            known = ", ".join(ARGUMENTS[name])
            return (f"there is no {name} {_q(value)} (the {name}s are {known})",
                    f"no existe {ARGUMENTS_ES[name]} «{visible(str(value))}» (son {known})")
    canonical = args_key(**args)
    if key != canonical:        # a session never reads another spelling of the same arguments
        return (f"its arguments are not written as fbcli writes them: {_q(key)}, not {canonical} "
                f"(all of object, place and region, sorted, null where unset)",
                f"sus argumentos no están escritos como los escribe fbcli: «{visible(key)}», no {canonical} "
                f"(object, place y region, en orden, null si no hay)")
    return None


def _q(v: Any) -> str:
    return "'" + visible(str(v)) + "'"
