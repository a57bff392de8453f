"""The live controller: lines said while the arm moves take effect between two simulated steps.

The controller drives each line's motion itself: the Session answers a line as a Motion
(Session.begin, fbcli/stepwise.py) that it advances one simulated step (one control period,
motion.DT) at a time. Its listener, installed as the robot's `control.on_step`, runs after every
simulated step: it takes the lines that are due into a queue and acts on nothing. Between two
advances, with nothing of the Session's or the robot's on its stack, the controller applies what
was queued (`apply_queued`): a line is applied at once when it can change the motion in progress
— a speed correction re-times it, "stop" halts it, a position correction during the move to the
place re-targets it — and otherwise waits for the motion to end. Nothing here is global.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace
from typing import Callable

from fbcli.errors import ParseError
from fbcli.messages import say
from fbcli.modes.common import clear_turn, safe_advance, safe_handle
from fbcli.realtime.timeline import Line
from fbcli.robot.motion import DT
from fbcli.turn import Turn

KEPT_AFTER_STOP = ("help", "show", "quit")   # meta actions a stop does not cancel (Live.cancel_waiting)
AFTER_STEPS = 24          # joint velocities "after" are read this many steps (0.1 s) after a line


@dataclass
class _Record:
    """Timing of one line while it is being measured (mutable until `after` is read)."""

    at: float
    before: tuple[float, ...]
    due: float                     # simulated time at which `after` is read
    after: tuple[float, ...] | None = None


@dataclass(frozen=True)
class Timing:
    """When a line took effect (s after its timeline's start) and the joint velocities around it."""

    at: float
    before: tuple[float, ...]
    after: tuple[float, ...]

    def to_json(self) -> dict:
        return {"at": round(self.at, 6), "joint_velocities_before": [round(v, 6) for v in self.before],
                "joint_velocities_after": [round(v, 6) for v in self.after]}


@dataclass(frozen=True)
class Outcome:
    """One line's answer: the line, its Turn, and its timing (for timed or live lines)."""

    line: Line
    turn: Turn
    timing: Timing | None = None


@dataclass(eq=False)
class Live:
    """Applies due lines to one session's robot while it moves; collects the answers."""

    session: object
    robot: object
    source: Callable[[float], list[Line]]            # lines due `elapsed` s after the start
    observe: Callable[[], None] | None = None        # called first at every tick (benchmarks, tests)
    notify: Callable[[Outcome], None] | None = None  # told at once of a line applied in flight
    t0: float = 0.0
    queued: deque = field(default_factory=deque)     # due at the last step, for the applier
    waiting: deque = field(default_factory=deque)    # due while moving, applied after the motion
    outcomes: list[Outcome] = field(default_factory=list)
    _measuring: list = field(default_factory=list)   # [(_Record, index in outcomes)]

    def __post_init__(self) -> None:
        self.robot.control.on_step = self.tick

    def close(self) -> None:
        self.robot.control.on_step = None

    # ------------------------------------------------------------ the clock
    def elapsed(self) -> float:
        return self.robot.sim_time - self.t0

    def restart(self) -> None:
        """A new untimed line starts: timed lines count from now."""
        self.t0 = self.robot.sim_time

    def tick(self) -> None:
        """The listener, after every simulated step: read pending velocities, queue the lines due now."""
        if self.observe is not None:
            self.observe()
        if self._measuring:
            now = self.robot.sim_time
            for item in [m for m in self._measuring if now >= m[0].due - 1e-9]:
                self._finish(item)
        self.queued.extend(self.source(self.elapsed()))

    def apply_queued(self) -> None:
        """The applier, between two advances of the motion: the queued lines, in the order they came."""
        while self.queued:
            self.apply(self.queued.popleft())

    def _record(self) -> _Record:
        return _Record(self.elapsed(), self.robot.joint_velocities(),
                       self.robot.sim_time + AFTER_STEPS * DT)

    def _finish(self, item) -> None:
        rec, i = item
        rec.after = self.robot.joint_velocities()
        self._measuring.remove(item)
        o = self.outcomes[i]
        self.outcomes[i] = Outcome(o.line, o.turn, Timing(rec.at, rec.before, rec.after))

    def settle(self) -> None:
        """The motion is over: velocities still owed are read now."""
        for item in list(self._measuring):
            self._finish(item)

    def _add(self, line: Line, turn: Turn, rec: _Record) -> None:
        self.outcomes.append(Outcome(line, turn, Timing(rec.at, rec.before, rec.before)))
        self._measuring.append((rec, len(self.outcomes) - 1))

    # ------------------------------------------------------------ applying
    def apply(self, line: Line) -> None:
        """A line is due while the arm moves: act now if it changes the motion, else let it wait."""
        ctl = self.robot.control
        if not ctl.in_flight or ctl.halt_requested:
            self.waiting.append(line)
            return
        if line.error is not None or clear_turn(self.session, line.text) is not None:
            self._add(line, self.error_turn(line) if line.error else clear_turn(self.session, line.text),
                      self._record())
            return
        kind, intent = self.classify(line.text)
        if kind == "wait":
            self.waiting.append(line)
            return
        rec = self._record()
        if kind == "stop":
            turn = self.stop_turn(line.text, intent)
            self.cancel_waiting(turn.lang, rec)
        elif isinstance(intent, ParseError):    # answered (not understood) without moving
            turn = self.session.not_understood(line.text, intent)
        else:                       # "now": the session re-times or re-targets through the robot
            turn = safe_handle(self.session, line.text, intent)
        self._add(line, turn, rec)
        if self.notify is not None:
            self.notify(self.outcomes[-1])

    def classify(self, text: str):
        """("now" | "stop" | "wait", intent or ParseError): what a line said during a motion does.
        The line is parsed here, once; the Session's public API does the rest."""
        s = self.session
        try:
            intent = s.parse(text)
        except ParseError as e:
            return "now", e
        if intent.kind == "meta" and intent.action == "stop":
            return "stop", intent
        if intent.kind != "correction":
            return "wait", intent
        c = s.resolve(intent)
        if c.elliptical:
            return "now", intent                # "more of what?": changes nothing
        if c.feedback == "accuracy" and c.axis == "speed":
            return "now", intent
        if c.feedback == "position" and self.robot.control.retargetable:
            return "now", intent
        return "wait", intent

    def stop_turn(self, text: str, intent) -> Turn:
        """Session.stop, saying what was kept: corrections said during this run are saved already."""
        turn = self.session.stop(text, intent)
        kept = [o.line.text for o in self.outcomes if o.turn.ok and o.turn.changes]
        if not kept:
            return turn
        return replace(turn, message=say("stopped_kept", turn.lang, what="; ".join(kept)))

    def cancel_waiting(self, lang: str, rec: _Record) -> None:
        """A stop cancels what was said before it and waited for the motion to end: each such line
        is answered "not done" (nothing moves, nothing is learned). Only a question (help, show)
        and quit still wait: they neither move the arm nor teach it."""
        keep: deque = deque()
        for line in self.waiting:
            try:
                intent = self.session.parse(line.text)
            except ParseError:
                intent = None
            if intent is not None and intent.kind == "meta" and intent.action in KEPT_AFTER_STOP:
                keep.append(line)
                continue
            msg = say("cancelled_by_stop", lang)
            run = getattr(self.session, "run", None)
            turn = Turn(input=line.text, ok=False, message=msg, error=msg, lang=lang, intent=intent,
                        task=run.task_json() if run is not None else None)
            self._add(line, turn, _Record(rec.at, rec.before, rec.due))
        self.waiting = keep

    def error_turn(self, line: Line) -> Turn:
        return self.session.refuse(line.text, *line.error)

    # ------------------------------------------------------------ after the motion
    def handle(self, line: Line) -> Outcome:
        """A line handled as usual (the arm is idle): its Turn, timed if the line was."""
        if line.error is not None:
            return self._done(line, self.error_turn(line), self._record())
        cleared = clear_turn(self.session, line.text)
        if cleared is not None:
            return self._done(line, cleared, self._record())
        rec = self._record()
        turn = safe_advance(self.session, line.text, between=self.apply_queued)
        return self._done(line, turn, rec)

    def _done(self, line: Line, turn: Turn, rec: _Record) -> Outcome:
        self._add(line, turn, rec)
        return self.outcomes[-1]

    def drain(self, pending: deque) -> None:
        """After a motion: the lines that waited, then the timed lines not yet due, in order."""
        self.waiting.extend(self.queued)      # due at the motion's last step: none left in flight
        self.queued.clear()
        while self.waiting or pending:
            line = self.waiting.popleft() if self.waiting else pending.popleft()
            self.handle(line)
            if self.outcomes[-1].turn.quit:
                break
        self.settle()

    def take(self) -> list[Outcome]:
        """The answers collected so far, in input order; the list starts again empty."""
        self.settle()
        out, self.outcomes = sorted(self.outcomes, key=lambda o: o.line.index), []
        return out
