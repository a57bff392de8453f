"""One scripted conversation, each turn labelled by its kind, shared by bench/session.py's runs.

A cycle: a command (grasp and carry to the table's middle, held in the feedback window), held
position corrections (the held tool moves now), a speed correction, OK (let go and depart), a
position correction after let go (re-grasp where it lies and carry), OK again.
"""
from __future__ import annotations

KINDS = ("command", "held position correction", "speed correction", "OK (release and depart)",
         "correction after release (re-grasp)")

HELD = ["a little more to the left", "a bit more to the right", "further", "a little closer",
        "slightly higher", "a bit lower"]
SPEED = ["more slowly", "not so slowly"]


def cycle(i: int) -> list[tuple[str, str]]:
    """The (kind, line) pairs of cycle i (the corrections vary with i)."""
    held = [HELD[(i + k) % len(HELD)] for k in range(4)]
    return ([("command", "put the cube in the middle of the table")]
            + [("held position correction", h) for h in held]
            + [("speed correction", SPEED[i % 2])]
            + [("OK (release and depart)", "OK")]
            + [("correction after release (re-grasp)", ("a little more to the left", "a little more to the right")[i % 2])]
            + [("OK (release and depart)", "OK")])


def script(n_cycles: int) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    for i in range(n_cycles):
        out += cycle(i)
    return out
