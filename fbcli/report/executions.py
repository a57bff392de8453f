"""Executions from the event log: which feedback belonged to which run of a task (pure).

A Session writes the feedback of each execution (a command and what followed it) under its own
row of the sessions table, so per user and task key (task + object + place + region), in log
order, an execution is the feedback of one session id; an OK (one batch of approval events)
closes it, and feedback after it in the same session reopens it (the OK no longer stands). An
undo marks the execution of the feedback it reverts (an undone OK reopens it); a reset marks the
open execution (or the last one) of each key it cleared.

Events without a session id (logged before sessions were, or imported) are split by what they
hold: an OK ends an execution, and a correction whose `value_before` is not the value the open
execution last had for that parameter was given to a new sample. There, a command repeated
without OK whose value is the one in use (a taught value is used at its centre) cannot be told
from the run before it. An execution with no feedback at all leaves nothing in the log.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any, Iterable

CORRECTION_KINDS = ("position", "accuracy")
SAME_VALUE = 1e-9          # values are stored as doubles: the same run logs the same number


@dataclass
class ParamTrace:
    """One parameter within one execution (normalised units, as logged)."""

    sampled: float | None = None          # the value in use when its first feedback came
    value: float | None = None            # the value in use at the end of the execution
    model: dict[str, Any] | None = None   # the model after it (None: back to the defaults)


@dataclass
class Execution:
    """One run of a task key by one user, as the log shows it."""

    user: str
    task: str
    args_key: str
    number: int                           # 1, 2, ... per user and task key
    start: float
    end: float
    session: int | None
    corrections_by_param: dict[str, int] = field(default_factory=dict)
    approved: bool = False
    undone: int = 0                       # feedbacks (one correction, one OK) undone in it
    reset: bool = False
    params: dict[str, ParamTrace] = field(default_factory=dict)
    families: set[str] = field(default_factory=set)
    _approval_batch: str | None = None
    _undone_batches: set[str] = field(default_factory=set)
    _approved: set[str] = field(default_factory=set)     # parameters of the OK's batch

    @property
    def corrections(self) -> int:
        return sum(self.corrections_by_param.values())

    @property
    def args(self) -> dict[str, Any]:
        try:
            d = json.loads(self.args_key)
        except ValueError:
            d = {}
        return {k: d.get(k) if isinstance(d, dict) else None for k in ("object", "place", "region")}

    @property
    def family(self) -> str | None:
        """fuzzy | beta | mixed (a switch during it) | None (no model logged)."""
        if not self.families:
            return None
        return next(iter(self.families)) if len(self.families) == 1 else "mixed"


def _family(model: dict[str, Any] | None) -> str | None:
    if not model:
        return None
    return "beta" if model.get("kind") == "beta" else "fuzzy"


class _Segmenter:
    """Feeds events one at a time; `executions` holds the result, in the order they began."""

    def __init__(self) -> None:
        self.executions: list[Execution] = []
        self._open: dict[tuple[str, str, str], Execution] = {}
        self._last: dict[tuple[str, str, str], Execution] = {}
        self._count: dict[tuple[str, str, str], int] = {}
        self._of_event: dict[int, Execution] = {}
        self._value_before: dict[int, float | None] = {}
        self._kind: dict[int, str] = {}

    def _new(self, key, ev) -> Execution:
        self._count[key] = self._count.get(key, 0) + 1
        ex = Execution(ev.user, ev.task, ev.args_key, self._count[key], ev.time, ev.time, ev.session)
        self.executions.append(ex)
        self._open[key] = self._last[key] = ex
        return ex

    def _close(self, key) -> None:
        self._open.pop(key, None)

    @staticmethod
    def _continues(ex: Execution, ev, after_ok: bool = False) -> bool:
        """Whether feedback `ev` was given to the run `ex`: the same session, else (no session
        logged) not after its OK and the same value in use."""
        if ex.session is not None or ev.session is not None:
            return ex.session == ev.session
        if after_ok:
            return False
        tr = ex.params.get(ev.param)
        if tr is None or tr.value is None or ev.value_before is None:
            return True
        return abs(tr.value - ev.value_before) <= SAME_VALUE

    def feed(self, ev) -> None:
        key = (ev.user, ev.task, ev.args_key)
        ex = self._open.get(key)
        if ex is not None and ex._approval_batch is not None and (
                ev.batch != ex._approval_batch or ev.kind != "approval" or ev.param in ex._approved):
            self._close(key)                      # the OK's batch is over: the execution with it
            ex = None
        if ev.kind in CORRECTION_KINDS or ev.kind == "approval":
            self._feedback(key, ex, ev)
        elif ev.kind == "undo":
            self._undo(key, ex, ev)
        elif ev.kind == "reset":
            target = ex or self._last.get(key)
            if target is not None:
                target.reset = True
                target.end = ev.time
                target.params.setdefault(ev.param, ParamTrace()).model = None
        elif ev.kind == "convert" and ex is not None:
            tr = ex.params.setdefault(ev.param, ParamTrace(ev.value_before, ev.value_before))
            tr.model = ev.model_after
            ex.families.add(_family(ev.model_after) or "fuzzy")
            ex.end = ev.time

    def _feedback(self, key, ex: Execution | None, ev) -> None:
        if ex is None:
            last = self._last.get(key)
            if ev.kind in CORRECTION_KINDS and last is not None and last.approved \
                    and self._continues(last, ev, after_ok=True):
                ex = last                          # OK, then more feedback on the same run
                self._open[key] = ex
                ex.approved, ex._approval_batch = False, None
            else:
                ex = self._new(key, ev)
        elif ex._approval_batch is None and not self._continues(ex, ev):
            self._close(key)                       # a new sample: the command was given again
            ex = self._new(key, ev)
        tr = ex.params.setdefault(ev.param, ParamTrace(sampled=ev.value_before))
        if tr.sampled is None:
            tr.sampled = ev.value_before
        tr.value, tr.model = ev.value_after, ev.model_after
        fam = _family(ev.model_after)
        if fam:
            ex.families.add(fam)
        if ev.kind in CORRECTION_KINDS:
            ex.corrections_by_param[ev.param] = ex.corrections_by_param.get(ev.param, 0) + 1
        else:
            if ex._approval_batch != ev.batch:
                ex._approved = set()
            ex.approved, ex._approval_batch = True, ev.batch
            ex._approved.add(ev.param)
        ex.end = ev.time
        self._of_event[ev.id] = ex
        self._value_before[ev.id] = ev.value_before
        self._kind[ev.id] = ev.kind

    def _undo(self, key, ex: Execution | None, ev) -> None:
        target = self._of_event.get(ev.undoes) if ev.undoes is not None else None
        if target is None:                         # what it reverts is before --since
            return
        undone_kind = self._kind.get(ev.undoes)
        if undone_kind == "approval":
            target.approved, target._approval_batch = False, None
            if ex is None or ex is target:
                self._open[key] = target            # undoing OK leaves the run in hand
        tr = target.params.setdefault(ev.param, ParamTrace())
        if undone_kind in CORRECTION_KINDS:
            tr.value = self._value_before.get(ev.undoes)   # the session goes back to the value before
        tr.model = ev.model_after
        if ev.batch not in target._undone_batches:   # one undo reverts one feedback: one batch of undo events
            target._undone_batches.add(ev.batch)
            target.undone += 1
        target.end = ev.time


def executions(events: Iterable[Any]) -> list[Execution]:
    """The executions in `events` (taskdb Event objects or alike, in log order)."""
    seg = _Segmenter()
    for ev in events:
        seg.feed(ev)
    return seg.executions
