"""Session turns end to end: correction and command latency through --json, start-up, a 100-line script.

Run: .venv/bin/python bench/session.py   (prints a table; results go in docs/benchmarks.md)
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

CORRECTIONS = ["a little more to the left", "a bit more to the right", "further", "a little closer",
               "slightly higher", "more slowly", "not so slowly", "a bit lower"]

sys.path.append(os.path.dirname(os.path.abspath(__file__)))    # bench/turns.py (after the package)
from turns import KINDS, script  # noqa: E402


def _env(tmp: str) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=os.path.join(tmp, "db.sqlite3"), XDG_DATA_HOME=tmp, XDG_CACHE_HOME=tmp,
               XDG_CONFIG_HOME=tmp, NO_COLOR="1", TERM="xterm")
    return env


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def turn_latency(n_cycles: int = 8) -> dict[str, list[float]]:
    """Wall time from writing a line to `fbcli --json` to reading its Turn JSON, by kind of turn
    (bench/turns.py: command, held position corrections, a speed correction, OK, a correction
    after let go, OK); the first cycle warms up (it builds the scene) and is not counted."""
    out: dict[str, list[float]] = {k: [] for k in KINDS}
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.Popen([sys.executable, "-m", "fbcli", "--json", "--seed", "1", "--user", "bench"],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=_env(tmp), cwd=tmp)
        lines = script(n_cycles + 1)
        per_cycle = len(lines) // (n_cycles + 1)
        for i, (kind, line) in enumerate(lines):
            t = time.perf_counter()
            p.stdin.write(line + "\n")
            p.stdin.flush()
            turn = json.loads(p.stdout.readline())
            dt = time.perf_counter() - t
            if not turn["ok"]:
                raise SystemExit(f"turn failed: {line!r}: {turn['message']}")
            if i >= per_cycle:
                out[kind].append(dt)
        p.stdin.close()
        p.wait()
    return out


def first_command(wait: float = 1.5) -> tuple[float, float]:
    """In the REPL (a pty): the first command right after the prompt appears, and after `wait` s
    at the prompt (the robot warms in the background meanwhile). Seconds from Enter to the next
    prompt, each in a fresh process."""
    import pexpect
    out = []
    for pause in (0.0, wait):
        with tempfile.TemporaryDirectory() as tmp:
            child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--seed", "1", "--user", "bench"], env=_env(tmp),
                                  cwd=tmp, encoding="utf-8", timeout=120, dimensions=(50, 200))
            child.expect("fbcli>")
            time.sleep(pause)
            t = time.perf_counter()
            child.sendline("put the cube in the middle of the table")
            child.expect("correct me")
            child.expect("fbcli>")
            out.append(time.perf_counter() - t)
            child.sendcontrol("d")
            child.expect(pexpect.EOF)
    return out[0], out[1]


def first_prompt() -> float:
    import pexpect
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--user", "bench"], env=_env(tmp), cwd=tmp,
                              encoding="utf-8", timeout=60)
        child.expect("fbcli>")
        dt = time.perf_counter() - t
        child.sendcontrol("d")
        child.expect(pexpect.EOF)
    return dt


def naive_imports() -> float:
    code = "import numpy, scipy.stats, pybullet, lark, prompt_toolkit, rich"
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], capture_output=True)
    return time.perf_counter() - t


def script_100() -> float:
    lines = []
    for i in range(10):
        lines.append("put the cube in the middle of the table")
        lines.extend(CORRECTIONS)
        lines.append("OK")
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "fbcli", "--seed", "1", "--user", "bench"],
                       input="\n".join(lines[:100]) + "\n", capture_output=True, text=True, env=_env(tmp), cwd=tmp)
        return time.perf_counter() - t


def main() -> None:
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    fp = [first_prompt() for _ in range(5)]
    ni = [naive_imports() for _ in range(5)]
    print(f"start to first prompt:      median {statistics.median(fp) * 1e3:.0f} ms "
          f"(naive import of numpy, scipy.stats, pybullet, lark, prompt_toolkit, rich: "
          f"{statistics.median(ni) * 1e3:.0f} ms)")
    now, later = first_command()
    print(f"first command in the REPL:  {now * 1e3:.0f} ms typed at once, {later * 1e3:.0f} ms typed 1.5 s "
          f"after the prompt")
    print(f"100-line script end to end: {script_100():.2f} s")
    by_kind = turn_latency()
    print(f"turns via --json (load average {os.getloadavg()[0]:.1f}):")
    for k in KINDS:
        xs = by_kind[k]
        print(f"  {k:38s} n={len(xs):3d}  p50 {statistics.median(xs) * 1e3:7.1f} ms  p95 {pct(xs, 0.95) * 1e3:7.1f} ms")


if __name__ == "__main__":
    main()
