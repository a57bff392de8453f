"""Real-time benchmark (issue 8): reaction latency and keeping up with the wall clock.

Run: python bench/realtime.py             (60 s of simulated motion at rate 1; ~75 s wall)
     python bench/realtime.py --seconds 20

The interactive path itself runs: the prompt-toolkit prompt in its thread (asyncio
`prompt_async` with patched stdout, its live status line redrawn every 0.1 s on a real
pseudo-terminal), the worker stepping the simulation at rate 1 in the main thread. A feeder
types a speed correction about every 0.7 s of wall time while the arm moves.

- reaction latency: wall time from a line arriving (queued by the prompt's thread) to the
  control change (the motion re-timed: the model adapted and stored, the new factor in
  force), and the part of it spent handling the line (parse + adapt + one transaction);
- missed deadlines: steps finishing more than one control period (1/240 s) behind the
  pacer's schedule (`Motion._pace`'s anchor: wall = anchor + sim / rate, re-anchored when the
  robot resumes after waiting), per minute; whether a run of late steps began after a pause
  (> 10 ms without a step) and whether that pause came before an instruction's first step.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

COMMANDS = ["put the cube on the shelf", "OK", "put the cube on the table", "OK",
            "put the cube in the box", "OK"]
CORRECTIONS = ["a little more slowly", "a little faster"]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=60.0, help="simulated seconds of motion to run")
    ap.add_argument("--rate", type=float, default=1.0)
    a = ap.parse_args()

    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import create_output

    from fbcli.dialogue import Session
    from fbcli.realtime import prompt
    from fbcli.render import Style
    from fbcli.robot import Robot
    from fbcli.robot.motion import DT
    from taskdb import TaskDB, load_library

    tmp = tempfile.mkdtemp()
    robot = Robot(seed=0)
    db = TaskDB.open(os.path.join(tmp, "bench.sqlite3"))
    session = Session(db=db, library=load_library(), rng=np.random.default_rng(0),
                      robot_factory=lambda: robot, user="bench")
    robot.set_realtime(a.rate)

    # a real pseudo-terminal for the prompt to draw on; a thread drains it
    master, slave = os.openpty()
    term = os.fdopen(slave, "w", encoding="utf-8")
    threading.Thread(target=lambda: _drain(master), daemon=True).start()
    output = create_output(stdout=term)

    arrivals: dict[int, float] = {}
    handling: list[float] = []
    latencies: list[float] = []
    lags: list[float] = []
    gaps: list[float] = []             # wall time since the step before (a pause = planning)
    prev_wall = [None]
    prev_op = [None]
    starts: list[bool] = []
    moving_sim = [0.0]
    last_sim = [robot.sim_time]

    worker = prompt.Worker(session, robot, lambda s: None, Style(), observe=lambda: observe())
    say = worker.say

    def timed_say(text: str) -> None:
        arrivals[worker._n] = time.perf_counter()
        say(text)
    worker.say = timed_say

    real_act = session.act      # a line said while the arm moves is parsed by the worker, then acted on

    def act(intent, text):
        t = time.perf_counter()
        try:
            return real_act(intent, text)
        finally:
            if robot.control.in_flight and text in CORRECTIONS:
                handling.append(time.perf_counter() - t)
    session.act = act

    def notified(o):          # told at once of a line applied in flight (Live.notify)
        if o.line.index in arrivals and o.line.text in CORRECTIONS:
            latencies.append(time.perf_counter() - arrivals[o.line.index])
        heard(o)
    heard = worker._heard

    cpu_seen = [None, 0.0, 0]          # the worker thread's CPU at the first and the last step observed, steps

    def observe():
        now = time.perf_counter()
        cpu_seen[1] = time.thread_time()
        if cpu_seen[0] is None:
            cpu_seen[0] = cpu_seen[1]
        else:
            cpu_seen[2] += 1
        s = robot.sim_time
        if robot.control.in_flight:
            moving_sim[0] += s - last_sim[0]
        last_sim[0] = s
        anchor = robot.motion._clock0           # the pacer's (wall, sim) anchor
        if anchor is not None:
            lags.append(now - (anchor[0] + (s - anchor[1]) / a.rate))
            gaps.append(0.0 if prev_wall[0] is None else now - prev_wall[0])
            starts.append(robot.control.op != prev_op[0])     # the first step of an instruction
        prev_wall[0] = now
        prev_op[0] = robot.control.op

    with create_pipe_input() as inp:
        ui = prompt.PromptThread(worker, robot, session, inp, output)
        ui.start()
        ui.ready.wait()

        def feeder():
            k = 0
            while moving_sim[0] < a.seconds:
                timed_say(COMMANDS[k % len(COMMANDS)])
                k += 1
                time.sleep(0.3)
                j = 0
                while robot.control.in_flight and moving_sim[0] < a.seconds:
                    time.sleep(0.7)
                    if robot.control.in_flight:
                        timed_say(CORRECTIONS[j % 2])
                        j += 1
                while robot.control.in_flight:
                    time.sleep(0.05)
            timed_say("quit")
        feed = threading.Thread(target=feeder, daemon=True)
        t0 = time.perf_counter()
        feed.start()
        try:
            worker._heard = notified
            worker.run()
        finally:
            ui.quit()
            ui.join(timeout=5)
        wall = time.perf_counter() - t0
    robot.close()
    db.close()

    minutes = moving_sim[0] / 60.0
    missed = sum(1 for x in lags if x > DT)
    # a miss right after a pause of > 10 ms with no step (IK planning of the next segment, the
    # database, the GIL held by the prompt's redraw) versus one in the middle of a trajectory
    flags = [x > DT for x in lags]
    episodes = sum(1 for i, f in enumerate(flags) if f and (i == 0 or not flags[i - 1]))
    after_pause = at_start = 0
    for i, miss in enumerate(flags):
        if miss:
            j = i
            while j > 0 and flags[j - 1] and gaps[j] <= 0.010:
                j -= 1
            after_pause += gaps[j] > 0.010
            at_start += gaps[j] > 0.010 and starts[j]
    print(f"rate {a.rate:g}: {moving_sim[0]:.1f} s simulated motion in {wall:.1f} s wall, "
          f"{len(lags)} steps observed, prompt live (status redrawn every 0.1 s)")
    cpu = cpu_seen[1] - (cpu_seen[0] or 0.0)
    print(f"the worker's thread (the robot, the Session, the applier), from the first step observed to the "
          f"last: {cpu:.2f} s CPU, {1e6 * cpu / max(cpu_seen[2], 1):.1f} us a control period "
          f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the end)")
    print()
    print(f"| measure | n | median | p95 | max |")
    print(f"|---|---|---|---|---|")
    if latencies:
        print(_row("reaction latency: line arrives -> motion re-timed (ms)", [x * 1e3 for x in latencies]))
        print(_row("  of which handling the line: parse + adapt + transaction (ms)", [x * 1e3 for x in handling]))
    print(_row("lag behind the pacer's schedule, per step (ms)", [x * 1e3 for x in lags]))
    print()
    print(f"missed deadlines (> 1/240 s behind): {missed} in {minutes:.2f} min of motion = "
          f"{missed / max(minutes, 1e-9):.1f} per minute ({100 * missed / max(len(lags), 1):.2f} % of steps); "
          f"> 20 ms behind: {sum(1 for x in lags if x > 0.020)}")
    print(f"  in {episodes} episodes (runs of late steps) = {episodes / max(minutes, 1e-9):.1f} per minute")
    print(f"  of the misses, {after_pause} are in a run of late steps that began right after a pause of "
          f"> 10 ms without a step, {at_start} of them at an instruction's first step (planning its first "
          f"segment); {missed - after_pause} are not")


def _row(name: str, xs: list[float]) -> str:
    if not xs:
        return f"| {name} | 0 | — | — | — |"
    s = sorted(xs)
    p95 = s[min(len(s) - 1, int(0.95 * len(s)))]
    return f"| {name} | {len(s)} | {statistics.median(s):.1f} | {p95:.1f} | {s[-1]:.1f} |"


def _drain(fd: int) -> None:
    try:
        while os.read(fd, 65536):
            pass
    except OSError:
        pass


if __name__ == "__main__":
    main()
