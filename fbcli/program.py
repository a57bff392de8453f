"""Low-level robot programs (pure, shared by the robot and the task library): typed instructions,
their text form and their data form.

Text: one instruction a line, `#` starts a comment (docs/interfaces.md "Low-level programs"):
    OPEN | CLOSE force | MOVE grasp(object) speed | MOVE place(place.x, place.y, place.z) speed
    MOVE above(button) speed | APPROACH 0.05 speed | DEPART 0.10 speed | PRESS force speed
    WAIT | HOME speed
An argument is a number (SI units) or a parameter name resolved at run time.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from typing import Any, Mapping

from fbcli.errors import RobotError


class Op(str, Enum):
    OPEN = "OPEN"
    CLOSE = "CLOSE"
    MOVE = "MOVE"
    APPROACH = "APPROACH"
    DEPART = "DEPART"
    PRESS = "PRESS"
    WAIT = "WAIT"
    HOME = "HOME"


class Target(str, Enum):
    GRASP = "grasp"     # grasp(object): the object's grasp pose, from above
    PLACE = "place"     # place(x, y, z): the let-go pose over the task's place
    ABOVE = "above"     # above(item): above a named scene item

Arg = float | str       # a number (SI units) or a parameter / task-argument name

# The typed signature of each op: names of its scalar arguments, in order.
_SIGNATURE: dict[Op, tuple[str, ...]] = {
    Op.OPEN: (), Op.CLOSE: ("force",), Op.MOVE: ("speed",), Op.APPROACH: ("distance", "speed"),
    Op.DEPART: ("distance", "speed"), Op.PRESS: ("force", "speed"), Op.WAIT: (), Op.HOME: ("speed",),
}
_TARGET_ARITY = {Target.GRASP: 1, Target.PLACE: 3, Target.ABOVE: 1}
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)?$")
_MOVE = re.compile(r"MOVE\s+([a-z]+)\s*\(([^)]*)\)\s*(.*)$", re.IGNORECASE)


def _err(en: str, es: str) -> RobotError:
    return RobotError(en, es, verbatim=True)     # it quotes program text: its numbers keep their points


def _arg(token: str, line: str) -> Arg:
    token = token.strip()
    try:
        return float(token)
    except ValueError:
        pass
    if not _NAME.match(token):
        raise _err(f"bad argument {token!r} in program line {line!r}",
                   f"argumento «{token}» no válido en la línea de programa «{line}»")
    return token


def _fmt(a: Arg) -> str:
    return a if isinstance(a, str) else f"{a:g}"


@dataclass(frozen=True)
class Instruction:
    """One step: op, optional MOVE target with its arguments, and the op's scalar arguments."""

    op: Op
    args: tuple[Arg, ...] = ()
    target: Target | None = None
    target_args: tuple[Arg, ...] = ()

    def arg(self, name: str) -> Arg:
        return self.args[_SIGNATURE[self.op].index(name)]

    def named_args(self) -> tuple[tuple[str, Arg], ...]:
        """The op's scalar arguments with their names, in order: (("distance", 0.1), ("speed", "speed"))."""
        return tuple(zip(_SIGNATURE[self.op], self.args))

    def to_text(self) -> str:
        head = self.op.value
        if self.target is not None:
            head += f" {self.target.value}({', '.join(_fmt(a) for a in self.target_args)})"
        return " ".join([head, *(_fmt(a) for a in self.args)])

    def to_data(self) -> dict[str, Any]:
        d: dict[str, Any] = {"op": self.op.value}
        if self.target is not None:
            d["target"] = self.target.value
            d["target_args"] = list(self.target_args)
        d.update(zip(_SIGNATURE[self.op], self.args))
        return d

    @staticmethod
    def from_data(d: Mapping[str, Any]) -> "Instruction":
        try:
            op = Op(str(d["op"]).upper())
            target = Target(d["target"]) if d.get("target") is not None else None
            if (op is Op.MOVE) != (target is not None):
                raise ValueError("MOVE needs a target, and only MOVE has one")
            targs = tuple(_check(a) for a in d.get("target_args", ()))
            if target is not None and len(targs) != _TARGET_ARITY[target]:
                raise ValueError(f"{target.value}() takes {_TARGET_ARITY[target]} arguments")
            args = tuple(_check(d[name]) for name in _SIGNATURE[op])
        except (KeyError, ValueError, TypeError) as e:
            raise _err(f"bad program step {dict(d)!r}: {e}", f"paso de programa no válido {dict(d)!r}: {e}") from None
        return Instruction(op, args, target, targs)

    @staticmethod
    def parse(line: str) -> "Instruction":
        text = line.split("#", 1)[0].strip()
        word = text.split(None, 1)[0].upper() if text else ""
        try:
            op = Op(word)
        except ValueError:
            raise _err(f"unknown instruction {word or line!r} (known: {', '.join(o.value for o in Op)})",
                       f"instrucción desconocida «{word or line}» (conocidas: {', '.join(o.value for o in Op)})") from None
        target, targs = None, ()
        rest = text[len(word):].strip()
        if op is Op.MOVE:
            m = _MOVE.match(text)
            if not m:
                raise _err(f"MOVE needs a target like grasp(object): {line!r}",
                           f"MOVE necesita un destino como grasp(object): {line!r}")
            try:
                target = Target(m.group(1).lower())
            except ValueError:
                raise _err(f"unknown MOVE target {m.group(1)!r} (grasp, place, above)",
                           f"destino de MOVE desconocido {m.group(1)!r} (grasp, place, above)") from None
            targs = tuple(_arg(t, line) for t in m.group(2).split(",") if t.strip())
            if len(targs) != _TARGET_ARITY[target]:
                raise _err(f"{target.value}() takes {_TARGET_ARITY[target]} arguments: {line!r}",
                           f"{target.value}() lleva {_TARGET_ARITY[target]} argumentos: {line!r}")
            rest = m.group(3).strip()
        tokens = rest.split()
        if len(tokens) != len(_SIGNATURE[op]):
            names = " ".join(_SIGNATURE[op]) or "no arguments"
            raise _err(f"{op.value} takes {names}: {line!r}", f"{op.value} lleva {names}: {line!r}")
        return Instruction(op, tuple(_arg(t, line) for t in tokens), target, targs)


def _check(a: Any) -> Arg:
    if isinstance(a, bool) or not isinstance(a, (int, float, str)):
        raise TypeError(f"argument {a!r} is neither a number nor a name")
    if isinstance(a, str):
        if not _NAME.match(a):
            raise ValueError(f"bad name {a!r}")
        return a
    return float(a)


@dataclass(frozen=True)
class Program:
    """A sequence of instructions; at most one WAIT (the feedback window)."""

    steps: tuple[Instruction, ...]

    def __post_init__(self) -> None:
        if sum(s.op is Op.WAIT for s in self.steps) > 1:
            raise _err("a program has at most one WAIT", "un programa tiene como mucho un WAIT")

    @staticmethod
    def parse(text: str) -> "Program":
        """Parse the text form; also accepts ' / ' as a line separator (the one-line form)."""
        lines = [ln for raw in text.splitlines() for ln in raw.split(" / ")]
        return Program(tuple(Instruction.parse(ln) for ln in lines if ln.split("#", 1)[0].strip()))

    def to_text(self) -> str:
        return "".join(s.to_text() + "\n" for s in self.steps)

    def to_data(self) -> list[dict[str, Any]]:
        return [s.to_data() for s in self.steps]

    @staticmethod
    def from_data(data: list[Mapping[str, Any]]) -> "Program":
        if not isinstance(data, list):
            raise _err("a program's data form is a list of steps", "la forma de datos de un programa es una lista de pasos")
        return Program(tuple(Instruction.from_data(d) for d in data))

    def grasped(self, task_args: Mapping[str, Any]) -> tuple[str, ...]:
        """The objects the program's MOVE grasp steps go for, their arguments read from `task_args`."""
        return tuple(str(task_args.get(s.target_args[0], s.target_args[0]))
                     for s in self.steps if s.target is Target.GRASP)

    def carried(self, held: str, task_args: Mapping[str, Any]) -> "Program | None":
        """The program for an arm that holds `held` already: without the steps that would take it
        (its leading OPENs, MOVE grasp of `held`, CLOSE), so the object is carried on to the
        program's place, never let fall and grasped again; None when the program does not begin
        by taking `held`, or takes it to no place (a pick of it again is done again, from where
        it was picked up)."""
        i = 0
        while i < len(self.steps) and self.steps[i].op is Op.OPEN:
            i += 1
        grasp, close = self.steps[i:i + 2] if i + 2 <= len(self.steps) else (None, None)
        if grasp is None or grasp.target is not Target.GRASP or close.op is not Op.CLOSE \
                or str(task_args.get(grasp.target_args[0], grasp.target_args[0])) != held:
            return None
        rest = self.steps[i + 2:]
        return Program(rest) if any(s.target is Target.PLACE for s in rest) else None

    def uses_gripper(self) -> bool:
        """Whether the program opens or closes the gripper, grasps or presses: it needs the gripper
        free (a held tool is put down first); one that only moves the arm carries a tool along."""
        return any(s.op in (Op.OPEN, Op.CLOSE, Op.PRESS) or s.target is Target.GRASP for s in self.steps)

    def split(self) -> tuple[tuple[Instruction, ...], tuple[Instruction, ...]]:
        """The steps before WAIT and those after it (empty when there is no WAIT)."""
        for i, s in enumerate(self.steps):
            if s.op is Op.WAIT:
                return self.steps[:i], self.steps[i + 1:]
        return self.steps, ()

    def parameters(self) -> tuple[str, ...]:
        """Every name the program refers to, in order of first use."""
        seen: list[str] = []
        for s in self.steps:
            for a in (*s.target_args, *s.args):
                if isinstance(a, str) and a not in seen:
                    seen.append(a)
        return tuple(seen)
