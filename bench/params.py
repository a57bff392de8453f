"""Benchmarks of fbcli.params: sampling speed and acceptance, the cost of one update, and learning
with a simulated operator (paper rules against adaptive rules, fuzzy and beta).

    python bench/params.py            # every table (a few minutes on 2 cores)
    python bench/params.py learning   # only the learning table (also: sampling, updates, steps)
    python bench/params.py learning steps --seed 31337   # on operators drawn from another seed

The constants of the default rules were chosen on the default seeds (learning 2024, steps 7):
`--seed` draws other operators, the held-out check of those choices (docs/benchmarks.md).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from fbcli.params import (Beta, ParamSpec, acceptance_rate, new_model, position_feedback,  # noqa: E402
                          sample, sample_batch)
from fbcli.params.simulate import NOMINAL, TOLERANCE, newcomer, trial  # noqa: E402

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


def learning(trials: int = 200, later: int = 10, seed: int = 2024) -> None:
    print(f"Learning with a simulated operator: {trials} hidden targets uniform on [0.1, 0.9]; hedge = the level whose")
    print(f"nominal size {NOMINAL} is nearest the error (log scale); 'right' = within {TOLERANCE};")
    print(f"an approval ('OK') after each run reaches the target (except where noted); {later} later runs;")
    print("then the target moves by 0.3 (re-teach). Newcomer: three operators each teach a target within")
    print("0.03 of one place, then a fourth, whose target is also within 0.03, runs the task once.")
    print("At most 40 corrections a run (a run that hits it counts 40). place.x floor 0.005 (the library's).\n")
    print("| model | rules | first run: median (p90) | later runs right with none | "
          "re-teach: median (p90) | newcomer: median (p90) | newcomer, no shared priors |")
    print("|---|---|---|---|---|---|---|")
    spec = ParamSpec("place.x", 0.0, 0.8, "m", floor=0.005)
    for fam in ("fuzzy", "beta"):
        for rules, appr in (("paper", True), ("paper", False), ("adaptive", True)):
            rng = np.random.default_rng(seed)
            res, new, alone = [], [], []
            for _ in range(trials):
                t = float(rng.uniform(0.1, 0.9))
                res.append(trial(new_model(fam), spec, t, t + 0.3 if t < 0.5 else t - 0.3, rng, rules,
                                 later=later, approval=appr))
                if appr:
                    new.append(newcomer(fam, spec, t, rng, rules))
                    alone.append(newcomer(fam, spec, t, rng, rules, shared=False))
            f = np.array([r.first for r in res])
            lr = np.mean([r.later_right for r in res])
            rt = np.array([r.reteach for r in res])
            label = rules + ("" if appr else ", no approval")

            def stat(xs):
                return f"{np.median(xs):.0f} ({np.percentile(xs, 90):.0f})" if len(xs) else "-"
            print(f"| {fam} | {label} | {stat(f)} | {lr:.0%} | {stat(rt)} | {stat(np.array(new))} | "
                  f"{stat(np.array(alone))} |")
    print()


def accuracy(sequences: int = 200, length: int = 200) -> None:
    """Accuracy feedback: wrong-way steps, flat fall-backs and non-finite numbers over random words."""
    import math
    from fbcli.params import accuracy_feedback, approve, rules as R
    from fbcli.params.beta import sigma_max
    print(f"Accuracy feedback: {sequences} random sequences of {length} words each (faster / more slowly / harder /")
    print("with more care at random levels, runs of the same word, an OK now and then), from the library's")
    print("defaults (centre 0.3). Wrong way: the centre or the value in use moved against the word; sigma")
    print("against eq. (10) (beta; unless held by its bounds); flat: a beta that fell to Beta(1, 1).\n")
    print("| model | rules | steps | wrong-way centre | wrong-way value | wrong-way sigma | flat | max spread | non-finite |")
    print("|---|---|---|---|---|---|---|---|---|")
    spec = ParamSpec("speed", 5.0, 100.0, "%", constants=(0.125, 0.25, 0.5, 1.0, 2.0), floor=0.01)
    for fam in ("fuzzy", "beta"):
        for rules in ("paper", "adaptive"):
            rng = np.random.default_rng(11)
            n = wc = wv = ws = flat = bad = 0
            top = 0.0
            for _ in range(sequences):
                m = new_model(fam, 0.3)
                v = m.center
                for _ in range(length):
                    if rng.random() < 0.05:
                        m = approve(m, spec, v, rules=rules).model
                        continue
                    d, level = int(rng.choice([1, -1])), int(rng.integers(1, 6))
                    for _ in range(int(rng.integers(1, 6)) if rng.random() < 0.3 else 1):
                        u = accuracy_feedback(m, spec, v, d, level, rules=rules)
                        nm = u.model
                        n += 1
                        wc += d * (nm.center - m.center) < -1e-12
                        wv += d * (u.value - v) < 0
                        if fam == "beta":
                            cap = min(R.spread_cap(m, spec), sigma_max(nm.center))
                            held = (d > 0 and nm.dispersion >= 0.97 * cap) or \
                                   (d < 0 and nm.dispersion <= 1.2 * spec.floor)
                            ws += d * (nm.dispersion - m.dispersion) < -1e-12 and (rules == "paper" or not held)
                        flat += fam == "beta" and nm.alpha == 1 and nm.beta == 1
                        bad += not all(math.isfinite(x) for x in nm.spreads())
                        top = max(top, max(nm.spreads()))
                        m, v = nm, u.value
            print(f"| {fam} | {rules} | {n} | {wc} | {wv} | {ws if fam == 'beta' else '-'} | {flat} | "
                  f"{top:.3g} | {bad} |")
    print()


def steps(trials: int = 200, changes: int = 5, seed: int = 7) -> None:
    """Learned hedge steps: an operator whose words mean half, the same, or twice the nominal sizes."""
    from fbcli.params import rules as R
    from fbcli.params.simulate import run_once
    print(f"Learned hedge steps (adaptive rules): {trials} operators, each teaches a target, then changes "
          f"their mind by 0.3, {changes} times;")
    print("mean corrections per change of mind, with the steps learned (STEP_GAIN "
          f"{R.STEP_GAIN}) and with them frozen.\n")
    print("| operator's hedges mean | model | steps | change 1 | change 2 | change 3 | change 4 | change 5 |")
    print("|---|---|---|---|---|---|---|---|")
    spec = ParamSpec("place.x", 0.0, 0.8, "m", floor=0.005)
    gain = R.STEP_GAIN
    try:
        for scale in (0.5, 1.0, 2.0):
            nominal = tuple(n * scale for n in NOMINAL)
            for fam in ("fuzzy", "beta"):
                for learn in (True, False):
                    R.STEP_GAIN = gain if learn else 1.0
                    rng = np.random.default_rng(seed)
                    rows = []
                    for _ in range(trials):
                        t = float(rng.uniform(0.1, 0.9))
                        m = run_once(new_model(fam), spec, t, rng, "adaptive", nominal=nominal).model
                        row = []
                        for _ in range(changes):
                            t = t + 0.3 if t < 0.5 else t - 0.3
                            ep = run_once(m, spec, t, rng, "adaptive", nominal=nominal)
                            row.append(ep.corrections)
                            m = ep.model
                        rows.append(row)
                    means = " | ".join(f"{v:.2f}" for v in np.mean(rows, axis=0))
                    print(f"| x{scale:g} | {fam} | {'learned' if learn else 'frozen'} | {means} |")
    finally:
        R.STEP_GAIN = gain
    print()


if __name__ == "__main__":
    args = sys.argv[1:]
    seed = None
    if "--seed" in args:
        i = args.index("--seed")
        seed = int(args[i + 1])
        del args[i:i + 2]
    which = args or ["sampling", "updates", "accuracy", "learning", "steps"]
    for w in which:
        fn = {"sampling": sampling, "updates": updates, "accuracy": accuracy, "learning": learning, "steps": steps}[w]
        if seed is not None and w in ("learning", "steps"):
            print(f"(operators drawn from seed {seed})")
            fn(seed=seed)
        else:
            fn()
