"""Meta actions (help, quit, show, repeat, stop, set_user, use_model, undo, reset): one function
each, found in ACTIONS by the intent's `action`.

Each takes (session, text, meta, lang) and is declared by what it gives back: those in SAYS
return the Turn at once; those in MOVES, the ones that may move the arm (quit, repeat, stop,
set_user, undo), are Session paths (fbcli/stepwise.py: generators that yield their robot calls
and return the Turn). They are part of the Session (fbcli/dialogue.py) and use its underscore
members; front ends never call them directly.
"""
from __future__ import annotations

import json
import re
import time
import unicodedata
from typing import Callable

from fbcli import planning
from fbcli.domain import FAMILIES, FAMILY_ES, TASKS, bare_es
from fbcli.errors import DialogueError
from fbcli.language.intent import Meta
from fbcli.language.normalise import normalise
from fbcli.textfold import folded
from fbcli.messages import (OBJECTS_ES, PLACES_ES, REGIONS_ES, TASKS_ES, and_list, count, event_word, label,
                            param_label, param_name, program_lines, say, shift_text, task_name,
                            task_phrase)
from fbcli.numerals import number
from fbcli.params import Update, convert, model_from_dict
from fbcli.report.progress import progress
from fbcli.stepwise import Move, Steps
from fbcli.sanitise import visible
from fbcli.turn import TABLE_KEEP, ParamChange, Turn
from taskdb.names import name_refusal

HELP_EN = (
    "Commands:    put the screwdriver at the other end of the table · pick up the hammer · "
    "give me the pliers · press the button · go home",
    "Corrections: a little more to the left · much more to the right · further · up a bit · "
    "3 cm to the left · more slowly · not so fast · with more care · harder",
    "Also:        more / much more (the last correction again) · OK · undo · reset · reset all · "
    "show parameters|program|history|progress · use the beta model · I am Ana · repeat · stop · clear · quit",
)
HELP_ES = (
    "Órdenes:      coloca el cubo en el centro de la mesa · coge el martillo · dame los alicates · "
    "pulsa el botón · vuelve a casa",
    "Correcciones: un poco más a la izquierda · mucho más a la derecha · más al fondo · "
    "3 cm a la izquierda · más despacio · no tan rápido · con más cuidado · más fuerte",
    "También:      más / mucho más (otra vez la última corrección) · vale · deshaz · reinicia · reinicia todo · "
    "muestra los parámetros|el programa|el historial|el progreso · usa el modelo beta · soy Ana · repite · "
    "para · limpia · salir",
)


def act(s, text: str, m: Meta, lang: str) -> Steps:
    """The Turn of a meta intent (a Session path: fbcli/stepwise.py): a MOVES action's path run
    within it, a SAYS action's Turn as it is; a reset of one task needs a task in hand."""
    if m.action not in ACTIONS:
        raise DialogueError(f"unknown action {m.action}", f"acción desconocida {m.action}")
    if m.action in NEED_TASK and s.run is None and m.arg != "all":
        return s._turn(text, lang, say(NEED_TASK[m.action], lang), ok=False, intent=m)
    if m.action in MOVES:
        return (yield from MOVES[m.action](s, text, m, lang))
    return SAYS[m.action](s, text, m, lang)


def help_(s, text: str, m: Meta, lang: str) -> Turn:
    first, second = (HELP_ES, HELP_EN) if lang == "es" else (HELP_EN, HELP_ES)
    return s._turn(text, lang, first[0], intent=m, lines=first[1:] + ("",) + second)


def quit_(s, text: str, m: Meta, lang: str) -> Steps:
    held = s.run.args.get("object") if s.run is not None and s.run.phase == "window" else None
    steps = yield from s._close_window()
    msg = _let_go_note(held, "let_go_on_quit", lang) + say("bye", lang)     # said, not done silently
    return s._turn(text, lang, msg, intent=m, quit=True, steps=tuple(steps))


def repeat(s, text: str, m: Meta, lang: str) -> Steps:
    if s.last_command is None:
        return s._turn(text, lang, say("nothing_to_repeat", lang), ok=False, intent=m)
    return (yield from s._command(text, s.last_command, lang))


def stop(s, text: str, m: Meta, lang: str) -> Steps:
    return (yield from s._stop(text, m))


def set_user(s, text: str, m: Meta, lang: str) -> Steps:
    name = (m.arg or "").strip()
    # the line as typed (the grammar reads "I am ../../x" as "x"), its whitespace as spaces: a tab
    # between the carrier phrase and the name is whitespace; then the name as typed ("ana\tb")
    line = "".join(" " if ch.isspace() else ch for ch in text)
    why = name_refusal(line) or name_refusal(_typed_name(text, name))
    if why is not None:
        return s._turn(text, lang, say("bad_user_chars", lang, why=why[lang == "es"], typed=visible(text),
                                       name=visible(name)), ok=False, intent=m)
    if not (1 <= len(name) <= 64) or any(unicodedata.category(ch)[0] == "C" for ch in name):
        return s._turn(text, lang, say("bad_user", lang), ok=False, intent=m)
    held = s.run.args.get("object") if s.run is not None and s.run.phase == "window" else None
    steps = yield from s._close_window()
    s.db.user(name)
    s.user = name = s.db.user_name(name) or name      # "soy ana" is Ana, shown as first typed
    s.run, s.last_correction, s.last_command = None, None, None
    known = bool(s.db.parameters(name))
    msg = say("set_user" if known else "new_user", lang, user=name)
    return s._turn(text, lang, _let_go_note(held, "finished_prev", lang) + msg, intent=m, steps=tuple(steps))


def _typed_name(text: str, name: str) -> str:
    """The part of `text` the grammar read as `name` (its words, whatever whitespace between them),
    as typed; `name` itself when it cannot be found there."""
    words = name.split()
    if not words:
        return name
    typed = folded(text)             # normalise() keeps folded(text)'s positions
    pattern = re.compile(r"\s+".join(re.escape(w) for w in words), re.IGNORECASE)
    found = list(pattern.finditer(normalise(typed)))
    return typed[found[-1].start():found[-1].end()] if found else name


def _let_go_note(held: str | None, key: str, lang: str) -> str:
    """"(Let go of the cube …) " when the feedback window closed on a held object, else ""."""
    return say(key, lang, obj=held) + " " if held not in (None, "button") else ""


def use_model(s, text: str, m: Meta, lang: str) -> Turn:
    """New parameters use `family`; this task's parameters are converted (centre = mean, eq. 3-4)."""
    family = m.arg if m.arg in FAMILIES else "fuzzy"
    s.family = family
    changes = []
    if s.run is not None:
        s.log_session()                    # before the transaction: a rollback must not take its row
        with s.db.transaction():
            changes = _convert_all(s, text, m, family)
    msg = say("use_model", lang, family=family, family_es=FAMILY_ES[family], n=len(changes))
    return s._turn(text, lang, msg, intent=m, changes=tuple(changes))


def _convert_all(s, text: str, m: Meta, family: str) -> list[ParamChange]:
    run, changes = s.run, []
    for name in list(run.models):
        old = run.models[name]
        if (old.kind == "beta") == (family == "beta"):
            continue
        value = run.values[name]
        upd = s._persist(name, "convert", text, m, value,
                         lambda mm, v=value: Update(convert(mm, family), v, 0.0, False))
        run.models[name] = upd.model
        changes.append(ParamChange(name, run.specs[name], upd.model, value, "convert", before=old,
                                   value_before=value))
    return changes


def undo(s, text: str, m: Meta, lang: str) -> Steps:
    """Revert the user's last feedback or reset on this task (all parameters it changed) from the
    log; with no task in hand, or right after a `reset all`, the last one on any task."""
    run = s.run
    session = s.log_session()                        # before the transaction: a rollback must not take its row
    with s.db.transaction():                         # what is undone is the event whose way back was checked
        latest = s.db.undoable(s.user)               # on any task: a `reset all` is undone from anywhere
        every = latest is not None and latest.kind == "reset" and (latest.intent or {}).get("arg") == "all"
        task = None if run is None or every else run.task
        back = _way_back(s, run, s.db.undoable(s.user, task))
        if back is not None and back.refused:        # no room to take the object back: nothing changes
            return s._turn(text, lang, say("undo_" + back.outcome, lang, obj=run.args["object"], other=back.in_the_way),
                           ok=False, intent=m, room=back.to_json())
        ev = s.db.undo(s.user, task, utterance=text, session=session)
    if ev is None:
        return s._turn(text, lang, say("nothing_to_undo" if run else "nothing_to_undo_any", lang), ok=False,
                       intent=m)
    if ev.kind == "convert" and ev.model_before:    # "use the beta model" undone: the family too
        s.family = "beta" if ev.model_before.get("kind") == "beta" else "fuzzy"
    s.last_correction = None
    if run is None:
        return s._turn(text, lang, _undone_message(s, ev, None, lang), intent=m)
    old_values = dict(run.values)
    if _reverts_value(run, ev):
        run.values[ev.param] = float(ev.value_before)
        run.values.update(back.values if back is not None else {})     # beside what lies at the old spot
    changes = _reload_models(s, old_values)
    steps = []
    if s._robot is not None and run.values != old_values:
        if ev.param.startswith("place.") and run.phase == "window":
            steps = yield Move(s.robot, "move_held", (run.robot_values(),))
        else:
            s.robot.set_values(run.robot_values())
    msg = _undone_message(s, ev, run, lang)
    if changes and _world_stays(run, ev):           # said plainly: nothing moved back
        obj = run.args.get("object")
        msg += " " + (say("undone_arm_stays", lang) if obj in (None, "button") else
                      say("undone_world_stays", lang, obj=obj))
    if back is not None:
        msg += " " + say("undo_room_nearest" if back.outcome == "nearest" else "room_stopped_beside", lang,
                         obj=run.args["object"], other=back.in_the_way, how=shift_text(back.first, back.to, lang))
    after = say("next_correction" if run.phase == "window" else "next_done", lang)    # what to do now
    return s._turn(text, lang, msg, intent=m, changes=tuple(changes), steps=tuple(steps),
                   room=back.to_json() if back is not None else None, next=after if changes else None)


def _world_stays(run, ev) -> bool:
    """Undoing `ev` takes back what was learned from a motion the window no longer holds: an OK (the
    object let go, the arm moved away) or a move of the held object, after the window closed. Undo
    never moves the arm then — it may be reaching for nothing, or for what the operator took (give):
    the message says so, and `repeat` runs the task again with what is restored."""
    return run.phase != "window" and ev.args_key == run.args_key and ev.kind in ("approval", "position")


def _reverts_value(run, ev) -> bool:
    """Undoing `ev` puts one of the run's values back (a position or accuracy feedback on its key)."""
    return ev is not None and ev.args_key == run.args_key and ev.param in run.values \
        and ev.value_before is not None and ev.kind in ("position", "accuracy")


def _way_back(s, run, ev):
    """How undoing `ev` takes the held object back past what lies at the place now (planning.way_back),
    or None: it moves no held object, or its old spot and the way there are free."""
    if run is None or s._robot is None or run.phase != "window" or not _reverts_value(run, ev):
        return None
    room = s._room(run)
    return None if room is None else planning.way_back(run, room, ev.param, float(ev.value_before))


def _reload_models(s, old_values: dict[str, float]) -> list[ParamChange]:
    """The task's models as stored now (the library's first model where nothing is stored)."""
    run, changes = s.run, []
    for name in run.models:
        stored = s.db.learned(s.user, run.task, run.args_key, name)
        model = model_from_dict(stored) if stored is not None else s._default_model(name)
        if model.to_dict() != run.models[name].to_dict() or run.values[name] != old_values[name]:
            changes.append(ParamChange(name, run.specs[name], model, run.values[name], "undo",
                                       before=run.models[name], value_before=old_values[name]))
            run.models[name] = model
    return changes


def _undone_message(s, ev, run, lang: str) -> str:
    said = ev.utterance or ev.kind
    if ev.kind == "reset":                           # what a reset forgot is back
        if (ev.intent or {}).get("arg") == "all":
            return say("undone_reset_all", lang, said=said, **_taught_counts(s, lang))
        return say("undone_reset", lang, said=said, what=task_phrase(ev.task, _args(ev.args_key), lang))
    shown = run.models.get(ev.param) if run is not None and ev.args_key == run.args_key else None
    if shown is None and ev.model_before:
        shown = model_from_dict(ev.model_before)        # feedback given to other arguments of the task
    if ev.kind in ("approval", "convert"):           # one feedback that changed every parameter
        return say("undone_all", lang, what=said)
    if shown is None:
        return say("undone_plain", lang, what=said, param=ev.param)
    return say("undone", lang, what=said, param=ev.param, center=shown.center, dispersion=shown.dispersion)


def _args(args_key: str | None) -> dict:
    """A task key's arguments (object, place, region) from its JSON; {} if unreadable."""
    try:
        args = json.loads(args_key) if args_key else {}
    except (ValueError, TypeError):
        return {}
    return args if isinstance(args, dict) else {}


def _taught_counts(s, lang: str) -> dict:
    """What the user has learned now, for a sentence: n parameters, k_tasks ("2 tasks"), tasks (their names)."""
    learned = s.db.parameters(s.user)
    tasks = sorted({t for t, _, _ in learned}, key=lambda t: TASKS.index(t) if t in TASKS else len(TASKS))
    return {"n": len(learned), "k_tasks": count(len(tasks), "task", lang),
            "tasks": and_list([task_name(t, lang) for t in tasks], lang), "user": s.user}


def reset(s, text: str, m: Meta, lang: str) -> Turn:
    """`reset`: forget what the user taught for the task key in hand (task, object, place, region),
    back to that region's first model; `reset all`: every task of the user (one undo takes either back)."""
    if m.arg == "all":
        return _reset_all(s, text, m, lang)
    run = s.run
    what = task_phrase(run.task, run.args, lang)
    taught = [p for (t, key, p) in s.db.parameters(s.user, run.task) if key == run.args_key]
    n = s.db.reset(s.user, run.task, args_key=run.args_key, utterance=text, session=s.log_session(),
                   intent_json=m.to_json())                  # this key only
    changes = _defaults_again(s, "reset")
    s.last_correction = None
    if not n:
        return s._turn(text, lang, say("reset_nothing", lang, what=what), intent=m, changes=tuple(changes))
    names = and_list([param_name(p, lang) for p in run.models if p in taught], lang)
    return s._turn(text, lang, say("reset", lang, n=n, what=what, names=names), intent=m, changes=tuple(changes))


def reset_all_question(s, lang: str) -> str | None:
    """What the REPL asks before `reset all` ("Forget everything you taught me, Ana — …? (yes / no)"),
    or None when the user has taught nothing (there is nothing to confirm)."""
    counts = _taught_counts(s, lang)
    return say("reset_all_ask", lang, **counts) if counts["n"] else None


def _reset_all(s, text: str, m: Meta, lang: str) -> Turn:
    counts = _taught_counts(s, lang)
    if not counts["n"]:
        return s._turn(text, lang, say("reset_all_nothing", lang, user=s.user), intent=m)
    s.db.reset(s.user, None, utterance=text, session=s.log_session(), intent_json=m.to_json())
    changes = _defaults_again(s, "reset") if s.run is not None else []
    s.last_correction = None
    return s._turn(text, lang, say("reset_all", lang, **counts), intent=m, changes=tuple(changes))


def _defaults_again(s, event: str) -> list[ParamChange]:
    """The run's models back to their first models; the changes of those that were not there already."""
    run, changes = s.run, []
    for name in run.models:
        before = run.models[name]
        run.models[name] = s._default_model(name)
        if before.to_dict() != run.models[name].to_dict():
            changes.append(ParamChange(name, run.specs[name], run.models[name], run.values[name], event,
                                       before=before))
    return changes


HISTORY_ROWS = 20


def show(s, text: str, m: Meta, lang: str) -> Turn:
    what = m.arg or "parameters"
    run = s.run
    if what == "history":
        return _history(s, text, m, lang)
    if what == "progress":            # the report of this user (and of the current task key, if any)
        head, shown = progress(s.db, s.user, run.task if run else None, run.args_key if run else None, lang)
        return s._turn(text, lang, head, intent=m, progress=shown)
    if run is None:
        key = "nothing_to_show" if what == "parameters" else "no_task"
        return s._turn(text, lang, say(key, lang), ok=False, intent=m)
    if what == "program":
        return s._turn(text, lang, label("program", lang) + ":", intent=m, listing=run.program_text)
    changes = tuple(ParamChange(n, run.specs[n], run.models[n], run.values[n], "show", source=run.sources.get(n),
                                use=run.uses.get(n), moved=n in run.moved) for n in run.values)
    return s._turn(text, lang, label("parameters", lang) + ":", intent=m, changes=changes,
                   lines=_not_as_taught(run, lang))


def _not_as_taught(run, lang: str) -> tuple[str, ...]:
    """The line under `show parameters` while the run's place is the nearest free spot to a taught
    place that was taken (the note the command said: fbcli/messages.py "room_taught"), else none."""
    placed = run.placement
    if placed is None or not placed.taught or not placed.still_used(run):
        return ()
    return (say("room_taught_show", lang, obj=run.args["object"], other=placed.in_the_way,
                params=and_list([param_name(n, lang) for n in placed.taught], lang),
                how=shift_text(placed.first, placed.to, lang)),)


def _history(s, text: str, m: Meta, lang: str) -> Turn:
    """The last HISTORY_ROWS events of the user (of the task in hand, if any), the newest last;
    says so when older ones are left out."""
    run = s.run
    events = s.db.history(s.user, run.task if run else None, limit=HISTORY_ROWS + 1)
    more = len(events) > HISTORY_ROWS
    events = list(reversed(events[:HISTORY_ROWS]))
    head = label("history", lang) + ":"
    if not events:
        return s._turn(text, lang, head, intent=m, lines=(label("no_history", lang),))
    cols = ("when", "task", "args", "param", "event", "change", "said")
    rows = [event_row(e, lang) for e in events]
    keep = [i for i in range(len(cols)) if not (cols[i] == "task" and len({r[i] for r in rows}) == 1)]
    table = tuple(tuple(row[i] for i in keep) for row in [tuple(label(c, lang).lower() for c in cols), *rows])
    lines = (say("history_more", lang, shown=HISTORY_ROWS, user=s.user),) if more else ()
    return s._turn(text, lang, head, intent=m, table=table, lines=lines)


def _when(t: float | None, now: float) -> str:
    """When an event was, for a history row: its time of day today ("07:36"), else with its date
    ("12-16 18:02", one unit in the table: TABLE_KEEP)."""
    if not t:
        return "—"
    at = time.localtime(t)
    if time.strftime("%Y-%m-%d", at) == time.strftime("%Y-%m-%d", time.localtime(now)):
        return time.strftime("%H:%M", at)
    return time.strftime("%m-%d" + TABLE_KEEP + "%H:%M", at)


def event_row(e, lang: str = "en", now: float | None = None) -> tuple[str, ...]:
    """One row of `show history`: when (`now`: the time it is, for "today"), task, object/place,
    parameter, event, value before → after, what was said — in `lang`."""
    now = time.time() if now is None else now
    vb = "—" if e.value_before is None else number(e.value_before, ".3f", lang)
    va = "—" if e.value_after is None else number(e.value_after, ".3f", lang)
    when = _when(e.time, now)
    args = _args(e.args_key)
    es = lang == "es"

    def name(table, v):
        return bare_es(table, v) if es and v else (v or "")
    where = name(OBJECTS_ES, args.get("object"))
    if args.get("place"):
        where += "→" + name(PLACES_ES, args["place"])
    if args.get("region"):              # the region wraps as one (TABLE_KEEP): "(far end)", not "(far" "end)"
        region = name(REGIONS_ES, args["region"]) if es else args["region"].replace("_", " ")
        where += " (" + region.replace(" ", TABLE_KEEP) + ")"
    task = TASKS_ES.get(e.task, e.task) if es else e.task
    return (when, task, where or "—", param_label(e.param, lang) if e.param else "", event_word(e.kind, lang),
            f"{vb}→{va}", e.utterance or "")


# The handler protocol: every action is in exactly one of these, by what it returns.
SAYS: dict[str, Callable[..., Turn]] = {               # the Turn, at once; never moves the arm
    "help": help_, "show": show, "use_model": use_model, "reset": reset,
}
MOVES: dict[str, Callable[..., Steps]] = {             # a Session path: yields its Moves, returns the Turn
    "quit": quit_, "repeat": repeat, "stop": stop, "set_user": set_user, "undo": undo,
}
ACTIONS: dict[str, Callable] = {**SAYS, **MOVES}       # every action by name
NEED_TASK = {"reset": "no_task_reset"}   # what each says with no task in hand (`reset all`, undo need none)
