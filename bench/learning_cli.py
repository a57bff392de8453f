"""The learning targets measured as an operator meets them: a simulated operator talks to `fbcli --json`
(the real session, grammar, task database and PyBullet arm) and corrects place.x until it is within
the tolerance, then says OK. Slower than bench/params.py (every command runs the arm), so fewer trials.

    python bench/learning_cli.py [--trials 10] [--seed 5]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fbcli.params.simulate import MAX_CORRECTIONS, NOMINAL, TOLERANCE, hedge  # noqa: E402

COMMAND = "put the cube in the middle of the table"
WORDS = {1: "a tiny bit more to the", 2: "a little more to the", 3: "more to the", 4: "much more to the",
         5: "very much more to the"}


class Fbcli:
    """One `fbcli --json` process (one user): a line in, one Turn JSON line out."""

    def __init__(self, db: str, user: str, family: str, seed: int, rules: str):
        exe = str(Path(sys.executable).with_name("fbcli"))
        self.p = subprocess.Popen([exe, "--json", "--db", db, "--user", user, "--model", family,
                                   "--seed", str(seed), "--rules", rules],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1,
                                  env=dict(os.environ, COLUMNS="100"))

    def say(self, line: str) -> dict:
        self.p.stdin.write(line + "\n")
        self.p.stdin.flush()
        return json.loads(self.p.stdout.readline())

    def close(self) -> None:
        self.p.stdin.close()
        self.p.wait(timeout=60)


def run(fb: Fbcli, target: float) -> int | None:
    """One execution: the command, corrections of place.x until within TOLERANCE, OK. None if it failed."""
    t = fb.say(COMMAND)
    if not t["ok"]:
        return None
    x = t["parameters"]["place.x"]["value"]
    n = 0
    while abs(target - x) > TOLERANCE and n < MAX_CORRECTIONS:
        e = target - x
        t = fb.say(f"{WORDS[hedge(e, NOMINAL)]} {'right' if e > 0 else 'left'}")
        if not t["ok"]:
            return None
        x = t["parameters"]["place.x"]["value"]
        n += 1
    fb.say("OK")
    return n


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--later", type=int, default=3)
    ap.add_argument("--rules", default="adaptive")
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    print(f"Simulated operator through fbcli --json: {a.trials} targets of place.x uniform on [0.15, 0.85],")
    print(f"'right' within {TOLERANCE} (normalised; 1.6 cm of table), hedges by error size {NOMINAL}; rules {a.rules}.\n")
    print("| model | first run: median (p90) | later runs with none | re-teach after 0.3: median (p90) "
          "| newcomer after 3 operators: median (p90) |")
    print("|---|---|---|---|---|")
    for family in ("fuzzy", "beta"):
        first, later, reteach, newcomer = [], [], [], []
        with tempfile.TemporaryDirectory() as tmp:
            for i in range(a.trials):
                t = float(rng.uniform(0.15, 0.85))
                fb = Fbcli(f"{tmp}/own{i}.sqlite3", "ana", family, a.seed + i, a.rules)
                first.append(run(fb, t))
                later += [run(fb, t) == 0 for _ in range(a.later)]
                reteach.append(run(fb, t + 0.3 if t < 0.5 else t - 0.3))
                fb.close()
                lab = f"{tmp}/lab{i}.sqlite3"
                for k, user in enumerate(("bea", "carl", "dora")):
                    fb = Fbcli(lab, user, family, 100 * a.seed + 10 * i + k, a.rules)
                    run(fb, t + float(rng.uniform(-0.03, 0.03)))
                    fb.close()
                fb = Fbcli(lab, "eli", family, 1000 + i, a.rules)
                newcomer.append(run(fb, t + float(rng.uniform(-0.03, 0.03))))
                fb.close()

        def stat(xs):
            xs = np.array([x if x is not None else MAX_CORRECTIONS for x in xs])
            return f"{np.median(xs):.0f} ({np.percentile(xs, 90):.0f})"
        print(f"| {family} | {stat(first)} | {np.mean(later):.0%} | {stat(reteach)} | {stat(newcomer)} |")


if __name__ == "__main__":
    main()
