"""Benchmarks of fbcli.params: sampling speed and acceptance, the cost of one update, and learning
with a simulated operator (paper rules against adaptive rules, fuzzy and beta).

    python bench/params.py            # all three tables (about a minute on 2 cores)
    python bench/params.py learning   # only the learning table
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fbcli.params import (Beta, ParamSpec, acceptance_rate, new_model, position_feedback,  # noqa: E402
                          sample, sample_batch)
from fbcli.params.simulate import NOMINAL, TOLERANCE, trial  # noqa: E402

PLACE = ParamSpec("place.x", 0.0, 0.8, "m")


def rate(fn, n: int, repeat: int = 3) -> float:
    """Best of `repeat` runs: calls (or samples) per second."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return n / best


def sampling() -> None:
    from scipy import stats

    rng = np.random.default_rng(0)
    models = {"beta(10,10), sigma 0.109": new_model("beta"),
              "beta, sigma 0.109/2^6": Beta.fit(0.5, new_model("beta").dispersion / 64),
              "beta, sigma 0.109/2^10": Beta.fit(0.5, new_model("beta").dispersion / 1024, integer=False),
              "fuzzy L-R, alpha 0.225": new_model("fuzzy"),
              "fuzzy L-R, alpha 0.225/2^10": new_model("fuzzy", dispersion=0.225 / 1024)}
    print("Sampling: samples per second (best of 3) and acceptance rate of III.C\n")
    print("| model | method | samples/s | acceptance |")
    print("|---|---|---|---|")
    for name, m in models.items():
        for whole in (True, False):
            where = "whole [0,1]" if whole else "adaptive interval"
            n_s = 2000 if (not whole or acceptance_rate(m, whole_domain=True) > 0.01) else 50
            r = rate(lambda: [sample(m, rng, whole_domain=whole) for _ in range(n_s)], n_s)
            acc = acceptance_rate(m, whole_domain=whole)
            print(f"| {name} | paper, scalar, {where} | {r:,.0f} | {acc:.2%} |")
            n_b = 100_000 if acc > 0.01 else 2_000
            r = rate(lambda: sample_batch(m, rng, n_b, whole_domain=whole), n_b)
            print(f"| {name} | paper, vectorised, {where} | {r:,.0f} | {acc:.2%} |")
        if m.kind == "beta":
            a, b = m.alpha, m.beta
            print(f"| {name} | scipy.stats.beta.rvs, 1 at a time | "
                  f"{rate(lambda: [stats.beta.rvs(a, b, random_state=rng) for _ in range(2000)], 2000):,.0f} | - |")
            print(f"| {name} | scipy.stats.beta.rvs, size=100000 | "
                  f"{rate(lambda: stats.beta.rvs(a, b, size=100_000, random_state=rng), 100_000):,.0f} | - |")
            print(f"| {name} | numpy Generator.beta, 1 at a time | "
                  f"{rate(lambda: [rng.beta(a, b) for _ in range(20000)], 20000):,.0f} | - |")
            print(f"| {name} | numpy Generator.beta, size=100000 | "
                  f"{rate(lambda: rng.beta(a, b, 100_000), 100_000):,.0f} | - |")
    print()


def updates() -> None:
    print("One position-feedback update (eqs. 5, 11, 12): microseconds per call (best of 3, 2000 calls)\n")
    print("| model | rules | us/update |")
    print("|---|---|---|")
    models = {"fuzzy L-R": new_model("fuzzy"), "beta, integer (paper)": new_model("beta"),
              "beta, real": new_model("beta", integer=False)}
    for name, m in models.items():
        for rules in ("paper", "adaptive"):
            n = 2000
            r = rate(lambda: [position_feedback(m, PLACE, 0.4, 1, 2, rules=rules) for _ in range(n)], n)
            print(f"| {name} | {rules} | {1e6 / r:.1f} |")
    print()


def learning(trials: int = 200, later: int = 10) -> None:
    print(f"Learning with a simulated operator: {trials} hidden targets uniform on [0.1, 0.9]; hedge = the level whose")
    print(f"nominal size {NOMINAL} is nearest the error (log scale); 'right' = within {TOLERANCE};")
    print(f"an approval ('OK') after each run reaches the target (except where noted); {later} later runs;")
    print("then the target moves by 0.3. At most 40 corrections a run (a run that hits it counts 40).\n")
    print("| model | rules | floor | first run: median (p90) corrections | later runs right with none | "
          "re-teach: median (p90) corrections |")
    print("|---|---|---|---|---|---|")
    configs = [("paper", 0.01, True), ("paper", 0.01, False), ("adaptive", 0.01, True), ("adaptive", 0.005, True)]
    for fam in ("fuzzy", "beta"):
        for rules, floor, appr in configs:
            spec = ParamSpec("place.x", 0.0, 0.8, "m", floor=floor)
            rng = np.random.default_rng(2024)
            res = []
            for _ in range(trials):
                t = float(rng.uniform(0.1, 0.9))
                res.append(trial(new_model(fam), spec, t, t + 0.3 if t < 0.5 else t - 0.3, rng, rules,
                                 later=later, approval=appr))
            f = np.array([r.first for r in res])
            lr = np.mean([r.later_right for r in res])
            rt = np.array([r.reteach for r in res])
            label = rules + ("" if appr else ", no approval")
            fl = "-" if rules == "paper" else f"{floor:g}"
            print(f"| {fam} | {label} | {fl} | {np.median(f):.0f} ({np.percentile(f, 90):.0f}) | {lr:.0%} | "
                  f"{np.median(rt):.0f} ({np.percentile(rt, 90):.0f}) |")
    print()


if __name__ == "__main__":
    which = sys.argv[1:] or ["sampling", "updates", "learning"]
    for w in which:
        {"sampling": sampling, "updates": updates, "learning": learning}[w]()
