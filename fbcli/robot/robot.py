"""`Robot`: the simulated PA-10 in its scene, running low-level programs step by step.

A program runs until its WAIT (the feedback window: the object held at the place);
`move_held` moves the held object now (or grasps it again where it lies and carries it),
`set_values` changes speed / force for later steps, `finish` runs the steps after WAIT.
`room` tells what lies at a place (room.py), `check_place` whether it can be reached.

The rest of the package: arm.py / urdf.py the arm's numbers and URDF, layout.py the scene's
(pure data), scene.py builds it in PyBullet, ik.py the inverse kinematics, plan.py and route.py
the paths, motion.py the motions and the simulated clock, control.py in-flight control,
grasp.py what the gripper holds, rest.py resting tools frozen, steps.py / quiet.py a call as a
generator over control periods with fds 1 and 2 silenced, port.py what the Session asks of a robot.
"""
from __future__ import annotations

import math
import os
import sys
from typing import Mapping

import numpy as np

from fbcli.domain import OBJECTS_ES, PLACE_PARAMS, PLACES_ES, PLURAL_OBJECTS
from fbcli.errors import RobotError
from fbcli.robot import arm, layout, scene
from fbcli.robot.control import Control, Halted, Retarget
from fbcli.robot.grasp import Grasp, squeeze
from fbcli.robot.ik import REST, Kinematics
from fbcli.robot.motion import DOWN, DT, SOLVER_ITERATIONS, Motion, down_yaw
from fbcli.robot.program import Instruction, Op, Program, Target
from fbcli.robot.quiet import connect, import_pybullet, quiet_steps
from fbcli.robot.rest import RestingTools
from fbcli.robot.result import StepResult
from fbcli.robot.room import Room, footprint
from fbcli.robot.steps import Steps, at_once

DEFAULTS = {"speed": 0.5, "force": 10.0}
SPEED_RANGE = (0.01, 1.0)          # fraction of the joints' velocity limits
FORCE_RANGE = (0.5, 60.0)          # N
WARM_DISTANCE = 0.10               # m: IK for a target this near the commanded TCP starts warm (plain IK)
CLEAR_STEP = 0.01                  # m between the points of a move checked for clearance (coarse physics)
ABOVE_CLEARANCE = 0.03             # fingertips this far above an item after MOVE above(item)
ROOM_HEIGHT = 0.30                 # m above a place's surface: what lies this low there takes its room
PUT_BACK_DROP = 0.003              # m above where it lay that a held tool is put back and let go
_REGRASP = Program.parse("OPEN\nMOVE grasp(object) speed\nCLOSE force\nMOVE place(place.x, place.y, place.z) speed")
_PUT_BACK = Program.parse("MOVE grasp(object) speed\nOPEN\nDEPART 0.10 speed")   # back to the grasp it was taken at

_CARRIES = (Op.MOVE, Op.APPROACH, Op.DEPART, Op.HOME, Op.PRESS)   # what carries a held object


class Robot:
    """The PA-10, its gripper and wrist sensor, and the work scene, in one BulletClient."""

    def __init__(self, seed: int = 0, gui: bool = False):
        pb, _ = import_pybullet()
        if gui and sys.platform.startswith("linux") and not os.environ.get("DISPLAY"):
            raise RobotError("--gui needs a display (DISPLAY is not set); run without it for headless",
                       "--gui necesita una pantalla (DISPLAY no está definida); sin --gui funciona sin pantalla")
        try:
            self.p = connect(pb.GUI if gui else pb.DIRECT)
        except Exception as e:  # PyBullet raises a bare error when no display is there
            raise RobotError(f"cannot open the simulation ({'GUI' if gui else 'DIRECT'}): {e}",
                       f"no se puede abrir la simulación ({'GUI' if gui else 'DIRECT'}): {e}") from None
        p = self.p
        p.setPhysicsEngineParameter(fixedTimeStep=DT, deterministicOverlappingPairs=1,
                                   numSolverIterations=SOLVER_ITERATIONS, solverResidualThreshold=1e-4,
                                   enableConeFriction=0)
        p.setGravity(0, 0, -9.81)
        if gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0)
            p.resetDebugVisualizerCamera(cameraDistance=1.9, cameraYaw=0.0, cameraPitch=-35.0,
                                         cameraTargetPosition=(0.0, 0.1, 0.75))
        self.scene = scene.build(p)
        self._ik_client = connect(pb.DIRECT)
        self.kin = Kinematics(self._ik_client, scene.load_arm(self._ik_client))
        self.rng = np.random.default_rng(seed)
        home = self.kin.solve(layout.HOME_TCP, DOWN, REST, self.rng)
        self.home_q = np.array(home.q)
        self.motion = Motion(p, self.scene.robot, self.scene.button, self.kin, self.rng, self.home_q)
        self.motion.step(24)
        self._program: Program | None = None         # the program started last
        self._args: dict = {}                         # its task arguments: object, place, region
        self._values: dict[str, float] = dict(DEFAULTS)   # its parameter values (world units)
        self._after_wait: tuple[Instruction, ...] = ()    # its steps after WAIT, for finish()
        self._waiting = False                         # in its feedback window
        self.grasp = Grasp(p, self.scene)
        self.resting = RestingTools(p, self.scene)   # untouched tools frozen (not ik.REST, the rest pose)
        self.motion.guard = lambda: self.resting.guard(self.grasp.held)
        self.motion.coarse = self._clear_move
        self._grip_offset = np.array([0.0, 0.0, layout.GRASP_TCP_HEIGHT])   # TCP - held object's underside centre
        self._last_reachable: tuple | None = None  # the last check_place that passed (place, TCP, orn, q)
        self._taken_at: dict[str, tuple] = {}      # object -> (its underside's centre, TCP orientation) when grasped
        self._last_graspable: tuple | None = None  # the last check_grasp that passed (object, pose, q)

    # -- queries ---------------------------------------------------------------
    @property
    def waiting(self) -> bool:
        """In the feedback window (stopped at the program's WAIT)."""
        return self._waiting

    @property
    def holding(self) -> bool:
        """The task object is between both fingers, touching them (or fixed to them: grasp.py)."""
        return self.grasp.holding

    @property
    def held(self) -> str | None:
        """The object in the gripper now (held as `holding` says), else None."""
        return self.grasp.held if self.holding else None

    @property
    def friction_failures(self) -> int:
        """How many grasps needed the fixed-constraint fallback (friction proved unstable)."""
        return self.grasp.friction_failures

    def extent(self, place: str) -> dict[str, tuple[float, float]]:
        """World extents (m) that place.x / place.y / place.z (height above the surface) map onto."""
        return layout.place(place).extent()

    def object_position(self, obj: str) -> tuple[float, float, float]:
        """Position of `obj`'s frame (its centre of mass; for "button" the cap's top), read back."""
        if obj == "button":
            x, y, z = self.p.getLinkState(self.scene.button, 0, computeForwardKinematics=True)[4]
            return (x, y, z + layout.BUTTON_CAP[1] / 2)
        return tuple(self.p.getBasePositionAndOrientation(self._body(obj))[0])

    def room(self, place: str, obj: str) -> Room:
        """Where at `place` the object `obj` could be let go (fbcli/robot/room.py), read back from
        the simulation: `obj`'s box about its frame now (it keeps its yaw when carried) with the
        open fingers, among the boxes of the other tools and the button lying there (from the
        surface up to ROOM_HEIGHT). At a hand-over place that surface is the table below it, which
        the object drops onto when it is let go there: its own box counts there (the fingers open
        high above), and only where it ends (Room `aloft`)."""
        pl = layout.place(place)
        body = self._body(obj)
        (x, y, _), orn = self.p.getBasePositionAndOrientation(body)
        (x0, y0, _), (x1, y1, _) = self.p.getAABB(body)
        yaw = self.p.getEulerFromQuaternion(orn)[2]
        things = [(name, self.p.getAABB(b)) for name, b in self.scene.objects.items() if name != obj]
        button = [self.p.getAABB(self.scene.button, link) for link in (-1, 0)]
        things.append(("button", (tuple(map(min, *(b[0] for b in button))), tuple(map(max, *(b[1] for b in button))))))
        low, high = pl.surface - 0.01, pl.surface + ROOM_HEIGHT
        box = ((x0 - x, x1 - x), (y0 - y, y1 - y))
        return Room.around(place, box if pl.hand_over else footprint(box, yaw),
                           [(name, ((lo[0], hi[0]), (lo[1], hi[1]))) for name, (lo, hi) in things
                            if lo[2] < high and hi[2] > low], aloft=pl.hand_over)

    def trajectory(self) -> tuple[tuple[float, tuple[float, ...]], ...]:
        """(sim time, joint angles) sampled every few steps since the robot was made."""
        return tuple(self.motion.trace)

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the robot was made."""
        return self.motion.time

    @property
    def control(self) -> Control:
        """The in-flight control of the motion in progress (fbcli/robot/control.py)."""
        return self.motion.control

    def joint_velocities(self) -> tuple[float, ...]:
        """The arm's seven joint velocities now (rad/s), read back from the simulation."""
        return tuple(s[1] for s in self.p.getJointStates(self.scene.robot, arm.ARM))

    def halt(self) -> None:
        """Stop the arm within one control period; the rest of the program is cancelled."""
        self.motion.control.halt()

    def set_realtime(self, rate: float | None) -> None:
        """Run the simulation against the wall clock at `rate` x real time (None: as fast as it goes)."""
        if rate is not None and not rate > 0:
            raise RobotError(f"rate must be positive, not {rate!r}", f"la velocidad de reproducción debe ser positiva, no {rate!r}")
        self.motion.rate, self.motion._clock0 = rate, None

    # -- the program API -------------------------------------------------------
    # start, finish and move_held run at once; their *_steps twins are the same calls as
    # generators that pause between two control periods while a front end listens (steps.py)
    def start(self, program: Program, task_args: Mapping, values: Mapping[str, float]) -> list[StepResult]:
        """Run `program` until its WAIT (or its end). A program that begins by taking the object
        held now carries it on (Program.carried: the window closes, nothing is let go); otherwise
        a pending feedback window is finished first, and an object still held after it is put back
        where it was grasped (MOVE grasp, OPEN, DEPART 0.10) before a program that uses the gripper
        (Program.uses_gripper: press, another object's grasp); HOME carries it along."""
        return at_once(self.start_steps(program, task_args, values))

    def finish(self) -> list[StepResult]:
        """The steps after WAIT (let go, move away); nothing when not waiting."""
        return at_once(self.finish_steps())

    def move_held(self, values: Mapping[str, float]) -> list[StepResult]:
        """Carry the object to new place values: now if held, else grasp it again where it lies."""
        return at_once(self.move_held_steps(values))

    @quiet_steps
    def start_steps(self, program: Program, task_args: Mapping, values: Mapping[str, float]) -> Steps:
        """start(), pausing between control periods."""
        self.motion.resume()
        merged = {**DEFAULTS, **_floats(values)}
        self._check_values(merged)
        args = dict(task_args)
        carried = program.carried(self.held, args) if self.held is not None else None
        program = carried or program
        self._precheck(program, args, merged)
        if carried is not None:            # held already: the window closes, the object stays held
            self._waiting, self._after_wait, results = False, (), []
        else:
            results = (yield from self._finish()) if self._waiting else []
            if self.held is not None and program.uses_gripper() and not (yield from self._put_back(results)):
                return results
        self._program, self._args, self._values = program, args, merged
        before, self._after_wait = program.split()
        has_wait = any(s.op is Op.WAIT for s in program.steps)
        ok = yield from self._run(before, results)
        if ok and has_wait:
            self._waiting = True
            results.append(self._result("WAIT", True, 0.0))
        return results

    @quiet_steps
    def finish_steps(self) -> Steps:
        """finish(), pausing between control periods."""
        return (yield from self._finish())

    def _finish(self) -> Steps:
        if not self._waiting:
            return []
        self.motion.resume()
        self._waiting = False
        results: list[StepResult] = []
        yield from self._run(self._after_wait, results)
        return results

    def _put_back(self, results: list[StepResult]) -> Steps:
        """Put the object held down where it was grasped (`_PUT_BACK`): moved from above to the
        grasp it was taken at, PUT_BACK_DROP higher, let go, and away. False when a step failed."""
        obj = self.grasp.held
        bottom, orn = self._taken_at[obj]
        self._args, self._after_wait = {"object": obj}, ()
        move, *rest = _PUT_BACK.steps
        tcp = tuple(float(v) for v in bottom + self._grip_offset + np.array([0.0, 0.0, PUT_BACK_DROP]))

        def down() -> Steps:
            dt = yield from self.motion.move_from_above(tcp, self._value("speed"), orn, hop=True)
            return self._after_move(move.to_text(), dt)
        r = yield from self._attempt(move.to_text(), down())
        results.append(r)
        return r.ok and (yield from self._run(rest, results))

    def set_values(self, values: Mapping[str, float]) -> None:
        """Change speed / force (or other values) for the steps that follow."""
        merged = {**self._values, **_floats(values)}
        self._check_values(merged)
        self._values = merged
        if self.control.in_flight and "speed" in values:
            self.control.retime(merged["speed"])      # the move in progress, too

    def check_place(self, place: str, values: Mapping[str, float]) -> None:
        """Raise RobotError if the object could not be let go at these place values; moves nothing."""
        pl = layout.place(place)
        x, y, z = pl.at({**self._values, **_floats(values)})
        (sx0, sx1), (sy0, sy1) = pl.support
        if not (sx0 <= x <= sx1 and sy0 <= y <= sy1) or z < 0.0:
            raise RobotError(f"({x:.3f}, {y:.3f}) m is not over the {place}; the object would not rest there",
                       f"({x:.3f}, {y:.3f}) m no está sobre {PLACES_ES.get(place, place)}; el objeto no quedaría ahí")
        tcp = self._place_tcp(pl, x, y, z)
        orn = self.motion.orn if self.grasp.held else DOWN
        key = (place, tcp, orn, tuple(self.motion.q_cmd))
        if key == self._last_reachable:
            return                      # just checked (a correction is checked, then carried out)
        above = (tcp[0], tcp[1], max(layout.TRAVEL_Z, tcp[2] + layout.APPROACH_CLEARANCE))
        seed, near = self.motion.q_cmd, math.dist(self.motion.commanded_tcp(), tcp) < WARM_DISTANCE
        for target in (tcp, above):
            # warm (plain IK first) from a pose near the target: the arm's, for a correction's new
            # place; the place's solution, for the point above it
            sol = self.kin.solve(target, orn, seed, self.rng, warm=near)
            seed, near = (sol.q, True) if sol is not None else (seed, near)
            if sol is None:
                raise RobotError(f"the arm cannot reach ({x:.3f}, {y:.3f}) m at {z:.3f} m above the {place}",
                           f"el brazo no alcanza ({x:.3f}, {y:.3f}) m a {z:.3f} m sobre {PLACES_ES.get(place, place)}")
        self._last_reachable = key

    @quiet_steps
    def move_held_steps(self, values: Mapping[str, float]) -> Steps:
        """move_held(), pausing between control periods."""
        place_step = self._place_step()
        if place_step is None:
            raise RobotError("this task has no place to correct", "esta tarea no tiene un lugar que corregir")
        merged = {**self._values, **_floats(values)}
        self._check_values(merged)
        self.check_place(self._args["place"], merged)
        if self.control.in_flight:
            if not self.control.retargetable:
                raise RobotError("only the move to the place can be corrected while the arm moves",
                           "mientras el brazo se mueve solo se puede corregir el movimiento hacia el lugar")
            self._values = merged
            self.control.retarget()          # the move in flight goes to the new place
            return []
        self._values = merged
        self.motion.resume()
        results: list[StepResult] = []
        if self._waiting and self.holding:
            pl = layout.place(self._args["place"])
            tcp = self._place_tcp(pl, *pl.at(merged))

            def carry() -> Steps:
                dt = yield from self.motion.move_line(tcp, self._value("speed"))
                dt += yield from self._true_up(values=merged)
                ok = self.holding
                return self._result(place_step.to_text(), ok, dt,
                                    error=None if ok else "the object slipped out of the gripper")
            results.append((yield from self._attempt(place_step.to_text(), carry())))
            return results
        self._waiting = False
        if (yield from self._run(_REGRASP.steps, results, hop=True)):
            self._waiting = True
            results.append(self._result("WAIT", True, 0.0))
        return results

    def close(self) -> None:
        """Disconnect both BulletClients (the scene's and the IK's copy)."""
        for c in (self.p, self._ik_client):
            try:
                c.disconnect()
            except Exception:
                pass

    def __enter__(self) -> "Robot":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- execution -------------------------------------------------------------
    def _run(self, steps, results: list[StepResult], hop: bool = False) -> Steps:
        """Execute `steps` until WAIT or a failure. `hop`: the moves stay low when their start and
        target are near each other (Motion.plan_from_above): a re-grasp where the object lies."""
        for s in steps:
            if s.op is Op.WAIT:
                break
            if s.op in _CARRIES and self.grasp.lock():      # the grasp is verified: hold it
                self.motion.hold_fingers(self.grasp.squeeze)
            r = yield from self._attempt(s.to_text(), self._exec(s, hop), s.op is Op.MOVE and s.target is Target.PLACE)
            results.append(r)
            if not r.ok:
                self._waiting = False
                return False
        return True

    def _attempt(self, text: str, step: Steps, retargetable: bool = False) -> Steps:
        """Run one step (`step`: a generator returning its StepResult) as `text` under in-flight
        control (`retargetable`: a move to the place); a halt or a RobotError in it is its failed
        StepResult (after a halt the arm holds: `_halted`)."""
        t0 = self.motion.time
        self.control.begin(text, float(self._values.get("speed", DEFAULTS["speed"])), retargetable)
        try:
            return (yield from step)
        except Halted as e:
            yield from self._halted()
            return self._result(text, False, self.motion.time - t0, error=e.message_en)
        except RobotError as e:
            return self._result(text, False, 0.0, error=e.message_en)
        finally:
            self.control.end()

    def _exec(self, s: Instruction, hop: bool = False) -> Steps:
        """One instruction (docs/robot.md "Programs and execution"); returns its StepResult."""
        m, text = self.motion, s.to_text()
        if s.op is Op.OPEN:
            m.watch = None
            held = self.grasp.release()
            dt = yield from m.open()
            if held is not None:
                self.grasp.touch_again(held)
                t0 = m.time
                yield from m.settle_object(self.scene.objects[held])
                dt += m.time - t0
            return self._result(text, True, dt)
        if s.op is Op.CLOSE:
            obj = self._args.get("object")
            body = self.scene.objects.get(obj) if obj else None
            dt, touching = yield from m.close(squeeze(obj, self._value(s.arg("force"))),
                                              (lambda: self.grasp.touching(obj)) if body is not None else (lambda: False),
                                              width=layout.OBJECTS[obj].width if body is not None else None)
            if body is None:
                return self._result(text, True, dt)
            if not touching:
                return self._result(text, False, dt, error=f"the gripper closed without holding the {obj}")
            self.grasp.take(obj, squeeze(obj, self._value(s.arg("force"))))
            tcp = np.array(m.tcp_pose()[:3])
            self._grip_offset = tcp - self._bottom(obj)
            self._taken_at[obj] = (self._bottom(obj), m.orn)
            m.watch = self.grasp.watch
            return self._result(text, True, dt)
        if s.op is Op.MOVE:
            t0, retargeted = m.time, False
            while True:
                try:
                    pos, orn = self._target(s)
                    dt = yield from m.move_from_above(pos, self._value(s.arg("speed")), orn, hop=hop)
                    if s.target is Target.PLACE and self.grasp.held is not None:
                        dt += yield from self._true_up(s)
                    if not self.control.retarget_requested:     # (one may come during the true-up)
                        break
                    self.control.retarget_requested, retargeted = False, True
                except Retarget:       # corrected in flight: plan again from here (control.py)
                    retargeted = True
            return self._after_move(text, m.time - t0 if retargeted else dt)
        if s.op in (Op.APPROACH, Op.DEPART):
            d = self._value(s.arg("distance"))
            x, y, z = m.commanded_tcp()
            dt = yield from m.move_line((x, y, z + (d if s.op is Op.DEPART else -d)), self._value(s.arg("speed")))
            return self._after_move(text, dt)
        if s.op is Op.PRESS:
            want = self._value(s.arg("force"))
            dt, peak = yield from m.press(want, self._value(s.arg("speed")))
            err = None if m.press_reached else f"the wrist sensor never read {want:g} N (peak {peak:.1f} N)"
            return self._result(text, m.press_reached, dt, force=peak, error=err)
        if s.op is Op.HOME:
            dt = yield from m.move_joints(self.home_q, self._value(s.arg("speed")))
            return self._after_move(text, dt)
        return self._result(text, True, 0.0)

    def _clear_move(self, qs) -> tuple[list[int], list[bool]] | None:
        """Where along the move through joint waypoints `qs` nothing can be touched, so that it
        may be simulated coarsely (motion.py): the pieces (CLEAR_STEP long at most) of each
        interval between two waypoints, and a clear flag at each point between the pieces along
        the whole move, both ends included (rest.py `clear_along`); None while carrying by
        friction alone."""
        if self.grasp.held is not None and self.grasp.constraint is None:
            return None
        tcp = np.array(self.motion.tcp_pose()[:3])
        ends = [np.array(self.kin.fk(q)[0]) - tcp for q in qs]
        counts = [max(1, math.ceil(float(np.linalg.norm(b - a)) / CLEAR_STEP)) for a, b in zip(ends, ends[1:])]
        points = [ends[0]] + [a + (b - a) * (t / m) for a, b, m in zip(ends, ends[1:], counts)
                              for t in range(1, m + 1)]
        return counts, self.resting.clear_along(self.grasp.held, points)

    def _halted(self) -> Steps:
        """After a halt: nothing after it runs; the arm holds; the button's spring is let go."""
        self._after_wait, self._waiting = (), False
        self.control.end()              # not in flight any more: what is said now waits
        for _ in range(120):            # the brake: hold the pose the arm had at the halt
            if max(abs(v) for v in self.joint_velocities()) < 2e-3:
                break
            if self.motion.tick():
                yield
                self.motion.after_pause()
        if self.motion.spring:
            self.motion.spring = False
            self.p.setJointMotorControl2(self.scene.button, 0, self.p.POSITION_CONTROL, targetPosition=0.0,
                                         force=500.0)

    def _true_up(self, s: Instruction | None = None, values: Mapping[str, float] | None = None) -> Steps:
        """Closed-loop finish of a place move: shift the TCP by the held object's measured error
        (the paper's cameras would see it), so the object, not the TCP, is where the values say."""
        pl = layout.place(self._args.get("place"))
        if values is None:
            values = {n: self._value(a) for n, a in zip(PLACE_PARAMS, s.target_args)}
        want = np.array([*pl.at(values)]) + np.array([0.0, 0.0, pl.surface])
        t0 = self.motion.time
        for _ in range(3):
            yield from self.motion.periods(4 if self.grasp.locked else 12)    # locked: it follows the fingers at once
            err = self._bottom(self.grasp.held) - want
            if float(np.max(np.abs(err))) < 5e-4 or float(np.max(np.abs(err))) > 0.03:
                break       # there, or not in the grip as grasped (then the step reports the slip)
            tcp = np.array(self.motion.commanded_tcp()) - err
            yield from self.motion.move_line(tuple(tcp), 0.2)
        self._grip_offset = np.array(self.motion.tcp_pose()[:3]) - self._bottom(self.grasp.held)
        return self.motion.time - t0

    def _after_move(self, text: str, dt: float) -> StepResult:
        """A move's result: not ok when the object it carried slipped out of the gripper on the way."""
        if self.grasp.held is not None and not self.grasp.holding:
            self.grasp.touch_again(self.grasp.release())
            self.motion.watch = None
            return self._result(text, False, dt, error="the object slipped out of the gripper")
        return self._result(text, True, dt)

    def _result(self, op: str, ok: bool, dt: float, force: float | None = None,
                error: str | None = None) -> StepResult:
        """A StepResult with the TCP pose and the task object's position read back now."""
        obj = self._args.get("object")
        pos = self.object_position(obj) if obj in self.scene.objects else None
        return StepResult(op, ok, dt, self.motion.tcp_pose(), pos, force, error)

    # -- targets and values ----------------------------------------------------
    def _target(self, s: Instruction):
        """A MOVE's TCP position and orientation: over the object to grasp it, at the place values
        (the held object's underside there), or above the button."""
        if s.target is Target.GRASP:
            obj = self._arg(s.target_args[0])
            self.resting.thaw(obj)                     # the arm goes for it
            return self._grasp_pose(obj)
        if s.target is Target.PLACE:
            pl = layout.place(self._args.get("place"))
            vals = {name: self._value(a) for name, a in zip(PLACE_PARAMS, s.target_args)}
            return self._place_tcp(pl, *pl.at(vals)), self.motion.orn
        item = self._arg(s.target_args[0])
        if item != "button":
            raise RobotError(f"no scene item called {item!r}", f"no hay ningún elemento llamado «{item}»")
        x, y = layout.BUTTON_XY
        top = layout.TABLE_TOP + layout.BUTTON_HOUSING[1] + layout.BUTTON_CAP[1]
        return (x, y, top + ABOVE_CLEARANCE + arm.FINGERTIP_BELOW_TCP), DOWN

    def _grasp_pose(self, obj: str):
        """The TCP's position and orientation that grasp `obj` where it lies: over its centre,
        fingertips just above its underside, turned to its yaw."""
        pos, q = self.p.getBasePositionAndOrientation(self._body(obj))
        yaw = self.p.getEulerFromQuaternion(q)[2]
        yaw = (yaw + math.pi / 2) % math.pi - math.pi / 2       # a parallel gripper: yaw mod pi
        bottom = self._bottom(obj)
        return (pos[0], pos[1], bottom[2] + layout.GRASP_TCP_HEIGHT), down_yaw(yaw)

    def check_grasp(self, obj: str) -> None:
        """RobotError (both languages), before anything moves, when the arm cannot reach `obj`
        where it lies (knocked off the table, say): the point above it at travel height and the
        grasp pose, as MOVE grasp goes there. Its IK restarts draw from a generator of its own,
        so the robot's draws, and so every motion after it, stay what they were."""
        pos, orn = self._grasp_pose(obj)
        key = (obj, pos, orn, tuple(self.motion.q_cmd))
        if key == self._last_graspable:
            return                      # just checked (the Session checks a command's grasps, then start)
        above = (pos[0], pos[1], max(layout.TRAVEL_Z, pos[2] + layout.APPROACH_CLEARANCE))
        seed, rng = self.motion.q_cmd, np.random.default_rng(0)
        for target in (above, pos):
            sol = self.kin.solve(target, orn, seed, rng)
            if sol is None:
                x, y, z = self._bottom(obj)
                obj_es, many = OBJECTS_ES.get(obj, obj), obj in PLURAL_OBJECTS
                raise RobotError(
                    f"The {obj} {'lie' if many else 'lies'} where the arm cannot reach {'them' if many else 'it'}, "
                    f"at ({x:.3f}, {y:.3f}) m, {z:.3f} m above the floor. Nothing moved and nothing was learned.",
                    f"{obj_es[:1].upper() + obj_es[1:]} {'están' if many else 'está'} donde el brazo no llega, "
                    f"en ({x:.3f}, {y:.3f}) m, "
                    f"a {z:.3f} m del suelo. No se ha movido nada ni se ha aprendido nada.")
            seed = sol.q
        self._last_graspable = key

    def _place_tcp(self, pl: layout.Place, x: float, y: float, z: float) -> tuple[float, float, float]:
        """The TCP that puts the held object's underside centre at (x, y) and z above `pl`'s surface."""
        g = self._grip_offset if self.grasp.held else np.array([0.0, 0.0, layout.GRASP_TCP_HEIGHT])
        return (x + float(g[0]), y + float(g[1]), pl.surface + z + float(g[2]))

    def _place_step(self) -> Instruction | None:
        """The program's move to the place (what a correction re-targets), or None."""
        if self._program is None:
            return None
        for s in self._program.steps:
            if s.target is Target.PLACE:
                return s
        return None

    def _value(self, a) -> float:
        """An instruction's argument as a number: a literal, or the value of the parameter it names."""
        if isinstance(a, float):
            return a
        if a in self._values:
            return float(self._values[a])
        raise RobotError(f"no value for the parameter {a!r}", f"falta el valor del parámetro «{a}»")

    def _arg(self, a) -> str:
        """A target's argument as a name: the task argument it names ("object" -> "cube"), or itself."""
        return str(self._args.get(a, a)) if isinstance(a, str) else str(a)

    def _check_values(self, v: Mapping[str, float]) -> None:
        """RobotError (both languages) for a speed or force outside what the arm can do."""
        s, f = v.get("speed", DEFAULTS["speed"]), v.get("force", DEFAULTS["force"])
        if not (SPEED_RANGE[0] <= s <= SPEED_RANGE[1]):
            raise RobotError(f"speed {s:g} is not a fraction of the velocity limits in [0.01, 1]",
                       f"la velocidad {s:g} no es una fracción de los límites de velocidad en [0.01, 1]")
        if not (FORCE_RANGE[0] <= f <= FORCE_RANGE[1]):
            raise RobotError(f"force {f:g} N is outside [0.5, 60] N", f"la fuerza {f:g} N está fuera de [0.5, 60] N")

    def _precheck(self, program: Program, args: dict, values: dict) -> None:
        """Before anything moves: every parameter has a value, every object exists, and the place
        can be reached with a fresh grasp (RobotError otherwise)."""
        for s in program.steps:
            for a in s.args:
                if isinstance(a, str) and a not in values:
                    raise RobotError(f"no value for the parameter {a!r}", f"falta el valor del parámetro «{a}»")
            if s.target is Target.GRASP:
                self.check_grasp(str(args.get(s.target_args[0], s.target_args[0])))
            elif s.target is Target.PLACE:
                place = args.get("place")
                if place is None:
                    raise RobotError("the task has no place to go to", "la tarea no tiene lugar de destino")
                vals = {n: (a if isinstance(a, float) else values.get(a))
                        for n, a in zip(PLACE_PARAMS, s.target_args)}
                held, self.grasp.held = self.grasp.held, None      # the check assumes a fresh, nominal grasp
                try:
                    self.check_place(place, {k: v for k, v in vals.items() if v is not None})
                finally:
                    self.grasp.held = held

    def _body(self, obj) -> int:
        """`obj`'s body id in the scene; RobotError (both languages) for an unknown object."""
        try:
            return self.scene.objects[obj]
        except KeyError:
            raise RobotError(f"unknown object {obj!r} (known: {', '.join(self.scene.objects)})",
                       f"objeto desconocido {obj!r} (conocidos: {', '.join(self.scene.objects)})") from None

    def _bottom(self, obj: str) -> np.ndarray:
        """The centre of `obj`'s underside now (world m)."""
        x, y, z = self.object_position(obj)
        return np.array([x, y, z - layout.OBJECTS[obj].height / 2])


def _floats(values: Mapping) -> dict[str, float]:
    try:
        return {str(k): float(v) for k, v in values.items()}
    except (TypeError, ValueError, AttributeError):
        raise RobotError(f"values must be numbers: {values!r}", f"los valores deben ser números: {values!r}") from None


