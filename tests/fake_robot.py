"""FakeRobot: a kinematic stand-in for the PyBullet `Robot` that honours RobotPort.

For tests where physics is not the point (the dialogue, the session, the front ends): places
are reached exactly, a step lasts its path length over the commanded TCP speed, a press reads
exactly the commanded force, nothing slips. The real robot keeps its own tests (test_robot*,
test_realtime, the transcripts).
"""
from __future__ import annotations

import math
from typing import Mapping

from fbcli.domain import PLACE_PARAMS
from fbcli.errors import RobotError
from fbcli.robot import layout
from fbcli.robot.control import Control
from fbcli.robot.program import Instruction, Op, Program, Target
from fbcli.robot.result import StepResult
from fbcli.robot.room import Room, footprint, moved, spec_box
from fbcli.robot.robot import DEFAULTS, FORCE_RANGE, SPEED_RANGE     # (imports no pybullet)

TCP_SPEED = 1.0                   # m/s of the TCP at speed 1 (the whole velocity limit)
GRIPPER_S = 0.3                   # s to open or close the fingers
REACH = 0.95                      # m from the arm's base axis (horizontal) it can reach
DOWN = (1.0, 0.0, 0.0, 0.0)       # the TCP's orientation: pointing down



class FakeRobot:
    """Objects and TCP as points; a held object moves with the TCP. No simulator."""

    def __init__(self) -> None:
        self.control = Control()
        self.sim_time = 0.0
        self.closed = False
        self._tcp = layout.HOME_TCP
        self._objects = {name: (o.start[0], o.start[1], layout.TABLE_TOP + o.height / 2)
                         for name, o in layout.OBJECTS.items()}
        self._held: str | None = None
        self._program: Program | None = None
        self._args: dict = {}
        self._values: dict[str, float] = dict(DEFAULTS)
        self._after: tuple[Instruction, ...] = ()
        self._waiting = False
        self._taken_at: dict[str, tuple[float, float, float]] = {}   # object -> the TCP that grasped it

    # -- RobotPort -------------------------------------------------------------
    @property
    def waiting(self) -> bool:
        return self._waiting

    @property
    def holding(self) -> bool:
        return self._held is not None

    @property
    def held(self) -> str | None:
        return self._held

    def start(self, program: Program, task_args: Mapping, values: Mapping[str, float]) -> list[StepResult]:
        merged = {**DEFAULTS, **{k: float(v) for k, v in values.items()}}
        _check_values(merged)
        args = dict(task_args)
        carried = program.carried(self._held, args) if self._held is not None else None
        program = carried or program
        for s in program.steps:
            if s.target is Target.GRASP:
                self._position(str(args.get(s.target_args[0], s.target_args[0])))
            elif s.target is Target.PLACE:
                self.check_place(args.get("place"), {n: merged[a] for n, a in zip(PLACE_PARAMS, s.target_args)
                                                     if isinstance(a, str) and a in merged})
        if carried is not None:            # as Robot.start: held already, carried on
            self._waiting, self._after, results = False, (), []
        else:
            results = self.finish() if self._waiting else []
            if self._held is not None and program.uses_gripper() and not self._put_back(results):
                return results
        self._program, self._args, self._values = program, args, merged
        before, self._after = program.split()
        if self._run(before, results) and any(s.op is Op.WAIT for s in program.steps):
            self._waiting = True
            results.append(self._result("WAIT", True, 0.0))
        return results

    def finish(self) -> list[StepResult]:
        if not self._waiting:
            return []
        self._waiting = False
        results: list[StepResult] = []
        self._run(self._after, results)
        return results

    def move_held(self, values: Mapping[str, float]) -> list[StepResult]:
        step = next((s for s in (self._program.steps if self._program else ()) if s.target is Target.PLACE), None)
        if step is None:
            raise RobotError("this task has no place to correct", "esta tarea no tiene un lugar que corregir")
        merged = {**self._values, **{k: float(v) for k, v in values.items()}}
        _check_values(merged)
        self.check_place(self._args["place"], merged)
        self._values = merged
        results: list[StepResult] = []
        if self._waiting and self._held is not None:
            results.append(self._exec(step))
            return results
        self._waiting = False
        regrasp = Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force\n" + step.to_text())
        if self._run(regrasp.steps, results):
            self._waiting = True
            results.append(self._result("WAIT", True, 0.0))
        return results

    def set_values(self, values: Mapping[str, float]) -> None:
        merged = {**self._values, **{k: float(v) for k, v in values.items()}}
        _check_values(merged)
        self._values = merged

    def check_place(self, place: str, values: Mapping[str, float]) -> None:
        pl = layout.place(place)
        x, y, z = pl.at({**self._values, **values})
        (sx0, sx1), (sy0, sy1) = pl.support
        if not (sx0 <= x <= sx1 and sy0 <= y <= sy1) or z < 0.0:
            raise RobotError(f"({x:.3f}, {y:.3f}) m is not over the {place}; the object would not rest there",
                             f"({x:.3f}, {y:.3f}) m no está sobre {place}; el objeto no quedaría ahí")
        bx, by, _ = layout.ROBOT_BASE
        if math.hypot(x - bx, y - by) > REACH:
            raise RobotError(f"the arm cannot reach ({x:.3f}, {y:.3f}) m at {z:.3f} m above the {place}",
                             f"el brazo no alcanza ({x:.3f}, {y:.3f}) m a {z:.3f} m sobre {place}")

    def check_grasp(self, obj: str) -> None:
        self._position(obj)

    def room(self, place: str, obj: str) -> Room:
        """The room of fbcli/robot/room.py from the kinematic positions: every tool as it lies in its
        rack (long side along y), the button as its housing's square."""
        self._position(obj)
        things = [(name, moved(spec_box(layout.OBJECTS[name]), x, y))
                  for name, (x, y, _) in self._objects.items() if name != obj]
        (bx, by), r = layout.BUTTON_XY, layout.BUTTON_HOUSING[0]
        things.append(("button", ((bx - r, bx + r), (by - r, by + r))))
        box, aloft = spec_box(layout.OBJECTS[obj]), layout.place(place).hand_over     # as Robot.room
        return Room.around(place, box if aloft else footprint(box, 0.0), things, aloft=aloft)

    def object_position(self, obj: str) -> tuple[float, float, float]:
        if obj == "button":
            x, y = layout.BUTTON_XY
            return (x, y, layout.TABLE_TOP + layout.BUTTON_HOUSING[1] + layout.BUTTON_CAP[1])
        return self._position(obj)

    def halt(self) -> None:
        self.control.halt()

    def close(self) -> None:
        self.closed = True

    # -- execution -------------------------------------------------------------
    def _put_back(self, results: list[StepResult]) -> bool:
        """As Robot._put_back: to the TCP that grasped the held object, let go, away."""
        self._args, self._after = {"object": self._held}, ()
        move, *rest = Program.parse("MOVE grasp(object) speed\nOPEN\nDEPART 0.10 speed").steps
        results.append(self._result(move.to_text(), True,
                                    self._travel(self._taken_at[self._held], self._num("speed"), True)))
        return self._run(rest, results)

    def _run(self, steps, results: list[StepResult]) -> bool:
        for s in steps:
            if s.op is Op.WAIT:
                break
            try:
                r = self._exec(s)
            except RobotError as e:
                r = self._result(s.to_text(), False, 0.0, error=e.message_en)
            results.append(r)
            if not r.ok:
                self._waiting = False
                return False
        return True

    def _exec(self, s: Instruction) -> StepResult:
        text = s.to_text()
        if s.op is Op.OPEN:
            if self._held is not None:
                x, y, _ = self._objects[self._held]
                self._objects[self._held] = (x, y, self._surface_below(x, y) + self._height(self._held) / 2)
                self._held = None
            return self._result(text, True, self._wait(GRIPPER_S))
        if s.op is Op.CLOSE:
            obj = self._args.get("object")
            dt = self._wait(GRIPPER_S)
            if obj is None or obj == "button":
                return self._result(text, True, dt)
            ox, oy, oz = self._objects[obj]
            if math.dist(self._tcp, (ox, oy, oz - self._height(obj) / 2 + layout.GRASP_TCP_HEIGHT)) > 1e-6:
                return self._result(text, False, dt, error=f"the gripper closed without holding the {obj}")
            self._held, self._taken_at[obj] = obj, self._tcp
            return self._result(text, True, dt)
        if s.op is Op.MOVE:
            return self._result(text, True, self._travel(self._target(s), self._num(s.arg("speed")), True))
        if s.op in (Op.APPROACH, Op.DEPART):
            d = self._num(s.arg("distance"))
            x, y, z = self._tcp
            return self._result(text, True, self._travel((x, y, z + (d if s.op is Op.DEPART else -d)),
                                                         self._num(s.arg("speed"))))
        if s.op is Op.PRESS:
            down_and_up = 2 * layout.BUTTON_TRAVEL / (self._num(s.arg("speed")) * TCP_SPEED)
            return self._result(text, True, self._wait(down_and_up), force=self._num(s.arg("force")))
        if s.op is Op.HOME:
            return self._result(text, True, self._travel(layout.HOME_TCP, self._num(s.arg("speed")), True))
        return self._result(text, True, 0.0)

    def _target(self, s: Instruction) -> tuple[float, float, float]:
        if s.target is Target.GRASP:
            obj = str(self._args.get(s.target_args[0], s.target_args[0]))
            x, y, z = self._position(obj)
            return (x, y, z - self._height(obj) / 2 + layout.GRASP_TCP_HEIGHT)
        if s.target is Target.PLACE:
            pl = layout.place(self._args.get("place"))
            vals = {n: self._num(a) for n, a in zip(PLACE_PARAMS, s.target_args)}
            x, y, z = pl.at(vals)
            lift = layout.GRASP_TCP_HEIGHT if self._held is None else self._grip()
            return (x, y, pl.surface + z + lift)
        x, y, top = self.object_position("button")
        return (x, y, top + 0.03 + 0.015)

    def _travel(self, to: tuple[float, float, float], speed: float, from_above: bool = False) -> float:
        """Move the TCP (and what it holds) to `to`; the time is the path length over the TCP speed."""
        (x0, y0, z0), (x1, y1, z1) = self._tcp, to
        if from_above and math.hypot(x1 - x0, y1 - y0) > 1e-9:
            up = max(layout.TRAVEL_Z, z0, z1)
            length = (up - z0) + math.hypot(x1 - x0, y1 - y0) + (up - z1)
        else:
            length = math.dist(self._tcp, to)
        if self._held is not None:
            g = self._grip()
            self._objects[self._held] = (x1, y1, z1 - g + self._height(self._held) / 2)
        self._tcp = to
        return self._wait(length / (speed * TCP_SPEED))

    def _wait(self, dt: float) -> float:
        self.sim_time += dt
        return dt

    def _grip(self) -> float:
        return layout.GRASP_TCP_HEIGHT

    def _surface_below(self, x: float, y: float) -> float:
        for pl in layout.PLACES.values():
            (sx0, sx1), (sy0, sy1) = pl.support
            if pl.name != "operator" and sx0 <= x <= sx1 and sy0 <= y <= sy1:
                return pl.surface
        return layout.TABLE_TOP

    def _num(self, a) -> float:
        if isinstance(a, float):
            return a
        if a in self._values:
            return float(self._values[a])
        raise RobotError(f"no value for the parameter {a!r}", f"falta el valor del parámetro «{a}»")

    def _position(self, obj: str) -> tuple[float, float, float]:
        try:
            return self._objects[obj]
        except KeyError:
            raise RobotError(f"unknown object {obj!r} (known: {', '.join(self._objects)})",
                             f"objeto desconocido {obj!r} (conocidos: {', '.join(self._objects)})") from None

    def _height(self, obj: str) -> float:
        return layout.OBJECTS[obj].height

    def _result(self, op: str, ok: bool, dt: float, force: float | None = None,
                error: str | None = None) -> StepResult:
        obj = self._args.get("object")
        pos = self._objects.get(obj) if obj in self._objects else None
        return StepResult(op, ok, dt, (*self._tcp, *DOWN), pos, force, error)


def _check_values(v: Mapping[str, float]) -> None:
    s, f = v.get("speed", DEFAULTS["speed"]), v.get("force", DEFAULTS["force"])
    if not (SPEED_RANGE[0] <= s <= SPEED_RANGE[1]):
        raise RobotError(f"speed {s:g} is outside {list(SPEED_RANGE)}", f"la velocidad {s:g} está fuera de {list(SPEED_RANGE)}")
    if not (FORCE_RANGE[0] <= f <= FORCE_RANGE[1]):
        raise RobotError(f"force {f:g} N is outside {list(FORCE_RANGE)} N", f"la fuerza {f:g} N está fuera de {list(FORCE_RANGE)} N")
