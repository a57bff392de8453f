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


def _env(tmp: str) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=os.path.join(tmp, "db.sqlite3"), XDG_DATA_HOME=tmp, XDG_CACHE_HOME=tmp,
               XDG_CONFIG_HOME=tmp, NO_COLOR="1", TERM="xterm")
    return env


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def turn_latency(n_commands: int = 10, per_command: int = 8) -> tuple[list[float], list[float]]:
    """Wall time from writing a line to reading its Turn JSON, for corrections and for commands."""
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.Popen([sys.executable, "-m", "fbcli", "--json", "--seed", "1", "--user", "bench"],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=_env(tmp), cwd=tmp)

        def ask(line: str) -> float:
            t = time.perf_counter()
            p.stdin.write(line + "\n")
            p.stdin.flush()
            json.loads(p.stdout.readline())
            return time.perf_counter() - t

        ask("put the cube in the middle of the table")      # warm-up: builds the scene
        ask("OK")
        cmd, cor = [], []
        for i in range(n_commands):
            cmd.append(ask("put the cube in the middle of the table"))
            for c in CORRECTIONS[:per_command]:
                cor.append(ask(c))
            ask("OK")
        p.stdin.close()
        p.wait()
    return cor, cmd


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
    fp = [first_prompt() for _ in range(5)]
    ni = [naive_imports() for _ in range(5)]
    print(f"start to first prompt:      median {statistics.median(fp) * 1e3:.0f} ms "
          f"(naive import of numpy, scipy.stats, pybullet, lark, prompt_toolkit, rich: "
          f"{statistics.median(ni) * 1e3:.0f} ms)")
    print(f"100-line script end to end: {script_100():.2f} s")
    cor, cmd = turn_latency()
    print(f"correction turn via --json: n={len(cor)} p50 {statistics.median(cor) * 1e3:.1f} ms, "
          f"p95 {pct(cor, 0.95) * 1e3:.1f} ms")
    print(f"command turn via --json:    n={len(cmd)} p50 {statistics.median(cmd) * 1e3:.1f} ms, "
          f"p95 {pct(cmd, 0.95) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
