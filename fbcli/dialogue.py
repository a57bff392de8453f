"""Session.handle(utterance) -> Turn: parse, resolve, plan, execute, adapt, persist (no terminal)."""
from __future__ import annotations

import json
import time
import unicodedata
from dataclasses import replace
from typing import Any, Callable

from fbcli import confirm, planning
from fbcli.errors import DialogueError, FbcliError, ParseError, RobotError
from fbcli.language.intent import Command, Correction, Meta
from fbcli.messages import FAMILY_ES, delta_text, say, world_text
from fbcli.turn import ParamChange, Turn

POSITION_PARAM = {"x": "place.x", "y": "place.y", "z": "place.z"}
HELP_EN = (
    "Commands:    put the screwdriver at the other end of the table · pick up the hammer · "
    "give me the pliers · press the button · go home",
    "Corrections: a little more to the left · much more to the right · further · up a bit · "
    "3 cm to the left · more slowly · not so fast · with more care · harder",
    "Also:        more / much more (the last correction again) · OK · undo · reset · "
    "show parameters|program|history · use the beta model · I am Ana · repeat · stop · quit",
)
HELP_ES = (
    "Órdenes:     coloca el cubo en el centro de la mesa · coge el martillo · dame los alicates · "
    "pulsa el botón · vuelve a casa",
    "Correcciones: un poco más a la izquierda · mucho más a la derecha · más al fondo · "
    "3 cm a la izquierda · más despacio · no tan rápido · con más cuidado · más fuerte",
    "También:     más / mucho más (otra vez la última corrección) · vale · deshaz · reinicia · "
    "muestra los parámetros|el programa|el historial · usa el modelo beta · soy Ana · repite · para · salir",
)


class Session:
    """One operator's conversation with the robot; all state is here, injected, none global."""

    def __init__(self, *, db, library, rng, robot_factory: Callable[[], Any], user: str,
                 family: str | None = None, rules: str = "adaptive", lang: str = "auto", parser=None):
        self.db = db
        self.library = library
        self.rng = rng
        self._robot_factory = robot_factory
        self._robot = None
        self.user = user
        self.family = family
        self.rules = rules
        self.lang_pref = lang
        if parser is None:
            from fbcli.language import Parser
            parser = Parser()
        self.parser = parser
        self.run: planning.TaskRun | None = None
        self.last_correction: Correction | None = None
        self.last_command: Command | None = None
        self.pending: confirm.Proposal | None = None     # asked "did you mean …?", not yet answered
        self._pending_lang = "en"
        self.db.user(user)
        self.user = self.db.user_name(user) or user        # as first typed, whatever the case now

    # ------------------------------------------------------------------ plumbing
    @property
    def robot(self):
        if self._robot is None:
            self._robot = self._robot_factory()
        return self._robot

    def close(self) -> None:
        if self._robot is not None:
            self._robot.close()
            self._robot = None

    def _lang(self, intent_lang: str | None) -> str:
        return self.lang_pref if self.lang_pref in ("en", "es") else (intent_lang or "en")

    def _robot_state(self, force: float | None = None) -> dict[str, Any] | None:
        if self._robot is None or self.run is None:
            return None
        obj = self.run.args.get("object")
        pos = None
        if obj and obj != "button":
            pos = [round(float(v), 6) for v in self.robot.object_position(obj)]
        return {"object": obj, "object_position": pos, "force": force}

    def _turn(self, text: str, lang: str, message: str, ok: bool = True, **kw) -> Turn:
        task = self.run.task_json() if self.run else None
        state = kw.pop("robot_state", None)
        if state is None and kw.get("steps"):
            state = self._robot_state()
        return Turn(input=text, ok=ok, message=message, lang=lang, error=None if ok else message,
                    task=task, robot_state=state, **kw)

    # ------------------------------------------------------------------ entry
    def handle(self, text: str) -> Turn:
        """Answer one utterance; never raises for anything a user can type."""
        text = unicodedata.normalize("NFC", text)
        pending, self.pending = self.pending, None
        if pending is not None:                      # the answer to "did you mean …?"
            answer = confirm.reply(text)
            if answer == "yes":
                return replace(self._act(pending.text, pending.intent), input=text)
            if answer == "no":
                return self._turn(text, self._pending_lang, confirm.dropped(self._pending_lang))
        try:
            intent = self.parser.parse(text)
        except ParseError as e:
            lang = self._lang(getattr(e, "lang", None))
            candidate = getattr(e, "candidate", None)
            if candidate is not None:
                return self.propose(text, confirm.Proposal(candidate.text, candidate.intent, "paraphrase",
                                                           distance=candidate.distance), lang)
            return Turn(input=text, ok=False, message=e.message(lang), error=e.message(lang), lang=lang,
                        suggestion=getattr(e, "suggestion", None),
                        task=self.run.task_json() if self.run else None)
        return self._act(text, intent)

    def propose(self, text: str, proposal: confirm.Proposal, lang: str) -> Turn:
        """Keep `proposal` pending and ask "Did you mean '…'? (yes / no)"; nothing moves."""
        self.pending, self._pending_lang = proposal, lang
        keys = proposal.turn_keys()
        return self._turn(text, lang, confirm.question(proposal, lang), ok=False,
                          understood_as=keys.get("understood_as"), voice=keys.get("voice"))

    def _act(self, text: str, intent) -> Turn:
        """Act on an intent understood from `text` (parsed, or a confirmed proposal)."""
        lang = self._lang(intent.lang)
        try:
            if intent.kind == "command":
                return self._command(text, intent, lang)
            if intent.kind == "correction":
                return self._correction(text, intent, lang)
            if intent.kind == "approval":
                return self._approval(text, intent, lang)
            return self._meta(text, intent, lang)
        except FbcliError as e:
            return self._turn(text, lang, e.message(lang), ok=False, intent=intent)

    # ------------------------------------------------------------------ commands
    def _close_window(self) -> list:
        """A new command lets go of what is held and moves away without adapting anything."""
        if self.run is None or self.run.phase != "window":
            return []
        self.run.phase = "done"
        return list(self.robot.finish())

    def _command(self, text: str, cmd: Command, lang: str) -> Turn:
        if cmd.object is None and cmd.task in planning.NEEDS_OBJECT and self.run is not None \
                and self.run.args.get("object") not in (None, "button"):
            cmd = replace(cmd, object=self.run.args["object"])        # "put it on the shelf"
        prev_steps = self._close_window()
        tdef = self.library.task(cmd.task)
        args = planning.task_args(cmd, tdef.place)
        run = self._plan(cmd.task, tdef, args)
        values = run.robot_values()
        if args.get("place"):
            try:
                self.robot.check_place(args["place"], values)
            except RobotError as e:
                return self._turn(text, lang, say("unreachable", lang, why=e.message(lang)), ok=False,
                                  intent=cmd, steps=tuple(prev_steps))
        changes = tuple(ParamChange(n, run.specs[n], run.models[n], run.values[n], "sampled")
                        for n in run.values)       # as sampled, before any correction in flight
        prev = self.run, self.last_command, self.last_correction
        self.run, self.last_command, self.last_correction = run, cmd, None   # in flight (realtime)
        try:
            steps = list(self.robot.start(run.program, dict(args), values))
        except FbcliError:
            self.run, self.last_command, self.last_correction = prev
            raise
        failed = [s for s in steps if not s.ok]
        force = max((s.force for s in steps if s.force is not None), default=None)
        if failed:
            run.phase = "done"
            msg = say("robot_failed", lang, why=failed[0].error or failed[0].op)
            return self._turn(text, lang, msg, ok=False, intent=cmd, changes=changes,
                              steps=tuple(prev_steps + steps), program_text=run.program_text,
                              robot_state=self._robot_state(force))
        if not self.robot.waiting:
            run.phase = "done"
        msg = self._started_message(run, lang, force)
        return self._turn(text, lang, msg, intent=cmd, changes=changes, steps=tuple(prev_steps + steps),
                          program_text=run.program_text, robot_state=self._robot_state(force))

    def _started_message(self, run: planning.TaskRun, lang: str, force: float | None) -> str:
        if run.task == "home":
            return say("home", lang)
        if run.task == "press":
            return say("pressed", lang, force=force or 0.0)
        if run.args.get("place"):
            return say("started", lang, obj=run.args["object"], place=run.args["place"])
        return say("picked", lang, obj=run.args["object"])

    def _plan(self, task: str, tdef, args: dict[str, Any]) -> planning.TaskRun:
        from fbcli.params import model_from_dict, sample
        from fbcli.robot import Program
        key = planning.args_key(args)
        extent = self.robot.extent(args["place"]) if args.get("place") else None
        specs, models, values = {}, {}, {}
        for name, pdef in tdef.params.items():
            specs[name] = planning.build_spec(name, pdef, extent)
            learned = self.db.learned(self.user, task, key, name)
            models[name] = (model_from_dict(learned) if learned is not None
                            else self._first_model(tdef, args, name, specs[name]))
            values[name] = float(sample(models[name], self.rng))
        program = Program.parse(tdef.program_text)
        return planning.TaskRun(task, args, key, program, program.to_text(), specs, models, values)

    def _first_model(self, tdef, args: dict[str, Any], name: str, spec):
        """The model a parameter starts from for this user: the destination's prior, else the library's."""
        prior = self.library.prior(args.get("place"), args.get("region"), name)
        object_x = None          # where the object lies now decides "the other end"
        if name == "place.x" and args.get("object") and args.get("place"):
            object_x = float(spec.from_world(self.robot.object_position(args["object"])[0]))
        return planning.default_model(tdef.params[name], self.family, prior, object_x)

    def _default_model(self, name: str):
        run = self.run
        return self._first_model(self.library.task(run.task), run.args, name, run.specs[name])

    # ------------------------------------------------------------------ corrections
    def _correction(self, text: str, c: Correction, lang: str) -> Turn:
        if c.elliptical:
            if self.last_correction is None:
                return self._turn(text, lang, say("ellipsis_alone", lang), ok=False, intent=c)
            c = c.resolved(self.last_correction)
        if self.run is None:
            return self._turn(text, lang, say("no_task", lang), ok=False, intent=c)
        name = POSITION_PARAM.get(c.axis, c.axis)
        if name not in self.run.specs:
            return self._turn(text, lang, say("no_param", lang, task=self.run.task, param=name),
                              ok=False, intent=c)
        if c.feedback == "position":
            return self._position(text, c, name, lang)
        return self._accuracy(text, c, name, lang)

    def _amount(self, c: Correction, name: str):
        if c.amount is None:
            return None
        unit = c.amount.unit
        is_length = unit in ("mm", "cm", "m")
        if (name.startswith("place.") and not is_length) or (not name.startswith("place.") and is_length):
            units = "mm, cm, m" if name.startswith("place.") else "%"
            raise DialogueError(*(say("amount_unit", x, unit=unit, param=name, units=units) for x in ("en", "es")))
        return (float(c.amount.value), unit)

    def _position(self, text: str, c: Correction, name: str, lang: str) -> Turn:
        from fbcli.params import position_feedback
        run = self.run
        spec, model, value = run.specs[name], run.models[name], run.values[name]
        amount = self._amount(c, name)
        upd = position_feedback(model, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules)
        new_values = dict(run.values, **{name: upd.value})
        trial = replace(run, values=new_values)
        try:
            self.robot.check_place(run.args["place"], trial.robot_values())
        except RobotError as e:
            return self._turn(text, lang, say("unreachable", lang, why=e.message(lang)), ok=False, intent=c)
        steps = list(self.robot.replace(trial.robot_values()))
        failed = [s for s in steps if not s.ok]
        if failed:
            return self._turn(text, lang, say("robot_failed", lang, why=failed[0].error or failed[0].op),
                              ok=False, intent=c, steps=tuple(steps))
        upd = self._persist(name, "position", text, c, value, lambda m: position_feedback(
            m, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules), upd)
        run.values[name], run.models[name] = upd.value, upd.model
        if self.robot.waiting:             # held again (re-grasped if it had been let go)
            run.phase = "window"
        self.last_correction = c
        change = ParamChange(name, spec, upd.model, upd.value, "position", before=model, value_before=value,
                             delta=upd.delta, clipped=upd.clipped)
        msg = say("moved", lang, param=name, delta_world=delta_text(spec, upd.delta),
                  world=world_text(spec, upd.value), center=upd.model.center, dispersion=upd.model.dispersion)
        if upd.clipped:
            msg += " " + say("clipped", lang, place=run.args.get("place"))
        return self._turn(text, lang, msg, intent=c, changes=(change,), steps=tuple(steps))

    def _accuracy(self, text: str, c: Correction, name: str, lang: str) -> Turn:
        from fbcli.params import accuracy_feedback
        run = self.run
        spec, model, value = run.specs[name], run.models[name], run.values[name]
        amount = self._amount(c, name)
        upd = self._persist(name, "accuracy", text, c, value, lambda m: accuracy_feedback(
            m, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules))
        run.values[name], run.models[name] = upd.value, upd.model
        if self._robot is not None:
            self.robot.set_values(run.robot_values())
        self.last_correction = c
        change = ParamChange(name, spec, upd.model, upd.value, "accuracy", before=model, value_before=value,
                             delta=upd.delta, clipped=upd.clipped)
        msg = say("accuracy", lang, param=name, world=world_text(spec, upd.value),
                  center=upd.model.center, dispersion=upd.model.dispersion)
        return self._turn(text, lang, msg, intent=c, changes=(change,), robot_state=self._robot_state())

    def _persist(self, name: str, kind: str, text: str, intent, value: float, update, provisional=None):
        """Apply `update` to the stored model and log the event, in one transaction.

        The model is re-read inside the transaction, so a second process teaching the same user
        at the same time loses nothing: the update applies to what is stored now.
        """
        from fbcli.params import model_from_dict
        run = self.run
        with self.db.transaction():
            stored = self.db.learned(self.user, run.task, run.args_key, name)
            before = model_from_dict(stored) if stored is not None else run.models[name]
            same = before.to_dict() == run.models[name].to_dict()
            upd = provisional if (provisional is not None and same) else update(before)
            self.db.record(self.user, run.task, run.args_key, name, kind, text,
                           json.dumps(intent.to_json(), ensure_ascii=False) if intent is not None else None,
                           value, upd.value, before.to_dict(), upd.model.to_dict())
        return upd

    # ------------------------------------------------------------------ approval
    def _approval(self, text: str, intent, lang: str) -> Turn:
        from fbcli.params import approve
        run = self.run
        if run is None or run.phase != "window":
            return self._turn(text, lang, say("approved_nothing", lang), intent=intent)
        changes = []
        with self.db.transaction():          # one feedback: one undo takes it all back
            for name in list(run.values):
                spec, model, value = run.specs[name], run.models[name], run.values[name]
                upd = self._persist(name, "approval", text, intent, value,
                                    lambda m, s=spec, v=value: approve(m, s, v, rules=self.rules))
                run.models[name], run.values[name] = upd.model, upd.value
                changes.append(ParamChange(name, spec, upd.model, upd.value, "approval", before=model,
                                           value_before=value, delta=upd.delta))
        steps = list(self.robot.finish())
        run.phase = "done"
        self.last_correction = None
        msg = say("approved", lang) + (" " + say("let_go", lang) if run.args.get("place") else "")
        return self._turn(text, lang, msg, intent=intent, changes=tuple(changes),
                          steps=tuple(steps), robot_state=self._robot_state())

    # ------------------------------------------------------------------ meta
    def _meta(self, text: str, m: Meta, lang: str) -> Turn:
        a = m.action
        if a == "help":
            first, second = (HELP_ES, HELP_EN) if lang == "es" else (HELP_EN, HELP_ES)
            return self._turn(text, lang, first[0], intent=m, lines=first[1:] + ("",) + second)
        if a == "quit":
            self._close_window()
            return self._turn(text, lang, say("bye", lang), intent=m, quit=True)
        if a == "show":
            return self._show(text, m, lang)
        if a == "repeat":
            if self.last_command is None:
                return self._turn(text, lang, say("nothing_to_repeat", lang), ok=False, intent=m)
            return self._command(text, self.last_command, lang)
        if a == "stop":
            if self.run is None or self.run.phase != "window":
                return self._turn(text, lang, say("stopped_nothing", lang), intent=m)
            steps = self._close_window()
            return self._turn(text, lang, say("stopped", lang), intent=m, steps=tuple(steps))
        if a == "set_user":
            return self._set_user(text, m, lang)
        if a == "use_model":
            return self._use_model(text, m, lang)
        if self.run is None:
            return self._turn(text, lang, say("nothing_to_undo", lang) if a == "undo" else say("no_task", lang),
                              ok=False, intent=m)
        if a == "undo":
            return self._undo(text, m, lang)
        if a == "reset":
            return self._reset(text, m, lang)
        raise DialogueError(f"unknown action {a}", f"acción desconocida {a}")

    def _set_user(self, text: str, m: Meta, lang: str) -> Turn:
        name = (m.arg or "").strip()
        if not (1 <= len(name) <= 64) or any(unicodedata.category(ch)[0] == "C" for ch in name):
            return self._turn(text, lang, say("bad_user", lang), ok=False, intent=m)
        steps = self._close_window()
        self.db.user(name)
        self.user = name = self.db.user_name(name) or name      # "soy ana" is Ana, shown as first typed
        self.run, self.last_correction, self.last_command = None, None, None
        known = bool(self.db.parameters(name))
        return self._turn(text, lang, say("set_user" if known else "new_user", lang, user=name), intent=m,
                          steps=tuple(steps))

    def _use_model(self, text: str, m: Meta, lang: str) -> Turn:
        """New parameters use `family`; this task's parameters are converted (centre = mean, eq. 3-4)."""
        family = m.arg if m.arg in ("fuzzy", "beta") else "fuzzy"
        self.family = family
        changes = []
        if self.run is not None:
            with self.db.transaction():
                changes = self._convert_all(text, m, family)
        msg = say("use_model", lang, family=family, family_es=FAMILY_ES[family], n=len(changes))
        return self._turn(text, lang, msg, intent=m, changes=tuple(changes))

    def _convert_all(self, text: str, m: Meta, family: str) -> list[ParamChange]:
        from fbcli.params import Update, convert
        changes = []
        for name in list(self.run.models):
            old = self.run.models[name]
            if (old.kind == "beta") == (family == "beta"):
                continue
            value = self.run.values[name]
            upd = self._persist(name, "convert", text, m, value,
                                lambda mm, v=value: Update(convert(mm, family), v, 0.0, False))
            self.run.models[name] = upd.model
            changes.append(ParamChange(name, self.run.specs[name], upd.model, value, "convert", before=old,
                                       value_before=value))
        return changes

    def _undo(self, text: str, m: Meta, lang: str) -> Turn:
        """Revert the user's last feedback on this task (all parameters it changed) from the log."""
        from fbcli.params import model_from_dict
        run = self.run
        ev = self.db.undo(self.user, run.task, utterance=text)
        if ev is None:
            return self._turn(text, lang, say("nothing_to_undo", lang), ok=False, intent=m)
        changes, steps = [], []
        if ev.kind == "convert" and ev.model_before:    # "use the beta model" undone: the family too
            self.family = "beta" if ev.model_before.get("kind") == "beta" else "fuzzy"
        old_values = dict(run.values)
        if ev.args_key == run.args_key and ev.param in run.values and ev.value_before is not None \
                and ev.kind in ("position", "accuracy"):
            run.values[ev.param] = float(ev.value_before)
        for name in run.models:
            stored = self.db.learned(self.user, run.task, run.args_key, name)
            model = model_from_dict(stored) if stored is not None else self._default_model(name)
            if model.to_dict() != run.models[name].to_dict() or run.values[name] != old_values[name]:
                changes.append(ParamChange(name, run.specs[name], model, run.values[name], "undo",
                                           before=run.models[name], value_before=old_values[name]))
                run.models[name] = model
        if self._robot is not None and run.values != old_values:
            if ev.param.startswith("place.") and run.phase == "window":
                steps = list(self.robot.replace(run.robot_values()))
            else:
                self.robot.set_values(run.robot_values())
        self.last_correction = None
        shown = run.models.get(ev.param) if ev.args_key == run.args_key else None
        if shown is None and ev.model_before:
            shown = model_from_dict(ev.model_before)        # feedback given to other arguments of the task
        if ev.kind in ("approval", "convert"):           # one feedback that changed every parameter
            msg = say("undone_all", lang, what=ev.utterance or ev.kind)
        elif shown is None:
            msg = say("undone_plain", lang, what=ev.utterance or ev.kind, param=ev.param)
        else:
            msg = say("undone", lang, what=ev.utterance or ev.kind, param=ev.param, center=shown.center,
                      dispersion=shown.dispersion)
        return self._turn(text, lang, msg, intent=m, changes=tuple(changes), steps=tuple(steps))

    def _reset(self, text: str, m: Meta, lang: str) -> Turn:
        run = self.run
        n = self.db.reset(self.user, run.task)
        changes = []
        for name in run.models:
            before = run.models[name]
            run.models[name] = self._default_model(name)
            changes.append(ParamChange(name, run.specs[name], run.models[name], run.values[name], "reset",
                                       before=before))
        self.last_correction = None
        return self._turn(text, lang, say("reset", lang, task=run.task, n=n), intent=m, changes=tuple(changes))

    def _show(self, text: str, m: Meta, lang: str) -> Turn:
        what = m.arg or "parameters"
        run = self.run
        if what == "history":
            events = self.db.history(self.user, run.task if run else None, limit=20)
            lines = tuple(_event_line(e) for e in events) or (("(sin historial)" if lang == "es"
                                                                 else "(no history)"),)
            head = "Historial:" if lang == "es" else "History:"
            return self._turn(text, lang, head, intent=m, lines=lines)
        if run is None:
            return self._turn(text, lang, say("no_task", lang), ok=False, intent=m)
        if what == "program":
            head = "Programa:" if lang == "es" else "Program:"
            return self._turn(text, lang, head, intent=m, lines=tuple(run.program_text.splitlines()))
        changes = tuple(ParamChange(n, run.specs[n], run.models[n], run.values[n], "show") for n in run.values)
        head = "Parámetros:" if lang == "es" else "Parameters:"
        return self._turn(text, lang, head, intent=m, changes=changes)


def _event_line(e) -> str:
    vb = "—" if e.value_before is None else f"{e.value_before:.3f}"
    va = "—" if e.value_after is None else f"{e.value_after:.3f}"
    when = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(e.time)) if e.time else "—"
    return f"{when}  {e.task:<6} {e.param or '':<8} {e.kind:<9} {vb} → {va}  {e.utterance or ''}"
