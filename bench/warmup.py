"""Does the REPL's background parser warm-up (fbcli/warmup.py) still pay? With and without, alternated.

Run: .venv/bin/python bench/warmup.py [--runs N]   (prints the figures for docs/benchmarks.md)

1. In-process, fresh interpreters: the first parse of each of warmup.COMMON's sentences in a
   Parser just loaded from the grammar cache (what the warm-up takes off a first turn), against a
   parse of the same sentence once warmed.
2. The REPL on a pseudo-terminal, a fresh process per run, the grammar cache of an earlier run
   (as a user has it), runs with and without the warm-up alternated: Enter -> the next prompt for
   the first command ("put the cube in the middle of the table") typed at once and 1.5 s after
   the prompt, then its first corrections ("not so slowly", "a little more to the left").
   "Without" is the same fbcli started the same way with warmup.COMMON emptied (an earlier
   version of this bench imported fbcli.frontend before the prompt for it, which took part of the
   start-up off "without"'s first command typed at once and favoured it by 30-80 ms).
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.append(os.path.dirname(os.path.abspath(__file__)))    # bench/session.py (after the package)
from session import _env, _expect, grammar_cache, pct  # noqa: E402

LINES = ("put the cube in the middle of the table", "not so slowly", "a little more to the left")
# the same start as `-m fbcli` (fbcli.cli, everything else imported as lazily), with nothing to warm
WITHOUT = "import sys, fbcli.warmup as w; w.COMMON = (); from fbcli.cli import main; sys.exit(main())"

FIRST_PARSES = """
import json, time
from fbcli.language import Parser
from fbcli.warmup import COMMON
p = Parser()
p.parse("OK")                     # the parser's own first-use costs aside
first, again = [], []
for text in COMMON:
    t = time.perf_counter(); p.parse(text); first.append(time.perf_counter() - t)
    t = time.perf_counter(); p.parse(text); again.append(time.perf_counter() - t)
print(json.dumps([first, again]))
"""


def first_parses(n: int) -> tuple[list[float], list[float]]:
    """Per sentence of COMMON, over `n` fresh interpreters: its first parse, and a second one (s)."""
    import json
    first: list[float] = []
    again: list[float] = []
    for _ in range(n):
        out = subprocess.run([sys.executable, "-c", FIRST_PARSES], capture_output=True, text=True, check=True)
        f, a = json.loads(out.stdout)
        first += f
        again += a
    return first, again


def repl_run(warm: bool, pause: float, cache: str) -> list[float]:
    """One fresh REPL: Enter -> next prompt of each of LINES (s), the first typed `pause` s after the prompt."""
    import pexpect
    argv = ["-m", "fbcli"] if warm else ["-c", WITHOUT]
    with tempfile.TemporaryDirectory() as tmp:
        child = pexpect.spawn(sys.executable, [*argv, "--seed", "1", "--user", "bench"],
                              env=dict(_env(tmp), XDG_CACHE_HOME=cache), cwd=tmp, encoding="utf-8",
                              timeout=120, dimensions=(50, 200))
        _expect(child, "fbcli>")
        time.sleep(pause)
        out = []
        for line in LINES:
            t = time.perf_counter()
            child.sendline(line)
            _expect(child, "OK")          # every answer ends "... or say OK." / "Say OK to keep this ..."
            _expect(child, "fbcli>")
            out.append(time.perf_counter() - t)
        child.sendcontrol("d")
        child.expect(pexpect.EOF)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=6, help="REPL runs per variant and pause (alternated)")
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    first, again = first_parses(3)
    print(f"first parse of a COMMON sentence, freshly loaded parser (n {len(first)}): median "
          f"{statistics.median(first) * 1e3:.2f} ms, p95 {pct(first, 0.95) * 1e3:.2f}, max {max(first) * 1e3:.2f}; "
          f"sum over the {len(first) // 3} sentences {sum(first) / 3 * 1e3:.0f} ms; "
          f"once warmed: median {statistics.median(again) * 1e3:.3f} ms")
    cache = grammar_cache()
    res: dict[tuple[bool, float], list[list[float]]] = {}
    for _ in range(args.runs):
        for pause in (0.0, 1.5):
            for warm in (True, False):                      # alternated: the load drifts alike for both
                res.setdefault((warm, pause), []).append(repl_run(warm, pause, cache))
    print(f"load average {load0:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          "Enter -> next prompt, ms, median (p95)")
    print("| first line typed | warm-up | n | " + " | ".join(LINES) + " |")
    print("|---|---|---|" + "---|" * len(LINES))
    for pause in (0.0, 1.5):
        for warm in (True, False):
            runs = res[(warm, pause)]
            cells = [f"{statistics.median(xs) * 1e3:.0f} ({pct(xs, 0.95) * 1e3:.0f})" for xs in zip(*runs)]
            when = "at once" if pause == 0 else f"{pause} s after the prompt"
            print(f"| {when} | {'on' if warm else 'off'} | {len(runs)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
