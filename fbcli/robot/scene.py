"""Build the scene of layout.py in a BulletClient: floor, table, shelf, box, tools, button, arm."""
from __future__ import annotations

import importlib.resources
from dataclasses import dataclass

from fbcli.robot import arm, layout

FRICTION_FINGER = 1.5
FRICTION_OBJECT = 1.0
FRICTION_SURFACE = 0.8


@dataclass(frozen=True)
class Scene:
    """Body ids of one built scene."""

    robot: int
    objects: dict[str, int]
    button: int
    statics: tuple[int, ...]


def urdf_path() -> str:
    """Path of the committed PA-10 URDF inside the installed package."""
    return str(importlib.resources.files("fbcli.robot").joinpath("data/pa10.urdf"))


def _box(p, half, pos, rgba, mass=0.0) -> int:
    """A box body of half extents `half` centred at `pos` (static when `mass` is 0)."""
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba)
    body = p.createMultiBody(baseMass=mass, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                             basePosition=pos)
    p.changeDynamics(body, -1, lateralFriction=FRICTION_SURFACE, restitution=0.0)
    return body


def _span(lo_hi_x, lo_hi_y, z0, z1):
    """The half extents and the centre of the box spanning x, y and z0..z1 (for `_box`)."""
    (x0, x1), (y0, y1) = lo_hi_x, lo_hi_y
    return [(x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2], [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]


def load_arm(p, fixed_pose: bool = True) -> int:
    """Load the PA-10 at the layout's base pose (fixed base)."""
    orn = p.getQuaternionFromEuler((0.0, 0.0, layout.ROBOT_YAW))
    return p.loadURDF(urdf_path(), basePosition=layout.ROBOT_BASE, baseOrientation=orn,
                      useFixedBase=fixed_pose, flags=p.URDF_USE_INERTIA_FROM_FILE)


def build(p) -> Scene:
    """Create every body of the scene in client `p` (world frame of layout.py)."""
    statics = []
    # the floor: a slab, not an infinite plane (whose AABB would pair with every link)
    statics.append(_box(p, [3.0, 3.0, 0.05], [0.0, 0.0, -0.05], (0.5, 0.5, 0.5, 1)))
    t = layout.TABLE_TOP
    half, pos = _span(layout.TABLE_X, layout.TABLE_Y, t - 0.04, t)
    statics.append(_box(p, half, pos, (0.72, 0.55, 0.38, 1)))
    bx, by, _ = layout.ROBOT_BASE
    half, pos = _span((bx - 0.12, bx + 0.12), (by - 0.12, by + 0.12), 0.0, t - 0.025)
    statics.append(_box(p, half, pos, (0.3, 0.3, 0.3, 1)))
    half, pos = _span(layout.SHELF_X, layout.SHELF_Y, 0.0, layout.SHELF_TOP)
    statics.append(_box(p, half, pos, (0.55, 0.40, 0.30, 1)))
    (x0, x1), (y0, y1), w = layout.BOX_X, layout.BOX_Y, 0.01
    half, pos = _span((x0 - w, x1 + w), (y0 - w, y1 + w), 0.0, layout.BOX_FLOOR)
    statics.append(_box(p, half, pos, (0.45, 0.30, 0.2, 1)))
    top = layout.BOX_FLOOR + layout.BOX_WALL
    for wx, wy in (((x0 - w, x0), (y0 - w, y1 + w)), ((x1, x1 + w), (y0 - w, y1 + w)),
                   ((x0, x1), (y0 - w, y0)), ((x0, x1), (y1, y1 + w))):
        half, pos = _span(wx, wy, layout.BOX_FLOOR, top)
        statics.append(_box(p, half, pos, (0.6, 0.45, 0.3, 1)))
    objects = {name: _object(p, spec) for name, spec in layout.OBJECTS.items()}
    button = _button(p)
    robot = load_arm(p)
    for link in arm.FINGERS:
        p.changeDynamics(robot, link, lateralFriction=FRICTION_FINGER, spinningFriction=0.01)
    p.enableJointForceTorqueSensor(robot, arm.FLANGE_JOINT, True)
    return Scene(robot, objects, button, tuple(statics))


def _object(p, spec: layout.ObjectSpec) -> int:
    """A tool's body (its boxes, one compound shape) at its rack position, asleep."""
    halves = [[s / 2 for s in part.size] for part in spec.parts]
    offsets = [list(part.offset) for part in spec.parts]
    if len(spec.parts) == 1:
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=halves[0])
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=halves[0], rgbaColor=(0.8, 0.2, 0.1, 1))
    else:
        n = len(halves)
        col = p.createCollisionShapeArray([p.GEOM_BOX] * n, halfExtents=halves, collisionFramePositions=offsets)
        vis = p.createVisualShapeArray([p.GEOM_BOX] * n, halfExtents=halves, visualFramePositions=offsets,
                                       rgbaColors=[(0.8, 0.2, 0.1, 1)] * n)
    x, y = spec.start
    body = p.createMultiBody(baseMass=spec.mass, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                             basePosition=(x, y, layout.TABLE_TOP + spec.height / 2))
    p.changeDynamics(body, -1, lateralFriction=FRICTION_OBJECT, spinningFriction=0.005,
                     rollingFriction=0.0005, restitution=0.0, linearDamping=0.04, angularDamping=0.04,
                     activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING)
    p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_SLEEP)   # it starts at rest
    return body


def _button(p) -> int:
    """The button: a static housing and a cap on a prismatic joint (its spring: Motion.press)."""
    (hr, hh), (cr, ch) = layout.BUTTON_HOUSING, layout.BUTTON_CAP
    x, y = layout.BUTTON_XY
    base_col = p.createCollisionShape(p.GEOM_CYLINDER, radius=hr, height=hh)
    base_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=hr, length=hh, rgbaColor=(0.2, 0.2, 0.2, 1))
    cap_col = p.createCollisionShape(p.GEOM_CYLINDER, radius=cr, height=ch)
    cap_vis = p.createVisualShape(p.GEOM_CYLINDER, radius=cr, length=ch, rgbaColor=(0.85, 0.1, 0.1, 1))
    body = p.createMultiBody(
        baseMass=0, baseCollisionShapeIndex=base_col, baseVisualShapeIndex=base_vis,
        basePosition=(x, y, layout.TABLE_TOP + hh / 2),
        linkMasses=[0.05], linkCollisionShapeIndices=[cap_col], linkVisualShapeIndices=[cap_vis],
        linkPositions=[(0, 0, hh / 2 + ch / 2)], linkOrientations=[(0, 0, 0, 1)],
        linkInertialFramePositions=[(0, 0, 0)], linkInertialFrameOrientations=[(0, 0, 0, 1)],
        linkParentIndices=[0], linkJointTypes=[p.JOINT_PRISMATIC], linkJointAxis=[(0, 0, 1)])
    p.changeDynamics(body, 0, lateralFriction=FRICTION_SURFACE, restitution=0.0)
    p.setJointMotorControl2(body, 0, p.POSITION_CONTROL, targetPosition=0.0, force=500.0)
    p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING)
    return body
