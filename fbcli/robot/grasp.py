"""What the gripper holds and how.

CLOSE grasps by friction (grasp.take). Once the arm carries the object, the verified grasp is
held by a fixed constraint where the object is in the fingers (grasp.lock), limited to the force
friction could carry (two contacts x mu x the squeeze), and the fingers stop colliding with it:
the contact solver then has no finger-object contacts to solve (each cost ~10 solver rows a step,
and PyBullet's friction let held tools creep). Before the lock, if friction proves unstable (the
object shifts or turns in the fingers), a fixed constraint is made where the object is then.
"""
from __future__ import annotations

import math

from fbcli.robot import arm, layout, scene

GRIP_MAX = 15.0                       # N: the gripper's rated squeeze (above it small tools twist out)
HOLD_SAFETY = 4.0                     # squeeze >= 4 x what friction needs to carry the object's weight
SLIP_SHIFT, SLIP_TURN = 0.005, 0.12   # m, rad: a held object moving more in the fingers has slipped
FALLBACK_FORCE = 200.0                # N: the constraint made when friction proved unstable


def squeeze(obj: str | None, force: float) -> float:
    """Finger force for CLOSE: the force parameter, limited to the gripper's rated squeeze
    (GRIP_MAX), and never less than friction needs to hold the object's weight with a
    safety factor (a gripper controller's holding floor)."""
    if obj not in layout.OBJECTS:
        return min(force, GRIP_MAX)
    mu = scene.FRICTION_FINGER * scene.FRICTION_OBJECT
    return max(min(force, GRIP_MAX), HOLD_SAFETY * layout.OBJECTS[obj].mass * 9.81 / (2.0 * mu))


class Grasp:
    """The held object (or None), its pose in the TCP frame at grasp time, the fallback constraint."""

    def __init__(self, p, sc: scene.Scene):
        self.p, self.scene = p, sc
        self.held: str | None = None
        self.constraint: int | None = None
        self.friction_failures = 0
        self.squeeze = 0.0                # N: the fingers' squeeze on the held object
        self.locked = False               # held by the constraint of lock(), not by contacts
        self._rel0 = None
        # called every few steps by the monitor: bound once (see Motion.__init__)
        self._contacts = p.getContactPoints
        self._link_state = p.getLinkState
        self._base_pose = p.getBasePositionAndOrientation
        self._invert = p.invertTransform
        self._multiply = p.multiplyTransforms

    def touching(self, obj: str | None) -> bool:
        """Both fingers touch `obj`."""
        if obj is None:
            return False
        body, robot = self.scene.objects[obj], self.scene.robot
        return all(self._contacts(bodyA=robot, bodyB=body, linkIndexA=f) for f in arm.FINGERS)

    @property
    def holding(self) -> bool:
        return self.held is not None and (self.constraint is not None or self.touching(self.held))

    def relative(self, obj: str):
        """The object's pose in the TCP frame."""
        tcp = self._link_state(self.scene.robot, arm.TCP_LINK, computeForwardKinematics=True)
        inv = self._invert(tcp[4], tcp[5])
        pos, orn = self._base_pose(self.scene.objects[obj])
        return self._multiply(inv[0], inv[1], pos, orn)

    def take(self, obj: str, squeeze_n: float) -> None:
        """The fingers have closed on `obj` (by friction), squeezing with `squeeze_n` newtons."""
        self.held, self._rel0, self.squeeze = obj, self.relative(obj), squeeze_n

    def lock(self) -> bool:
        """Hold the verified grasp by a fixed constraint at the object's pose in the fingers now,
        as strong as friction (2 contacts x mu x squeeze), and stop the fingers colliding with it.
        The fingers must then be held where they are (Motion.hold_fingers). False when nothing
        is held by friction (no object, or already constrained)."""
        if self.held is None or self.constraint is not None:
            return False
        body, robot = self.scene.objects[self.held], self.scene.robot
        pos, orn = self.relative(self.held)
        self.constraint = self.p.createConstraint(robot, arm.TCP_LINK, body, -1, self.p.JOINT_FIXED,
                                                  (0, 0, 0), pos, (0, 0, 0), orn)
        mu = scene.FRICTION_FINGER * scene.FRICTION_OBJECT
        self.p.changeConstraint(self.constraint, maxForce=2.0 * mu * self.squeeze)
        for f in arm.FINGERS:
            self.p.setCollisionFilterPair(robot, body, f, -1, 0)
        self.locked = True
        return True

    def watch(self) -> None:
        """Friction grasp monitor: if the held object shifts (> 5 mm) or turns (> 0.12 rad) in
        the fingers, friction has proved unstable, and a fixed constraint is made where the
        object is now, with both fingers still touching it (nothing is moved to make it)."""
        if self.held is None or self.constraint is not None or self._rel0 is None:
            return
        (p1, o1), (p0, o0) = self.relative(self.held), self._rel0
        turn = 2.0 * math.acos(min(1.0, abs(sum(a * b for a, b in zip(o0, o1)))))
        if (math.dist(p1, p0) < SLIP_SHIFT and turn < SLIP_TURN) or not self.touching(self.held):
            return
        self.constraint = self.p.createConstraint(
            self.scene.robot, arm.TCP_LINK, self.scene.objects[self.held], -1, self.p.JOINT_FIXED,
            (0, 0, 0), p1, (0, 0, 0), o1)
        self.p.changeConstraint(self.constraint, maxForce=FALLBACK_FORCE)
        self.friction_failures += 1

    def release(self) -> str | None:
        """Let go (the fingers are about to open): drop the constraint; returns what was held. A locked
        grasp's fingers stay out of contact with the object until `touch_again` (after they opened)."""
        if self.constraint is not None:
            self.p.removeConstraint(self.constraint)
            self.constraint = None
        held, self.held, self._rel0 = self.held, None, None
        return held

    def touch_again(self, obj: str) -> None:
        """After a locked grasp's release, once the fingers have opened: they collide with `obj` again."""
        if self.locked:
            for f in arm.FINGERS:
                self.p.setCollisionFilterPair(self.scene.robot, self.scene.objects[obj], f, -1, 1)
            self.locked = False
