#!/usr/bin/env python3
"""Voice benchmark: the issue's targets on the held-out part of every fixture set, and speed.

    .venv/bin/python bench/voice.py [--jobs 2] [--part held|calib] [--all] [--no-timing] [--noisy-timing]
                                    [--set option=value ...]

Decodes what scripts/calibrate_voice.py decodes (cached in tests/data/voice/.cache/; `--all`: in
all seven conditions, not only the calibration's three), then
prints, per set and condition, the outcomes under the shipped calibration
(fbcli/voice/calibration.py): act right / act wrong / confirm / refuse. Then a timing pass
over the clean held-out recordings in this process: CPU and wall real-time factor, and the
latency from the end of the recording to the answer (the whole decode runs after the
recording stops: push-to-talk); `--noisy-timing`: the same CPU figure for the held natural
recordings at 10 dB, and the front end's share. Figures go to docs/benchmarks.md ("Voice") and docs/voice.md.
"""
from __future__ import annotations

import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))


def pct(a: int, n: int) -> str:
    return f"{a}/{n} ({100.0 * a / n:.0f} %)" if n else "-"


def outcome_table(rows, cal, parse, part: str) -> None:
    from fbcli.voice import evaluate
    print(f"### Outcomes on the {part} part (act right / act WRONG / confirm / refuse)\n")
    print("| set | kind | " + " | ".join(evaluate.CONDITIONS) + " |")
    print("|---|---|" + "---|" * len(evaluate.CONDITIONS))
    for s in evaluate.SETS:
        for ig in (True, False):
            cells = []
            for c in evaluate.CONDITIONS:
                sel = [r for r in rows if r["set"] == s and r["part"] == part and r["condition"] == c
                       and r["in_grammar"] == ig]
                if not sel:
                    cells.append("")
                    continue
                t = evaluate.tally(sel, cal, parse)
                cells.append(f"{t['act_right']} / **{t['act_wrong']}** / {t['confirm']} / {t['refuse']} of {t['n']}")
            if any(cells):
                print(f"| {s} | {'in grammar' if ig else 'out of grammar'} | " + " | ".join(cells) + " |")
    print()


def targets(rows, cal, parse, part: str) -> None:
    from fbcli.voice import evaluate
    print(f"### Targets ({part} part)\n")
    print("| target | measured |")
    print("|---|---|")
    oog = [r for r in rows if r["part"] == part and not r["in_grammar"]]
    t = evaluate.tally(oog, cal, parse)
    print(f"| 0 wrong acts, out-of-grammar, every set and condition | {t['act_wrong']} of {t['n']} acted on |")
    ig10 = [r for r in rows if r["part"] == part and r["in_grammar"]
            and r["condition"] in ("clean", "white20", "white10", "babble20", "babble10")]
    t = evaluate.tally(ig10, cal, parse)
    print(f"| 0 wrong acts, in grammar, SNR >= 10 dB (all sets) | {t['act_wrong']} of {t['n']} |")
    for s, cond, label, need in (("natural", "clean", "natural voices clean: act or confirm >= 99 %, act >= 95 %", None),
                                 ("natural", "white10", "natural voices, white 10 dB: act or confirm >= 90 %", None),
                                 ("natural", "babble10", "natural voices, babble 10 dB: act or confirm >= 90 %", None),
                                 ("espeak", "clean", "espeak-ng voices clean: act or confirm >= 90 %", None)):
        sel = [r for r in rows if r["part"] == part and r["in_grammar"] and r["set"] == s and r["condition"] == cond]
        t = evaluate.tally(sel, cal, parse)
        ac = t["act_right"] + t["confirm_right"]
        print(f"| {label} | act or confirm (right) {pct(ac, t['n'])}, act {pct(t['act_right'], t['n'])}, "
              f"wrong acts {t['act_wrong']} |")
    print()


def timing(parse) -> None:
    from fbcli.voice import evaluate
    from fbcli.voice.engine import compile_grammar, open_recognizer
    from fbcli.voice.models import find_model
    model = find_model("en")
    with tempfile.TemporaryDirectory() as td:
        t = time.perf_counter()
        g = compile_grammar(model, directory=Path(td))
        cold = time.perf_counter() - t
        t = time.perf_counter()
        compile_grammar(model, directory=Path(td))
        warm = time.perf_counter() - t
    rec = open_recognizer("en")
    from fbcli.voice import audio
    lat, cpus, cpu, secs = [], [], 0.0, 0.0
    for s in evaluate.SETS:
        for fx in evaluate.fixtures(s):
            if fx.part != "held":
                continue
            a = audio.load(fx.path)
            c0 = resource.getrusage(resource.RUSAGE_SELF).ru_utime
            t0 = time.perf_counter()
            rec.recognise(a)
            lat.append(time.perf_counter() - t0)
            cpus.append(resource.getrusage(resource.RUSAGE_SELF).ru_utime - c0)
            cpu += cpus[-1]
            secs += a.seconds
    q = statistics.quantiles(lat, n=20)
    print("### Speed (clean held-out recordings, this process)\n")
    print("| measure | value |")
    print("|---|---|")
    print(f"| grammar build cold / cached ({g.states} states, {g.arcs} arcs) | {cold * 1000:.0f} / {warm * 1000:.0f} ms |")
    print(f"| decoder start-up (model + FSG + phone loop) | {rec.startup_seconds * 1000:.0f} ms |")
    print(f"| utterances | {len(lat)} ({secs:.1f} s of audio) |")
    print(f"| real-time factor, CPU time / audio time | {cpu / secs:.3f} |")
    print(f"| real-time factor, wall time / audio time | {sum(lat) / secs:.3f} |")
    print(f"| end of recording -> answer, wall, p50 / p95 | {statistics.median(lat) * 1000:.0f} / {q[18] * 1000:.0f} ms |")
    qc = statistics.quantiles(cpus, n=20)
    print(f"| end of recording -> answer, CPU time (a core of its own), p50 / p95 | "
          f"{statistics.median(cpus) * 1000:.0f} / {qc[18] * 1000:.0f} ms |")
    with open("/proc/loadavg") as f:
        print(f"| load average during the run | {f.read().split()[0]} |")
    print()


def noisy_timing() -> None:
    """CPU real-time factor of the held natural recordings at white and babble 10 dB, and of the
    front end alone (denoise.prepare) on them: what noise costs."""
    from fbcli.voice import denoise, evaluate
    from fbcli.voice.engine import open_recognizer
    rec = open_recognizer("en")
    fxs = evaluate.fixtures("natural")
    print("### Speed, noisy held-out recordings (natural, this process)\n")
    print("| condition | utterances | CPU RTF, all | CPU RTF, the front end |")
    print("|---|---|---|---|")
    for condition in ("white10", "babble10"):
        audios = [evaluate.noisy(fx, condition, fxs) for fx in fxs if fx.part == "held"]
        secs = sum(a.seconds for a in audios)
        c0 = resource.getrusage(resource.RUSAGE_SELF).ru_utime
        for a in audios:
            rec.recognise(a)
        c1 = resource.getrusage(resource.RUSAGE_SELF).ru_utime
        for a in audios:
            denoise.prepare(a, None, rec.front)
        c2 = resource.getrusage(resource.RUSAGE_SELF).ru_utime
        print(f"| {condition} | {len(audios)} | {(c1 - c0) / secs:.3f} | {(c2 - c1) / secs:.3f} |")
    with open("/proc/loadavg") as f:
        print(f"\nload average: {f.read().split()[0]}\n")


def main(argv: list[str]) -> int:
    import calibrate_voice
    from fbcli.language import parse
    from fbcli.voice.decoder import default_calibration
    jobs = int(argv[argv.index("--jobs") + 1]) if "--jobs" in argv else 2
    part = argv[argv.index("--part") + 1] if "--part" in argv else None     # None: both
    # --all: every condition of evaluate.CONDITIONS (20, 10, 5 dB)
    conditions = calibrate_voice.evaluate.CONDITIONS if "--all" in argv else calibrate_voice.CONDITIONS
    # only the part asked for; `--set option=value` as scripts/calibrate_voice.py takes it (e.g. mllr=none)
    rows = calibrate_voice.decoded(jobs, conditions=conditions, part=part, settings=calibrate_voice.settings_of(argv))
    cal = default_calibration()
    parts = [part] if part else ["held", "calib"]
    for part in parts:
        targets(rows, cal, parse, part)
        outcome_table(rows, cal, parse, part)
    if "--no-timing" not in argv:
        timing(parse)
    if "--noisy-timing" in argv:
        noisy_timing()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
