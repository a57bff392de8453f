"""Reproduce the paper's Tables I and II beside its numbers, and write Fig. 5 as ASCII to docs/fig5.txt.

    python bench/paper_tables.py            # prints both tables (paper rules and adaptive) and writes docs/fig5.txt
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fbcli.params import ParamSpec, new_model  # noqa: E402
from fbcli.params.paper import TABLE_I, TABLE_II, fig5, replay  # noqa: E402

SPEC = ParamSpec("p", 0.0, 1.0, "m")   # the tables' p is already normalised


def table(title: str, rows_by_rules: dict) -> str:
    out = [title, "", "| paper p | said at p | ours p (paper rules) | delta | dispersion after | "
           "ours p (adaptive) | delta | dispersion after |", "|---|---|---|---|---|---|---|---|"]
    paper, adaptive = rows_by_rules["paper"], rows_by_rules["adaptive"]
    for a, b in zip(paper, adaptive):
        clip = lambda r: " (edge)" if r.model.center in (0.0, 1.0) or (r.p + r.delta) in (0.0, 1.0) else ""
        out.append(f"| {a.step.paper_p:.3f} | {a.step.words} | {a.p:.3f} | {a.delta:+.3f}{clip(a)} | "
                   f"{a.dispersion_after:.4f} | {b.p:.3f} | {b.delta:+.3f}{clip(b)} | {b.dispersion_after:.4f} |")
    return "\n".join(out)


def plot(models, width: int = 72, height: int = 9) -> str:
    """One panel per density, each scaled to its own peak (printed), on a shared x axis [0, 1]."""
    x = (np.arange(width) + 0.5) / width
    lines = []
    for i, m in enumerate(models):
        f = m.density(x)
        peak = float(f.max())
        lines.append(f"step {i}: alpha={m.alpha}, beta={m.beta}, mean={m.center:.3f}, sigma={m.dispersion:.4f}"
                     + ("" if i == 0 else f", sigma/previous={m.dispersion / models[i - 1].dispersion:.3f}")
                     + f", peak f={peak:.1f}")
        levels = np.round(f / peak * height).astype(int)
        for row in range(height, 0, -1):
            lines.append("|" + "".join("#" if lv >= row else " " for lv in levels))
        lines.append("+" + "-" * width)
    ticks = [" "] * (width + 1)
    for t in (0.0, 0.25, 0.5, 0.75, 1.0):
        col = min(int(round(t * width)), width)
        for j, ch in enumerate(f"{t:g}"):
            if col + j <= width:
                ticks[col + j] = ch
    lines.append("".join(ticks))
    return "\n".join(lines)


def main() -> None:
    for title, tab, fam in (("Table I: position feedback, L-R fuzzy number (centre 0.5, alpha 0.225)", TABLE_I, "fuzzy"),
                            ("Table II: position feedback, beta (alpha = beta = 10, integer)", TABLE_II, "beta")):
        rows = {r: replay(tab, new_model(fam), SPEC, rules=r) for r in ("paper", "adaptive")}
        print(table(title, rows))
        print()
    models = fig5(new_model("beta"), SPEC)
    text = ("Fig. 5 (reproduced): the beta density after successive corrections 'more to the right'\n"
            "(level 3, c3 = 1, paper rules: mean = corrected value, sigma halved, integer alpha, beta).\n"
            "Written by `python bench/paper_tables.py`.\n\n" + plot(models) + "\n")
    (ROOT / "docs" / "fig5.txt").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
