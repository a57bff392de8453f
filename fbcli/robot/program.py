"""The robot's low-level programs: the one parser lives in fbcli/program.py (the task library uses it too)."""
from fbcli.program import Arg, Instruction, Op, Program, Target

__all__ = ["Arg", "Instruction", "Op", "Program", "Target"]
