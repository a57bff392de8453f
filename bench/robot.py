"""Robot simulation benchmark: scene creation, one IK solve, each seed task, a correction.

Run: python bench/robot.py           (prints a results table; wall times on this machine)
     python bench/robot.py --sweep   (the grasp sweep of docs/robot.md: 80 store/give runs)
     python bench/robot.py --tasks   (only the seed tasks at speed 1.0 and 0.5: a fixed workload
                                      to count instructions with, e.g. under valgrind's callgrind)
     python bench/robot.py --phases  (the seed tasks, split by instruction and motion phase: control
                                      periods, physics steps, and the wall time of the physics)
     python bench/robot.py --live    (the seed tasks as --realtime runs them, unpaced: a listener on
                                      every control period, each robot call advanced a pause at a
                                      time by stepwise.Motion; CPU per control period)
     python bench/robot.py --live --rate 1   (the same against the wall clock, as --realtime paces it:
                                      CPU per period, periods late, the trajectories' digest)
"""
from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

def _seed_programs() -> dict[str, str]:
    """The seed task library's programs (taskdb/library.json), the ones fbcli runs."""
    from taskdb import load_library
    lib = load_library()
    return {t: lib.task(t).program_text for t in ("store", "pick", "give", "press", "home")}


SEEDS = _seed_programs()


CASES = [("store", {"object": "screwdriver", "place": "shelf"}, "shelf"),
         ("store", {"object": "hammer", "place": "table"}, "table"),
         ("pick", {"object": "wrench"}, None),
         ("give", {"object": "cube", "place": "operator"}, "operator"),
         ("press", {}, None), ("home", {}, None)]


def _mid(r, place, speed):
    e = r.extent(place)
    return {"place.x": sum(e["x"]) / 2, "place.y": sum(e["y"]) / 2, "place.z": 0.02, "speed": speed, "force": 10.0}


def main() -> None:
    t0 = time.perf_counter()
    from fbcli.robot import Program, Robot
    from fbcli.robot.motion import DOWN
    from fbcli.robot import layout
    Robot(0).close()                       # first one pays the import of pybullet
    t_import = time.perf_counter() - t0
    rows: list[tuple[str, ...]] = []

    times = []
    for i in range(5):
        t = time.perf_counter()
        r = Robot(i)
        times.append(time.perf_counter() - t)
        r.close()
    rows.append(("scene creation (Robot(seed), median of 5)", f"{1000 * statistics.median(times):.1f} ms", "", ""))
    rows.append(("first Robot incl. importing pybullet", f"{1000 * t_import:.1f} ms", "", ""))

    r = Robot(0)
    rng = np.random.default_rng(0)
    pl = layout.PLACES["table"]
    ik_t = []
    for _ in range(100):
        target = (rng.uniform(*pl.x), rng.uniform(*pl.y), layout.TABLE_TOP + rng.uniform(0.02, 0.3))
        t = time.perf_counter()
        sol = r.kin.solve(target, DOWN, r.home_q, rng)
        ik_t.append(time.perf_counter() - t)
        assert sol is not None
    rows.append(("one IK solve to < 1 mm from the home pose (median / max of 100)",
                 f"{1000 * statistics.median(ik_t):.2f} ms", f"max {1000 * max(ik_t):.2f} ms", ""))
    r.close()

    total_sim = total_wall = total_cpu = 0.0
    for speed in (1.0, 0.5):
        r = Robot(0)
        for task, args, place in CASES:
            v = _mid(r, place, speed) if place else {"speed": speed, "force": 10.0}
            s0, t, c = r.sim_time, time.perf_counter(), time.process_time()
            r.start(Program.parse(SEEDS[task]), args, v)
            r.finish()
            wall, cpu, sim = time.perf_counter() - t, time.process_time() - c, r.sim_time - s0
            total_sim, total_wall, total_cpu = total_sim + sim, total_wall + wall, total_cpu + cpu
            rows.append((f"{task} {args.get('object', '')} (speed {speed})", f"{1000 * wall:.0f} ms",
                         f"sim {sim:.2f} s", f"{sim / wall:.0f}x", f"{sim / cpu:.0f}x"))
        r.close()
    rows.append(("all seed tasks above", f"{1000 * total_wall:.0f} ms", f"sim {total_sim:.2f} s",
                 f"{total_sim / total_wall:.0f}x", f"{total_sim / total_cpu:.0f}x"))

    r = Robot(0)
    v = _mid(r, "table", 1.0)
    r.start(Program.parse(SEEDS["store"]), {"object": "pliers", "place": "table"}, v)
    s0, t, c = r.sim_time, time.perf_counter(), time.process_time()
    r.move_held(dict(v, **{"place.x": v["place.x"] + 0.05}))
    wall, cpu, sim = time.perf_counter() - t, time.process_time() - c, r.sim_time - s0
    rows.append(("correction while held: move_held(+5 cm)", f"{1000 * wall:.0f} ms", f"sim {sim:.2f} s",
                 f"{sim / wall:.0f}x", f"{sim / cpu:.0f}x"))
    r.finish()
    s0, t, c = r.sim_time, time.perf_counter(), time.process_time()
    r.move_held(dict(v, **{"place.x": v["place.x"] - 0.05}))
    wall, cpu, sim = time.perf_counter() - t, time.process_time() - c, r.sim_time - s0
    rows.append(("correction after let go: re-grasp and carry (-10 cm)", f"{1000 * wall:.0f} ms",
                 f"sim {sim:.2f} s", f"{sim / wall:.0f}x", f"{sim / cpu:.0f}x"))
    r.close()

    w = max(len(a) for a, *_ in rows)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; sim/CPU = simulated / process CPU time")
    print(f"{'what':<{w}}  {'wall':>10}  {'simulated':>12}  {'sim/wall':>8}  {'sim/CPU':>8}")
    for row in rows:
        a, b, c, d, e = (*row, "", "", "", "")[:5]
        print(f"{a:<{w}}  {b:>10}  {c:>12}  {d:>8}  {e:>8}")


def sweep() -> None:
    """5 tools x 4 places x force 2 / 40 N x speed 0.5 / 1.0 at a random point of each extent."""
    import itertools
    import math
    from fbcli.robot import Program, Robot
    from fbcli.robot import layout
    ok_runs = fallback = 0
    cases = list(itertools.product(layout.OBJECTS, ["table", "shelf", "box", "operator"], [2.0, 40.0], [1.0, 0.5]))
    for i, (obj, place, force, speed) in enumerate(cases):
        r = Robot(1)
        rng = np.random.default_rng(i)
        e = r.extent(place)
        v = {f"place.{a}": rng.uniform(*e[a]) for a in "xyz"} | {"speed": speed, "force": force}
        res = r.start(Program.parse(SEEDS["give" if place == "operator" else "store"]), {"object": obj, "place": place}, v)
        held = r.object_position(obj)
        res += r.finish()
        rest = r.object_position(obj)
        at = held if place == "operator" else rest
        err = math.hypot(at[0] - v["place.x"], at[1] - v["place.y"])
        good = all(s.ok for s in res) and err < 0.01
        ok_runs += good
        fallback += r.friction_failures > 0
        print(f"{obj:12s} {place:8s} {force:4.0f} N  speed {speed:.1f}  error {1000 * err:5.1f} mm  "
              f"{'ok' if good else 'FAILED'}{'  (constraint fallback)' if r.friction_failures else ''}")
        r.close()
    print(f"{ok_runs} of {len(cases)} within 1 cm; the constraint fallback engaged in {fallback}")


def tasks() -> None:
    """The seed tasks of main() at speed 1.0 and 0.5, nothing else timed."""
    from fbcli.robot import Program, Robot
    sim = 0.0
    for speed in (1.0, 0.5):
        r = Robot(0)
        for task, args, place in CASES:
            v = _mid(r, place, speed) if place else {"speed": speed, "force": 10.0}
            r.start(Program.parse(SEEDS[task]), args, v)
            r.finish()
        sim += r.sim_time
        r.close()
    print(f"seed tasks: {sim:.2f} s simulated (including 2 x 0.1 s of scene set-up)")


def phases() -> None:
    """The seed tasks of main(), each control period counted under (instruction, phase): the
    Motion method that stepped it (a trajectory coarse or period by period, a settle, CLOSE...)."""
    from collections import defaultdict
    from fbcli.robot import Program, Robot
    seen: dict[tuple[str, str], list] = defaultdict(lambda: [0, 0, 0.0])   # periods, physics steps, s

    def counted(r):
        m, period, stepsim = r.motion, r.motion._period, r.motion._stepsim
        clock = [0.0]

        def timed():
            t = time.perf_counter()
            stepsim()
            clock[0] += time.perf_counter() - t

        def period_counted() -> None:
            frame = sys._getframe(1)
            if frame.f_code.co_name == "tick":          # Motion.tick, then maybe Motion.periods:
                frame = frame.f_back
            if frame.f_code.co_name == "periods":       # the method that asked for them
                frame = frame.f_back
            caller = frame.f_code.co_name
            if caller == "_trajectory":
                caller = "trajectory, " + ("coarse" if m._coarse_now else "period by period")
            op = " ".join((m.control.op or "-").split("(")[0].split()[:2])
            physics, spent = m.physics_steps, clock[0]
            period()
            row = seen[(op, caller)]
            row[0] += 1
            row[1] += m.physics_steps - physics
            row[2] += clock[0] - spent
        m._stepsim, m._period = timed, period_counted

    sim = 0.0
    for speed in (1.0, 0.5):
        r = Robot(0)
        counted(r)
        s0 = r.sim_time
        for task, args, place in CASES:
            v = _mid(r, place, speed) if place else {"speed": speed, "force": 10.0}
            r.start(Program.parse(SEEDS[task]), args, v)
            r.finish()
        sim += r.sim_time - s0
        r.close()
    total = sum(row[2] for row in seen.values())
    print(f"load average {os.getloadavg()[0]:.1f}; seed tasks {sim:.2f} s simulated; physics {1000 * total:.0f} ms wall")
    print(f"{'instruction':14s} {'phase':34s} {'periods':>8s} {'physics':>8s} {'ms':>7s} {'us/step':>8s} {'share':>6s}")
    for (op, phase), (periods, physics, spent) in sorted(seen.items(), key=lambda kv: -kv[1][2]):
        print(f"{op:14s} {phase:34s} {periods:8d} {physics:8d} {1000 * spent:7.1f} "
              f"{1e6 * spent / max(physics, 1):8.1f} {100 * spent / total:5.1f}%")


def live(rate: float | None = None) -> None:
    """The seed tasks of main() as a live front end runs them: `control.on_step` set (every period
    ends in a pause), each robot call advanced one pause at a time by stepwise.Motion, as
    fbcli/realtime does; unpaced, or at `rate` x the wall clock (`--rate R`: then the periods more
    than one control period behind the pacer's schedule are counted, as bench/realtime.py does).
    The CPU a control period costs there, the physics included, and a digest of the trajectories
    (Robot.trajectory(), every 8th period's joints), which pacing must not change."""
    import hashlib

    from fbcli.robot import Program, Robot
    from fbcli.robot.motion import DT
    from fbcli.stepwise import Motion, Move

    def path(r, program, args, v):
        yield Move(r, "start", (program, args, v))
        yield Move(r, "finish")

    periods = advances = 0
    cpu = wall = sim = 0.0
    lags: list[float] = []
    digest = hashlib.sha256()
    for speed in (1.0, 0.5):
        r = Robot(0)
        r.set_realtime(rate)

        def heard(m=r.motion):
            if rate and m._clock0 is not None:
                lags.append(time.perf_counter() - m._clock0[0] - (m.time - m._clock0[1]) / rate)
        r.control.on_step = heard
        for task, args, place in CASES:
            v = _mid(r, place, speed) if place else {"speed": speed, "force": 10.0}
            motion = Motion(path(r, Program.parse(SEEDS[task]), args, v))
            n0, s0, t, c = r.motion.steps, r.sim_time, time.perf_counter(), time.thread_time()
            while motion.advance():
                advances += 1
            cpu, wall = cpu + time.thread_time() - c, wall + time.perf_counter() - t
            periods, sim = periods + r.motion.steps - n0, sim + r.sim_time - s0
        digest.update(repr(r.trajectory()).encode())
        r.close()
    paced = f"at rate {rate:g}" if rate else "unpaced"
    late = sum(1 for x in lags if x > DT)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; live seed tasks, {paced}: "
          f"{periods} control periods ({advances} advances), {sim:.2f} s simulated, "
          f"wall {1000 * wall:.0f} ms, CPU {1000 * cpu:.0f} ms: {1e6 * cpu / periods:.1f} us CPU a period, "
          f"sim/CPU {sim / cpu:.0f}x; trajectories {digest.hexdigest()[:16]}")
    if rate:
        print(f"periods late (> 1/240 s behind the pacer's schedule): {late} of {len(lags)} "
              f"({100 * late / max(len(lags), 1):.2f} %), max lag {1000 * max(lags, default=0.0):.1f} ms")


if __name__ == "__main__":
    args = sys.argv[1:]
    (sweep() if "--sweep" in args else tasks() if "--tasks" in args else phases() if "--phases" in args
     else live(float(args[args.index("--rate") + 1]) if "--rate" in args else None) if "--live" in args
     else main())
