"""Tools lying untouched are frozen as static bodies, and thawed before anything can touch them.

PyBullet keeps running the narrowphase of a sleeping tool against the table at every step
(~10 000 instructions a tool, of an idle step's ~400 000); a static body pairs with nothing
static. A frozen tool has mass 0 (PyBullet makes it a fixed base; its pose is kept); thawing
gives back its mass (and so its inertia, computed again from its shape) and wakes it. Every
few steps `guard` thaws a frozen tool within MARGIN of the gripper, of the held object or of a
tool that moves, and freezes a tool that has been still on two checks running and is near none
of them. The arm's own approach to grasp a tool thaws it too (`thaw`).
"""
from __future__ import annotations

import math

import numpy as np

from fbcli.robot import arm, scene

MARGIN = 0.04                  # m around the gripper / a moving object's box
CLEAR = 0.02                   # m: a move is clear when its sweep keeps this far from every other body
STILL_LINEAR, STILL_ANGULAR = 5e-3, 0.1   # m/s, rad/s: a resting box in PyBullet reads up to ~0.03 rad/s
GRIPPER_LINKS = (arm.FLANGE_JOINT, *arm.FINGERS)   # the palm (on the flange link) and the fingers


class RestingTools:
    """Which of one scene's tools are frozen (static) while they rest, and the clearance of a move
    from them and the static bodies (`clear_along`, for the coarse physics)."""

    def __init__(self, p, sc: scene.Scene):
        self.p, self.scene = p, sc
        self.mass = {n: p.getDynamicsInfo(b, -1)[0] for n, b in sc.objects.items()}
        self.frozen: set[str] = set()
        self._still: dict[str, int] = {}
        self._names = {b: n for n, b in sc.objects.items()}
        # called every few steps: bound once (see Motion.__init__)
        self._aabb = p.getAABB
        self._overlapping = p.getOverlappingObjects
        self._velocity = p.getBaseVelocity
        self._change = p.changeDynamics

    def freeze(self, name: str) -> None:
        """Make `name` a static body where it lies (a no-op when it is frozen already)."""
        if name not in self.frozen:
            self.p.resetBaseVelocity(self.scene.objects[name], (0, 0, 0), (0, 0, 0))   # (else it drifts on)
            self._change(self.scene.objects[name], -1, mass=0.0)    # (asleep, too: else it still pairs)
            self._change(self.scene.objects[name], -1, activationState=self.p.ACTIVATION_STATE_SLEEP)
            self.frozen.add(name)

    def thaw(self, name: str | None) -> None:
        """Make `name` a dynamic body again (a no-op when it is not frozen)."""
        if name in self.frozen:
            self._change(self.scene.objects[name], -1, mass=self.mass[name],
                         activationState=self.p.ACTIVATION_STATE_WAKE_UP)
            self.frozen.discard(name)
            self._still[name] = 0

    def _is_still(self, body: int) -> bool:
        lin, ang = self._velocity(body)
        return math.hypot(*lin) < STILL_LINEAR and math.hypot(*ang) < STILL_ANGULAR

    def guard(self, held: str | None) -> None:
        """Thaw what may be touched before the next check; freeze what is still and untouched."""
        robot, objects, frozen = self.scene.robot, self.scene.objects, self.frozen
        boxes = [self._aabb(robot, link) for link in GRIPPER_LINKS]
        moving = []
        for name, body in objects.items():
            if name in frozen:
                continue
            if name != held and self._is_still(body):
                self._still[name] = self._still.get(name, 0) + 1
            else:
                self._still[name] = 0
                moving.append(name)
                boxes.append(self._aabb(body))
        near = set()
        names = self._names
        for lo, hi in _clusters(boxes):
            found = self._overlapping([a - MARGIN for a in lo], [a + MARGIN for a in hi]) or ()
            near.update([names[b] for b, _ in found if b in names])
        for name in objects:            # in the scene's order, not a set's (which varies with the
            if name in near and name in frozen:     # string hash seed, and so would the simulation)
                self.thaw(name)
        for name in objects:
            if name not in frozen and name not in near and self._still.get(name, 0) >= 2:
                self.freeze(name)

    def clear_along(self, held: str | None, shifts) -> list[bool]:
        """For each of `shifts` (TCP displacements from now, one per point of a move): do the
        gripper and `held`, shifted by it, keep CLEAR from every other tool and every static body
        (table, shelf, box, pedestal)? All False while another tool is moving. Where the gripper
        cannot touch anything it may be simulated coarsely (motion.py)."""
        robot, objects = self.scene.robot, self.scene.objects
        boxes = [self._aabb(robot, link) for link in GRIPPER_LINKS]
        if held is not None:
            boxes.append(self._aabb(objects[held]))
        others = []
        for name, body in objects.items():
            if name == held:
                continue
            if name not in self.frozen and not self._is_still(body):
                return [False] * len(shifts)
            others.append(self._aabb(body))
        others += [self._aabb(b) for b in self.scene.statics]
        lo = np.min([b[0] for b in boxes], axis=0) - CLEAR          # the gripper's box now, grown
        hi = np.max([b[1] for b in boxes], axis=0) + CLEAR
        o_lo, o_hi = np.array([b[0] for b in others]), np.array([b[1] for b in others])
        d = np.asarray(shifts, float)[:, None, :]                   # (point, other body, axis)
        touch = np.all((o_lo < hi + d) & (o_hi > lo + d), axis=2)
        return (~touch.any(axis=1)).tolist()


def _clusters(boxes):
    """The boxes merged into one bounding box when they lie within 0.3 m of each other (one
    query for the gripper and what it holds), else as they are."""
    lo = [min(v) for v in zip(*(b[0] for b in boxes))]
    hi = [max(v) for v in zip(*(b[1] for b in boxes))]
    if max(h - l for l, h in zip(lo, hi)) < 0.3:
        return [(lo, hi)]
    return boxes
