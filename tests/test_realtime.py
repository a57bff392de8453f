"""Real time (issue 8): lines said while the arm moves, on the real PyBullet robot, the real
parser and a real SQLite task database. Timelines are piped (`@T text`), so every run is
deterministic in simulated time; nothing here looks at the wall clock."""
from __future__ import annotations

import io
import json
from collections import deque

import numpy as np
import pytest

from fbcli.dialogue import Session
from fbcli.realtime import piped
from fbcli.realtime.live import Live
from fbcli.realtime.timeline import Line, groups, parse_line, script
from fbcli.robot import Robot
from fbcli.robot.motion import DT
from taskdb import TaskDB, load_library

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

COMMAND = "put the cube on the shelf"


@pytest.fixture
def make(tmp_path):
    """A fresh (robot, session) pair: same seeds every time, its own database file."""
    made = []

    def build(name: str = "a", seed: int = 0):
        robot = Robot(seed=0)
        db = TaskDB.open(str(tmp_path / f"{name}.sqlite3"))
        s = Session(db=db, library=load_library(), rng=np.random.default_rng(seed),
                    robot_factory=lambda: robot, user="ana")
        made.append((robot, db))
        return robot, s

    yield build
    for robot, db in made:
        robot.close()
        db.close()


def run_json(robot, session, script_text: str, rate=None, log=None) -> list[dict]:
    """Run a timeline through the piped front end; `log` collects what the control hook sees."""
    robot.set_realtime(rate)
    out = io.StringIO()
    observe = None if log is None else recorder(robot, log)
    assert piped.run(session, robot, io.StringIO(script_text), out, json_mode=True, observe=observe) == 0
    return [json.loads(line) for line in out.getvalue().splitlines()]


def recorder(robot, log: list):
    """After every step: (sim time, instruction in progress, its progress, joint velocities)."""
    return lambda: log.append((robot.sim_time, robot.control.op, robot.control.progress,
                               np.array(robot.joint_velocities())))


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """The command alone (no timed lines): its turn, what the control hook saw, its start time,
    and the middle of the longest trajectory segment of the move to the place (s after start)."""
    robot = Robot(seed=0)
    db = TaskDB.open(str(tmp_path_factory.mktemp("base") / "b.sqlite3"))
    s = Session(db=db, library=load_library(), rng=np.random.default_rng(0), robot_factory=lambda: robot,
                user="ana")
    log: list = []
    t0 = robot.sim_time
    turns = run_json(robot, s, COMMAND + "\n", log=log)
    assert turns[0]["ok"], turns[0]["message"]
    a, b = longest_segment(log, "MOVE place")
    assert b - a > 1.5                          # a move of about two seconds
    yield {"turn": turns[0], "log": log, "t0": t0, "mid": round((a + b) / 2 - t0, 3)}
    robot.close()
    db.close()


def longest_segment(log, prefix: str) -> tuple[float, float]:
    """(start, end) elapsed time of the longest trajectory segment of the first step `prefix`."""
    segs, start, prev = [], None, None
    for t, op, pr, _ in log:
        if op is None or not op.startswith(prefix):
            if start is not None and segs:
                break
            continue
        if start is None or pr < prev - 0.3:
            if start is not None:
                segs.append((start, t))
            start = t
        prev = pr
        end = t
    segs.append((start, end))
    return max(segs, key=lambda s: s[1] - s[0])


def speeds(log, lo: float, hi: float) -> float:
    """Mean of the fastest joint's speed over the steps in [lo, hi)."""
    vs = [np.max(np.abs(v)) for t, _, _, v in log if lo <= t < hi]
    return float(np.mean(vs))


def test_timeline_lines_parse():
    assert parse_line(0, "@0.8 much more slowly").at == 0.8
    assert parse_line(0, "@1.2s stop").text == "stop"
    assert parse_line(0, "@ soon stop").error is not None
    assert parse_line(0, "@0,8 mucho más despacio").at == 0.8      # the Spanish decimal comma, as «3,5 cm»
    assert parse_line(0, "@,5 para") == Line(0, "para", at=0.5)
    assert parse_line(0, "@abc más").error[1] == "Una línea con tiempo es «@SEGUNDOS frase», por ejemplo «@0,8 más despacio»."
    assert parse_line(0, "more slowly").at is None
    lines = list(script(io.StringIO("@0.1 x\n# c\n\ngo home\n@1 stop\nOK\n")))
    assert [(h.text if h else None, [t.text for t in ts]) for h, ts in groups(lines)] == \
        [(None, ["x"]), ("go home", ["stop"]), ("OK", [])]




def first_step_time(log, prefix: str) -> float:
    return next(t for t, op, _, _ in log if op and op.startswith(prefix))


def last_step_time(log, prefix: str) -> float:
    return [t for t, op, _, _ in log if op and op.startswith(prefix)][-1]


def test_speed_correction_halfway_makes_the_rest_of_the_move_slower(make, base):
    log0, t0, mid = base["log"], base["t0"], base["mid"]
    robot, s = make("rt")
    log: list = []
    # level 5: under the default rules a fuzzy hedge moves c_i KAPPA alpha (the same distance as a
    # beta's), so "much more slowly" (level 4) slows this sampled speed by ~20 %, under the 30 % below
    turns = run_json(robot, s, f"{COMMAND}\n@{mid} very much more slowly\n", log=log)
    assert len(turns) == 2 and turns[1]["ok"], turns[1]["message"]
    rt = turns[1]["realtime"]
    assert mid <= rt["at"] < mid + DT + 1e-9
    # the model adapted as usual (one event stored), and the speed is lower from now on
    assert turns[0]["parameters"]["speed"] == base["turn"]["parameters"]["speed"]      # as sampled
    assert turns[1]["parameters"]["speed"]["world"] < turns[0]["parameters"]["speed"]["world"]
    assert [e.kind for e in s.db.history("ana")] == ["accuracy"]
    # the same motion up to the correction; the rest of the move is slower
    at = t0 + mid
    assert speeds(log, at - 0.3, at) == pytest.approx(speeds(log0, at - 0.3, at), rel=1e-9)
    assert speeds(log, at + 0.05, at + 0.5) < 0.7 * speeds(log0, at + 0.05, at + 0.5)
    before, after = (np.max(np.abs(rt[k])) for k in ("joint_velocities_before", "joint_velocities_after"))
    assert after < 0.7 * before
    assert last_step_time(log, "MOVE place") > last_step_time(log0, "MOVE place") + 0.5
    # no jump: the joints never move faster than in the uncorrected run
    assert max(np.max(np.abs(v)) for *_, v in log) < 1.1 * max(np.max(np.abs(v)) for *_, v in log0)
    # and it still ends with the cube held at the sampled place
    p, pos = turns[0]["parameters"], turns[0]["robot"]["object_position"]
    assert turns[0]["ok"]
    assert abs(pos[0] - p["place.x"]["world"]) < 0.01 and abs(pos[1] - p["place.y"]["world"]) < 0.01


def test_stop_halts_within_one_control_period_and_no_later_step_runs(make, base):
    mid = base["mid"]
    robot, s = make("rt")
    log: list = []
    turns = run_json(robot, s, f"{COMMAND}\n@{mid} stop\nOK\n", log=log)
    cmd, stop, ok = turns
    assert stop["ok"] and stop["intent"]["action"] == "stop"
    at = stop["realtime"]["at"]
    assert mid <= at < mid + DT + 1e-9
    # the halt was applied at that very step (within 1/240 s of the line's moment; `at` is
    # rounded to 1e-6 s in the JSON)
    t_halt = robot.control.halted_at - base["t0"]
    assert abs(t_halt - at) <= 5e-7 + 1e-12
    # the move in progress is the last step; nothing after it (no WAIT, no OPEN, no DEPART) ran
    steps = cmd["robot"]["steps"]
    assert steps[-1]["op"].startswith("MOVE place") and not steps[-1]["ok"]
    assert steps[-1]["error"] == "stopped by the operator"
    assert [st["op"] for st in steps[:-1]] == [st["op"] for st in base["turn"]["robot"]["steps"][:3]]
    halt_abs = robot.control.halted_at
    assert all(op is None for t, op, _, _ in log if t > halt_abs + 1e-9)
    # the arm brakes at once: one step later the fastest joint has lost most of its speed
    v_at = max(abs(v) for v in stop["realtime"]["joint_velocities_before"])
    v_next = next(np.max(np.abs(v)) for t, _, _, v in log if t > halt_abs + 1e-9)
    assert v_next < 0.1 * v_at
    assert max(abs(v) for v in stop["realtime"]["joint_velocities_after"]) < 0.005
    # the cube stays held; nothing was learned, and OK has nothing to approve
    assert robot.holding and not robot.waiting
    assert cmd["robot"]["object_position"][2] > 0.8
    assert s.db.history("ana") == []
    assert ok["ok"] and "nothing" in ok["message"].lower()
    # the robot is not corrupted: the next command runs the whole program
    again = run_json(robot, s, "put the cube on the table\n")[0]
    assert again["ok"] and [st["ok"] for st in again["robot"]["steps"]] == [True] * len(again["robot"]["steps"])


def test_a_correction_during_motion_is_queued_by_the_listener_and_applied_between_two_steps(make, base):
    """Ordering, not wall time: the listener of step N queues the line and returns; the session
    acts on it after that, before step N+1 is taken, never from inside the listener."""
    mid = base["mid"]
    robot, s = make("rt")
    events: list = []
    listening = [False]
    real_act = s.act

    def act(intent, text):
        events.append(("act", robot.motion.steps, listening[0], text))
        return real_act(intent, text)
    s.act = act
    pending = deque([Line(1, "very much more slowly", at=mid)])
    live = Live(s, robot, lambda elapsed: [pending.popleft()] if pending and elapsed >= mid - 1e-9 else [])
    listener = robot.control.on_step

    def listen():
        events.append(("listen", robot.motion.steps))
        listening[0] = True
        try:
            listener()
        finally:
            listening[0] = False
        events.append(("listened", robot.motion.steps, len(live.queued)))
    robot.control.on_step = listen
    try:
        live.restart()
        live.handle(Line(0, COMMAND))
        live.drain(deque())
        cmd, corr = (o.turn for o in live.take())
    finally:
        live.close()
    assert cmd.ok and corr.ok, (cmd.message, corr.message)
    k = next(i for i, e in enumerate(events) if e[0] == "act" and e[3] == "very much more slowly")
    _, n, inside, _ = events[k]
    assert not inside                                   # not re-entered from the listener
    assert events[k - 1] == ("listened", n, 1)          # step n's listener queued it and returned
    assert events[k - 3] == ("listened", n - 1, 0)      # ... and it was not due one step before
    assert events[k + 1] == ("listen", n + 1)           # applied before the next step was taken
    assert robot.control.on_step is None
    assert [e.kind for e in s.db.history("ana")] == ["accuracy"]


def test_position_correction_mid_move_ends_at_the_corrected_place(make, base):
    mid = base["mid"]
    robot, s = make("rt")
    turns = run_json(robot, s, f"{COMMAND}\n@{mid} more to the left\n")
    cmd, corr = turns
    assert corr["ok"], corr["message"]
    assert mid <= corr["realtime"]["at"] < mid + DT + 1e-9
    x0 = base["turn"]["parameters"]["place.x"]["world"]
    x1, y = corr["parameters"]["place.x"]["world"], cmd["parameters"]["place.y"]["world"]
    assert x1 < x0 - 0.01                       # a real correction, not within the tolerance
    assert cmd["ok"] and cmd["robot"]["steps"][-1]["op"] == "WAIT"
    pos = cmd["robot"]["object_position"]       # read back from the simulation, held at WAIT
    assert abs(pos[0] - x1) < 0.01 and abs(pos[1] - y) < 0.01
    assert abs(pos[0] - base["turn"]["robot"]["object_position"][0]) > 0.01
    assert [e.kind for e in s.db.history("ana")] == ["position"]
    # OK then lets go at the corrected place
    ok = run_json(robot, s, "OK\n")[0]
    assert ok["ok"] and abs(ok["robot"]["object_position"][0] - x1) < 0.01


def test_several_lines_in_one_control_period_are_applied_in_order(make, base):
    mid = base["mid"]
    robot, s = make("rt")
    turns = run_json(robot, s, f"{COMMAND}\n@{mid} more slowly\n@{mid} much more slowly\n"
                               f"@{mid} show program\n@{mid} stop\n")
    cmd, slow, slower, show, stop = turns
    ats = [t["realtime"]["at"] for t in (slow, slower, stop)]
    assert ats[0] == ats[1] == ats[2] and mid <= ats[0] < mid + DT + 1e-9
    # in order: the second correction starts from the first one's result
    assert slower["parameters"]["speed"]["world"] < slow["parameters"]["speed"]["world"] \
        < cmd["parameters"]["speed"]["world"]
    events = s.db.history("ana")[::-1]
    assert [e.kind for e in events] == ["accuracy", "accuracy"]
    assert events[1].model_before == events[0].model_after
    # "show program" is no motion command: it waited for the motion (ended by the stop) to end
    assert show["ok"] and show["realtime"]["at"] > ats[0]
    assert cmd["robot"]["steps"][-1]["error"] == "stopped by the operator"


def test_the_timeline_is_the_same_at_any_rate(make, base):
    script_text = f"{COMMAND}\n@{base['mid']} much more slowly\n@{base['mid'] + 0.5} stop\n"
    fast = run_json(*make("a"), script_text, rate=None)
    paced = run_json(*make("b"), script_text, rate=400.0)
    assert fast == paced


def test_cli_realtime_json_and_text(run_fbcli):
    script_text = "go home\n@0.0 more slowly\n@0.01 what\n@x stop\nquit\n"
    r = run_fbcli("--realtime", "--rate", "1000", "--json", "--seed", "1", input=script_text)
    assert r.returncode == 0, r.stderr
    objs = [json.loads(line) for line in r.stdout.splitlines()]
    assert [o["input"] for o in objs] == ["go home", "more slowly", "what", "@x stop", "quit"]
    assert "realtime" not in objs[0] and "realtime" not in objs[-1]
    assert set(objs[1]["realtime"]) == {"at", "joint_velocities_before", "joint_velocities_after"}
    assert len(objs[1]["realtime"]["joint_velocities_before"]) == 7
    assert not objs[2]["ok"] and not objs[3]["ok"] and "@SECONDS" in objs[3]["message"]
    t = run_fbcli("--realtime", "--rate", "1000", "--seed", "1", input="go home\n@0 más despacio\n")
    assert t.returncode == 0, t.stderr
    assert "› @0 más despacio" in t.stdout and "(simulados)" in t.stdout and "Traceback" not in t.stdout + t.stderr


def test_interactive_prompt_stops_the_arm_while_it_moves(make):
    """Through prompt-toolkit's pipe input: the command, then 'stop' typed while it runs."""
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput

    from fbcli.realtime import prompt

    robot, s = make("tty")
    robot.set_realtime(1.0)              # against the wall clock, as at a terminal
    shown: list[str] = []
    with create_pipe_input() as inp:
        inp.send_text(f"{COMMAND}\nstop\nquit\n")
        assert prompt.run(s, robot, {}, input=inp, output=DummyOutput(), write=shown.append) == 0
    text = "\n".join(shown)
    assert "› stop\nStopped" in text
    assert "stopped by the operator" in text
    # in the order typed: the command's answer, the stop typed while it moved (named, as the
    # prompt showed it long before), then quit — never echoed twice, never out of order
    assert f"› {COMMAND}" not in text and text.rstrip().endswith("Bye.")
    assert text.index("stopped by the operator") < text.index("› stop") < text.index("Bye.")
    assert s.run.phase == "done" and s.db.history("ana") == []
    assert robot.control.halted_at is not None and robot.control.halted_at < 1.0
    assert "WAIT" not in text


def test_status_line_shows_the_step_in_progress(make):
    from fbcli.realtime.prompt import status_text

    robot, s = make("status")
    seen: list[str] = []
    assert status_text(robot) == ""
    run_json(robot, s, "go home\n", log=None)
    robot.set_realtime(None)
    out = io.StringIO()
    piped.run(s, robot, io.StringIO("pick up the hammer\n"), out, json_mode=True,
              observe=lambda: seen.append(status_text(robot)))
    assert any(x.startswith("▶ MOVE grasp(object) speed") and "%" in x for x in seen)
    assert status_text(robot) == ""


def test_stop_during_a_feedback_window_move_learns_nothing(make):
    robot, s = make("window")
    turns = run_json(robot, s, f"{COMMAND}\nmuch more to the left\n@0.2 para\nOK\n")
    cmd, corr, stop, ok = turns
    assert cmd["ok"] and stop["ok"] and stop["message"].startswith("Parado")
    assert 0.2 <= stop["realtime"]["at"] < 0.2 + DT + 1e-9
    assert not corr["ok"] and corr["robot"]["steps"][-1]["error"] == "stopped by the operator"
    assert robot.holding and s.db.history("ana") == []
    assert "nothing" in ok["message"].lower()


def test_the_piped_path_imports_no_prompt_toolkit():
    import subprocess
    import sys
    code = "import sys, fbcli.realtime, fbcli.realtime.piped; print('prompt_toolkit' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "False", r.stderr


def test_stop_cancels_a_correction_that_waited_for_the_motion(make, base):
    """A position correction said during the move to grasp waits for the motion to end; a stop
    after it cancels it: the task is not run again, nothing is learned, the answers say so in order."""
    starts = [t - base["t0"] for t, op, _, _ in base["log"] if op and op.startswith("MOVE grasp")]
    a, b = starts[0], starts[-1]
    corr_at, stop_at = round(a + (b - a) / 3, 3), round(a + 2 * (b - a) / 3, 3)
    robot, s = make("cancel")
    turns = run_json(robot, s, f"{COMMAND}\n@{corr_at} a little more to the left\n@{stop_at} stop\n")
    cmd, corr, stop = turns
    assert cmd["robot"]["steps"][-1]["op"].startswith("MOVE grasp")
    assert cmd["robot"]["steps"][-1]["error"] == "stopped by the operator"
    assert not corr["ok"] and corr["message"].startswith("Cancelled by the stop")
    assert corr["robot"] is None and corr["parameters"] == {}
    assert corr["realtime"]["at"] == stop["realtime"]["at"]
    assert stop["ok"] and stop["message"].startswith("Stopped; nothing was learned")
    assert s.db.history("ana") == [] and not robot.holding


def test_stop_keeps_a_question_that_waited_and_lines_said_after_it(make, base):
    robot, s = make("keep")
    mid = base["mid"]
    turns = run_json(robot, s, f"{COMMAND}\n@{mid} show parameters\n@{mid + 0.1} para\n"
                               f"@{mid + 0.2} más despacio\n")
    cmd, show, stop, slow = turns
    assert show["ok"] and show["realtime"]["at"] > stop["realtime"]["at"]
    assert stop["ok"] and stop["message"].startswith("Parado")
    # said after the stop: not cancelled, handled as usual once the arm is still
    assert not slow["message"].startswith("Cancelado") and slow["realtime"]["at"] >= stop["realtime"]["at"]


def test_interactive_realtime_prompt_clears_the_screen_and_says_nothing(make):
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput

    from fbcli.realtime import prompt

    robot, s = make("clear")
    shown: list[str] = []
    with create_pipe_input() as inp:
        inp.send_text("clear\nquit\n")
        assert prompt.run(s, robot, {}, input=inp, output=DummyOutput(), write=shown.append) == 0
    text = "\n".join(shown[1:])          # after the banner
    assert "clear" not in text and "understand" not in text and text.strip() == "Bye."
