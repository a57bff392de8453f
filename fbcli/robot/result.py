"""What one executed step reports (pure)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class StepResult:
    """One step: its op (the instruction's text), success, simulated duration (s),
    TCP pose (x, y, z, qx, qy, qz, qw), the task object's position read back from the
    simulation (or None), the wrist sensor's peak force during a PRESS (N, else None),
    and an error message when not ok."""

    op: str
    ok: bool
    sim_time: float
    pose: tuple[float, ...]
    object_position: tuple[float, float, float] | None = None
    force: float | None = None
    error: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"op": self.op, "ok": self.ok, "sim_time": round(self.sim_time, 4),
                "pose": [round(v, 5) for v in self.pose],
                "object_position": None if self.object_position is None
                else [round(v, 5) for v in self.object_position],
                "force": None if self.force is None else round(self.force, 3), "error": self.error}
