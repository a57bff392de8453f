"""Session turns end to end: each kind of turn through --json, the REPL's first command, start-up, a script.

Run: .venv/bin/python bench/session.py   (prints a table; results go in docs/benchmarks.md)

Each kind of turn (bench/turns.py: command, held position correction, speed correction, OK,
correction after let go) is timed from writing its line to `fbcli --json` to reading its Turn
JSON; the REPL's first command on a pseudo-terminal from Enter to the prompt after its answer
(in a fresh process each time, with the grammar cache of an earlier run, as a user has it).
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


CPR_ASK, CPR_ANSWER = "\x1b[6n", "\x1b[1;1R"    # a terminal's cursor position report (ANSI DSR 6)


def _expect(child, pattern: str) -> None:
    """Wait for `pattern`, answering prompt-toolkit's cursor position requests as a terminal
    does (unanswered, prompt-toolkit waits up to a second for them after each line)."""
    while child.expect_exact([pattern, CPR_ASK]) == 1:
        child.send(CPR_ANSWER)


def grammar_cache() -> str:
    """A user cache dir holding the grammar's tables, as after fbcli's first run on a machine."""
    cache = tempfile.mkdtemp(prefix="fbcli-bench-cache-")
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(_env(tmp), XDG_CACHE_HOME=cache)
        subprocess.run([sys.executable, "-m", "fbcli", "parse", "OK"], env=env, cwd=tmp, capture_output=True,
                       check=True)
    return cache


def first_command(pause: float, cache: str | None) -> tuple[float, float]:
    """In the REPL on a pty: (start -> prompt, Enter -> the answer's next prompt) of the first
    command, typed `pause` s after the prompt appears, in a fresh process; `cache`: the grammar
    cache dir (None: a cold one, as at the very first run after installing)."""
    import pexpect
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(_env(tmp), XDG_CACHE_HOME=cache or tmp)
        t0 = time.perf_counter()
        child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--seed", "1", "--user", "bench"], env=env,
                              cwd=tmp, encoding="utf-8", timeout=120, dimensions=(50, 200))
        _expect(child, "fbcli>")
        prompt = time.perf_counter() - t0
        time.sleep(pause)
        t = time.perf_counter()
        child.sendline("put the cube in the middle of the table")
        _expect(child, "correct me")
        _expect(child, "fbcli>")
        answer = time.perf_counter() - t
        child.sendcontrol("d")
        child.expect(pexpect.EOF)
    return prompt, answer


def first_prompt() -> float:
    import pexpect
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--user", "bench"], env=_env(tmp), cwd=tmp,
                              encoding="utf-8", timeout=60)
        _expect(child, "fbcli>")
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
    load0 = os.getloadavg()[0]
    by_kind = turn_latency()
    rows = [(f"{k} (--json)", by_kind[k]) for k in KINDS]
    cache = grammar_cache()
    prompts = []
    for label, pause, c, n in (("typed at once", 0.0, cache, 5), ("typed 1.5 s after the prompt", 1.5, cache, 5),
                               ("typed at once, cold grammar cache (first run after installing)", 0.0, None, 1)):
        runs = [first_command(pause, c) for _ in range(n)]
        prompts += [p for p, _ in runs]
        rows.append((f"first command in the REPL (pty), {label}: Enter -> answer", [a for _, a in runs]))
    print(f"load average {load0:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; ms")
    print("| turn | n | p50 | p95 |")
    print("|---|---|---|---|")
    for label, xs in rows:
        print(f"| {label} | {len(xs)} | {statistics.median(xs) * 1e3:.1f} | {pct(xs, 0.95) * 1e3:.1f} |")
    fp = [first_prompt() for _ in range(5)]
    ni = [naive_imports() for _ in range(5)]
    print(f"start to first prompt: median {statistics.median(fp + prompts) * 1e3:.0f} ms "
          f"(naive import of numpy, scipy.stats, pybullet, lark, prompt_toolkit, rich: "
          f"{statistics.median(ni) * 1e3:.0f} ms)")
    print(f"100-line script end to end: {script_100():.2f} s")


if __name__ == "__main__":
    main()
