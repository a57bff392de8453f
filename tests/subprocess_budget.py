"""Waiting on a subprocess without a wall-clock deadline (tests/test_voice_cli.py).

A wait fails only when the awaited process and its descendants have spent `cpu_s` seconds of CPU
without the condition being met (a loop), or when all of them have sat asleep, using no CPU, for
`idle_s` seconds (a deadlock). Neither depends on how loaded the machine is: a process starved of
a core is runnable, not asleep, and uses no CPU time while it waits for one.
"""
from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Callable

CPU_S = 300.0     # CPU seconds of the process tree (fbcli starts and decodes an utterance in ~2-5)
IDLE_S = 60.0     # the whole tree asleep this long with no CPU used: nothing will happen
TICK = os.sysconf("SC_CLK_TCK")


def _stats() -> dict[int, tuple[int, str, float]]:
    """{pid: (parent pid, state, CPU seconds)} of every process readable in /proc."""
    out = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            text = (d / "stat").read_text()
        except OSError:
            continue
        f = text[text.rindex(")") + 2:].split()     # after "pid (comm) ": state ppid ... utime stime
        out[int(d.name)] = (int(f[1]), f[0], (int(f[11]) + int(f[12])) / TICK)
    return out


def tree(pid: int) -> tuple[float, bool]:
    """(CPU seconds used by `pid` and its descendants, whether any of them is runnable or in I/O)."""
    stats = _stats()
    kids: dict[int, list[int]] = {}
    for p, (pp, _, _) in stats.items():
        kids.setdefault(pp, []).append(p)
    cpu, busy, todo = 0.0, False, [pid]
    while todo:
        p = todo.pop()
        if p in stats:
            cpu += stats[p][2]
            busy |= stats[p][1] in ("R", "D")
            todo.extend(kids.get(p, []))
    return cpu, busy


class Budget:
    """What a wait on process `pid` may cost before it fails (see the module's docstring)."""

    def __init__(self, pid: int, cpu_s: float = CPU_S, idle_s: float = IDLE_S):
        self.pid, self.cpu_s, self.idle_s = pid, cpu_s, idle_s
        self.start_cpu, _ = tree(pid)
        self._last_cpu, self._idle_since = self.start_cpu, None

    def exceeded(self) -> str | None:
        """Why the wait should give up, or None."""
        cpu, busy = tree(self.pid)
        if cpu - self.start_cpu > self.cpu_s:
            return f"used {cpu - self.start_cpu:.0f} s of CPU"
        if busy or cpu > self._last_cpu:
            self._idle_since = None
        elif self._idle_since is None:
            self._idle_since = time.monotonic()
        elif time.monotonic() - self._idle_since > self.idle_s:
            return f"asleep for {self.idle_s:.0f} s with nothing to do"
        self._last_cpu = cpu
        return None


def wait_until(cond: Callable[[], bool], pid: int, what: str, alive: Callable[[], bool] = lambda: True,
               output: Callable[[], str] = lambda: "") -> None:
    """Poll `cond` until it holds; AssertionError when the process ends first (`alive`) or the
    budget of process `pid` is spent."""
    budget = Budget(pid)
    while not cond():
        assert alive() or cond(), f"the process exited waiting for {what}: {output()}"
        why = budget.exceeded()
        assert why is None, f"gave up waiting for {what}: the process {why}: {output()}"
        time.sleep(0.05)
