"""Where a turn's time goes: cProfile of each kind of turn, split into parse, resolve, learning
update, SQLite, IK, physics steps, the rest of the robot's Python, and JSON.

Run: .venv/bin/python bench/profile_turns.py [--cycles 6] [--warm-parser]
     valgrind --tool=callgrind --callgrind-out-file=/tmp/cg/turn.%p \
         .venv/bin/python bench/profile_turns.py --callgrind /tmp/cg --cycles 2
         (instruction counts per kind of turn, which the machine's load does not change:
         each turn is bracketed by CALLGRIND_ZERO_STATS / CALLGRIND_DUMP_STATS_AT(kind), from
         a two-line C helper compiled with `cc` at start; the script then sums the dumps)

In-process (a Session on a temporary SQLite file, Robot(seed=1)); each turn is `Session.handle`
plus `json.dumps(turn.to_json())`, as `fbcli --json` does. The first cycle warms up (imports,
scene, caches) and is not counted.
"""
from __future__ import annotations

import argparse
import cProfile
import json
import os
import pstats
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.append(str(Path(__file__).resolve().parent))   # bench/turns.py (after the package: bench/taskdb.py)

from turns import KINDS, script  # noqa: E402

# (category, how to measure it from the pstats of the turns):
#   ("cum", file part, function) inclusive time of that function;
#   ("tot", name part) self time of a builtin (the C of PyBullet, sqlite3)
PARTS = [
    ("parse", [("cum", "fbcli/language/parser.py", "parse")]),
    ("learning update", [("cum", "fbcli/params/feedback.py", "position_feedback"),
                         ("cum", "fbcli/params/feedback.py", "accuracy_feedback"),
                         ("cum", "fbcli/params/feedback.py", "approve"),
                         ("cum", "fbcli/dialogue.py", "_plan")]),
    ("SQLite", [("cum", "taskdb/db.py", "*")]),
    ("IK", [("cum", "fbcli/robot/ik.py", "solve")]),
    ("physics steps", [("cum", "bench/profile_turns.py", "physics_step")]),
    ("JSON", [("cum", "fbcli/turn.py", "to_json"), ("cum", "json/__init__.py", "dumps")]),
]
ROBOT = [("fbcli/robot/robot.py", n) for n in ("start", "finish", "move_held", "check_place", "set_values", "room")]


def _session(tmp: str):
    import numpy as np

    from fbcli.dialogue import Session
    from fbcli.robot import Robot
    from taskdb import TaskDB, load_library
    db = TaskDB.open(os.path.join(tmp, "bench.sqlite3"))

    def robot():
        r = Robot(seed=1)
        step = r.motion._stepsim          # a partial of a builtin: invisible to cProfile, so wrap it

        def physics_step():
            step()
        r.motion._stepsim = physics_step
        return r
    return Session(db=db, library=load_library(), rng=np.random.default_rng(1),
                   robot_factory=robot, user="bench")


def _cum(st: dict, file_part: str, func: str, top_only: bool = True) -> float:
    """Inclusive time of the function(s); with func "*", of every function of that file that
    is not called from that same file (so nothing counts twice)."""
    total = 0.0
    for (fn, _, name), (_, _, _, ct, callers) in st.items():
        if file_part not in fn.replace(os.sep, "/") or (func != "*" and name != func):
            continue
        if func == "*":
            outside = {c: v for c, v in callers.items() if file_part not in c[0].replace(os.sep, "/")}
            total += sum(v[3] for v in outside.values())
        else:
            total += ct
    return total


def _tot(st: dict, name_part: str) -> float:
    return sum(v[2] for (fn, _, name), v in st.items() if name_part in name)


def split(prof: cProfile.Profile, total: float) -> dict[str, float]:
    st = pstats.Stats(prof).stats
    out = {}
    for cat, rules in PARTS:
        out[cat] = sum(_cum(st, r[1], r[2]) if r[0] == "cum" else _tot(st, r[1]) for r in rules)
    robot = sum(_cum(st, f, n) for f, n in ROBOT)
    out["robot, other Python"] = max(0.0, robot - out["IK"] - out["physics steps"])
    out["resolve and the rest"] = max(0.0, total - sum(out.values()))
    return out


_HELPER = """#include <valgrind/callgrind.h>
void cg_zero(void) { CALLGRIND_ZERO_STATS; }
void cg_dump(const char *label) { CALLGRIND_DUMP_STATS_AT(label); }
"""


def _callgrind_requests(tmp: str):
    """(zero, dump) client requests of callgrind via ctypes (no-ops outside valgrind)."""
    import ctypes
    import subprocess
    src, lib = os.path.join(tmp, "cg.c"), os.path.join(tmp, "libcg.so")
    with open(src, "w") as f:
        f.write(_HELPER)
    subprocess.run(["cc", "-shared", "-fPIC", "-O1", "-o", lib, src], check=True)
    h = ctypes.CDLL(lib)
    h.cg_dump.argtypes = [ctypes.c_char_p]
    return h.cg_zero, lambda label: h.cg_dump(label.encode())


def callgrind_totals(out_dir: str) -> dict[str, list[int]]:
    """Instructions of each dumped turn, by kind, from the callgrind dump files in out_dir."""
    found: dict[str, list[int]] = {}
    for name in sorted(os.listdir(out_dir)):
        label = total = None
        with open(os.path.join(out_dir, name), errors="replace") as f:
            for line in f:
                if line.startswith("desc: Trigger: Client Request: "):
                    label = line.split(": ", 3)[3].strip()
                elif line.startswith(("summary:", "totals:")):
                    total = int(line.split()[1])
        if label in KINDS and total is not None:
            found.setdefault(label, []).append(total)
    return found


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cycles", type=int, default=6)
    ap.add_argument("--callgrind", metavar="DIR", default=None,
                    help="run under callgrind writing dumps to DIR; count instructions per turn instead of timing")
    ap.add_argument("--totals", metavar="DIR", default=None, help="print the counts of an earlier --callgrind run")
    ap.add_argument("--warm-parser", action="store_true",
                    help="first warm the parser on fbcli/warmup.py's COMMON, as the REPL does in the background "
                         "(else a sentence's first use of a lexer state compiles its scanner in that turn)")
    a = ap.parse_args()
    if a.totals:
        return _print_counts(callgrind_totals(a.totals))
    tmp = tempfile.mkdtemp()
    zero = dump = None
    if a.callgrind:
        zero, dump = _callgrind_requests(tmp)
    s = _session(tmp)
    if a.warm_parser:
        from fbcli.warmup import COMMON
        s.parser.warm(COMMON)
    lines = script(a.cycles + 1)
    per_cycle = len(lines) // (a.cycles + 1)
    profs = {k: cProfile.Profile() for k in KINDS}
    times: dict[str, list[float]] = {k: [] for k in KINDS}
    for i, (kind, line) in enumerate(lines):
        counted = i >= per_cycle
        prof = profs[kind] if counted and zero is None else None
        if counted and zero is not None:
            zero()
        t = time.perf_counter()
        if prof is not None:
            prof.enable()
        turn = s.handle(line)
        json.dumps(turn.to_json(), ensure_ascii=False)
        if prof is not None:
            prof.disable()
        dt = time.perf_counter() - t
        if counted and dump is not None:
            dump(kind)
        if not turn.ok:
            raise SystemExit(f"turn failed: {line!r}: {turn.message}")
        if counted:
            times[kind].append(dt)
    s.close()
    s.db.close()
    if a.callgrind:
        return _print_counts(callgrind_totals(a.callgrind))
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {a.cycles} cycles after one warm-up; "
          f"ms per turn, cProfile on (it adds ~20-40 % to Python-heavy parts)")
    cats = [c for c, _ in PARTS] + ["robot, other Python", "resolve and the rest"]
    print("| turn | n | p50 ms | " + " | ".join(cats) + " |")
    print("|---|---|---|" + "---|" * len(cats))
    for k in KINDS:
        n = len(times[k])
        sp = split(profs[k], sum(times[k]))
        print(f"| {k} | {n} | {1e3 * statistics.median(times[k]):.1f} | "
              + " | ".join(f"{1e3 * sp[c] / n:.2f}" for c in cats) + " |")


def _print_counts(found: dict[str, list[int]]) -> None:
    print("| turn | n | instructions, median (M) | min | max |")
    print("|---|---|---|---|---|")
    for k in KINDS:
        xs = found.get(k, [])
        if xs:
            print(f"| {k} | {len(xs)} | {statistics.median(xs) / 1e6:.1f} | {min(xs) / 1e6:.1f} | {max(xs) / 1e6:.1f} |")


if __name__ == "__main__":
    main()
