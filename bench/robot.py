"""Robot simulation benchmark: scene creation, one IK solve, each seed task, a correction.

Run: python bench/robot.py   (prints a results table; wall times on this machine)
"""
from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

SEEDS = {
    "store": "OPEN / MOVE grasp(object) speed / CLOSE force / MOVE place(place.x, place.y, place.z) speed / "
             "WAIT / OPEN / DEPART 0.10 speed",
    "pick": "OPEN / MOVE grasp(object) speed / CLOSE force / DEPART 0.15 speed / WAIT",
    "give": "OPEN / MOVE grasp(object) speed / CLOSE force / MOVE place(place.x, place.y, place.z) speed / "
            "WAIT / OPEN / DEPART 0.10 speed",
    "press": "MOVE above(button) speed / PRESS force speed / WAIT / DEPART 0.10 speed",
    "home": "HOME speed",
}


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
    rows: list[tuple[str, str, str, str]] = []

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

    cases = [("store", {"object": "screwdriver", "place": "shelf"}, "shelf"),
             ("store", {"object": "hammer", "place": "table"}, "table"),
             ("pick", {"object": "wrench"}, None),
             ("give", {"object": "cube", "place": "operator"}, "operator"),
             ("press", {}, None), ("home", {}, None)]
    total_sim = total_wall = 0.0
    for speed in (1.0, 0.5):
        r = Robot(0)
        for task, args, place in cases:
            v = _mid(r, place, speed) if place else {"speed": speed, "force": 10.0}
            s0, t = r.sim_time, time.perf_counter()
            r.start(Program.parse(SEEDS[task]), args, v)
            r.finish()
            wall, sim = time.perf_counter() - t, r.sim_time - s0
            total_sim, total_wall = total_sim + sim, total_wall + wall
            rows.append((f"{task} {args.get('object', '')} (speed {speed})", f"{1000 * wall:.0f} ms",
                         f"sim {sim:.2f} s", f"{sim / wall:.0f}x"))
        r.close()
    rows.append(("all seed tasks above", f"{1000 * total_wall:.0f} ms", f"sim {total_sim:.2f} s",
                 f"{total_sim / total_wall:.0f}x"))

    r = Robot(0)
    v = _mid(r, "table", 1.0)
    r.start(Program.parse(SEEDS["store"]), {"object": "pliers", "place": "table"}, v)
    s0, t = r.sim_time, time.perf_counter()
    r.replace(dict(v, **{"place.x": v["place.x"] + 0.05}))
    wall, sim = time.perf_counter() - t, r.sim_time - s0
    rows.append(("correction while held: replace(+5 cm)", f"{1000 * wall:.0f} ms", f"sim {sim:.2f} s",
                 f"{sim / wall:.0f}x"))
    r.finish()
    s0, t = r.sim_time, time.perf_counter()
    r.replace(dict(v, **{"place.x": v["place.x"] - 0.05}))
    wall, sim = time.perf_counter() - t, r.sim_time - s0
    rows.append(("correction after let go: re-grasp and carry (-10 cm)", f"{1000 * wall:.0f} ms", f"sim {sim:.2f} s",
                 f"{sim / wall:.0f}x"))
    r.close()

    w = max(len(a) for a, *_ in rows)
    print(f"{'what':<{w}}  {'wall':>10}  {'simulated':>12}  {'sim/wall':>8}")
    for a, b, c, d in rows:
        print(f"{a:<{w}}  {b:>10}  {c:>12}  {d:>8}")


if __name__ == "__main__":
    main()
