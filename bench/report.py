"""Report benchmark: `fbcli report` over a log of 100 000 events (reading, executions, summaries,
and each of the three renderers), the median of a few runs.

    python bench/report.py [--events 100000] [--repeat 3]

The log is written once through TaskDB.record/undo/reset, one transaction per feedback as a
session writes it, each execution under its own sessions row: 4 users, 3 task keys each, runs
of 0-5 corrections on 1-3 parameters ending with OK, an undo in every 10th run and a reset every
97th; user3 teaches with the paper's rules, the others with the adaptive ones (compared too).
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fbcli.params import Triangular  # noqa: E402
from fbcli.report import build, render_html, render_text  # noqa: E402
from taskdb import TaskDB, args_key  # noqa: E402

PARAMS = ("place.x", "place.y", "speed")
KEYS = [args_key("cube", "table", r) for r in ("middle", "left_end", "far_end")]


def model(c: float, s: float) -> dict:
    return Triangular(c, s, s).to_dict()


def write_log(path: str, events: int) -> int:
    """A log of about `events` events; the number of runs written."""
    db = TaskDB.open(path)
    runs = 0
    while db.event_count() < events:
        user, akey = f"user{runs % 4}", KEYS[(runs // 4) % len(KEYS)]
        n = (runs * 7) % 6
        values = {p: 0.2 + 0.6 * ((runs * 31 + i * 17) % 100) / 100 for i, p in enumerate(PARAMS)}
        rules = "paper" if user == "user3" else "adaptive"
        sid = db.start_session(user, {"rules": rules, "family": "fuzzy"})   # one row per execution, as Session
        for k in range(n):
            p = PARAMS[(runs + k) % len(PARAMS)]
            v = values[p]
            values[p] = v - 0.01
            db.record(user, "store", akey, p, "position", "a little more to the left", None, v, v - 0.01,
                      None, model(v - 0.01, 0.2 / (k + 2)), session=sid)
        if n and runs % 10 == 0:
            ev = db.undo(user, "store", utterance="undo", session=sid)
            values[ev.param] = ev.value_before
        with db.transaction():
            for p in PARAMS:
                db.record(user, "store", akey, p, "approval", "OK", None, values[p], values[p], None,
                          model(values[p], 0.1), session=sid)
        if runs % 97 == 96:
            db.reset(user, "store", utterance="reset", session=sid)
        runs += 1
    db.close()
    return runs


def timed(fn, repeat: int) -> tuple[str, object]:
    """'wall s (CPU s)', medians of `repeat` runs (CPU time moves less with the machine's load), and
    the last result."""
    walls, cpus, out = [], [], None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    return f"{statistics.median(walls):.2f} s ({statistics.median(cpus):.2f} s)", out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--events", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    base = "/dev/shm" if os.path.isdir("/dev/shm") else None     # writing the log needs no disk
    with tempfile.TemporaryDirectory(dir=base) as tmp:
        path = os.path.join(tmp, "taskdb.sqlite3")
        t0 = time.perf_counter()
        runs = write_log(path, a.events)
        t_write = time.perf_counter() - t0
        db = TaskDB.open(path, readonly=True)
        n_events = db.event_count()
        t_build, doc = timed(lambda: build(db), a.repeat)
        t_one, _ = timed(lambda: build(db, users=["user1"]), a.repeat)
        db.close()
        t_text, lines = timed(lambda: render_text(doc, width=100), a.repeat)
        t_json, text = timed(lambda: json.dumps(doc, ensure_ascii=False, indent=1, allow_nan=False), a.repeat)
        t_html, page = timed(lambda: render_html(doc), a.repeat)
    print(f"log: {n_events} events, {runs} runs written, {len(doc['executions'])} executions found "
          f"(writing it: {t_write:.1f} s)")
    print(f"load average (1 min) at the end: {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print("| step | wall (CPU), median of %d | output |" % a.repeat)
    print("|---|---|---|")
    print(f"| read + executions + summaries (all users) | {t_build} | {len(doc['executions'])} rows |")
    print(f"| read + executions + summaries (one user) | {t_one} | |")
    print(f"| terminal text | {t_text} | {len(lines)} lines |")
    print(f"| JSON | {t_json} | {len(text) / 1e6:.1f} MB |")
    print(f"| HTML | {t_html} | {len(page) / 1e6:.1f} MB |")


if __name__ == "__main__":
    main()
