"""Session: one operator's conversation — parse, resolve, plan, execute, adapt, persist (no terminal).

The public API, the only part front ends use (docs/architecture.md):
    parse(text) -> Intent        raises ParseError; pure (nothing changes)
    resolve(intent) -> Intent    an elliptical correction ("much more") filled from the last one
    act(intent, text) -> Turn    what the intent does; never raises for anything a user can type
    handle(text, parsed=None) -> Turn  act(parse(text), text), a parse error answered as a Turn;
                                 `parsed`: what parse(text) gave, when the front end has it already
    begin(text) -> Motion        handle(text) as a motion the front end advances a step at a time
                                 (--realtime; fbcli/stepwise.py): motion.turn once advance() is False
    stop(text) -> Turn           halt the motion in progress, else close the feedback window
    confirms(text) -> Proposal|None  the pending "did you mean …?" when `text` says yes to it
    expected_next(prefix) -> list[str]  the words the grammar takes after `prefix` (completion)
    language(lang) -> str        the language an answer is given in
    refuse(text, en, es) -> Turn an input the front end could not take (e.g. a bad timeline line)
Meta actions live in fbcli/meta.py.
"""
from __future__ import annotations

import json
import math
import unicodedata
from dataclasses import replace
from typing import Any, Callable

from fbcli import confirm, meta, planning
from fbcli.domain import LENGTH_UNITS, POSITION_PARAM
from fbcli.errors import DialogueError, FbcliError, ParseError, RobotError
from fbcli.language import Parser
from fbcli.language.intent import Command, Correction, Intent
from fbcli.messages import delta_text, param_name, quote, robot_failed, say, shift_text, world_text
from fbcli.params import accuracy_feedback, approve, model_from_dict, position_feedback
from fbcli.params.choose import TAUGHT, value_to_use
from fbcli.params.pool import pool
from fbcli.params.units import LENGTHS
from fbcli.robot import layout
from fbcli.robot.port import RobotPort
from fbcli.robot.program import Program
from fbcli.stepwise import Motion, Move, Steps, drive
from fbcli.turn import ParamChange, Turn


def at_limit(spec, value: float, direction: int) -> bool:
    """Whether `value` (normalised) is at its parameter's limit on the side `direction` points to, so a
    correction that way moves nothing and teaches nothing (both feedbacks refuse it): a length (place.x,
    y, z) with less than planning.MIN_MOVE of room left to its domain's edge, any other parameter at the
    edge itself (ParamSpec.at_edge)."""
    if spec.unit not in LENGTHS:
        return spec.at_edge(value, direction)
    lo, hi = spec.domain
    room = (hi - value) if direction > 0 else (value - lo)
    return room * abs(spec.span) * LENGTHS[spec.unit] < planning.MIN_MOVE


def limit_json(name: str, spec, value: float, direction: int) -> dict:
    """Turn JSON "at_limit" of a correction refused at its limit: the value its message quotes, as numbers."""
    lo, hi = spec.domain
    return {"param": name, "value": round(float(value), 6), "world": round(spec.to_world(value), 6),
            "unit": spec.unit, "limit": round(spec.to_world(hi if direction > 0 else lo), 6),
            "direction": direction}


class Session:
    """One operator's conversation with the robot; all state is here, injected, none global."""

    def __init__(self, *, db, library, rng, robot_factory: Callable[[], RobotPort], user: str,
                 family: str | None = None, rules: str = "adaptive", lang: str = "auto", parser=None,
                 shared_priors: bool = True):
        self.db = db
        self.library = library
        self.rng = rng
        self._robot_factory = robot_factory
        self._robot = None
        self.user = user
        self.family = family
        self.rules = rules
        self.shared_priors = shared_priors       # a new user's first model from the lab's (learning issue)
        self.lang_pref = lang
        self.parser = parser if parser is not None else Parser()
        self.run: planning.TaskRun | None = None
        self.last_correction: Correction | None = None
        self.last_command: Command | None = None
        self.pending: confirm.Proposal | None = None     # asked "did you mean …?", not yet answered
        self._pending_lang = "en"
        self._said_lang: str | None = None              # the last understood utterance's own language
        self._db_session: tuple[str, int] | None = None   # (user, the execution's sessions row), on first write
        self._conversation: int | None = None             # the first such row of this Session
        self.db.user(user)
        self.user = self.db.user_name(user) or user        # as first typed, whatever the case now

    # ------------------------------------------------------------------ plumbing
    @property
    def robot(self) -> RobotPort:
        """The robot, built on first use (planning alone needs none: extents come from the layout)."""
        if self._robot is None:
            self._robot = self._robot_factory()
        return self._robot

    @property
    def robot_started(self) -> RobotPort | None:
        """The robot if something has built it, else None (a view must not boot the simulator)."""
        return self._robot

    def log_session(self) -> int:
        """The id of the current execution's row in the database's sessions, made when it first
        writes: one row per command that got feedback, info {"rules", "family", "conversation": the
        first row of this Session}. Every event logged carries it, so a report knows which
        execution each feedback belonged to and under which rules. Call it outside a transaction,
        so a rollback cannot take back a row in use."""
        if self._db_session is None or self._db_session[0] != self.user:
            sid = self.db.start_session(self.user, {"rules": self.rules, "family": self.family,
                                                    "conversation": self._conversation})
            self._conversation = self._conversation or sid
            self._db_session = (self.user, sid)
        return self._db_session[1]

    def close(self) -> None:
        if self._robot is not None:
            self._robot.close()
            self._robot = None

    def language(self, intent_lang: str | None = None) -> str:
        """The answer's language: the --lang preference, else the utterance's, else the conversation's
        (the last understood utterance's: "no" after «pon el cubo en la caja»), else English."""
        return self.lang_pref if self.lang_pref in ("en", "es") else (intent_lang or self._said_lang or "en")

    def _own_lang(self, text: str, lang: str | None) -> str | None:
        """`lang` when the words of `text` mark a language (Parser.language_of), else None."""
        marks = getattr(self.parser, "language_of", None)
        return lang if marks is None or marks(text) else None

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

    # ------------------------------------------------------------------ public API
    def parse(self, text: str) -> Intent:
        """What `text` means (NFC-normalised first); raises ParseError. Changes nothing."""
        return self.parser.parse(unicodedata.normalize("NFC", text))

    def expected_next(self, prefix: str) -> list[str]:
        """The words the grammar accepts after `prefix` (its last word, if unfinished, completed):
        what a front end offers as completions. Changes nothing."""
        return self.parser.expected_next(unicodedata.normalize("NFC", prefix))

    def resolve(self, intent: Intent) -> Intent:
        """An elliptical correction ("more", "much more") as the last correction again; anything
        else, or an ellipsis with no correction before it, unchanged."""
        if isinstance(intent, Correction) and intent.elliptical and self.last_correction is not None:
            return intent.resolved(self.last_correction)
        return intent

    def handle(self, text: str, parsed: "Intent | ParseError | None" = None) -> Turn:
        """Answer one utterance: act(parse(text), text); never raises for anything a user can type.
        `parsed`: what parse(text) gave (the Intent, or the ParseError it raised) when the front
        end has parsed `text` already (for its own use, e.g. the REPL's "moving" note): it is
        not parsed again. A pending "did you mean …?" is answered first, as always."""
        return drive(self._handle(text, parsed))

    def begin(self, text: str) -> Motion:
        """handle(text) as a Motion: nothing has run yet; each motion.advance() runs one simulated
        step (or the code up to the next), motion.turn is the Turn once advance() returns False."""
        return Motion(self._handle(text))

    def _handle(self, text: str, parsed: "Intent | ParseError | None" = None) -> Steps:
        text = unicodedata.normalize("NFC", text)
        pending, confirmed = self.pending, self.confirms(text)
        self.pending = None
        if confirmed is not None:                    # "did you mean …?" answered yes
            return replace((yield from self._act(confirmed.intent, confirmed.text)), input=text)
        if pending is not None and confirm.reply(text) == "no":
            return self._turn(text, self._pending_lang, confirm.dropped(self._pending_lang))
        if parsed is None:
            try:
                parsed = self.parse(text)
            except ParseError as e:
                parsed = e
        if isinstance(parsed, ParseError):
            return self.not_understood(text, parsed)
        return (yield from self._act(parsed, text))

    def confirms(self, text: str) -> confirm.Proposal | None:
        """The pending proposal when `text` answers its "did you mean …?" with yes (handling `text`
        then acts on its intent), else None. Changes nothing."""
        if self.pending is not None and confirm.reply(unicodedata.normalize("NFC", text)) == "yes":
            return self.pending
        return None

    def propose(self, text: str, proposal: confirm.Proposal, lang: str) -> Turn:
        """Keep `proposal` pending and ask "Did you mean '…'? (yes / no)"; nothing moves."""
        self.pending, self._pending_lang = proposal, lang
        keys = proposal.turn_keys()
        return self._turn(text, lang, confirm.question(proposal, lang), ok=False,
                          understood_as=keys.get("understood_as"), voice=keys.get("voice"))

    def act(self, intent: Intent, text: str) -> Turn:
        """Do what `intent` (parsed from `text`) says; never raises for anything a user can type.
        A proposal still pending is dropped: the user said something else."""
        return drive(self._act(intent, text))

    def _act(self, intent: Intent, text: str) -> Steps:
        self.pending = None
        text = unicodedata.normalize("NFC", text)
        if (self.run is not None and self.run.phase == "window" and "place.y" in self.run.specs
                and hasattr(self.parser, "while_correcting")):      # a pick or press has no place to move back
            intent = self.parser.while_correcting(text, intent)     # a bare "back": further back, not home
        own = self._own_lang(text, intent.lang)
        self._said_lang = own or self._said_lang
        lang = self.language(own)
        try:
            if intent.kind == "command":
                return (yield from self._command(text, intent, lang))
            if intent.kind == "correction":
                return (yield from self._correction(text, intent, lang))
            if intent.kind == "approval":
                return (yield from self._approval(text, intent, lang))
            return (yield from meta.act(self, text, intent, lang))
        except FbcliError as e:
            return self._turn(text, lang, e.message(lang), ok=False, intent=intent)

    def stop(self, text: str = "stop", intent: Intent | None = None) -> Turn:
        """Halt the motion in progress (within one control period; the rest of the program is
        cancelled, nothing learned), else let go and move away from the feedback window."""
        return drive(self._stop(text, intent))

    def _stop(self, text: str, intent: Intent | None) -> Steps:
        lang = self.language(intent.lang if intent is not None else None)
        if self._robot is not None and self._robot.control.in_flight:
            self._robot.halt()
            if self.run is not None:
                self.run.phase = "done"
            return Turn(input=text, ok=True, message=say("stopped", lang), lang=lang, intent=intent,
                        task=self.run.task_json() if self.run is not None else None)
        if self.run is None or self.run.phase != "window":
            return self._turn(text, lang, say("stopped_nothing", lang), intent=intent)
        steps = yield from self._close_window()
        return self._turn(text, lang, say("stopped", lang), intent=intent, steps=tuple(steps))

    def status(self) -> dict[str, Any]:
        """What a status line shows: user, task (or None), the model family in use, the first
        parameter in use and its value (or None), and the answer language ("en" | "es" | None)."""
        run = self.run
        family = self.family or (next(iter(run.models.values())).kind if run and run.models else None)
        param = next(iter(run.values), None) if run else None
        return {"user": self.user, "task": run.task if run else None, "model": family, "param": param,
                "value": run.values[param] if param else None,
                "lang": self.lang_pref if self.lang_pref in ("en", "es") else None}

    def not_understood(self, text: str, e: ParseError) -> Turn:
        """The Turn of an utterance the grammar does not take: "did you mean …?" when the parser found
        a nearest sentence (a pending proposal), else the error (with a suggestion when there is one;
        pointing to help when not even its first word was taken)."""
        lang = self.language(self._own_lang(text, getattr(e, "lang", None)))
        if confirm.reply(text) == "no":         # "no" with no question asked: what it can mean here
            key = "no_alone_window" if self.run is not None and self.run.phase == "window" else "no_alone"
            return self._turn(text, lang, say(key, lang), ok=False)
        candidate = getattr(e, "candidate", None)
        if candidate is not None:
            return self.propose(text, confirm.Proposal(candidate.text, candidate.intent, "paraphrase",
                                                       distance=candidate.distance), lang)
        message = e.message(lang)
        if getattr(e, "word", "") and not getattr(e, "understood", "") and not getattr(e, "suggestion", None):
            # not one word taken: where to start, not the grammar's every first word (fbcli parse lists them)
            message = say("not_one_word", lang, word=quote(e.word, lang)) + " " + say("try_help", lang)
        return Turn(input=text, ok=False, message=message, error=message, lang=lang,
                    suggestion=getattr(e, "suggestion", None),
                    task=self.run.task_json() if self.run else None)

    def refuse(self, text: str, en: str, es: str) -> Turn:
        """A line the front end could not take (not for the grammar): the message in the user's language."""
        lang = "es" if self.lang_pref == "es" else "en"
        msg = es if lang == "es" else en
        return Turn(input=text, ok=False, message=msg, error=msg, lang=lang)

    # ------------------------------------------------------------------ commands
    def _close_window(self) -> Steps:
        """A new command lets go of what is held and moves away without adapting anything: the steps."""
        if self.run is None or self.run.phase != "window":
            return []
        self.run.phase = "done"
        return (yield Move(self.robot, "finish"))

    def _command(self, text: str, cmd: Command, lang: str) -> Steps:
        it = self.run.args.get("object") if self.run is not None else None
        if it in (None, "button") and self._robot is not None:
            it = self._robot.held                                     # the tool held (carried home, say)
        if cmd.object is None and cmd.task in planning.NEEDS_OBJECT and it not in (None, "button"):
            cmd = replace(cmd, object=it)                             # "put it on the shelf"
        held = self.run.args.get("object") if self.run is not None and self.run.phase == "window" else None
        tdef = self.library.task(cmd.task)
        args = planning.task_args(cmd, tdef.place)
        program = Program.parse(tdef.program_text)
        in_hand = self._robot.held if self._robot is not None else None
        kept = in_hand is not None and program.carried(in_hand, args) is not None   # carried on (robot.start)
        for obj in program.grasped(args):
            if not (kept and obj == in_hand):
                self.robot.check_grasp(obj)     # refused before what is held is let go (RobotError)
        prev_steps = [] if kept else (yield from self._close_window())
        # the new command let go of what was held: every answer says so, a refusal too
        let_go = say("finished_prev", lang, obj=held) + " " if prev_steps and held not in (None, "button") else ""
        put_back = None if kept or self._robot is None or not program.uses_gripper() else self._robot.held
        run = self._plan(cmd.task, tdef, args)
        placement = self._free_place(run)
        if placement is not None and placement.outcome == "no_room":
            full = say("no_room", lang, obj=args["object"], place=args["place"], region=args.get("region"))
            return self._turn(text, lang, let_go + full, ok=False,
                              intent=cmd, steps=tuple(prev_steps), room=placement.to_json())
        values = run.robot_values()
        if args.get("place"):
            try:
                self.robot.check_place(args["place"], values)
            except RobotError as e:
                return self._turn(text, lang, let_go + say("unreachable", lang, why=e.message(lang)), ok=False,
                                  intent=cmd, steps=tuple(prev_steps))
        changes = tuple(ParamChange(n, run.specs[n], run.models[n], run.values[n], "sampled",
                                    source=run.sources.get(n), use=run.uses.get(n), moved=n in run.moved)
                        for n in run.values)       # as sampled, before any correction in flight
        prev = self.run, self.last_command, self.last_correction, self._db_session
        self.run, self.last_command, self.last_correction = run, cmd, None   # in flight (realtime)
        self._db_session = None                  # a new execution: its feedback gets its own sessions row
        try:
            steps = yield Move(self.robot, "start", (run.program, dict(args), values))
        except FbcliError as e:
            self.run, self.last_command, self.last_correction, self._db_session = prev
            if not let_go:
                raise
            return self._turn(text, lang, let_go + e.message(lang), ok=False, intent=cmd, steps=tuple(prev_steps))
        if kept:        # the new run started: the last window closes, the object stays in the gripper
            if prev[0] is not None:
                prev[0].phase = "done"
            let_go += say("kept_hold", lang, obj=in_hand) + " "
        let_go_at = next((i for i, s in enumerate(steps) if s.op == "OPEN"), None)
        if put_back is not None and let_go_at is not None and all(s.ok for s in steps[:let_go_at + 1]):
            let_go += say("put_back", lang, obj=put_back) + " "      # robot.start put it down first
        failed = [s for s in steps if not s.ok]
        force = max((s.force for s in steps if s.force is not None), default=None)
        if failed:
            run.phase = "done"
            msg = let_go + robot_failed(failed[0], lang)
            return self._turn(text, lang, msg, ok=False, intent=cmd, changes=changes,
                              steps=tuple(prev_steps + steps), program_text=run.program_text,
                              robot_state=self._robot_state(force))
        if not self.robot.waiting:
            run.phase = "done"
        msg = let_go + self._started_message(run, lang, force, placement)
        return self._turn(text, lang, msg, intent=cmd, changes=changes, steps=tuple(prev_steps + steps),
                          program_text=run.program_text, robot_state=self._robot_state(force),
                          room=placement.to_json() if placement is not None else None)

    def _room(self, run: planning.TaskRun):
        """The room at the run's place for its object (fbcli/robot/room.py), or None: no tool to let go."""
        if not run.args.get("place") or run.args.get("object") not in layout.OBJECTS:
            return None
        return self.robot.room(run.args["place"], run.args["object"])

    def _free_place(self, run: planning.TaskRun) -> planning.Placement | None:
        """The run's place kept clear of what already lies there (planning.free_place), or None."""
        room = self._room(run)
        return None if room is None else planning.free_place(run, room, self.rng, self.rules)

    def _started_message(self, run: planning.TaskRun, lang: str, force: float | None,
                         placement: planning.Placement | None = None) -> str:
        if run.task == "home":
            msg = say("home", lang)
        elif run.task == "press":
            msg = say("pressed", lang, force=force or 0.0)
        elif run.args.get("place"):
            msg = say("started", lang, obj=run.args["object"], place=run.args["place"],
                      region=run.args.get("region"))
        else:
            msg = say("picked", lang, obj=run.args["object"])
        notes = self._origin_notes(run, lang)
        if placement is not None and placement.taught:      # the taught place was taken: where it went
            notes.append(say("room_taught", lang, obj=run.args["object"], other=placement.in_the_way,
                             how=shift_text(placement.first, placement.to, lang)))
        elif placement is not None:               # what lay where the place was drawn
            notes.append(say("room_" + placement.outcome, lang, other=placement.in_the_way))
        return " ".join(notes + [msg])     # what to do next stays last

    @staticmethod
    def _origin_notes(run: planning.TaskRun, lang: str) -> list[str]:
        """Say which values are what the operator taught, and which first models came from the lab."""
        notes = []
        taught = [n for n in run.values if run.uses.get(n) == TAUGHT and run.sources.get(n) == "learned"
                  and n not in run.moved]
        if taught:
            notes.append(say("as_taught", lang, params=", ".join(param_name(n, lang) for n in taught)))
        lab = [n for n in run.values if run.sources.get(n) == "lab"]
        if lab:
            notes.append(say("from_lab", lang, n=run.lab_users, params=", ".join(param_name(p, lang) for p in lab)))
        return notes

    def _plan(self, task: str, tdef, args: dict[str, Any]) -> planning.TaskRun:
        key = planning.args_key(args)
        extent = layout.place(args["place"]).extent() if args.get("place") else None
        specs, models, values, sources, uses, lab_users = {}, {}, {}, {}, {}, 0
        object_x, others = None, None            # others: what the lab taught, every parameter in one read
        for name, pdef in tdef.params.items():
            specs[name] = planning.build_spec(name, pdef, extent)
            if name == "place.x":
                object_x = self._object_x(args, name, specs[name])
            learned = self.db.learned(self.user, task, key, name)
            if learned is not None:
                models[name], sources[name] = model_from_dict(learned), "learned"
            else:
                models[name] = self._first_model(tdef, args, name, specs[name], object_x)
                sources[name] = "default"
                if others is None and self.shared_priors:
                    others = self.db.others_learned_all(self.user, task, key)
                lab = self._lab_model((others or {}).get(name, []), specs[name], models[name])
                if lab is not None:
                    (models[name], n), sources[name] = lab, "lab"
                    lab_users = max(lab_users, n)
            values[name], uses[name] = value_to_use(models[name], specs[name], self.rng, self.rules)
        program = Program.parse(tdef.program_text)
        return planning.TaskRun(task, args, key, program, program.to_text(), specs, models, values,
                                sources=sources, uses=uses, lab_users=lab_users, object_x=object_x)

    def _lab_model(self, taught: list, spec, default):
        """(pooled model, users pooled) from what other users of this database taught for this parameter
        of the task key (`taught`: their model dicts; params/pool.py), or None: shared priors off, nobody
        taught it, or only unreadable models."""
        if not self.shared_priors:
            return None
        found = []
        for d in taught:
            try:
                found.append(model_from_dict(d))
            except FbcliError:
                continue                          # one damaged row must not stop the newcomer
        family = "beta" if default.kind == "beta" else "fuzzy"
        return pool(found, spec, family, default)

    def _first_model(self, tdef, args: dict[str, Any], name: str, spec, object_x: float | None = None):
        """The model a parameter starts from for this user: the destination's prior, else the library's.

        `object_x` (normalised, place.x only): where the object lay when the run was planned, which
        decides "the other end"; None: where it lies now."""
        prior = self.library.prior(args.get("place"), args.get("region"), name)
        if object_x is None:
            object_x = self._object_x(args, name, spec)
        return planning.default_model(tdef.params[name], self.family, prior, object_x)

    def _object_x(self, args: dict[str, Any], name: str, spec) -> float | None:
        """Where the object lies now along place.x (normalised), which decides "the other end"; None for
        another parameter or a task without an object and a place."""
        if name == "place.x" and args.get("object") and args.get("place"):
            return float(spec.from_world(self.robot.object_position(args["object"])[0]))
        return None

    def _default_model(self, name: str):
        """The first model of `name` for the current run, as it was when the run was planned (reset and
        undo go back to it: the object the run has moved since does not turn "the other end" around)."""
        run = self.run
        x = run.object_x if name == "place.x" else None
        return self._first_model(self.library.task(run.task), run.args, name, run.specs[name], x)

    # ------------------------------------------------------------------ corrections
    def _correction(self, text: str, c: Correction, lang: str) -> Steps:
        c = self.resolve(c)
        if c.elliptical:
            alone = "reverse_alone" if c.reverse else "ellipsis_alone"      # "the other way" first
            return self._turn(text, lang, say(alone, lang), ok=False, intent=c)
        if self.run is None:
            return self._turn(text, lang, say("no_task", lang), ok=False, intent=c)
        name = POSITION_PARAM.get(c.axis, c.axis)
        if name not in self.run.specs:
            return self._turn(text, lang, say("no_param", lang, task=self.run.task, param=name),
                              ok=False, intent=c)
        if c.feedback == "position":
            return (yield from self._position(text, c, name, lang))
        return self._accuracy(text, c, name, lang)

    def _amount(self, c: Correction, name: str):
        if c.amount is None:
            return None
        unit = c.amount.unit
        is_length = unit in LENGTH_UNITS
        if (name.startswith("place.") and not is_length) or (not name.startswith("place.") and is_length):
            units = "mm, cm, m" if name.startswith("place.") else "%"
            raise DialogueError(*(say("amount_unit", x, unit=unit, param=name, units=units) for x in ("en", "es")))
        size = float(c.amount.value)
        if not math.isfinite(size):               # "10000…(400 digits) mm": no float holds it
            raise DialogueError(say("amount_too_large", "en"), say("amount_too_large", "es"))
        if size == 0:                             # "0 cm to the left", "-0 cm": a move of nothing teaches nothing
            raise DialogueError(say("amount_zero", "en"), say("amount_zero", "es"))
        return (size, unit)

    def _position(self, text: str, c: Correction, name: str, lang: str) -> Steps:
        run = self.run
        spec, model, value = run.specs[name], run.models[name], run.values[name]
        amount = self._amount(c, name)
        if at_limit(spec, value, c.direction):    # at the place's edge already: nothing moves, nothing is learned
            return self._turn(text, lang, say(planning.limit_key("at_limit", spec, value), lang, obj=run.args["object"],
                                              place=run.args["place"], param=name, world=world_text(spec, value, lang)),
                              ok=False, intent=c, at_limit=limit_json(name, spec, value, c.direction))
        upd = position_feedback(model, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules)
        room = self._room(run)
        in_the_way = None if room is None else planning.room_to_move(run, room, name, upd.value)
        if in_the_way is not None:       # stop beside it: what is learned is the move made
            stop, thing = in_the_way
            moved = abs(stop - value) * abs(spec.span)
            if moved * LENGTHS.get(spec.unit, 1.0) < planning.MIN_MOVE:      # the parameter's unit, in metres
                return self._turn(text, lang, say("room_blocked", lang, obj=run.args["object"], other=thing),
                                  ok=False, intent=c, room={"in_the_way": thing, "outcome": "blocked"})
            amount = (moved, spec.unit)
            upd = position_feedback(model, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules)
        new_values = dict(run.values, **{name: upd.value})
        trial = replace(run, values=new_values)
        try:
            self.robot.check_place(run.args["place"], trial.robot_values())
        except RobotError as e:
            return self._turn(text, lang, say("unreachable", lang, why=e.message(lang)), ok=False, intent=c)
        steps = yield Move(self.robot, "move_held", (trial.robot_values(),))
        failed = [s for s in steps if not s.ok]
        if failed:
            return self._turn(text, lang, robot_failed(failed[0], lang),
                              ok=False, intent=c, steps=tuple(steps))
        upd = self._persist(name, "position", text, c, value, lambda m: position_feedback(
            m, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules), upd)
        run.values[name], run.models[name] = upd.value, upd.model
        if self.robot.waiting:             # held again (re-grasped if it had been let go)
            run.phase = "window"
        self.last_correction = c
        change = ParamChange(name, spec, upd.model, upd.value, "position", before=model, value_before=value,
                             delta=upd.delta, clipped=upd.clipped)
        msg = say("moved", lang, param=name, delta_world=delta_text(spec, upd.delta, lang),
                  world=world_text(spec, upd.value, lang), center=upd.model.center, dispersion=upd.model.dispersion)
        if upd.clipped:
            msg += " " + say(planning.limit_key("clipped", spec, upd.value), lang, obj=run.args.get("object"),
                             place=run.args.get("place"))
        if in_the_way is not None:
            msg += " " + say("room_stopped_beside", lang, other=in_the_way[1])
        return self._turn(text, lang, msg, intent=c, changes=(change,), steps=tuple(steps),
                          room={"in_the_way": in_the_way[1], "outcome": "stopped_beside"} if in_the_way else None)

    def _accuracy(self, text: str, c: Correction, name: str, lang: str) -> Turn:
        run = self.run
        spec, model, value = run.specs[name], run.models[name], run.values[name]
        amount = self._amount(c, name)
        if at_limit(spec, value, c.direction):   # at its limit already: nothing changes, nothing is learned
            return self._turn(text, lang, say("accuracy_at_limit." + ("high" if c.direction > 0 else "low"), lang,
                                              param=name, world=world_text(spec, value, lang)), ok=False, intent=c,
                              at_limit=limit_json(name, spec, value, c.direction))
        upd = self._persist(name, "accuracy", text, c, value, lambda m: accuracy_feedback(
            m, spec, value, c.direction, c.level or 3, amount=amount, rules=self.rules))
        run.values[name], run.models[name] = upd.value, upd.model
        if self._robot is not None:
            self.robot.set_values(run.robot_values())
        self.last_correction = c
        change = ParamChange(name, spec, upd.model, upd.value, "accuracy", before=model, value_before=value,
                             delta=upd.delta, clipped=upd.clipped)
        msg = say("accuracy", lang, param=name, world=world_text(spec, upd.value, lang),
                  center=upd.model.center, dispersion=upd.model.dispersion)
        return self._turn(text, lang, msg, intent=c, changes=(change,), robot_state=self._robot_state())

    def _persist(self, name: str, kind: str, text: str, intent, value: float, update, provisional=None):
        """Apply `update` to the stored model and log the event, in one transaction.

        The model is re-read inside the transaction, so a second process teaching the same user
        at the same time loses nothing: the update applies to what is stored now.
        """
        run = self.run
        session = self.log_session()
        with self.db.transaction():
            stored = self.db.learned(self.user, run.task, run.args_key, name)
            before = model_from_dict(stored) if stored is not None else run.models[name]
            same = before.to_dict() == run.models[name].to_dict()
            upd = provisional if (provisional is not None and same) else update(before)
            self.db.record(self.user, run.task, run.args_key, name, kind, text,
                           json.dumps(intent.to_json(), ensure_ascii=False) if intent is not None else None,
                           value, upd.value, before.to_dict(), upd.model.to_dict(), session=session)
        return upd

    # ------------------------------------------------------------------ approval
    def _approval(self, text: str, intent, lang: str) -> Steps:
        run = self.run
        if run is None or run.phase != "window":
            return self._turn(text, lang, say("approved_nothing", lang), intent=intent)
        changes = []
        self.log_session()                   # before the transaction: a rollback must not take its row
        with self.db.transaction():          # one feedback: one undo takes it all back
            for name in list(run.values):
                spec, model, value = run.specs[name], run.models[name], run.values[name]
                upd = self._persist(name, "approval", text, intent, value,
                                    lambda m, s=spec, v=value: approve(m, s, v, rules=self.rules))
                run.models[name], run.values[name] = upd.model, upd.value
                changes.append(ParamChange(name, spec, upd.model, upd.value, "approval", before=model,
                                           value_before=value, delta=upd.delta))
        steps = yield Move(self.robot, "finish")
        run.phase = "done"
        self.last_correction = None
        msg = say("approved", lang) + (" " + say("let_go", lang) if run.args.get("place") else "")
        return self._turn(text, lang, msg, intent=intent, changes=tuple(changes),
                          steps=tuple(steps), robot_state=self._robot_state())
