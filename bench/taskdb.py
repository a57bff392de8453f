"""Task database benchmark: one feedback transaction, opening, replaying 100,000 events, file size.

    python bench/taskdb.py [--events 100000] [--feedbacks 2000]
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

from taskdb import TaskDB, args_key  # noqa: E402

INTENT = {"kind": "correction", "feedback": "position", "axis": "x", "direction": 1, "level": 2,
          "amount": None, "elliptical": False, "lang": "en"}


def model(a: float, s: float) -> dict:
    return {"kind": "fuzzy-lr", "a": a, "alpha_l": s, "alpha_r": s, "shape": "linear"}


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def row(name: str, xs: list[float], unit: str = "ms") -> str:
    return (f"| {name} | {len(xs)} | {statistics.median(xs):.3f} | {pct(xs, 0.9):.3f} | {pct(xs, 0.99):.3f} "
            f"| {unit} |")


def feedback_transactions(path: str, n: int) -> tuple[list[float], list[float]]:
    """Read the learned model, compute, record: one transaction each (as the dialogue does)."""
    key = args_key("screwdriver", "shelf", "left")
    tx, rec = [], []
    with TaskDB.open(path) as db:
        db.user("bench")
        for i in range(n):
            t0 = time.perf_counter()
            with db.transaction():
                m = db.learned("bench", "store", key, "place.x") or model(0.15, 0.3)
                new = model(min(1.0, m["a"] + 0.001), max(0.01, m["alpha_l"] * 0.999))
                db.record("bench", "store", key, "place.x", "position", "a little more to the right", INTENT,
                          m["a"], new["a"], m, new)
            tx.append((time.perf_counter() - t0) * 1e3)
        for i in range(n):
            t0 = time.perf_counter()
            db.record("bench", "store", key, "speed", "accuracy", "más despacio", INTENT, 0.3, 0.29,
                      model(0.3, 0.2), model(0.29, 0.2))
            rec.append((time.perf_counter() - t0) * 1e3)
    return tx, rec


def opens(path: str, n: int) -> list[float]:
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        db = TaskDB.open(path)
        out.append((time.perf_counter() - t0) * 1e3)
        db.close()
    return out


def fill(path: str, n: int) -> float:
    """n events for one user over 5 tasks x 4 arguments x 2 parameters, 1000 a transaction; seconds."""
    keys = [(t, args_key(o, "shelf", r), p) for t in ("store", "pick", "give", "press", "home")
            for o, r in (("screwdriver", "left"), ("wrench", None), ("hammer", "middle"), ("cube", "far_end"))
            for p in ("place.x", "speed")]
    t0 = time.perf_counter()
    with TaskDB.open(path) as db:
        i = 0
        while i < n:
            with db.transaction():
                for _ in range(min(1000, n - i)):
                    t, k, p = keys[i % len(keys)]
                    a = (i % 997) / 997
                    db.record("bench", t, k, p, "position", f"a little more to the right {i}", INTENT,
                              a, a, model(a, 0.2), model(a, 0.1))
                    i += 1
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--events", type=int, default=100_000)
    ap.add_argument("--feedbacks", type=int, default=2000)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "taskdb.sqlite3")
        t0 = time.perf_counter()
        TaskDB.open(path).close()
        create_ms = (time.perf_counter() - t0) * 1e3
        tx, rec = feedback_transactions(path, a.feedbacks)
        op = opens(path, 50)

        big = os.path.join(d, "big.sqlite3")
        fill_s = fill(big, a.events)
        size = sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d) if f.startswith("big.sqlite3"))
        with TaskDB.open(big) as db:
            rep = []
            for _ in range(5):
                t0 = time.perf_counter()
                state = db.replay("bench")
                rep.append((time.perf_counter() - t0) * 1e3)
            assert state == db.parameters("bench")
            t0 = time.perf_counter()
            doc = db.export_user("bench")
            export_ms = (time.perf_counter() - t0) * 1e3
            export_bytes = len(json.dumps(doc, ensure_ascii=False, indent=1))
        mem = TaskDB.open(":memory:")
        t0 = time.perf_counter()
        mem.import_data(doc)
        import_ms = (time.perf_counter() - t0) * 1e3
        assert mem.parameters("bench") == state
        mem.close()

    print(f"sqlite {__import__('sqlite3').sqlite_version}, Python {sys.version.split()[0]}, WAL, synchronous=NORMAL")
    print("| measure | n | p50 | p90 | p99 | unit |")
    print("|---|---|---|---|---|---|")
    print(row("feedback transaction (learned + record, BEGIN IMMEDIATE)", tx))
    print(row("record() alone (its own transaction)", rec))
    print(row("TaskDB.open, existing file", op))
    print(row(f"replay of {a.events:,} events", rep))
    print(f"| create a new database (first open) | 1 | {create_ms:.3f} | | | ms |")
    print(f"| write {a.events:,} events (1000 a transaction) | 1 | {fill_s:.2f} | | | s |")
    print(f"| file size after {a.events:,} events (closed: WAL checkpointed) | 1 | {size / 2**20:.1f} | | | MiB |")
    print(f"| ... per event | 1 | {size / a.events:.0f} | | | bytes |")
    print(f"| export_user of {a.events:,} events | 1 | {export_ms:.0f} | | | ms |")
    print(f"| ... JSON size | 1 | {export_bytes / 2**20:.1f} | | | MiB |")
    print(f"| import_data of it into :memory: | 1 | {import_ms:.0f} | | | ms |")


if __name__ == "__main__":
    main()
