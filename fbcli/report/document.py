"""The report as one JSON-able document (docs/interfaces.md): what the three renderers show.

`build(db, ...)` reads the log through TaskDB; `document(executions, ...)` is pure.
"""
from __future__ import annotations

import json
from typing import Any, Callable, Iterable

from fbcli.domain import OBJECTS_ES, PLACES_ES, REGIONS_ES, TASKS_ES, bare_es
from fbcli.errors import FbcliError
from fbcli.params import model_from_dict
from fbcli.report.executions import Execution
from fbcli.report.executions import executions as segment
from fbcli.report.summary import by_key, by_method, summarise

FORMAT = 1


def _measures(model: dict[str, Any] | None, cache: dict[str, tuple[float, float] | None]):
    """(centre, dispersion) of a logged model dict (eq. 3-4 for a beta), None for the defaults."""
    if not model:
        return None
    text = json.dumps(model, sort_keys=True)
    if text not in cache:
        try:
            m = model_from_dict(model)
            cache[text] = (round(float(m.center), 6), round(float(m.dispersion), 6))
        except FbcliError:                 # a model this fbcli cannot read (imported from a newer one)
            cache[text] = None
    return cache[text]


def _round(v: float | None) -> float | None:
    return None if v is None else round(float(v), 6)


def _row(e: Execution, rules: str, param_names: list[str], cache) -> dict[str, Any]:
    params = {}
    for name, tr in sorted(e.params.items()):
        cd = _measures(tr.model, cache)
        params[name] = {"sampled": _round(tr.sampled), "value": _round(tr.value),
                        "model": tr.model.get("kind") if tr.model else None,
                        "center": cd[0] if cd else None, "dispersion": cd[1] if cd else None}
    by_param = {n: e.corrections_by_param.get(n, 0) for n in param_names}
    by_param.update({n: c for n, c in e.corrections_by_param.items() if n not in by_param})
    return {"user": e.user, "task": e.task, **e.args, "args_key": e.args_key, "execution": e.number,
            "start": e.start, "end": e.end, "session": e.session, "family": e.family, "rules": rules,
            "corrections": e.corrections, "corrections_by_param": by_param, "approved": e.approved,
            "undone": e.undone, "reset": e.reset, "params": params}


def document(execs: list[Execution], *, rules_of: Callable[[Execution], str],
             param_names: Callable[[str], list[str]], database: str | None = None,
             filters: dict[str, Any] | None = None, users: list[str] | None = None,
             events: int | None = None) -> dict[str, Any]:
    """The report document of these executions (all in log order)."""
    cache: dict[str, tuple[float, float] | None] = {}
    rows = [_row(e, rules_of(e), param_names(e.task), cache) for e in execs]
    summary = []
    for (user, task, akey), seq in by_key(execs).items():
        last = {}
        for e in seq:                                # the model in force after the last run of each param
            for name, tr in e.params.items():
                last[name] = tr
        final = {}
        for name, tr in sorted(last.items()):
            cd = _measures(tr.model, cache)
            final[name] = {"center": cd[0] if cd else None, "dispersion": cd[1] if cd else None}
        summary.append({"user": user, "task": task, **seq[0].args, "args_key": akey,
                        "families": sorted({e.family for e in seq if e.family}),
                        "rules": sorted({rules_of(e) for e in seq}),
                        **summarise([seq]).to_json(), "params": final})
    methods = [{"family": fam, "rules": rules, **summarise(seqs).to_json()}
               for (fam, rules), seqs in by_method(execs, rules_of).items()]
    return {"report": FORMAT, "database": database, "filters": filters or {}, "events": events,
            "users": users if users is not None else sorted({e.user for e in execs}),
            "executions": rows, "summary": summary, "methods": methods}


def build(db, *, users: list[str] | None = None, task: str | None = None, since: float | None = None,
          filters: dict[str, Any] | None = None) -> dict[str, Any]:
    """The report of `db`'s log: these users (all if None), this task, events since Unix time `since`.

    Executions are numbered from the first event read, so with `since` the first run is the first
    one after that time."""
    read = 0

    def counted(events):
        nonlocal read
        for ev in events:
            read += 1
            yield ev
    execs = segment(counted(db.events(users, task, since)))
    infos = db.session_info([e.session for e in execs if e.session is not None])

    def rules_of(e: Execution) -> str:
        rules = infos.get(e.session, {}).get("rules") if e.session is not None else None
        return rules if rules in ("adaptive", "paper") else "unknown"

    def param_names(task_id: str) -> list[str]:
        t = db.library.tasks.get(task_id)
        return list(t.params) if t is not None else []

    names = users if users is not None else sorted({e.user for e in execs})
    return document(execs, rules_of=rules_of, param_names=param_names, database=db.path,
                    filters=filters, users=names, events=read)


def key_label(row: dict[str, Any], lang: str = "en") -> str:
    """'store screwdriver → table (far end)' / «guardar destornillador → mesa (otro extremo)»: a task
    key for people, in `lang` (a region's id as words: "far_end" -> "far end")."""
    def es(table: dict[str, str], word: str) -> str:
        return bare_es(table, word) if lang == "es" else word.replace("_", " ")

    parts = [TASKS_ES.get(row["task"], row["task"]) if lang == "es" else row["task"]]
    if row.get("object") and row.get("object") != "button":
        parts.append(es(OBJECTS_ES, row["object"]))
    if row.get("place"):
        region = f" ({es(REGIONS_ES, row['region'])})" if row.get("region") else ""
        parts.append("→ " + es(PLACES_ES, row["place"]) + region)
    return " ".join(parts)


def task_keys(doc: dict[str, Any]) -> list[tuple[str, str]]:
    """(task, args_key) pairs of the document's executions, in first-seen order."""
    seen: dict[tuple[str, str], None] = {}
    for r in doc["executions"]:
        seen.setdefault((r["task"], r["args_key"]), None)
    return list(seen)


def rows_of(doc: dict[str, Any], task: str, akey: str, user: str | None = None) -> list[dict[str, Any]]:
    return [r for r in doc["executions"]
            if r["task"] == task and r["args_key"] == akey and (user is None or r["user"] == user)]


def users_of(rows: Iterable[dict[str, Any]]) -> list[str]:
    return list(dict.fromkeys(r["user"] for r in rows))
