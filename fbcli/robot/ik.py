"""Inverse kinematics on a kinematic copy of the arm in its own BulletClient (nothing simulated).

PyBullet's null-space IK (joint limits, ranges, rest pose) is called repeatedly — call,
set the copy's joints to the answer, measure, repeat; within 1 cm, plain IK finishes
(the rest-pose pull otherwise stalls it at ~1 mm), lightly damped — until the TCP is within 1 mm
and 0.01 rad of the target; when stuck it restarts from random seeds of the injected
Generator. Solutions are clipped to the joint limits.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fbcli.robot import arm

POS_TOL = 1e-3          # m
ORN_TOL = 1e-2          # rad
# The plain (near) IK's damping of every joint: PyBullet's default (0.1) moves a joint a fifth of
# the way a step, so a waypoint 4 cm on took all 40 iterations to 0.05 mm; 0.01 takes ~5 to 0.001 mm.
NEAR_DAMPING = 0.01
# A comfortable elbow-up pose, the arm leaning toward the operator, gripper down.
REST = (0.0, 0.45, 0.0, 1.75, 0.0, 0.95, 0.0)


@dataclass(frozen=True)
class Solution:
    q: tuple[float, ...]
    pos_error: float
    orn_error: float


def orn_error(q1, q2) -> float:
    """Angle (rad) between two unit quaternions (x, y, z, w)."""
    d = abs(sum(a * b for a, b in zip(q1, q2)))
    return 2.0 * math.acos(min(1.0, d))


class Kinematics:
    """FK and iterated IK of the PA-10's TCP, on a copy of the arm in client `p`."""

    def __init__(self, p, body: int):
        self.p, self.body = p, body
        n = p.getNumJoints(body)
        self.dofs = [j for j in range(n) if p.getJointInfo(body, j)[2] != p.JOINT_FIXED]
        lo = list(arm.LOWER) + [0.0, 0.0]
        hi = list(arm.UPPER) + [arm.FINGER_STROKE] * 2
        self.lower, self.upper = lo, hi
        self.ranges = [h - l for l, h in zip(lo, hi)]
        self.rest = list(REST) + [0.0, 0.0]
        self._lo = np.array(arm.LOWER)
        self._hi = np.array(arm.UPPER)
        self._reset = p.resetJointStatesMultiDof       # bound once (see Motion.__init__)
        self._link_state = p.getLinkState
        self._ik = p.calculateInverseKinematics
        self._null_kw = {"lowerLimits": self.lower, "upperLimits": self.upper, "jointRanges": self.ranges,
                         "restPoses": self.rest, "maxNumIterations": 60, "residualThreshold": 1e-5}
        self._near_kw = {"maxNumIterations": 40, "residualThreshold": 1e-6,
                         "jointDamping": [NEAR_DAMPING] * len(self.lower)}
        self._at: list[float] | None = None            # the copy's joint angles now (None: unknown)

    def set(self, q) -> None:
        """Put the copy's arm joints at q (at rest)."""
        v = [float(x) for x in q]
        if v != self._at:
            self._reset(self.body, arm.ARM, [[x] for x in v])
            self._at = v

    def fk(self, q, link: int = arm.TCP_LINK) -> tuple[tuple[float, ...], tuple[float, ...]]:
        """World position and orientation of `link` (default the TCP) at joint angles q."""
        self.set(q)
        s = self._link_state(self.body, link, computeForwardKinematics=True)
        return s[4], s[5]

    def _refine(self, pos, orn, q0, iters: int, near: bool = False) -> Solution:
        q = np.clip(np.asarray(q0, dtype=float), self._lo, self._hi)
        best = None
        for _ in range(iters):
            self.set(q)
            if near:    # close: plain damped least squares, which the rest pose no longer biases
                sol = self._ik(self.body, arm.TCP_LINK, pos, orn, **self._near_kw)
            else:       # far: null-space IK keeps the joints inside their limits, near the rest pose
                sol = self._ik(self.body, arm.TCP_LINK, pos, orn, **self._null_kw)
            q = np.clip(np.array(sol[:7]), self._lo, self._hi)
            p_now, o_now = self.fk(q)
            e_pos = math.dist(p_now, pos)
            e_orn = orn_error(o_now, orn)
            if best is None or e_pos + 0.1 * e_orn < best.pos_error + 0.1 * best.orn_error:
                best = Solution(tuple(float(v) for v in q), e_pos, e_orn)
            if e_pos < POS_TOL and e_orn < ORN_TOL:
                break
            near = e_pos < 0.01 and e_orn < 0.05
        return best

    def solve(self, pos, orn, seed, rng: np.random.Generator | None = None,
              iters: int = 12, restarts: int = 8, warm: bool = False) -> Solution | None:
        """Joint angles putting the TCP at (pos, orn), near `seed`; None when unreachable.

        `warm`: the seed is a solution for a nearby target (a path's previous waypoint), so
        start with plain IK."""
        sol = self._refine(pos, orn, seed, iters, near=warm)
        if sol.pos_error < POS_TOL and sol.orn_error < ORN_TOL:
            return sol
        starts = [REST]
        if rng is not None:
            starts += [tuple(rng.uniform(self._lo * 0.8, self._hi * 0.8)) for _ in range(restarts)]
        for start in starts:
            sol = self._refine(pos, orn, start, iters)
            if sol.pos_error < POS_TOL and sol.orn_error < ORN_TOL:
                return sol
        return None
