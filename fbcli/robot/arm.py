"""The PA-10's numbers (pure data): joints, limits, link lengths, masses, gripper geometry.

Source of the kinematics: the published Mitsubishi PA10-7C data (standard DH,
d = 0.317, 0, 0.45, 0, 0.48, 0, 0.07 m; alpha = -90, +90, -90, +90, -90, +90, 0 deg),
as restated in issue 4: seven revolute joints S1, S2, S3, E1, E2, W1, W2 with axes
z, y, z, y, z, y, z at the zero pose (arm straight up), joint limits S1 +-177,
S2 +-94, S3 +-174, E1 +-137, E2 +-255, W1 +-165, W2 +-255 deg, velocity limits
1, 1, 2, 2, 6.28, 6.28, 6.28 rad/s, link masses 9.78 ... 0.24 kg.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint and the link it moves (a solid cylinder along the link's z)."""

    name: str
    axis: str            # "y" or "z", in the link frame at the zero pose
    offset: float        # m: this joint's origin above the previous joint's origin
    limit_deg: float     # symmetric position limit
    velocity: float      # rad/s
    mass: float          # kg of the link it moves
    radius: float        # m: the link's cylinder
    length: float        # m: the link's cylinder (from this joint to the next)

    @property
    def limit(self) -> float:
        return math.radians(self.limit_deg)


# offsets: S1 at the base; S2 0.317 above; S3 and E2 sit midway along the upper arm
# and forearm (their axes run along the link, so where they sit does not change the
# kinematics); S2->E1 = 0.20 + 0.25 = 0.45; E1->W1 = 0.24 + 0.24 = 0.48; W1->flange 0.07.
JOINTS: tuple[JointSpec, ...] = (
    JointSpec("S1", "z", 0.000, 177.0, 1.00, 9.78, 0.080, 0.317),
    JointSpec("S2", "y", 0.317, 94.0, 1.00, 8.41, 0.070, 0.200),
    JointSpec("S3", "z", 0.200, 174.0, 2.00, 3.52, 0.060, 0.250),
    JointSpec("E1", "y", 0.250, 137.0, 2.00, 4.31, 0.055, 0.240),
    JointSpec("E2", "z", 0.240, 255.0, 6.28, 3.45, 0.050, 0.240),
    JointSpec("W1", "y", 0.240, 165.0, 6.28, 1.46, 0.045, 0.035),
    JointSpec("W2", "z", 0.035, 255.0, 6.28, 0.24, 0.040, 0.035),
)
FLANGE_OFFSET = 0.035          # W2 -> flange, so W1 -> flange = 0.07 m
FLANGE_HEIGHT = 1.317          # base -> flange at the zero pose (0.317 + 0.45 + 0.48 + 0.07)

# Gripper (flange frame, z out of the flange): a palm box, two prismatic fingers
# closing along the palm's x, and the tool centre point (TCP) 1.5 cm above the fingertips.
PALM_SIZE = (0.10, 0.04, 0.03)
PALM_MASS = 0.30
FINGER_SIZE = (0.01, 0.02, 0.07)
FINGER_MASS = 0.05
FINGER_STROKE = 0.03           # m each; 0 = open (gap 0.06), STROKE = closed (gap 0)
FINGER_X0 = 0.035              # finger centre's |x| when open
OPEN_GAP = 2 * (FINGER_X0 - FINGER_SIZE[0] / 2)      # between the fingers' inner faces when open: 0.06 m
TCP_OFFSET = PALM_SIZE[2] + FINGER_SIZE[2] - 0.015   # flange -> TCP = 0.085 m
FINGERTIP_BELOW_TCP = 0.015

# Link indices in the loaded multibody (PyBullet numbers links as the joints above).
ARM = tuple(range(7))
FLANGE_JOINT = 7
FINGERS = (8, 9)
TCP_LINK = 10

LOWER = tuple(-j.limit for j in JOINTS)
UPPER = tuple(j.limit for j in JOINTS)
VELOCITY = tuple(j.velocity for j in JOINTS)
# Motor effort caps (N m) used by the position controller; generous, the trajectories bound speed.
EFFORT = (300.0, 300.0, 150.0, 150.0, 60.0, 60.0, 30.0)
