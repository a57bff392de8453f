"""Task database benchmark, on an SQLite file and on a PostgreSQL server over loopback: one feedback
transaction, stations correcting at once (throughput with 1, 4 and 16), opening, replaying, export/import.

    python bench/taskdb.py [--backend both|sqlite|postgres] [--postgres URL] [--events 100000]
                           [--feedbacks 2000] [--stations 1,4,16] [--per-station 200]

Without --postgres a throw-away cluster is started (tests/pgcluster.py: initdb in a temporary
directory, 127.0.0.1, a free port, default settings: fsync on, synchronous_commit on) and removed;
the disk it lives on is measured too (pg_test_fsync, and a timed loop of 8 kB writes + fdatasync,
which is what a durable COMMIT waits for), so the figures split into the disk's and fbcli's.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from taskdb import TaskDB, args_key  # noqa: E402

INTENT = {"kind": "correction", "feedback": "position", "axis": "x", "direction": 1, "level": 2,
          "amount": None, "elliptical": False, "lang": "en"}


def model(a: float, s: float) -> dict:
    """A fuzzy model as fbcli.params writes it (the import at the end builds every model it reads)."""
    return {"kind": "fuzzy-lr", "center": a, "alpha_l": s, "alpha_r": s, "left": "linear", "right": "linear"}


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def row(name: str, xs: list[float], unit: str = "ms") -> str:
    return (f"| {name} | {len(xs)} | {statistics.median(xs):.3f} | {pct(xs, 0.95):.3f} | {pct(xs, 0.99):.3f} "
            f"| {unit} |")


def one(name: str, value: str, unit: str) -> str:
    return f"| {name} | 1 | {value} | | | {unit} |"


def feedback_transactions(target: str, n: int) -> tuple[list[float], list[float]]:
    """Read the learned model, compute, record: one transaction each (as the dialogue does)."""
    key = args_key("screwdriver", "shelf", "left")
    tx, rec = [], []
    with TaskDB.open(target) as db:
        db.user("bench")
        for _ in range(n):
            t0 = time.perf_counter()
            with db.transaction():
                m = db.learned("bench", "store", key, "place.x") or model(0.15, 0.3)
                new = model(min(1.0, m["center"] + 0.001), max(0.01, m["alpha_l"] * 0.999))
                db.record("bench", "store", key, "place.x", "position", "a little more to the right", INTENT,
                          m["center"], new["center"], m, new)
            tx.append((time.perf_counter() - t0) * 1e3)
        for _ in range(n):
            t0 = time.perf_counter()
            db.record("bench", "store", key, "speed", "accuracy", "más despacio", INTENT, 0.3, 0.29,
                      model(0.3, 0.2), model(0.29, 0.2))
            rec.append((time.perf_counter() - t0) * 1e3)
    return tx, rec


STATION = textwrap.dedent("""
    import json, sys, time
    from pathlib import Path
    sys.path.insert(0, sys.argv[5])
    from taskdb import TaskDB, args_key
    target, user, n, go = sys.argv[1], sys.argv[2], int(sys.argv[3]), Path(sys.argv[4])
    db = TaskDB.open(target)
    db.user(user)
    key = args_key("screwdriver", "shelf", "left")
    print("ready", flush=True)
    while not go.exists():
        time.sleep(0.0005)
    lat = []
    for i in range(n):
        t0 = time.perf_counter()
        with db.transaction():
            m = db.learned(user, "store", key, "place.x") or {"kind": "fuzzy-lr", "a": 0.5, "alpha_l": 0.3,
                                                              "alpha_r": 0.3, "n": 0}
            new = dict(m, a=(m["a"] + 0.001) % 1.0, n=m["n"] + 1)
            db.record(user, "store", key, "place.x", "position", "more to the right", None, m["a"], new["a"], m, new)
        lat.append((time.perf_counter() - t0) * 1e3)
    print(json.dumps({"end": time.time(), "lat": lat}), flush=True)
""")


def stations(target: str, k: int, per: int, tmp: str) -> tuple[float, list[float]]:
    """k station processes, one operator each, `per` feedback transactions each, started together:
    (feedbacks per second over the whole burst, every transaction's latency)."""
    go = Path(tmp) / f"go-{k}-{time.time_ns()}"
    procs = [subprocess.Popen([sys.executable, "-c", STATION, target, f"station{k}-{i}", str(per), str(go),
                               str(ROOT)], stdout=subprocess.PIPE, text=True) for i in range(k)]
    for p in procs:
        assert p.stdout.readline().strip() == "ready"
    start = time.time()
    go.touch()
    ends, lat = [], []
    for p in procs:
        out, _ = p.communicate(timeout=600)
        assert p.returncode == 0
        d = json.loads(out)
        ends.append(d["end"])
        lat += d["lat"]
    with TaskDB.open(target) as db:          # nothing lost: every station's last model saw all its feedbacks
        for i in range(k):
            assert db.learned(f"station{k}-{i}", "store", args_key("screwdriver", "shelf", "left"),
                              "place.x")["n"] == per
    return k * per / (max(ends) - start), lat


def opens(target: str, n: int) -> list[float]:
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        db = TaskDB.open(target)
        out.append((time.perf_counter() - t0) * 1e3)
        db.close()
    return out


def fill(target: str, n: int) -> float:
    """n events for one user over 5 tasks x 4 arguments x 2 parameters, 1000 a transaction; seconds."""
    keys = [(t, args_key(o, "shelf", r), p) for t in ("store", "pick", "give", "press", "home")
            for o, r in (("screwdriver", "left"), ("wrench", None), ("hammer", "middle"), ("cube", "far_end"))
            for p in ("place.x", "speed")]
    t0 = time.perf_counter()
    with TaskDB.open(target) as db:
        i = 0
        while i < n:
            with db.transaction():
                for _ in range(min(1000, n - i)):
                    t, k, p = keys[i % len(keys)]
                    a = (i % 997) / 997
                    db.record("big", t, k, p, "position", f"a little more to the right {i}", INTENT,
                              a, a, model(a, 0.2), model(a, 0.1))
                    i += 1
    return time.perf_counter() - t0


def disk_flush(directory: str, n: int = 300) -> list[float]:
    """ms of one 8 kB write + fdatasync into a preallocated 16 MiB file in `directory` (a WAL segment's
    size and PostgreSQL's wal_sync_method on Linux): the disk's part of a durable commit."""
    path = os.path.join(directory, "fsync-probe")
    block, slots = os.urandom(8192), 2048
    fd = os.open(path, os.O_WRONLY | os.O_CREAT, 0o600)
    try:
        os.pwrite(fd, bytes(8192 * slots), 0)
        os.fsync(fd)
        out = []
        for i in range(n):
            t0 = time.perf_counter()
            os.pwrite(fd, block, 8192 * (i % slots))
            os.fdatasync(fd)
            out.append((time.perf_counter() - t0) * 1e3)
        return out
    finally:
        os.close(fd)
        os.unlink(path)


def pg_test_fsync(bin_dir: str | None, directory: str) -> str | None:
    """pg_test_fsync's "one 8kB write" fdatasync line (its mean), or None without the tool."""
    tool = bin_dir and os.path.join(bin_dir, "pg_test_fsync")
    if not tool or not os.path.exists(tool):
        return None
    out = subprocess.run([tool, "-s", "1", "-f", os.path.join(directory, "pg_test_fsync.probe")],
                         capture_output=True, text=True, timeout=300).stdout
    first = out.split("Compare file sync methods using two")[0]
    line = next((x for x in first.splitlines() if x.strip().startswith("fdatasync")), None)
    return " ".join(line.split()) if line else None


def feedback_round_trips(target: str) -> int:
    """How many times one feedback transaction waits for the server."""
    from pgcluster import round_trips
    key = args_key("screwdriver", "shelf", "left")
    with TaskDB.open(target) as db:
        db.record("rt", "store", key, "place.x", "position", None, None, 0.5, 0.5, None, model(0.5, 0.2))

        def feedback():
            with db.transaction():
                m = db.learned("rt", "store", key, "place.x")
                db.record("rt", "store", key, "place.x", "position", None, None, 0.5, 0.6, m, model(0.6, 0.2))
        return round_trips(db._conn.raw, feedback)


def run_backend(label: str, target: str, big: str | None, a, tmp: str, size_of) -> list[str]:
    lines = []
    t0 = time.perf_counter()
    TaskDB.open(target).close()
    create_ms = (time.perf_counter() - t0) * 1e3
    tx, rec = feedback_transactions(target, a.feedbacks)
    if target.startswith("postgresql://"):
        lines.append(one(f"{label}: round trips of one feedback transaction", str(feedback_round_trips(target)), "waits"))
    lines.append(row(f"{label}: feedback transaction (learned + record + commit)", tx))
    lines.append(row(f"{label}: record() alone (its own transaction)", rec))
    for k in a.stations:
        rate, lat = stations(target, k, a.per_station, tmp)
        lines.append(row(f"{label}: {k} stations at once, one transaction's latency", lat))
        lines.append(one(f"{label}: {k} stations at once, throughput", f"{rate:.0f}", "feedbacks/s"))
    lines.append(row(f"{label}: TaskDB.open, existing database", opens(target, 50)))
    lines.append(one(f"{label}: create a new database (first open)", f"{create_ms:.1f}", "ms"))
    if big is None:
        return lines
    fill_s = fill(big, a.events)
    lines.append(one(f"{label}: write {a.events:,} events (1000 a transaction)", f"{fill_s:.2f}", "s"))
    with TaskDB.open(big) as db:
        rep = []
        for _ in range(5):
            t0 = time.perf_counter()
            state = db.replay("big")
            rep.append((time.perf_counter() - t0) * 1e3)
        assert state == db.parameters("big")
        t0 = time.perf_counter()
        doc = db.export_user("big")
        export_ms = (time.perf_counter() - t0) * 1e3
        size = size_of(db)
    lines.append(row(f"{label}: replay of {a.events:,} events", rep))
    lines.append(one(f"{label}: size after {a.events:,} events (+ the rest)", f"{size / 2**20:.1f}", "MiB"))
    lines.append(one(f"{label}: export_user of {a.events:,} events", f"{export_ms:.0f}", "ms"))
    with TaskDB.open(":memory:") as mem:
        t0 = time.perf_counter()
        mem.import_data(doc)
        lines.append(one(f"{label}: import_data of it into :memory:", f"{(time.perf_counter() - t0) * 1e3:.0f}", "ms"))
    return lines


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--backend", choices=("both", "sqlite", "postgres"), default="both")
    ap.add_argument("--postgres", default=None, help="an admin URL of an existing server (PGPASSWORD set)")
    ap.add_argument("--events", type=int, default=100_000)
    ap.add_argument("--feedbacks", type=int, default=2000)
    ap.add_argument("--stations", default="1,4,16")
    ap.add_argument("--per-station", type=int, default=200)
    a = ap.parse_args()
    a.stations = [int(x) for x in a.stations.split(",")]
    out = ["| measure | n | p50 | p95 | p99 | unit |", "|---|---|---|---|---|---|"]
    notes = [f"Python {sys.version.split()[0]}, sqlite {__import__('sqlite3').sqlite_version} (WAL, synchronous=NORMAL)"]
    with tempfile.TemporaryDirectory() as d:
        if a.backend in ("both", "sqlite"):
            def file_size(_db, d=d):
                return sum(os.path.getsize(os.path.join(d, f)) for f in os.listdir(d) if f.startswith("big.sqlite3"))
            out += run_backend("SQLite", os.path.join(d, "taskdb.sqlite3"), os.path.join(d, "big.sqlite3"), a, d,
                               file_size)
        if a.backend in ("both", "postgres"):
            out += postgres(a, d, notes)
    print("\n".join(notes))
    print("\n".join(out))


def postgres(a, d: str, notes: list[str]) -> list[str]:
    import psycopg
    from pgcluster import Cluster
    cluster = None
    admin = a.postgres
    if admin is None:
        cluster = Cluster.start()
        os.environ.update(cluster.env())
        admin = cluster.url()
    base = admin.rsplit("/", 1)[0]
    disk: list[str] = []
    if cluster is not None:                      # the disk the server writes its WAL to
        flush = disk_flush(str(cluster.root))
        disk.append(row("disk of the cluster: one 8 kB write + fdatasync (timed loop)", flush))
        tool = pg_test_fsync(cluster.bin, str(cluster.root))
        if tool:
            notes.append(f"pg_test_fsync -s 1 on the cluster's disk, one 8kB write: {tool}")
    try:
        with psycopg.connect(admin, autocommit=True) as c:
            t = []
            c.execute("CREATE TEMP TABLE IF NOT EXISTS fsync_probe (a int)")
            for _ in range(200):                 # an empty-ish durable commit: the disk's WAL flush
                t0 = time.perf_counter()
                c.execute("INSERT INTO fsync_probe VALUES (1)")
                t.append((time.perf_counter() - t0) * 1e3)
            c.execute("CREATE TABLE IF NOT EXISTS public.fsync_probe2 (a int)")
            t2 = []
            for _ in range(200):
                t0 = time.perf_counter()
                c.execute("INSERT INTO public.fsync_probe2 VALUES (1)")
                t2.append((time.perf_counter() - t0) * 1e3)
            c.execute("DROP TABLE public.fsync_probe2")
            notes.append(f"a one-row autocommit INSERT on this server (its WAL flush): p50 {statistics.median(t2):.2f} ms, "
                         f"p95 {pct(t2, 0.95):.2f} ms (temp table, no WAL: p50 {statistics.median(t):.3f} ms)")
            notes.append(f"PostgreSQL {c.info.server_version // 10000}.{c.info.server_version % 10000} over "
                         f"127.0.0.1 (psycopg {psycopg.__version__}, {psycopg.pq.__impl__} libpq "
                         f"{psycopg.pq.version()}); fsync={c.execute('SHOW fsync').fetchone()[0]}, "
                         f"synchronous_commit={c.execute('SHOW synchronous_commit').fetchone()[0]}")
            for name in ("bench_taskdb", "bench_big", "bench_async"):
                c.execute(f"DROP DATABASE IF EXISTS {name}")
            for name in ("bench_taskdb", "bench_big"):
                c.execute(f"CREATE DATABASE {name}")

            c.execute("CREATE DATABASE bench_async")

        def db_size(db):
            return db._conn.execute("SELECT pg_database_size(current_database())").fetchone()[0]
        lines = run_backend("PostgreSQL", f"{base}/bench_taskdb", f"{base}/bench_big", a, d, db_size)
        # the same with the commit not waiting for its WAL flush (a lab may choose it in the URL):
        # what fbcli's statements cost over loopback, without the disk's fsync
        async_url = f"{base}/bench_async?options=-c%20synchronous_commit%3Doff"
        return disk + lines + run_backend("PostgreSQL, synchronous_commit=off", async_url, None, a, d, db_size)
    finally:
        if cluster is not None:
            cluster.stop()
            cluster.remove()
        else:
            with psycopg.connect(admin, autocommit=True) as c:
                for name in ("bench_taskdb", "bench_big", "bench_async"):
                    c.execute(f"DROP DATABASE IF EXISTS {name} WITH (FORCE)")


if __name__ == "__main__":
    main()
