"""RobotPort: exactly what the Session asks of a robot (the PyBullet `Robot` and the tests'
kinematic `FakeRobot` both honour it). Static scene data (place extents) is read from
fbcli.robot.layout, not from a robot, so planning needs no simulator."""
from __future__ import annotations

from typing import Mapping, Protocol, runtime_checkable

from fbcli.robot.control import Control
from fbcli.robot.program import Program
from fbcli.robot.result import StepResult
from fbcli.robot.room import Room


@runtime_checkable
class RobotPort(Protocol):
    """The executor of low-level programs, seen from the dialogue (docs/interfaces.md)."""

    @property
    def waiting(self) -> bool:
        """In the feedback window: stopped at the program's WAIT."""

    @property
    def held(self) -> str | None:
        """The object in the gripper now, else None (a program that begins by taking it carries it on)."""

    @property
    def control(self) -> Control:
        """In-flight control of the motion in progress (the Session reads `in_flight`)."""

    def start(self, program: Program, task_args: Mapping, values: Mapping[str, float]) -> list[StepResult]:
        """Run `program` until its WAIT or its end: the object held carried on when the program begins by
        taking it, else a pending feedback window finished first and what is still held put back."""

    def finish(self) -> list[StepResult]:
        """The steps after WAIT (let go, move away); nothing when not waiting."""

    def move_held(self, values: Mapping[str, float]) -> list[StepResult]:
        """Carry the object to new place values: now if held, else grasp it again and carry it."""

    def set_values(self, values: Mapping[str, float]) -> None:
        """Speed / force for the steps that follow (and the move in progress)."""

    def check_place(self, place: str, values: Mapping[str, float]) -> None:
        """Raise RobotError if the object could not be let go at these place values; moves nothing."""

    def check_grasp(self, obj: str) -> None:
        """Raise RobotError if the arm could not reach `obj` where it lies to grasp it; moves nothing."""

    def room(self, place: str, obj: str) -> Room:
        """Where at `place` `obj` could be let go without touching what lies there (room.py); moves nothing."""

    def object_position(self, obj: str) -> tuple[float, float, float]:
        """Where `obj`'s frame is now (world metres)."""

    def halt(self) -> None:
        """Stop the arm within one control period; the rest of the program is cancelled."""

    def close(self) -> None:
        """Release the simulator."""
