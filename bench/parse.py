"""Parse latency per utterance (p50/p99 over tests/data/utterances.tsv), grammar load time, and the
latency of a failed parse with its nearest-sentence fallback (p50/p95).

    python bench/parse.py [--rounds N] [--load-runs N]
    python bench/parse.py --in-grammar [--rounds N] [--root CHECKOUT]   # the in-grammar parse only

`--in-grammar` times the in-grammar table alone (no load times, no fallback set: seconds, not
minutes), one line of JSON; `--root` times another checkout's fbcli on the same table (to compare
two checkouts interleaved, docs/benchmarks.md).

The fallback set: the paraphrase rows (tests/data/paraphrases.tsv) that do not parse, seeded near
misses of every paraphrase row (bench/paraphrase.py) that do not parse, and the out-of-domain list;
each is timed through `Parser.parse` (explanation, did-you-mean and fallback included).

Load times are measured in fresh interpreters: "cold" builds the tables with Lark (no cache),
"cached" reads fbcli's table cache (fbcli/language/cache.py) from a temporary cache dir.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TABLE = ROOT / "tests" / "data" / "utterances.tsv"

_LOAD = r"""
import json, sys, time
t0 = time.perf_counter()
from fbcli.language import Parser
t1 = time.perf_counter()
p = Parser(cache_dir=sys.argv[1], use_cache=sys.argv[2] == "cache")
t2 = time.perf_counter()
p.parse("un poco más a la izquierda")
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "load": t2 - t1, "first": t3 - t2, "lark": "lark" in sys.modules}))
"""


def _utterances() -> list[str]:
    rows = [line.split("\t")[0] for line in TABLE.read_text(encoding="utf-8").splitlines()
            if line.strip() and not line.startswith("#")]
    return rows


def _failing(parser) -> list[str]:
    """Utterances the grammar rejects: paraphrases, near misses of them, out-of-domain requests."""
    sys.path[:0] = [str(ROOT / "bench"), str(ROOT / "tests")]
    import paraphrase
    import paraphrase_table
    from fbcli.language import ParseError
    rows = paraphrase_table.rows()
    texts = [r.text for r in rows] + [t for t, _ in paraphrase.near_misses(rows)] + \
        [t for _, t in paraphrase.out_of_domain()]
    out = []
    for t in texts:
        try:
            parser.parse_exact(t)
        except ParseError:
            out.append(t)
    return out


def _pct(xs: list[float], q: float) -> float:
    """The `q` quantile of the sorted nanosecond times `xs`, in µs."""
    return xs[min(len(xs) - 1, int(q * len(xs)))] / 1000


def _in_grammar(parser, rounds: int) -> tuple[list[float], list[int]]:
    """Per-utterance medians and all samples (ns, sorted) of `rounds` parses of each in-grammar row,
    after one parse of each (the states' scanners made)."""
    from fbcli.language import ParseError
    per_utterance, samples = [], []
    for u in _utterances():
        try:
            parser.parse(u)
        except ParseError:
            pass
        ts = []
        for _ in range(rounds):
            t = time.perf_counter_ns()
            parser.parse(u)
            ts.append(time.perf_counter_ns() - t)
        samples += ts
        per_utterance.append(statistics.median(ts))
    return sorted(per_utterance), sorted(samples)


def _load_times(mode: str, cache_dir: str, runs: int) -> dict[str, float]:
    samples = []
    for _ in range(runs):
        r = subprocess.run([sys.executable, "-c", _LOAD, cache_dir, mode], capture_output=True, text=True,
                           check=True, cwd=ROOT)
        samples.append(json.loads(r.stdout))
    return {k: (statistics.median(s[k] for s in samples) if k != "lark" else any(s[k] for s in samples))
            for k in samples[0]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=20, help="parses of each utterance (default 20)")
    ap.add_argument("--load-runs", type=int, default=3, help="fresh interpreters per load measurement")
    ap.add_argument("--in-grammar", action="store_true", help="time the in-grammar table only (one JSON line)")
    ap.add_argument("--root", type=Path, default=ROOT, help="the checkout whose fbcli is timed (default: this one)")
    args = ap.parse_args()

    sys.path.insert(0, str(args.root))
    from fbcli.language import Parser, ParseError
    if args.in_grammar:
        per_utterance, _ = _in_grammar(Parser(), args.rounds)
        print(json.dumps({"root": str(args.root), "utterances": len(per_utterance), "rounds": args.rounds,
                          "p50_us": _pct(per_utterance, 0.50), "p99_us": _pct(per_utterance, 0.99)}))
        return 0

    with tempfile.TemporaryDirectory() as cache:
        cold = _load_times("nocache", cache, args.load_runs)
        _load_times("cache", cache, 1)                      # writes the cache
        cached = _load_times("cache", cache, args.load_runs)
        size = sum(p.stat().st_size for p in Path(cache).glob("grammar-*.fbcache"))
        parser = Parser(cache_dir=cache)

    utterances = _utterances()
    per_utterance, samples = _in_grammar(parser, args.rounds)
    pct = _pct

    failing = _failing(parser)
    fb = []
    for u in failing:
        for _ in range(max(1, args.rounds // 5)):
            t = time.perf_counter_ns()
            try:
                parser.parse(u)
            except ParseError:
                pass
            fb.append(time.perf_counter_ns() - t)
    fb.sort()

    try:
        import interegular  # noqa: F401
        inter = "yes (Lark validates terminals on a cold build)"
    except ImportError:
        inter = "no"
    from fbcli.language.grammar import HAVE_REGEX
    print(f"utterances: {len(utterances)}  rounds: {args.rounds}  python {sys.version.split()[0]}  "
          f"regex module: {'yes' if HAVE_REGEX else 'no'}  interegular: {inter}")
    print()
    print(f"{'measure':52} {'value':>12}")
    print(f"{'-' * 52} {'-' * 12}")
    rows = [
        ("parse p50 per utterance (µs)", pct(per_utterance, 0.50)),
        ("parse p99 per utterance (µs)", pct(per_utterance, 0.99)),
        ("parse p50 over all parses (µs)", pct(samples, 0.50)),
        ("parse p99 over all parses (µs)", pct(samples, 0.99)),
        ("import fbcli.language (ms)", cached["import"] * 1000),
        ("grammar load, cold: no cache (ms)", cold["load"] * 1000),
        ("grammar load, from the cache (ms)", cached["load"] * 1000),
        ("first parse after a cached load (ms)", cached["first"] * 1000),
        ("import + cached load + first parse (ms)", (cached["import"] + cached["load"] + cached["first"]) * 1000),
        ("cache file (kB)", size / 1000),
        (f"failed parse + fallback p50 ({len(failing)} utterances, ms)", pct(fb, 0.50) / 1000),
        ("failed parse + fallback p95 (ms)", pct(fb, 0.95) / 1000),
    ]
    for name, value in rows:
        print(f"{name:52} {value:12.1f}")
    print(f"Lark imported by a cached load: {'yes' if cached['lark'] else 'no'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
