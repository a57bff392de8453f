"""The latency of a failed parse with its fallback, as CPU time as well as wall time, for this
checkout or another (`--root`), so that two versions can be timed side by side under the same load.

The failing set is bench/parse.py's (the paraphrase rows, their seeded near misses and the
out-of-domain lists that the grammar does not parse), built from this checkout's tables whatever
`--root` is; each is timed once through `Parser.parse` (explanation, readings and fallback
included). On a shared machine the wall time is the load's; the thread's CPU time is not stretched
by it. Run two at once to compare versions:

    git archive 38b401f | tar -x -C /tmp/start
    python bench/fallback_latency.py --root /tmp/start & python bench/fallback_latency.py
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, default=HERE, help="the checkout whose fbcli is timed (default: this one)")
    args = ap.parse_args()
    root = str(args.root.resolve())
    sys.path[:0] = [root]
    # an editable install's finder would import this checkout's fbcli whatever sys.path says
    sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in getattr(f, "__module__", "").lower()]
    import fbcli.language as language
    if not language.__file__.startswith(root):
        raise SystemExit(f"fbcli imported from {language.__file__}, not {root}")
    sys.path[1:1] = [str(HERE / "bench")]
    from parse import _failing                  # bench/parse.py's set, from this checkout's tables

    from fbcli.language import ParseError, Parser
    parser = Parser()
    failing = _failing(parser)
    wall, cpu = [], []
    for u in failing:
        t0, c0 = time.perf_counter_ns(), time.thread_time_ns()
        try:
            parser.parse(u)
        except ParseError:
            pass
        wall.append(time.perf_counter_ns() - t0)
        cpu.append(time.thread_time_ns() - c0)

    def pct(xs, q):
        xs = sorted(xs)
        return xs[min(len(xs) - 1, int(q * len(xs)))] / 1e6
    print(f"{root}: {len(failing)} failed parses; wall p50 {pct(wall, .5):.1f} / p95 {pct(wall, .95):.1f} ms; "
          f"CPU p50 {pct(cpu, .5):.1f} / p95 {pct(cpu, .95):.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
