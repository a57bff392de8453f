"""The simulated Mitsubishi PA-10: URDF, scene, low-level programs and their executor (PyBullet).

`Program` and `StepResult` are pure; `Robot` (which imports pybullet) loads on first use.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from fbcli.robot.program import Instruction, Op, Program, Target
from fbcli.robot.result import StepResult

if TYPE_CHECKING:
    from fbcli.robot.robot import Robot

__all__ = ["Robot", "Program", "Instruction", "Op", "Target", "StepResult"]


def __getattr__(name: str) -> Any:
    if name == "Robot":
        from fbcli.robot.robot import Robot    # lazy: Robot brings numpy's and PyBullet's start-up
        return Robot
    raise AttributeError(f"module 'fbcli.robot' has no attribute {name!r}")
