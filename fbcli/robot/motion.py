"""Physical motions of the simulated arm: Cartesian moves, gripper, press, settling.

Every simulated step goes through `Motion._period`, so time, the trajectory trace, the button's
spring and background planning are kept in one place. What steps is a generator over its control
periods (fbcli/robot/steps.py): while a front end listens (`control.on_step` set: --realtime,
Ctrl-C), each period ends with a pause (`tick`: paced against the wall clock, heard; then a yield,
the front end's turn: it re-times, halts or re-targets the motion through `control`, in its own
thread, with nothing of the robot's running; then `after_pause`: a halt is honoured). `Motion.step(n)` and
Robot's start / finish / move_held run them at once. Moves follow straight Cartesian
segments (plan.py: IK at waypoints 4 cm apart, warm-started from the previous one), joint
targets interpolated in time under a smooth (cubic) time scaling whose duration makes the
fastest joint reach `speed` x its velocity limit. A move's first segment is planned before it
starts; the later ones are planned a waypoint every control update while it runs.

The control period is DT (1/240 s): time, the monitors and a live front end's `on_step` count in
it. The physics steps once a period, except along the free part of a trajectory (where a
`Motion.run` cannot touch anything: nothing carried by friction alone, no other body near its sweep
there, no button pressed, and nothing listening every period): there one physics step covers
COARSE periods, two joint-target updates, aimed so that the arm follows the period-by-period path;
the trajectory's end is settled period by period again, before anything can be touched.
"""
from __future__ import annotations

import math
import time as _time
from collections import deque
from itertools import accumulate

import numpy as np

from fbcli.robot import arm, layout
from fbcli.robot.control import Control, Halted, Retarget
from fbcli.robot.ik import Kinematics, orn_error
from fbcli.robot.plan import Path, slerp
from fbcli.robot.route import around_base
from fbcli.robot.steps import Steps, at_once

DT = 1.0 / 240.0
TRACE_EVERY = 8           # steps between trace samples
TRACE_MAX = 200_000        # samples kept (about 1.8 h of simulated time)
CONTROL_EVERY = 2         # steps between joint-target updates along a trajectory
COARSE = 4                # control periods per physics step on the free part of a trajectory (a multiple of CONTROL_EVERY)
PEAK_RATE = 1.5           # peak / mean rate of the cubic time scaling s = 3u^2 - 2u^3
HOP_RANGE = 0.25          # m across: a re-grasp's moves stay low within it (plan_from_above)
PRESS_SPEED = 0.10        # m/s descent during PRESS at speed 1.0
PACE_AHEAD = 0.020        # s: paced periods run back to back until simulated time is this far ahead of the wall clock,
PACE_LEAD = 0.008         # s: then the pacer sleeps until it is this far ahead (the OS's wake-up delay under load)
DOWN = (1.0, 0.0, 0.0, 0.0)   # TCP z pointing down, fingers closing along world x


def down_yaw(yaw: float) -> tuple[float, float, float, float]:
    """Quaternion of the gripper pointing down, turned by `yaw` about the vertical."""
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    # Rz(yaw) * Rx(pi): (x, y, z, w) = (c, s, 0, 0)
    return (c, s, 0.0, 0.0)


_KP, _KD = [0.2] * 7, [1.0] * 7   # the arm's position-control gains (the part of the error corrected a step)
_KP_COARSE = [1.0 - (1.0 - k) ** COARSE for k in _KP]   # the same part per second at COARSE periods a step
# A coarse step's joint target: the trajectory's point LEAD periods ahead. Period by period, the
# COARSE / CONTROL_EVERY updates of those periods aim j * CONTROL_EVERY periods ahead, and the
# update j's target weighs a^(m - j) (1 - a) in where the arm ends (a = (1 - kp)^CONTROL_EVERY, the
# error left after an update); on a steady motion their weighted mean is the point LEAD ahead.
_A = (1.0 - _KP[0]) ** CONTROL_EVERY
_W = [_A ** (COARSE // CONTROL_EVERY - j) * (1.0 - _A) for j in range(1, COARSE // CONTROL_EVERY + 1)]
LEAD = sum(w * j * CONTROL_EVERY for j, w in enumerate(_W, 1)) / sum(_W)   # 3.22 periods at COARSE 4
SOLVER_ITERATIONS = 20     # the contact solver's iterations a physics step (at most: it stops at its residual)
COARSE_ITERATIONS = 40     # the same on a coarse step (its larger impulses converge slower near S1 || S3)
BACK = 2                   # pieces (1 cm each) behind the command that must be clear, too: the arm lags it
FINE_TAIL = 8              # control periods at a trajectory's end always simulated period by period
CLOSE_SPEED = 0.10         # m/s: the fingers closing in free space
TOUCH_SPEED = 0.03         # m/s: the fingers' last TOUCH_GAP to a known object's faces (CLOSE)
TOUCH_GAP = 0.002          # m


def _scaling(u: float) -> float:
    """The cubic time scaling s = 3u^2 - 2u^3: the path's part done at the time's part u."""
    return 3 * u * u - 2 * u ** 3


def _unclear_before(counts, flags) -> tuple[list[int], list[int]]:
    """From a move's clearance (`Motion.coarse`: the pieces of each waypoint interval, and a clear
    flag at each point along the whole move, both ends included): where each interval's pieces
    start, and how many of the pieces before each piece boundary are not clear (a piece is clear
    when both its ends are), so that any run of pieces is checked at once."""
    start = [0, *accumulate(counts)]
    unclear = [0, *accumulate(not (a and b) for a, b in zip(flags, flags[1:]))]
    return start, unclear


def _piece(start: list[int], x: float) -> int:
    """The piece (see _unclear_before) that position x (in waypoint intervals) falls in."""
    n = len(start) - 1
    k = min(int(x), n - 1)
    m = start[k + 1] - start[k]
    return start[k] + min(int((x - k) * m), m - 1)


class Motion:
    """Owns the arm's joint commands and the simulated clock of one scene."""

    def __init__(self, p, robot: int, button: int, kin: Kinematics, rng: np.random.Generator, q0):
        self.p, self.robot, self.button, self.kin, self.rng = p, robot, button, kin, rng
        self.time = 0.0
        self.steps = 0
        self.trace: deque[tuple[float, tuple[float, ...]]] = deque(maxlen=TRACE_MAX)
        self.q_cmd = np.array(q0, dtype=float)
        self.orn = DOWN
        self.spring = False
        self.watch = None         # called every TRACE_EVERY steps (the grasp monitor)
        self.guard = None         # called every TRACE_EVERY steps (freezing / thawing resting tools: rest.py)
        self.press_reached = False
        self.mimic_force = 0.0    # > 0: the right finger follows the left one (see close())
        self.rate: float | None = None     # run against the wall clock at `rate` x real time
        self._clock0: tuple[float, float] | None = None
        self.control = Control()          # in-flight re-timing, halt, re-target (control.py)
        self.planning: Path | None = None  # the path of the move in progress: a waypoint per update
        self.coarse = None        # (waypoints) -> (pieces of each interval, clear flag at each point) (Robot)
        self.physics_steps = 0    # stepSimulation calls (one a control period, or one for COARSE)
        self._coarse_now = False
        self._ahead = 0           # control periods the physics is ahead of `time` (after a coarse step)
        self._q_before: tuple[float, ...] = ()   # the joints before that step, when a trace sample falls inside it
        self._dt_now = DT
        # hot calls bound once (BulletClient builds a new partial at every attribute lookup)
        self._stepsim = p.stepSimulation
        self._control_array = p.setJointMotorControlArray
        self._motor = p.setJointMotorControl2
        self._joint_state = p.getJointState
        self._joint_states = p.getJointStates
        self._POS = p.POSITION_CONTROL
        # the arm's command gains: period by period (False) and coarse (True, see _physics)
        self._cmd_kws = {c: {"forces": arm.EFFORT, "positionGains": _KP_COARSE if c else _KP, "velocityGains": _KD}
                         for c in (False, True)}
        self._cmd_kw = self._cmd_kws[False]
        for j, v in zip(arm.ARM, q0):
            p.resetJointState(robot, j, float(v))
        for f in arm.FINGERS:
            p.resetJointState(robot, f, 0.0)
        self._command(self.q_cmd)
        self.fingers(0.0, 40.0)

    # -- low level -------------------------------------------------------------
    def _command(self, q, qd=None) -> None:
        if qd is None:
            self._control_array(self.robot, arm.ARM, self._POS, targetPositions=np.asarray(q).tolist(),
                                **self._cmd_kw)
        else:
            self._control_array(self.robot, arm.ARM, self._POS, targetPositions=list(q),
                                targetVelocities=list(qd), **self._cmd_kw)

    def fingers(self, target: float, force: float) -> None:
        """Both fingers' motors to position `target` (0 open .. FINGER_STROKE closed), up to `force`."""
        for f in arm.FINGERS:
            self.p.setJointMotorControl2(self.robot, f, self.p.POSITION_CONTROL, targetPosition=target,
                                         force=force, maxVelocity=0.1)

    def step(self, n: int = 1) -> None:
        """`periods(n)` at once (its pauses are not waited for)."""
        at_once(self.periods(n))

    def periods(self, n: int = 1) -> Steps:
        """Advance `n` control periods, each followed by a pause while a front end listens (see
        the module doc)."""
        for _ in range(n):
            if self.tick():
                yield
                self.after_pause()

    def tick(self) -> bool:
        """One control period (`_period`), and while a front end listens the start of its pause
        (control.py): paced against the wall clock, heard by `on_step`. True when the caller must
        pause now — `yield` (the front end's turn, where it may re-time, halt or re-target), then
        `after_pause()`. A loop that goes one period at a time writes that itself instead of
        `yield from periods()`, so that no generator is made a period."""
        self._period()
        if self.control.on_step is None:
            return False
        self._heard()
        return True

    def _heard(self) -> None:
        """A listened period's end, before its pause: paced against the wall clock, heard by `on_step`."""
        if self.rate:
            self._pace()
        self.control.on_step()

    def after_pause(self) -> None:
        """The end of a pause: a halt asked for in it is honoured now (Halted is raised)."""
        if self.control.halt_requested:
            self._halt()

    def _period(self) -> None:
        """One control period (DT): commands, the button's spring, the physics (one step a
        period, or one step of COARSE periods on a coarse trajectory), then the monitors."""
        p = self.p
        stepsim, robot = self._stepsim, self.robot
        left, right = arm.FINGERS
        if self.mimic_force:
            q_left = self._joint_state(robot, left)[0]
            self._motor(robot, right, self._POS, targetPosition=q_left,
                        force=self.mimic_force, maxVelocity=0.2, positionGain=1.0)
        if self.spring:
            q, qd = p.getJointState(self.button, 0)[:2]
            f = -layout.BUTTON_STIFFNESS * q - 20.0 * qd + 0.05 * 9.81
            if q < -layout.BUTTON_TRAVEL:
                f += 1e5 * (-layout.BUTTON_TRAVEL - q)
            p.setJointMotorControl2(self.button, 0, p.TORQUE_CONTROL, force=f)
        if self._ahead:             # this period was simulated by the last (coarse) physics step
            self._ahead -= 1
        else:
            dt = COARSE * DT if self._coarse_now else DT
            if dt != self._dt_now:
                p.setPhysicsEngineParameter(fixedTimeStep=dt, numSolverIterations=(
                    COARSE_ITERATIONS if self._coarse_now else SOLVER_ITERATIONS))
                self._dt_now = dt
            if self._coarse_now and (-self.steps) % TRACE_EVERY in range(1, COARSE):
                self._q_before = self.joints()      # a trace sample falls inside this step
            stepsim()
            self.physics_steps += 1
            self._ahead = COARSE - 1 if self._coarse_now else 0
        self.steps += 1
        self.time += DT
        if self.planning is not None and self.steps % CONTROL_EVERY == 0:
            self.planning.advance()
        if self.steps % TRACE_EVERY == 0:
            self.trace.append((self.time, self._joints_now()))
            if self.watch is not None:
                self.watch()
            if self.guard is not None:
                self.guard()
            if self.rate and self.control.on_step is None:
                self._pace()          # (live: every period, in tick)

    def resume(self) -> None:
        """The simulation resumes after standing still (the robot waited for a call): pace
        from now on, without catching up the wall time that passed meanwhile."""
        self._clock0 = None

    def _pace(self) -> None:
        """Keep simulated time at most `rate` x the wall clock, at most PACE_AHEAD ahead of it: once
        it is further ahead, sleep until it is PACE_LEAD ahead (or until the front end wakes the
        sleep: `control.wake`). So a few periods run back to back between two sleeps (a sleep costs
        ~30 us of CPU here, and the first period after one runs on cold caches at about twice its
        CPU), and a wake-up up to PACE_LEAD + 2 DT late (16 ms, less a period's work) makes no period
        late (more than DT behind its wall time)."""
        now = _time.perf_counter()
        anchor = self._clock0
        if anchor is None or now - anchor[0] > 0.5 + (self.time - anchor[1]) / self.rate:
            self._clock0 = (now, self.time)      # (re)anchor after a pause between calls
            return
        ahead = (self.time - anchor[1]) / self.rate - (now - anchor[0])
        if ahead > PACE_AHEAD:
            self.control.sleep(ahead - PACE_LEAD)

    def _halt(self) -> None:
        """Hold the joints where they are now, at zero velocity, from the next step on."""
        ctl = self.control
        ctl.halt_requested, ctl.halted_at = False, self.time
        self.q_cmd = np.array(self.joints())
        self._command(self.q_cmd, np.zeros(len(arm.ARM)))
        raise Halted()

    def _joints_now(self) -> tuple[float, ...]:
        """The joints at this period, also inside a coarse physics step (whose end the simulation
        is at): its motion in between is linear (a step integrates at its end velocity)."""
        q = self.joints()
        if not self._ahead:
            return q
        w = self._ahead / COARSE
        return tuple(a - (a - b) * w for a, b in zip(q, self._q_before))

    def joints(self) -> tuple[float, ...]:
        """The arm's seven joint angles now, read back from the simulation."""
        return tuple([s[0] for s in self._joint_states(self.robot, arm.ARM)])

    def finger_positions(self) -> tuple[float, float]:
        """How far each finger has closed (0 open .. FINGER_STROKE closed)."""
        a, b = self._joint_states(self.robot, arm.FINGERS)
        return a[0], b[0]

    def tcp_pose(self) -> tuple[float, ...]:
        """The TCP's pose now, read back: (x, y, z, qx, qy, qz, qw)."""
        s = self.p.getLinkState(self.robot, arm.TCP_LINK, computeForwardKinematics=True)
        return tuple(s[4]) + tuple(s[5])

    def commanded_tcp(self) -> tuple[float, float, float]:
        """Where the TCP is commanded to be (FK of the joint command), not where it is."""
        return self.kin.fk(self.q_cmd)[0]

    def wrench(self) -> np.ndarray:
        """The wrist sensor's reading now: (Fx, Fy, Fz, Mx, My, Mz)."""
        return np.array(self.p.getJointState(self.robot, arm.FLANGE_JOINT)[2])

    # -- planning --------------------------------------------------------------
    def solve(self, pos, orn, seed, warm: bool = False) -> np.ndarray | None:
        """Joint angles for the TCP at (pos, orn) near `seed` (ik.py), or None when unreachable."""
        sol = self.kin.solve(pos, orn, seed, self.rng, warm=warm)
        return None if sol is None else np.array(sol.q)

    def path(self, q0, points, p0=None, orn0=None) -> Path:
        """The joint path from q0 (TCP at FK(q0), or p0 / orn0) through `points` [(pos, orn)]."""
        if p0 is None or orn0 is None:
            p0, orn0 = self.kin.fk(q0)
        return Path(self.solve, q0, p0, orn0, points)

    def line(self, q0, p1, orn1, p0=None, orn0=None) -> list[np.ndarray]:
        """Joint waypoints along the straight TCP segment from FK(q0) (or p0) to p1."""
        return self.path(q0, [(p1, orn1)], p0, orn0).segment(0)

    # -- execution -------------------------------------------------------------
    def run(self, qs: list[np.ndarray], speed: float) -> Steps:
        """Follow joint waypoints at `speed` (fraction of the velocity limits); returns sim seconds."""
        t0 = self.time
        qs_a = np.array(qs)
        clear = None
        # not live (a real-time front end or Ctrl-C listens every period), no button being pressed
        if self.control.on_step is None and not self.spring and self.coarse is not None and len(qs_a) >= 2:
            clearance = self.coarse(qs_a)
            clear = None if clearance is None else _unclear_before(*clearance)
        yield from self._follow(qs_a, speed, clear)
        return self.time - t0

    def _physics(self, coarse: bool) -> None:
        """Simulate the next periods coarsely (COARSE per physics step) or one by one. The arm's
        position gain per step is raised so that it corrects the same part of its error per second."""
        if coarse != self._coarse_now:
            self._coarse_now = coarse
            self._cmd_kw = self._cmd_kws[coarse]

    def _follow(self, qs_a, speed: float, clear=None) -> Steps:
        """Motion.run's trajectory (`_trajectory`), then the settle at its end, simulated period
        by period: the physics is set back to fine once, when the trajectory ends, however it
        ends (also by a halt or a re-target), since what follows may touch something."""
        try:
            if len(qs_a) >= 2:
                yield from self._trajectory(qs_a, speed, clear)
        finally:
            self._physics(False)
        self._command(self.q_cmd)
        yield from self.settle_arm()

    def _trajectory(self, qs_a, speed: float, clear) -> Steps:
        """Follow the joint waypoints `qs_a` (at least two) under the cubic time scaling.

        `clear`: (start, unclear) of _unclear_before, or None (then all of it may touch something).
        A joint-target update is simulated coarsely when the pieces from BACK before the arm's
        command (the arm lags it) to the one the update aims into are all clear: the first part of
        a lift-off and the last of a descent onto a surface are fine, the rest coarse."""
        n = len(qs_a) - 1
        rate = np.max(np.abs(np.diff(qs_a, axis=0)) / (speed * np.array(arm.VELOCITY)))
        duration = max(PEAK_RATE * n * float(rate), 4 * DT)
        steps = max(1, math.ceil(duration / DT))
        ctl = self.control
        delta = qs_a[1:] - qs_a[:-1]
        period, command = self._period, self._command
        done = 0.0             # progress in steps at the planned speed (x ctl.factor when re-timed)
        j_now = 0              # the piece commanded last (the arm is in it or before)
        start, unclear = clear if clear is not None else ((), ())
        while done < steps:
            f = ctl.factor
            every = CONTROL_EVERY
            if clear is not None:
                u = min((done + COARSE * f) / steps, 1.0)
                aim = _piece(start, _scaling(u) * n)
                # (and not past the end: the run takes as many periods as period by period)
                coarse = unclear[aim + 1] == unclear[max(j_now - BACK, 0)] and done + COARSE * f <= steps - FINE_TAIL
                self._physics(coarse)
                every = COARSE if coarse else CONTROL_EVERY
            ahead = done + every * f
            u = min((done + LEAD * f if self._coarse_now else ahead) / steps, 1.0)
            x = _scaling(u) * n
            k = min(int(x), n - 1)
            q = qs_a[k] + delta[k] * (x - k)
            command(q)
            ctl.progress = u
            for j in range(1, every + 1):
                period()               # (tick() inlined: this loop runs most periods)
                if ctl.on_step is not None:
                    self._heard()
                    yield
                    self.after_pause()
                if ctl.factor != f or ctl.retarget_requested:
                    break
            done = ahead if j == every else done + j * f
            if clear is not None:
                j_now = _piece(start, x)
            if ctl.retarget_requested:
                ctl.retarget_requested = False
                self.q_cmd = np.array(q)
                raise Retarget()
        self.q_cmd = qs_a[-1].copy()

    def settle_arm(self, tol: float = 5e-4, max_steps: int = 60) -> Steps:
        """Hold the commanded pose until the joints are within `tol` rad of it, or have stopped
        (a steady-state error under gravity of a few 1e-4 rad, well under 0.1 mm at the TCP)."""
        for i in range(max_steps):
            states = self._joint_states(self.robot, arm.ARM)
            err = max(abs(s[0] - c) for s, c in zip(states, self.q_cmd))
            if err < tol or (i >= 4 and max(abs(s[1]) for s in states) < 2e-3 and err < 4 * tol):
                return
            if self.tick():
                yield
                self.after_pause()

    def move_line(self, p1, speed: float, orn=None) -> Steps:
        """Straight to TCP position `p1` (orientation `orn`, else the current one); sim seconds."""
        orn = self.orn if orn is None else orn
        qs = self.line(self.q_cmd, p1, orn)
        self.orn = orn
        return (yield from self.run(qs, speed))

    def plan_from_above(self, target, orn, hop: bool = False) -> Path:
        """Segments up to travel height, across (around the arm's base when a straight line
        would pass through the dead zone near it), and straight down onto `target` (unsolved yet).

        `hop`: when the target is within HOP_RANGE across, "travel height" is only
        APPROACH_CLEARANCE above the higher of the start and the target (a re-grasp and carry of
        an object just let go, on the same surface: nothing else is between them)."""
        p0, orn0 = self.kin.fk(self.q_cmd)
        z_travel = max(layout.TRAVEL_Z, target[2] + layout.APPROACH_CLEARANCE)
        if hop and math.dist(p0[:2], target[:2]) < HOP_RANGE:
            z_travel = max(p0[2], target[2]) + layout.APPROACH_CLEARANCE
            if p0[2] >= target[2] + layout.APPROACH_CLEARANCE:
                z_travel = p0[2]        # already above it (after DEPART): across, then down
        z_across = max(z_travel, p0[2]) if p0[2] < z_travel + 0.05 else p0[2]
        pts = []
        if p0[2] < z_travel - 1e-3:
            pts.append(((p0[0], p0[1], z_travel), orn0))
        start = pts[-1][0] if pts else p0
        via = around_base(start[:2], target[:2])
        for k, (x, y) in enumerate(via, 1):
            u = k / (len(via) + 1)
            pts.append(((x, y, start[2] + (z_across - start[2]) * u), slerp(orn0, orn, u)))
        pts.append(((target[0], target[1], z_across), orn))
        pts.append((tuple(target), orn))
        return self.path(self.q_cmd, pts, p0, orn0)

    def move_from_above(self, target, speed: float, orn=None, hop: bool = False) -> Steps:
        """The path of `plan_from_above` at `speed`, a segment at a time, the later ones planned
        while the earlier run; sim seconds."""
        orn = self.orn if orn is None else orn
        path = self.plan_from_above(target, orn, hop=hop)
        t = 0.0
        try:
            for i in range(path.count):
                seg = path.segment(i)          # the first one now; the later ones are mostly ready
                self.planning = path           # plan ahead while this one runs
                t += yield from self.run(seg, speed)
        finally:
            self.planning = None
        self.orn = orn
        return t

    def move_joints(self, q_goal, speed: float) -> Steps:
        """Straight in joint space to `q_goal` (HOME), at `speed`; sim seconds."""
        n = max(1, math.ceil(float(np.max(np.abs(np.array(q_goal) - self.q_cmd))) / 0.05))
        qs = [self.q_cmd + (np.array(q_goal) - self.q_cmd) * k / n for k in range(n + 1)]
        t = yield from self.run(qs, speed)
        self.orn = self.kin.fk(self.q_cmd)[1]
        return t

    def open(self, max_s: float = 0.6) -> Steps:
        """Open the fingers: first relax the squeeze where they are (no kick), then open."""
        t0 = self.time
        self.mimic_force = 0.0
        for f, q in zip(arm.FINGERS, self.finger_positions()):
            self.p.setJointMotorControl2(self.robot, f, self.p.POSITION_CONTROL, targetPosition=q,
                                         force=2.0, maxVelocity=0.05)
        yield from self.periods(8)
        self.fingers(0.0, 40.0)
        for _ in range(int(max_s / DT)):
            if self.tick():
                yield
                self.after_pause()
            if max(self.finger_positions()) < 0.002:
                break
        return self.time - t0

    def hold_fingers(self, force: float) -> None:
        """Keep both fingers where they are now, each with up to `force` (the grasp is held by a
        constraint: grasp.lock), instead of squeezing."""
        self.mimic_force = 0.0
        for f, q in zip(arm.FINGERS, self.finger_positions()):
            self._motor(self.robot, f, self._POS, targetPosition=q, force=force, maxVelocity=0.1)

    def close(self, force: float, contact, max_s: float = 1.0, width: float | None = None) -> Steps:
        """Close the fingers until both touch (`contact()`) and stop moving. The left finger's
        motor pushes with `force`, saturated, which is the squeeze; the right finger follows its
        position (a mimic joint, stiffer), so the pair closes centred and cannot drift.

        `width`: the object's across the fingers (m), when known. The fingers then close at
        CLOSE_SPEED to TOUCH_GAP short of its faces and touch at TOUCH_SPEED: met at 0.1 m/s, a
        square tool (the screwdriver) rolled about its long axis between them under 15 N, so the
        fingers never stood still and CLOSE ran to `max_s`."""
        t0 = self.time
        near = None if width is None else max((arm.OPEN_GAP - width) / 2 - TOUCH_GAP, 0.0)
        if near:
            self._close_to(near, force, CLOSE_SPEED)
        else:           # nothing known to touch (in free space all the way), or touching at once
            self._close_to(arm.FINGER_STROKE, force, CLOSE_SPEED if width is None else TOUCH_SPEED)
            near = None
        self.mimic_force = 3.0 * force
        still = 0
        prev = self.finger_positions()
        for _ in range(int(max_s / DT)):
            if self.tick():
                yield
                self.after_pause()
            now = self.finger_positions()
            if near is not None and now[0] >= near - 5e-4:      # just short of its faces: touch
                near = None
                self._close_to(arm.FINGER_STROKE, force, TOUCH_SPEED)
            moving = max(abs(a - b) for a, b in zip(now, prev)) > 2e-5
            prev = now
            still = still + 1 if (not moving and contact()) else 0
            if still >= 6 or min(now) > arm.FINGER_STROKE - 1e-4:
                break
        yield from self.periods(24)      # let the squeeze build up
        return self.time - t0, contact()

    def _close_to(self, q: float, force: float, speed: float) -> None:
        """The left finger's motor: to position `q`, pushing with up to `force`, at up to `speed`."""
        self._motor(self.robot, arm.FINGERS[0], self._POS, targetPosition=q, force=force, maxVelocity=speed)

    def press(self, force: float, speed: float, max_depth: float = 0.06) -> Steps:
        """Push straight down until the wrist sensor reads `force` more than at rest, hold, come back.

        Returns (sim seconds, peak force measured in N)."""
        t0 = self.time
        p = self.p
        p.changeDynamics(self.button, -1, activationState=p.ACTIVATION_STATE_WAKE_UP)
        p.setJointMotorControl2(self.button, 0, p.VELOCITY_CONTROL, force=0.0)
        self.spring = True
        yield from self.periods(12)
        samples = []
        for _ in range(6):
            if self.tick():
                yield
                self.after_pause()
            samples.append(self.wrench()[:3])
        base = np.mean(samples, axis=0)
        p0, orn = self.kin.fk(self.q_cmd)
        v = max(speed, 0.05) * PRESS_SPEED
        # the joint path straight down to the deepest point (IK once, not per step)
        bottom = (p0[0], p0[1], p0[2] - max_depth)
        path = np.array(self.line(self.q_cmd, bottom, orn, p0, orn) if max_depth > 0 else [self.q_cmd])
        n = len(path) - 1
        peak, q, reached = 0.0, self.q_cmd, False
        steps = int(max_depth / (v * DT))
        for i in range(1, steps + 1):
            x = n * i / steps
            k = min(int(x), n - 1)
            q = path[k] + (path[k + 1] - path[k]) * (x - k)
            self._command(q)
            if self.tick():
                yield
                self.after_pause()
            f = float(np.linalg.norm(self.wrench()[:3] - base))
            peak = max(peak, f)
            if f >= force:
                reached = True
                break
        self.q_cmd = np.array(q)
        for _ in range(24):
            if self.tick():
                yield
                self.after_pause()
            peak = max(peak, float(np.linalg.norm(self.wrench()[:3] - base)))
        yield from self.run(self.line(self.q_cmd, p0, orn), speed)
        self.spring = False
        p.setJointMotorControl2(self.button, 0, p.POSITION_CONTROL, targetPosition=0.0, force=500.0)
        yield from self.periods(6)
        self.press_reached = reached
        return self.time - t0, peak

    def settle_object(self, body: int, max_s: float = 1.5) -> Steps:
        """Step until `body` rests (slow linear and angular velocity, or a pose that moved under
        0.1 mm and 1e-3 rad over the last 12 steps: the same speeds, averaged) or `max_s` passes."""
        pose = self.p.getBasePositionAndOrientation
        before = pose(body)
        for i in range(int(max_s / DT)):
            if self.tick():
                yield
                self.after_pause()
            if i > 12:
                lin, ang = self.p.getBaseVelocity(body)
                if math.hypot(*lin) < 2e-3 and math.hypot(*ang) < 2e-2:
                    return
            if i % 12 == 11:
                now = pose(body)
                if i > 12 and math.dist(now[0], before[0]) < 1e-4 and orn_error(now[1], before[1]) < 1e-3:
                    return
                before = now
