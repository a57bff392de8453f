"""Summaries of executions: per user and task key, and per model family and update rules (pure)."""
from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Any, Iterable

from fbcli.report.executions import Execution


def median(xs: list[int]) -> float | None:
    return float(statistics.median(xs)) if xs else None


@dataclass(frozen=True)
class Summary:
    """A sequence of executions in order (one user's task key, or one family and rules' first runs)."""

    executions: int
    corrections: int
    first: float | None                 # corrections on the first run (median over sequences)
    later: float | None                 # median corrections on the later runs
    first_clean: float | None           # the number of the first run with no correction (median)
    approved: int
    undone: int
    resets: int
    sequences: int = 1
    clean_sequences: int = 0            # sequences that reached a run with no correction

    def to_json(self) -> dict[str, Any]:
        return {"executions": self.executions, "corrections": self.corrections,
                "median_first": self.first, "median_later": self.later,
                "first_without_correction": self.first_clean, "approved": self.approved,
                "undone": self.undone, "resets": self.resets, "sequences": self.sequences,
                "reached_no_correction": self.clean_sequences}


def summarise(sequences: Iterable[list[Execution]]) -> Summary:
    """Medians over sequences of executions, each in order: corrections on its first run, on its
    later runs, and the number of its first run without a correction (sequences that had one)."""
    seqs = [s for s in sequences if s]
    runs = [e for s in seqs for e in s]
    firsts = [s[0].corrections for s in seqs]
    later = [e.corrections for s in seqs for e in s[1:]]
    clean = [next(i for i, e in enumerate(s, 1) if e.corrections == 0) for s in seqs
             if any(e.corrections == 0 for e in s)]
    return Summary(executions=len(runs), corrections=sum(e.corrections for e in runs), first=median(firsts),
                   later=median(later), first_clean=median(clean), approved=sum(e.approved for e in runs),
                   undone=sum(e.undone for e in runs), resets=sum(e.reset for e in runs),
                   sequences=len(seqs), clean_sequences=len(clean))


def by_key(execs: list[Execution]) -> dict[tuple[str, str, str], list[Execution]]:
    """Executions grouped by (user, task, args_key), each group in order; groups in first-seen order."""
    out: dict[tuple[str, str, str], list[Execution]] = {}
    for e in execs:
        out.setdefault((e.user, e.task, e.args_key), []).append(e)
    return out


def by_method(execs: list[Execution], rules_of) -> dict[tuple[str, str], list[list[Execution]]]:
    """Sequences (one per user and task key) grouped by (family, rules); `rules_of(execution)` gives
    the rules ("adaptive", "paper", or "unknown" for a log written before sessions recorded them)."""
    out: dict[tuple[str, str], dict[tuple[str, str, str], list[Execution]]] = {}
    for e in execs:
        method = (e.family or "unknown", rules_of(e))
        out.setdefault(method, {}).setdefault((e.user, e.task, e.args_key), []).append(e)
    return {m: list(seqs.values()) for m, seqs in sorted(out.items())}
