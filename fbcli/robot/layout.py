"""The scene's layout (pure data, world frame, metres).

World frame (docs/architecture.md): x = the operator's left -> right, y = near -> far from
the operator, z up; the floor is z = 0. The operator stands at y < -0.3 facing the
table; the arm stands behind the table's middle, across from the operator.
"""
from __future__ import annotations

from dataclasses import dataclass

from fbcli.errors import RobotError

TABLE_TOP = 0.72                              # z of the work table's surface
TABLE_X = (-0.50, 0.50)                       # 1.0 m along x
TABLE_Y = (-0.30, 0.30)                       # 0.6 m along y
ROBOT_BASE = (0.0, 0.50, TABLE_TOP)           # on a pedestal 0.2 m behind the table's far edge
ROBOT_YAW = -1.5707963267948966               # the arm's forward (+x of its base) faces the operator (-y)


@dataclass(frozen=True)
class Place:
    """A destination: its support surface height and the usable extent place.* maps onto.

    x, y: world metres; z: the let-go height above `surface` (metres).
    `support` is the footprint (x, y) the object can rest on (for the reachability check).
    `hand_over`: the object is held out in the air there; let go, it drops onto `surface` below
    (the table), so the room looked for is that surface's (fbcli/robot/room.py).
    """

    name: str
    surface: float
    x: tuple[float, float]
    y: tuple[float, float]
    z: tuple[float, float]
    support: tuple[tuple[float, float], tuple[float, float]]
    hand_over: bool = False

    def extent(self) -> dict[str, tuple[float, float]]:
        return {"x": self.x, "y": self.y, "z": self.z}

    def at(self, values) -> tuple[float, float, float]:
        """World x, y and the height z above the surface that place.x/y/z in `values` give
        (the middle of the extent, and the lowest height, for a value not given)."""
        return (float(values.get("place.x", (self.x[0] + self.x[1]) / 2)),
                float(values.get("place.y", (self.y[0] + self.y[1]) / 2)), float(values.get("place.z", self.z[0])))


SHELF_TOP = TABLE_TOP + 0.20
SHELF_X = (0.54, 0.82)
SHELF_Y = (0.10, 0.50)
BOX_X = (-0.86, -0.54)                        # inside of the walls
BOX_Y = (0.12, 0.52)
BOX_FLOOR = TABLE_TOP + 0.01
BOX_WALL = 0.07                               # wall height above the box floor

PLACES: dict[str, Place] = {
    # the usable extent starts right of the tool rack at the table's left end
    "table": Place("table", TABLE_TOP, (-0.10, 0.40), (-0.15, 0.10), (0.005, 0.10), (TABLE_X, TABLE_Y)),
    "shelf": Place("shelf", SHELF_TOP, (0.60, 0.76), (0.24, 0.36), (0.005, 0.10), (SHELF_X, SHELF_Y)),
    "box": Place("box", BOX_FLOOR, (-0.77, -0.63), (0.26, 0.34), (0.005, 0.10), (BOX_X, BOX_Y)),
    # the hand-over zone for `give`: over the table's near edge, in the air
    "operator": Place("operator", TABLE_TOP, (-0.15, 0.15), (-0.24, -0.18), (0.10, 0.25), (TABLE_X, TABLE_Y),
                      hand_over=True),
}


def place(name) -> Place:
    """The destination called `name`; RobotError (both languages) for one the scene does not have."""
    try:
        return PLACES[name]
    except KeyError:
        raise RobotError(f"unknown place {name!r} (known: {', '.join(PLACES)})",
                         f"lugar desconocido {name!r} (conocidos: {', '.join(PLACES)})") from None


@dataclass(frozen=True)
class Part:
    """A box of an object, centred at `offset` from the object's frame (its centre of mass)."""

    size: tuple[float, float, float]
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ObjectSpec:
    """A tool: boxes (long side along y, the gripper closes across x), mass, start position."""

    name: str
    parts: tuple[Part, ...]
    mass: float
    start: tuple[float, float]                # x, y of its frame on the table

    @property
    def height(self) -> float:
        return max(p.size[2] for p in self.parts)

    @property
    def width(self) -> float:
        return self.parts[0].size[0]


# Realistic sizes and masses, simplified to boxes; they lie in a rack at the table's left end.
OBJECTS: dict[str, ObjectSpec] = {o.name: o for o in (
    ObjectSpec("screwdriver", (Part((0.026, 0.20, 0.026)),), 0.10, (-0.45, 0.02)),
    ObjectSpec("wrench", (Part((0.030, 0.20, 0.012)),), 0.15, (-0.38, 0.02)),
    ObjectSpec("pliers", (Part((0.036, 0.18, 0.016)),), 0.20, (-0.31, 0.02)),
    ObjectSpec("cube", (Part((0.040, 0.040, 0.040)),), 0.17, (-0.30, 0.22)),     # aluminium
    # handle 0.25 m with a 0.10 m wide head at its near end; frame at the centre of mass
    ObjectSpec("hammer", (Part((0.030, 0.25, 0.028), (0.0, 0.045, 0.0)),
                          Part((0.100, 0.032, 0.028), (0.0, -0.096, 0.0))), 0.45, (-0.20, -0.02)),
)}

BUTTON_XY = (0.40, 0.22)                      # on the table, right of the usable extent's far side
BUTTON_HOUSING = (0.06, 0.03)                 # radius, height (static)
BUTTON_CAP = (0.05, 0.035)                    # radius, height (sprung, on a prismatic joint; stands 3.5 cm proud)
BUTTON_TRAVEL = 0.025                         # m the cap can be pushed down
BUTTON_STIFFNESS = 2000.0                     # N/m of its spring
SCENE_ITEMS = ("button",)

# Motion clearances
TRAVEL_Z = TABLE_TOP + 0.30                   # lowest TCP height for travelling between places
APPROACH_CLEARANCE = 0.08                     # come down the last 8 cm vertically
GRASP_TCP_HEIGHT = 0.019                      # TCP above the surface when grasping (fingertips 4 mm up)
HOME_TCP = (0.0, 0.15, TABLE_TOP + 0.40)      # rest pose: above the table's middle
